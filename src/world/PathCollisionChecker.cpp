#include "csc3d/world/PathCollisionChecker.h"

#include "csc3d/core/Units.h"

#include <algorithm>
#include <cmath>

namespace csc3d
{
    namespace
    {
        constexpr double kInf = std::numeric_limits<double>::infinity();
        constexpr double kEps = std::numeric_limits<double>::epsilon();

        /** The interval of t in which a scalar a + t d lies in [lo, hi]; false when empty. */
        bool linearInterval(double a, double d, double lo, double hi, double &t0, double &t1)
        {
            if (d == 0.0)
            {
                if (a < lo || a > hi)
                    return false;
                t0 = -kInf;
                t1 = kInf;
                return true;
            }
            double u = (lo - a) / d, v = (hi - a) / d;
            if (u > v)
                std::swap(u, v);
            t0 = u;
            t1 = v;
            return true;
        }

        /** The branch and bound of a curve that turns about an axis (see the file description):
            Curve gives point(phi) and deviation(w), a bound on how far a piece turning w <= pi/2
            strays from its chord, every point from the chord point at the same fraction. */
        template <typename Curve>
        struct TurnSearch
        {
            Curve curve;
            const Obstacle *obstacle;
            double grow;
            double guard;  // rounding allowance on the deviation
            long tests{0};

            /** First angle in [phi0, phi1] (w <= pi/2) where the curve is in the grown
                obstacle, or +infinity. */
            double search(double phi0, double phi1, const Eigen::Vector3d &p0, const Eigen::Vector3d &p1, int depth)
            {
                if (obstacle->contains(p0, grow))
                    return phi0;
                const double w = phi1 - phi0;
                const double deviation = curve.deviation(w) + guard;
                const Eigen::Vector3d chord = p1 - p0;
                const double len = chord.norm();
                const Eigen::Vector3d d = len > 0.0 ? Eigen::Vector3d(chord / len) : Eigen::Vector3d::UnitX();
                ++tests;
                const double t = firstSegmentHit(p0, d, len, *obstacle, grow + deviation);
                if (t == kInf)
                    return kInf;
                if (deviation <= kArcLeafSagitta + guard || depth >= 60 || w <= 4.0 * kEps * (1.0 + phi1))
                {
                    // Within 1e-10 m of the chord: a hit. The curve's point at the chord's entry
                    // fraction is within the deviation of the chord's entry point, and the curve
                    // before it is outside the cylinder grown by g (to rounding).
                    const double f = len > 0.0 ? std::min(1.0, std::max(0.0, t / len)) : 0.0;
                    return phi0 + f * w;
                }
                const double mid = 0.5 * (phi0 + phi1);
                const Eigen::Vector3d pm = curve.point(mid);
                const double left = search(phi0, mid, p0, pm, depth + 1);
                if (left != kInf)
                    return left;
                return search(mid, phi1, pm, p1, depth + 1);
            }

            /** First angle in [0, theta] where the curve is in the grown obstacle, or
                +infinity: quarter turns searched in order, then the end point. */
            double first(double theta)
            {
                const int n = std::max(1, static_cast<int>(std::ceil(theta / halfPi)));
                Eigen::Vector3d p0 = curve.point(0.0);
                for (int i = 0; i < n; ++i)
                {
                    const double phi0 = theta * i / n, phi1 = (i + 1 == n) ? theta : theta * (i + 1) / n;
                    const Eigen::Vector3d p1 = curve.point(phi1);
                    const double phi = search(phi0, phi1, p0, p1, 0);
                    if (phi != kInf)
                        return phi;
                    p0 = p1;
                }
                return obstacle->contains(p0, grow) ? theta : kInf;  // the end point itself
            }
        };

        /** A circular arc: it strays from a chord by at most the sagitta 2 r sin^2(w / 4). */
        struct ArcCurve
        {
            const CircularArc *arc;
            Eigen::Vector3d point(double phi) const { return arcPoint(*arc, phi); }
            double deviation(double w) const
            {
                const double sq = std::sin(0.25 * w);
                return 2.0 * arc->radius * sq * sq;
            }
        };

        /** A helix: its height is linear in phi, so it strays from the chord point at the same
            fraction only horizontally, by the error of linear interpolation of a circle of
            radius r over w, at most r w^2 / 8. */
        struct HelixCurve
        {
            const Helix *helix;
            Eigen::Vector3d point(double phi) const { return helix->point(phi); }
            double deviation(double w) const { return 0.125 * helix->radius * w * w; }
        };
    }  // namespace

