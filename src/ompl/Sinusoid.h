#ifndef CSC3D_OMPL_SRC_SINUSOID_H
#define CSC3D_OMPL_SRC_SINUSOID_H

// Closed-form extremes and level crossings of f(phi) = c + a cos(phi) + b sin(phi) on
// [0, span]: every coordinate of a point or a tangent of a circular arc has this form
// (CircularArc::at: P = centre + r (cos phi radial + sin phi t0), T = cos phi t0 - sin phi radial).

#include <cmath>
#include <limits>

namespace csc3d
{
    namespace ompl
    {
        namespace detail
        {
            constexpr double twoPi = 6.283185307179586476925286766559;

            /** \brief Reduces \e x into [0, 2 pi). */
            inline double wrapPositive(double x)
            {
                double r = std::fmod(x, twoPi);
                if (r < 0.0)
                    r += twoPi;
                if (r >= twoPi)
                    r = 0.0;
                return r;
            }

            /** \brief Smallest phi in [0, span] where c + a cos(phi) + b sin(phi) leaves [lo, hi],
                or infinity when it stays inside. */
            inline double firstExit(double c, double a, double b, double span, double lo, double hi)
            {
                const double inf = std::numeric_limits<double>::infinity();
                const double f0 = c + a;
                if (!(f0 >= lo && f0 <= hi))
                    return 0.0;
                const double amp = std::hypot(a, b);
                if (!(amp > 0.0) || !(span > 0.0))
                    return inf;
                // f = c + amp cos(phi - phi0)
                const double phi0 = std::atan2(b, a);
                double first = inf;
                const double qh = (hi - c) / amp;  // above hi where cos(phi - phi0) > qh
                if (qh < 1.0)
                {
                    if (qh <= -1.0)
                        return 0.0;
                    first = std::fmin(first, wrapPositive(phi0 - std::acos(qh)));
                }
                const double ql = (lo - c) / amp;  // below lo where cos(phi - phi0) < ql
                if (ql > -1.0)
                {
                    if (ql >= 1.0)
                        return 0.0;
                    first = std::fmin(first, wrapPositive(phi0 + std::acos(ql)));
                }
                return first <= span ? first : inf;
            }

            /** \brief max |c + a cos(phi) + b sin(phi)| over phi in [0, span]. */
            inline double maxAbs(double c, double a, double b, double span)
            {
                const double amp = std::hypot(a, b);
                double m = std::fmax(std::fabs(c + a), std::fabs(c + a * std::cos(span) + b * std::sin(span)));
                if (!(amp > 0.0))
                    return m;
                const double phi0 = std::atan2(b, a);
                // Extremes at phi0 + k pi: f = c + amp (k even) or c - amp (k odd).
                for (int k = -2; k <= 4; ++k)
                {
                    const double phi = phi0 + k * (twoPi / 2.0);
                    if (phi >= 0.0 && phi <= span)
                        m = std::fmax(m, std::fabs(c + ((k % 2 == 0) ? amp : -amp)));
                }
                return m;
            }
        }  // namespace detail
    }      // namespace ompl
}  // namespace csc3d

#endif
