// Internal to DubinsAirplaneSolver.cpp, through DubinsAirplaneLevel.h: what the low case of a
// pair with level ends is solved from (docs/dubins-airplane.md section 3, "Level ends"): one
// side's transition radii and constants, the height balance of a word at a flight-path angle, the
// points where it may jump (the splits), and the bracketed root of a monotone piece.
// Its functions keep internal linkage (an unnamed namespace), so that the compiler treats them as
// it did when they were one file with the solver; nothing else may include it.
#ifndef CSC3D_SRC_CORE_DUBINS_AIRPLANE_LEVEL_HALF_H
#define CSC3D_SRC_CORE_DUBINS_AIRPLANE_LEVEL_HALF_H

#include "DubinsAirplaneBuild.h"
#include "DubinsPlanView.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace csc3d
{
    namespace
    {
        /** Where a piece of the pitch range ends at a point where F_w may jump, it is evaluated
            this far (in sigma = |sin gamma|) inside the piece: beyond where a turn angle within
            kAngleSnap of a whole turn is taken as none. */
        constexpr double kPieceInset = 1e-9;
        /** Steps of the bracketed root search of a monotone piece (Newton's, kept in the
            bracket). */
        constexpr int kMonotoneRootSteps = 100;
        /** The search of a monotone piece stops when |f| is this fraction of the tolerance at which
            a root is accepted (or the bracket is a few ulps wide): as far as the bisection of the
            scan goes. */
        constexpr double kMonotoneRootAim = 1e-6;

        /** A value of a monotone function, its derivative, and the length in closed form of the
            path it closes where it vanishes. */
        struct Slope
        {
            double f, df, length;
        };

        /** A root of a height balance: the flight-path angle, and the length of its path. */
        struct LevelRoot
        {
            double gamma, length;
        };

        /** The roots of one word on a half: at most one at level and one on each of the at most
            five pieces between its splits (levelSplits()), so held without an allocation. */
        struct LevelRoots
        {
            std::array<LevelRoot, 6> roots{};
            int n{0};
            void push_back(const LevelRoot &r)
            {
                if (n < static_cast<int>(roots.size()))
                    roots[n++] = r;
            }
            const LevelRoot *begin() const { return roots.data(); }
            const LevelRoot *end() const { return roots.data() + n; }
        };

        /** The root of a function \e f (returning a Slope) that is strictly monotone on [a, b], with
            f(a) = fa and f(b) = fb, one of which may be NaN: not evaluated yet, and evaluated only
            when a step would leave the bracket (no root there when f has the same sign at both
            ends). Newton's method from \e x0 (or the midpoint when x0 is outside), kept in the
            bracket, which every step shrinks; a bisection when a step would leave it, once the
            unknown end is known. Appends the
            root to \e out when |f| there is at most \e tol (a sign change across a jump is no
            root). */
        template <class F>
        void monotoneRoot(const F &f, double a, double b, double fa, double fb, double x0, double tol,
                          LevelRoots &out)
        {
            LevelRoot best{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()};
            double bestF = std::numeric_limits<double>::infinity();
            auto visit = [&](double x, const Slope &v) {
                if (std::abs(v.f) < bestF)
                {
                    bestF = std::abs(v.f);
                    best = {x, v.length};
                }
            };
            // the sign f takes at a, from the end that is known
            const double signA = !std::isnan(fa) ? fa : -fb;
            double x = x0 > a && x0 < b ? x0 : 0.5 * (a + b);
            for (int it = 0; it < kMonotoneRootSteps && bestF > kMonotoneRootAim * tol; ++it)
            {
                if (!(x > a && x < b))
                {
                    // a step out of the bracket: its unknown end first, then the midpoint
                    const bool low = std::isnan(fa);
                    double &fEnd = low ? fa : fb;
                    if (std::isnan(fEnd))
                    {
                        const double e = low ? a : b;
                        const Slope v = f(e);
                        if (!std::isfinite(v.f))
                            return;
                        visit(e, v);
                        fEnd = v.f;
                        if (v.f != 0.0 && (v.f > 0.0) == ((low ? fb : fa) > 0.0))
                            return;  // the same sign at both ends: no root on the piece
                        if (v.f == 0.0)
                            break;
                    }
                    x = 0.5 * (a + b);
                }
                const Slope v = f(x);
                if (!std::isfinite(v.f))
                    return;
                visit(x, v);
                if (v.f == 0.0 || !(b - a > 1e-15 * std::max(1.0, std::abs(a))))
                    break;
                if ((v.f > 0.0) == (signA > 0.0))
                {
                    a = x;
                    fa = v.f;
                }
                else
                {
                    b = x;
                    fb = v.f;
                }
                const double step = v.f / v.df;
                if (std::abs(step) <= 1e-15 * std::max(1.0, std::abs(x)) && bestF <= tol)
                    break;  // Newton's step is below the rounding of x: as close as it gets
                x = std::isfinite(step) ? x - step : 0.5 * (a + b);
            }
            if (bestF <= tol)
                out.push_back(best);
        }

        /** The geometry of word \e w over the half of the pitch range on the side of the climb,
            gamma = side asin(sigma), sigma in [0, sin gamma_max]: with level ends both
            transitions move their ends forward along their headings, P = p0 + sigma r1 h1 and
            Q = pf - sigma r2 h2, at radii r1, r2 fixed on the half (section 2), so the centres'
            difference D = c2 - c1 is linear in sigma. */
        struct LevelHalf
        {
            int side;
            double r1, r2, sigmaMax;
            /** cos gamma_max / sin gamma_max. */
            double cotMax;
            /** The transitions' radii signed as signedTransitionRadius() signs them: the start's
                a pull-up climbing, the goal's a push-over. */
            double signedR1() const { return side * r1; }
            double signedR2() const { return -side * r2; }
        };

        /** What the halves take of the vehicle and the pitch bound alone: sin and cot gamma_max,
            and the radii of a pull-up and a push-over from or to level (transitionRadius()). */
        struct LevelConstants
        {
            double airspeed, loadFactor, gravity, gmax;
            double sigmaMax, cotMax, pullUp, pushOver;
        };

        /** The LevelConstants of the problem's vehicle and bound, remembered for the last ones a
            thread asked: the solves of one state space, mission or benchmark ask the same, and
            their sine and square roots were 3 % of a level pair's time. */
        const LevelConstants &levelConstants(const Problem &pb)
        {
            const Vehicle &v = pb.vehicle;
            thread_local LevelConstants c{std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
            if (!(c.airspeed == v.airspeed() && c.loadFactor == v.loadFactor() && c.gravity == v.gravity() &&
                  c.gmax == pb.gmax))
            {
                const double s = std::sin(pb.gmax), g = 0.5 * pb.gmax;
                c = {v.airspeed(), v.loadFactor(), v.gravity(), pb.gmax, s, std::sqrt(1.0 - s * s) / s,
                     transitionRadius(v, 0.0, g), transitionRadius(v, g, 0.0)};
            }
            return c;
        }

        /** The half of side \e side: climbing, a pull-up from level and a push-over to it; the
            reverse descending. */
        LevelHalf levelHalf(const Problem &pb, int side)
        {
            const LevelConstants &c = levelConstants(pb);
            return {side, side > 0 ? c.pullUp : c.pushOver, side > 0 ? c.pushOver : c.pullUp, c.sigmaMax, c.cotMax};
        }

        /** The height balance of a word at one flight-path angle with level ends: f as
            balanceOf()'s, the plan view's length \e Lh and its straight's direction \e u (of a
            word with one), between the ends \e e. */
        struct LevelBalance
        {
            double f, Lh;
            Eigen::Vector2d u;
            Ends e;
        };

        /** The balance of word \e w at \e gamma on the half \e h (its transitions a pull-up and a
            push-over climbing, the reverse descending): balanceOf(), the plan view's length by
            dubinsLength(), which finds a word of two turns of one sense without an atan2. */
        LevelBalance levelBalance(const Problem &pb, const LevelHalf &h, DubinsWord w, double gamma)
        {
            const Ends e = endsFor(pb, gamma, h.signedR1(), h.signedR2());
            LevelBalance b{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(),
                           Eigen::Vector2d::UnitX(), e};
            Turns t;
            bool turned;
            if (dubinsLength(e.P.head<2>(), pb.head1, e.Q.head<2>(), pb.head2, pb.rh, w, b.Lh, t, turned))
            {
                b.u = t.u;
                b.f = heightBalance(e, b.Lh);
            }
            return b;
        }

        /** The values of sigma in (0, sigmaMax) where F_w of a CSC word may jump or end: a turn
            angle wraps (a1 = 0: the line from P along h1 touches the goal circle; a2 = 0: the line
            into Q along h2 touches the start circle; both conditions linear in sigma), and for an
            inner tangent the centres 2 rh apart (quadratic), where \e edge is set. Sorted; at most
            four. */
        int levelSplits(const Problem &pb, const LevelHalf &h, DubinsWord w, std::array<double, 4> &out, bool &edge)
        {
            edge = false;
            const int s1 = firstSense(w), s2 = lastSense(w);
            const double R = pb.rh;
            const Eigen::Vector2d h1 = pb.h1.head<2>(), h2 = pb.h2.head<2>();
            const Eigen::Vector2d p0 = pb.p0.head<2>(), pf = pb.pf.head<2>();
            const Eigen::Vector2d c1 = centreOf(p0, pb.head1, s1, R), c2 = centreOf(pf, pb.head2, s2, R);
            int n = 0;
            auto add = [&](double s) {
                if (s > 0.0 && s < h.sigmaMax)
                    out[n++] = s;
            };
            // cross(h1, c2(sigma) - P(sigma)) = s2 R, c2 - P = (c2 - p0) - sigma r2 h2
            const double k12 = cross2(h1, h2);
            if (k12 != 0.0)
            {
                add((cross2(h1, c2 - p0) - s2 * R) / (h.r2 * k12));
                // cross(h2, c1(sigma) - Q(sigma)) = s1 R, c1 - Q = (c1 - pf) + sigma r1 h1
                add((s1 * R - cross2(h2, c1 - pf)) / (h.r1 * -k12));
            }
            if (s1 != s2)
            {
                // |D0 - sigma m|^2 = 4 R^2, m = r1 h1 + r2 h2
                const Eigen::Vector2d D0 = c2 - c1, m = h.r1 * h1 + h.r2 * h2;
                const double qa = m.squaredNorm(), qb = -2.0 * D0.dot(m), qc = D0.squaredNorm() - 4.0 * R * R;
                const double disc = qb * qb - 4.0 * qa * qc;
                if (qa > 0.0 && disc >= 0.0)
                {
                    const double sq = std::sqrt(disc);
                    const int before = n;
                    add((-qb - sq) / (2.0 * qa));
                    add((-qb + sq) / (2.0 * qa));
                    edge = n > before;
                }
            }
            for (int i = 1; i < n; ++i)
                for (int j = i; j > 0 && out[j] < out[j - 1]; --j)
                    std::swap(out[j], out[j - 1]);
            return n;
        }
    }  // namespace
}  // namespace csc3d

#endif