    double firstSegmentHit(const Eigen::Vector3d &a, const Eigen::Vector3d &d, double length,
                           const Obstacle &obstacle, double grow, double limit)
    {
        const double len = std::min(length, limit);
        if (!(len >= 0.0))
            return kInf;
        const double R = obstacle.radius + grow;
        // Vertical range.
        double t0 = 0.0, t1 = len;
        double z0, z1;
        if (!linearInterval(a.z(), d.z(), -grow, obstacle.height + grow, z0, z1))
            return kInf;
        t0 = std::max(t0, z0);
        t1 = std::min(t1, z1);
        if (t0 > t1)
            return kInf;
        // Horizontal range: |q + t e| <= R, q = a_xy - c, e = d_xy.
        const double qx = a.x() - obstacle.centre.x(), qy = a.y() - obstacle.centre.y();
        const double ex = d.x(), ey = d.y();
        const double A = ex * ex + ey * ey;
        if (A <= 1e-30)
        {
            if (qx * qx + qy * qy > R * R)
                return kInf;
            return t0;
        }
        const double tc = -(qx * ex + qy * ey) / A;
        const double mx = qx + tc * ex, my = qy + tc * ey;
        const double m = std::sqrt(mx * mx + my * my);
        if (m > R)
            return kInf;
        const double half = std::sqrt((R - m) * (R + m) / A);
        t0 = std::max(t0, tc - half);
        t1 = std::min(t1, tc + half);
        if (t0 > t1)
            return kInf;
        return t0;
    }

    double firstArcHit(const CircularArc &arc, const Obstacle &obstacle, double grow, double limit, long *tests)
    {
        if (!(arc.radius > 0.0) || !(arc.angle > 0.0))
        {
            if (tests)
                ++*tests;
            return (limit >= 0.0 && obstacle.contains(arcPoint(arc, 0.0), grow)) ? 0.0 : kInf;
        }
        const double theta = std::min(arc.angle, limit / arc.radius);
        if (!(theta >= 0.0))
            return kInf;
        // Cheap rejection: the whole circle is farther from the axis than radius + grow.
        const double dx = arc.centre.x() - obstacle.centre.x(), dy = arc.centre.y() - obstacle.centre.y();
        const double reach = obstacle.radius + grow + arc.radius;
        if (dx * dx + dy * dy > reach * reach)
            return kInf;

        TurnSearch<ArcCurve> f{ArcCurve{&arc}, &obstacle, grow, 0.0};
        f.guard = 8.0 * kEps * (arc.centre.cwiseAbs().maxCoeff() + arc.radius);
        const double phi = f.first(theta);
        const double result = phi == kInf ? kInf : phi * arc.radius;
        if (tests)
            *tests += f.tests;
        return result;
    }
}  // namespace csc3d

namespace csc3d
{
    double firstHelixHit(const Helix &helix, const Obstacle &obstacle, double grow, double limit, long *tests)
    {
        const double perAngle = helix.length() > 0.0 && helix.angle > 0.0 ? helix.length() / helix.angle : 0.0;
        if (!(helix.radius > 0.0) || !(helix.angle > 0.0) || !(perAngle > 0.0))
        {
            if (tests)
                ++*tests;
            return (limit >= 0.0 && obstacle.contains(helix.point(0.0), grow)) ? 0.0 : kInf;
        }
        const double theta = std::min(helix.angle, limit / perAngle);
        if (!(theta >= 0.0))
            return kInf;
        // Cheap rejections: the whole circle is farther from the axis than radius + grow, or the
        // height range misses the grown cylinder's.
        const double dx = helix.centre.x() - obstacle.centre.x(), dy = helix.centre.y() - obstacle.centre.y();
        const double reach = obstacle.radius + grow + helix.radius;
        if (dx * dx + dy * dy > reach * reach)
            return kInf;
        const double z0 = helix.centre.z(), z1 = helix.point(theta).z();
        if (std::max(z0, z1) < -grow || std::min(z0, z1) > obstacle.height + grow)
            return kInf;

        TurnSearch<HelixCurve> f{HelixCurve{&helix}, &obstacle, grow, 0.0};
        f.guard = 8.0 * kEps * (helix.centre.cwiseAbs().maxCoeff() + helix.radius + std::abs(z1));
        const double phi = f.first(theta);
        if (tests)
            *tests += f.tests;
        return phi == kInf ? kInf : phi * perAngle;
    }
}  // namespace csc3d
