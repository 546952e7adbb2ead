// Internal to DubinsAirplaneSolver.cpp, which includes it once: the low case of a pair with level
// ends solved piece by piece in closed-form brackets, without a scan (docs/dubins-airplane.md
// section 3, "Level ends"), from the pieces of DubinsAirplaneLevelHalf.h.
// Its functions keep internal linkage (an unnamed namespace), so that the compiler treats them as
// it did when they were one file with the solver; nothing else may include it.
#ifndef CSC3D_SRC_CORE_DUBINS_AIRPLANE_LEVEL_H
#define CSC3D_SRC_CORE_DUBINS_AIRPLANE_LEVEL_H

#include "DubinsAirplaneBuild.h"
#include "DubinsAirplaneLevelHalf.h"
#include "DubinsAirplaneSteep.h"
#include "DubinsPlanView.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace csc3d
{
    namespace
    {
        /** A path that climbs |dz| over a horizontal length of at least \e B is at least
            sqrt(B^2 + dz^2) long (the length of a curve is at least that of its chord in the
            plane of horizontal and vertical arc length); for B <= 0, |dz|. */
        double climbBound(double B, double dz)
        {
            B = std::max(B, 0.0);
            return std::sqrt(B * B + dz * dz);
        }

        /** A bound prunes a word or a piece only when it exceeds the shortest path found by more than this
            fraction: a path whose length equals the bound in exact arithmetic is still solved,
            whatever the rounding of the two. */
        constexpr double kBoundMargin = 1e-12;

        /** Up to this tan(g / 2) wholeClimbBound() takes g from below by a series (within 3e-5 of
            it), beyond it by atan. */
        constexpr double kBoundSeriesMax = 0.5;

        /** Newton and secant steps that wholeClimbBound() takes toward the largest angle a
            root can have. */
        constexpr int kBoundSteps = 2;

        /** The length of a whole path (both transitions to gamma = side g and the word at gamma)
            that climbs D = |dz| on the half \e h with its root at g (sin g = sg, cos g = cg):
            with rho = r1 + r2 its plan view is Lh = (D - rho (1 - cos g)) / tan g, so its length
            l(g) = rho g + (D - rho (1 - cos g)) / sin g, decreasing in g wherever Lh >= 0. */
        double wholeLength(const LevelHalf &h, double D, double g, double sg, double cg)
        {
            // 1 - cos g = sin^2 g / (1 + cos g), without the cancellation
            const double rho = h.r1 + h.r2;
            return rho * g + (D - rho * sg * sg / (1.0 + cg)) / sg;
        }

        /** t = tan(g / 2) of the least angle g > 0 at which the two transitions (radii adding up to
            \e rho) and a horizontal length \e L flown at g between them climb D = |dz|: with
            cos(g) G = L sin g + (rho - D) cos g - rho, the smallest positive root of
            (2 rho - D) t^2 - 2 L t + D = 0, t = D / (L + sqrt(L^2 - D (2 rho - D))); NaN where
            there is none. The climb on the straight (levelStraightRoot()), and the bounds of a
            whole path of horizontal length at least L (wholeClimbBound(), levelThreeTurnRoots()). */
        double levelClimbTan(double rho, double D, double L)
        {
            const double disc = L * L - D * (2.0 * rho - D);
            return disc >= 0.0 ? D / (L + std::sqrt(disc)) : std::numeric_limits<double>::quiet_NaN();
        }

        /** The angle beyond which the transitions alone climb more than D (Lh < 0: no root). */
        double steepestWholeRoot(const LevelHalf &h, double D)
        {
            const double rho = h.r1 + h.r2;
            return D < 2.0 * rho ? std::acos(1.0 - D / rho) : halfPi;
        }

        /** A lower bound on the length of a whole path that climbs D = |dz| > 0 on the half
            \e h, at a root on the piece sigma in [sA, sB] where the horizontal length (the
            transitions' and the plan view's) is at least B + kappa (sigma - sA), kappa >= 0. A
            root at g has the horizontal length Hr(g) = (rho + (D - rho) cos g) / sin g
            (wholeLength()), decreasing in g wherever Lh >= 0, so it lies where
            Hr(g) >= B + kappa (sin g - sA), below the angle g* where they are equal, and its
            length is at least l at any angle above g*: the closed-form g* of kappa = 0 (as
            levelStraightRoot(), Ls = B), brought down by kBoundSteps steps that stay above g*,
            or the piece's end. The steps are taken in t = tan(g / 2), in which
            sin g = 2 t / (1 + t^2) and cos g = (1 - t^2) / (1 + t^2): the excess
            Hr - B - kappa (sin g - sA) times 2 t (1 + t^2) > 0 is the polynomial
            P(t) = (D + (2 rho - D) t^2) (1 + t^2) - 2 B t (1 + t^2) - 2 kappa t (2 t - sA (1 + t^2)),
            of the excess's sign, and l = rho g + (D (1 + t^2) - 2 rho t^2) / (2 t): one division a
            step, not a chain of them. climbBound() where this does not apply. */
        double wholeClimbBound(const LevelHalf &h, double D, double B, double kappa, double sA, double sB)
        {
            const double rho = h.r1 + h.r2;
            double hi = levelClimbTan(rho, D, B);
            if (!(D > 0.0) || std::isnan(hi))
                return climbBound(B, D);
            const double k = 2.0 * rho - D;
            auto P = [&](double t) {
                const double u = 1.0 + t * t;
                return (D + k * t * t) * u - 2.0 * B * t * u - 2.0 * kappa * t * (2.0 * t - sA * u);
            };
            auto dP = [&](double t) {
                const double t2 = t * t;
                return 2.0 * k * t * (1.0 + t2) + 2.0 * t * (D + k * t2) - 2.0 * B * (1.0 + 3.0 * t2) -
                       2.0 * kappa * (4.0 * t - sA * (1.0 + 3.0 * t2));
            };
            const double uh = 1.0 + hi * hi;
            // beyond the piece (sin g outside (sA, sB)), or where the transitions alone climb D
            // (cos g <= 1 - D / rho): the piece's steeper end
            if (!(2.0 * hi > sA * uh && 2.0 * hi < sB * uh && D - k * hi * hi > 0.0))
            {
                const double g = std::min(std::asin(sB), steepestWholeRoot(h, D));
                return g > std::asin(sA) ? wholeLength(h, D, g, std::sin(g), std::cos(g)) : climbBound(B, D);
            }
            double fh = P(hi), lo = sA / (1.0 + std::sqrt(1.0 - sA * sA));
            double fl = std::numeric_limits<double>::quiet_NaN();
            for (int i = 0; i < kBoundSteps && kappa > 0.0 && fh < 0.0; ++i)
            {
                double t = std::isnan(fl) ? hi - fh / dP(hi) : hi - fh * (hi - lo) / (fh - fl);
                if (!(t > lo && t < hi))
                    t = 0.5 * (lo + hi);
                const double ft = P(t);
                if (ft <= 0.0)
                {
                    hi = t;
                    fh = ft;
                }
                else
                {
                    lo = t;
                    fl = ft;
                }
            }
            // 2 atan(hi) from below where its alternating series cut after a negative term is within
            // 2 hi^13 / 13 of it: a bound no less valid, without the call
            const double t2 = hi * hi;
            const double odd = 1.0 / 7.0 - t2 * (1.0 / 9.0 - t2 / 11.0);
            const double g = hi <= kBoundSeriesMax ? 2.0 * hi * (1.0 - t2 * (1.0 / 3.0 - t2 * (0.2 - t2 * odd)))
                                                   : 2.0 * std::atan(hi);
            return rho * g + (D * (1.0 + t2) - 2.0 * rho * t2) / (2.0 * hi);
        }

        /** Where the centres of a three-turn word's outer circles come within this times rh, its
            plan view is not bounded by threeTurnPlanBound(): at 0 both places of the middle
            circle give it no turn. */
        constexpr double kThreeTurnApart = 1e-6;

        /** A lower bound on the plan view of a three-turn word with level ends, whose outer circles'
            centres are apart: its middle turn mid is at least half a turn, and its turns
            a1 - mid + a2 (LRL; the opposite for RLR) add up to the heading change chi2 - chi1
            modulo a whole turn, so a1 + mid + a2 >= 2 pi - theta, theta in [0, pi] the angle
            between the headings; less the turns' snapping to none (kAngleSnap each). */
        double threeTurnPlanBound(const Problem &pb)
        {
            const Eigen::Vector2d h1 = pb.h1.head<2>(), h2 = pb.h2.head<2>();
            const double theta = fastAtan2(std::abs(cross2(h1, h2)), h1.dot(h2));
            return pb.rh * (twoPi - theta - 3.0 * kAngleSnap);
        }

        /** The flight-path angles at which three-turn word \e w closes in height on the half
            \e h, by the scan of section 3 over the part of the half where its circles come within
            4 rh (|D0 - sigma m| <= 4 rh, an interval of sigma), at the scan's spacing over the
            whole range or finer; and gamma = 0 when F_w vanishes there. The scan is not made when
            wholeClimbBound() of the horizontal length \e dubins of the shortest Dubins path at the
            configurations' positions (which bounds every path's, its plan view a curve of
            curvature at most 1 / rh between them), or of threeTurnPlanBound() with the
            transitions', exceeds \e prune; a bracket of the scan is
            neither sampled nor searched when a root in it, at an angle no steeper than its
            steeper end, would be longer (wholeLength()) than \e prune, or when its shallower end
            is steeper than where a root's horizontal length falls to \e dubins. */
        std::vector<double> levelThreeTurnRoots(const Problem &pb, const LevelHalf &h, DubinsWord w, double tol,
                                                double dubins, double prune)
        {
            std::vector<double> out;
            const int s1 = firstSense(w), s2 = lastSense(w);
            const Eigen::Vector2d D0 = centreOf(pb.pf.head<2>(), pb.head2, s2, pb.rh) - centreOf(pb.p0.head<2>(), pb.head1, s1, pb.rh);
            const Eigen::Vector2d m = h.r1 * pb.h1.head<2>() + h.r2 * pb.h2.head<2>();
            const double qa = m.squaredNorm(), qb = -2.0 * D0.dot(m), qc = D0.squaredNorm() - 16.0 * pb.rh * pb.rh;
            const double disc = qb * qb - 4.0 * qa * qc;
            if (!(qa > 0.0) || disc < 0.0)
                return out;
            const double sq = std::sqrt(disc);
            // inside the interval, so that the scan's first and last points have a path
            const double sA = std::max(0.0, (-qb - sq) / (2.0 * qa) + kPieceInset);
            const double sB = std::min(h.sigmaMax, (-qb + sq) / (2.0 * qa) - kPieceInset);
            auto f = [&](double gamma) { return levelBalance(pb, h, w, gamma).f; };
            const double D = std::abs(pb.pf.z() - pb.p0.z()), gSteep = steepestWholeRoot(h, D);
            // F_w(0) = dz where the word has a path
            if (sA == 0.0 && D <= tol && std::abs(f(0.0)) <= tol)
                out.push_back(0.0);
            // every path is at least as long horizontally as the Dubins path at the positions
            if (!(sB > sA) || wholeClimbBound(h, D, dubins, 0.0, sA, sB) > prune)
                return out;
            // and its plan view at least threeTurnPlanBound() where the centres stay apart (their
            // difference D0 - sigma m is nearest 0 at sigma = D0.m / m.m), with the transitions'
            // (r1 + r2) sigma besides
            const double rho = h.r1 + h.r2, sNear = std::clamp(D0.dot(m) / qa, sA, sB);
            if ((D0 - sNear * m).norm() >= kThreeTurnApart * pb.rh)
            {
                const double Bc = threeTurnPlanBound(pb);
                if (wholeClimbBound(h, D, Bc + rho * sA, rho, sA, sB) > prune)
                    return out;
                dubins = std::max(dubins, Bc);
            }
            const double a = h.side * std::asin(sA), b = h.side * std::asin(sB);
            const int n = std::max(8, static_cast<int>(std::ceil(pb.scan * std::abs(b - a) / (2.0 * pb.gmax))));
            // a root is no steeper than where the horizontal length falls to that bound
            const double tDubins = levelClimbTan(rho, D, dubins);
            const double gDubins = std::isnan(tDubins) ? halfPi : 2.0 * std::atan(tDubins);
            auto longer = [&](double x0, double x1) {
                const double g = std::min(std::max(std::abs(x0), std::abs(x1)), gSteep);
                return std::min(std::abs(x0), std::abs(x1)) > gDubins ||
                       (g > 0.0 && wholeLength(h, D, g, std::sin(g), std::cos(g)) > prune);
            };
            for (double gamma : roots(f, std::min(a, b), std::max(a, b), n, tol, longer))
                out.push_back(gamma);
            return out;
        }

        /** The flight-path angles at which CSC word \e w closes in height on the half \e h, with
            the lengths of their paths: on each piece between the splits F_w is continuous and
            strictly decreasing in gamma (the length of a CSC word moves at most as fast as its
            ends, docs/dubins-airplane.md section 3), so it has one root where its ends differ in
            sign. \e L0 is the word's plan view from the configurations' own positions (infinite:
            none), where F_w = dz, and \e t0 its straight's direction there (t0.u). A piece is not
            solved when climbBound() of the horizontal length its paths have at least (what they
            have at its start: on it the plan view shrinks no faster than the transitions grow)
            exceeds \e prune. */
        LevelRoots levelRoots(const Problem &pb, const LevelHalf &h, DubinsWord w, int splits,
                              const std::array<double, 4> &at, double L0, const Turns &t0, double tol, double prune)
        {
            // F_w' = -(r1 + r2) sigma + sigma (r1 cos a1 + r2 cos a2) - Lh / cos^2 gamma: the
            // plan view shortens by cos a1 = u.h1 (cos a2 = u.h2) a metre its start (goal) moves
            // along its heading (toward the other end), u the straight's direction: the costate
            // of a word with a straight segment; u.m, m = r1 h1 + r2 h2, is how fast it shortens
            // as sigma grows
            auto shortening = [&](const Eigen::Vector2d &u) {
                return h.r1 * u.dot(pb.h1.head<2>()) + h.r2 * u.dot(pb.h2.head<2>());
            };
            auto slope = [&](double gamma) {
                const LevelBalance b = levelBalance(pb, h, w, gamma);
                const double sigma = std::abs(b.e.sin), c = b.e.cos, Lh = b.Lh;
                const double dL = -shortening(b.u);
                return Slope{b.f, -(h.r1 + h.r2) * sigma - sigma * dL - Lh / (c * c),
                             (h.r1 + h.r2) * std::abs(gamma) + Lh / c};
            };
            LevelRoots out;
            const double dz = pb.pf.z() - pb.p0.z();
            // At gamma = 0 the transitions vanish, and F_w may have a root there that no bracket
            // holds: the rest of a path from a point of a level turn is the rest of that turn,
            // while at any other gamma the ends move and the turn wraps round a whole turn.
            const double nan = std::numeric_limits<double>::quiet_NaN();
            const double f0 = std::isfinite(L0) ? dz : nan;
            const bool rootAtLevel = std::abs(f0) <= tol;
            if (rootAtLevel)
                out.push_back({0.0, L0});
            // gamma increases with sigma on the climbing half, decreases on the other; Newton's
            // start, for the pieces that are solved
            double x0 = std::numeric_limits<double>::quiet_NaN();
            for (int k = rootAtLevel ? 1 : 0; k <= splits; ++k)
            {
                const double sA = k == 0 ? 0.0 : at[k - 1] + kPieceInset;
                const double sB = k == splits ? h.sigmaMax : at[k] - kPieceInset;
                if (!(sB > sA))
                    continue;
                // the end at sigma = 0 is known; a piece after a split has its first end evaluated
                const double a = h.side * (k == 0 ? 0.0 : std::asin(sA));
                double fa = f0, H = L0;
                Eigen::Vector2d u = t0.u;
                if (k > 0)
                {
                    const LevelBalance e = levelBalance(pb, h, w, a);
                    fa = e.f;
                    H = (h.r1 + h.r2) * sA + e.Lh;
                    u = e.u;
                }
                if (!std::isfinite(fa) || climbBound(H, dz) > prune)
                    continue;
                // on a piece the plan view is a constant plus a convex function of D = c2 - c1,
                // which is linear in sigma: |D| for an outer tangent, and for an inner one
                // 2 rh (arg D +- asin(2 rh / |D|)) + S, S = sqrt(|D|^2 - 4 rh^2), whose Hessian is
                // [[4 rh^2 / S, -+2 rh], [-+2 rh, S]] / |D|^2 in the radial and normal directions
                // (positive semi-definite). So it is at least its tangent at sA, of slope -u.m
                const double kappa = std::max(0.0, h.r1 + h.r2 - shortening(u));
                if (wholeClimbBound(h, std::abs(dz), H, kappa, sA, sB) > prune)
                    continue;
                if (std::isnan(x0))
                    x0 = h.side * std::atan(std::abs(dz) / std::max(std::isfinite(L0) ? L0 : 1.0, 1.0));
                const double b = h.side * std::asin(sB);
                if (h.side > 0)
                    monotoneRoot(slope, a, b, fa, nan, x0, tol, out);
                else
                    monotoneRoot(slope, b, a, nan, fa, x0, tol, out);
            }
            return out;
        }

        /** The climb on the straight of a word with level ends, its turns \e turns long and its
            straight \e Ls, in closed form: with g = |gamma|, D = |dz| and rho = r1 + r2, the
            transitions move forward rho sin g and climb rho (1 - cos g). G_w(0) = -D and G_w
            grows wherever the transitions fit on the straight (section 3), so the root there is
            levelClimbTan() of Ls: into \e out (its straightClimb() into \e c), and true, when it
            is below the angle at which the transitions fill the straight (and gamma_max), else
            that angle when G_w vanishes there to the tolerance. */
        bool levelStraightRoot(const Problem &pb, const LevelHalf &h, double turns, double Ls, double dz, double tol,
                               LevelRoot &out, StraightClimb &c)
        {
            const double rho = h.r1 + h.r2, D = std::abs(dz);
            const double sEnd = std::min(h.sigmaMax, Ls / rho * (1.0 - 1e-15));
            if (!(sEnd > 0.0))
                return false;
            // the root's sine 2 t / (1 + t^2) against the end's, so that one of atan and asin is
            // taken, and the sine and cosine are rational in t
            const double tr = levelClimbTan(rho, D, Ls);
            const double q = 1.0 / (1.0 + tr * tr);
            const bool inside = 2.0 * tr * q < sEnd && tr < 1.0;
            const double g = inside ? 2.0 * std::atan(tr) : std::asin(sEnd);
            const double sg = inside ? 2.0 * tr * q : sEnd;
            const double cg = inside ? (1.0 - tr * tr) * q : std::sqrt(1.0 - sEnd * sEnd);
            const double gamma = h.side * g;
            // the transitions of the half: a pull-up and a push-over climbing, the reverse descending
            c = straightClimb(pb, Ls, h.side * sg, cg, h.signedR1(), h.signedR2());
            out = {gamma, turns + rho * g + c.straight / c.cos};
            return std::abs(straightClimbMismatch(c, dz)) <= tol;
        }

        /** A path of the low case, not built yet: its length in closed form, and what builds it. */
        struct LevelCandidate
        {
            double length;
            DubinsWord word;
            double gamma;
            /** The climb on the straight; else the whole path at gamma. */
            bool onStraight;
            /** The word's place in the order of the plan views. */
            int index;
            /** Of two candidates of one length the one of lower rank is kept: the whole path
                before the climb on the straight, each in the order of the words' plan views, so
                that the order in which they are solved does not choose. */
            int rank;
        };

        /** The low case of a pair whose ends are both level, into \e best: first the climb on
            the straight of each CSC word, in the order of the words' plan views from the
            configurations' own positions, then the whole path of each CSC word by its pieces
            (levelRoots()), then the three-turn words by levelThreeTurnRoots(). A word, a piece or
            a bracket is not solved where a bound on the length of its paths (climbBound(),
            wholeClimbBound(), wholeLength(): section 3) exceeds the shortest path found. The paths' lengths
            in closed form, and only the shortest built. Where no word has a root the pair is one
            of the steep cases; where the shortest does not close, the scan decides
            (scannedLowCase()). False when neither steep case has a path: they need a word at
            gamma_max shorter than the horizontal length its climb needs there, less than
            |dz| / tan gamma_max, and no word is shorter than the distance between its ends,
            which the transitions bring closer by at most (r1 + r2) sin gamma_max. */
        bool levelLowCase(const Problem &pb, double scale, DubinsAirplanePath &best)
        {
            const double dz = pb.pf.z() - pb.p0.z();
            const double tol = 1e-7 * scale;
            const LevelHalf h = levelHalf(pb, dz > 0.0 ? 1 : -1);
            const double reach = (pb.pf - pb.p0).head<2>().norm() - (h.r1 + h.r2) * h.sigmaMax;
            const bool steep = !(reach >= std::abs(dz) * h.cotMax * (1.0 + kBoundMargin));
            std::array<std::pair<double, DubinsWord>, 6> order;
            // the words' plan views at the positions, their turns found only for a word solved
            // further (dubinsLength())
            std::array<Turns, 6> plan0;
            std::array<bool, 6> turned{};
            // the climbs on the straight, by word, for the one built
            std::array<StraightClimb, 6> climbs;
            for (int i = 0; i < 6; ++i)
            {
                const DubinsWord w = kWords[i];
                const int k = static_cast<int>(w);
                double L;
                const bool ok = dubinsLength(pb.p0.head<2>(), pb.head1, pb.pf.head<2>(), pb.head2, pb.rh, w, L,
                                             plan0[k], turned[k]);
                order[i] = {ok ? L : std::numeric_limits<double>::infinity(), w};
            }
            // shortest first, words without a path at the positions themselves (infinite) last
            std::sort(order.begin(), order.end(), [](const auto &a, const auto &b) { return a.first < b.first; });
            // the turns of the i-th word (one with a path), and its length from them
            auto turnsOf = [&](int i) -> const Turns & {
                const DubinsWord w = order[i].second;
                const int k = static_cast<int>(w);
                if (!turned[k])
                {
                    dubins2D(pb.p0.head<2>(), pb.head1, pb.pf.head<2>(), pb.head2, pb.rh, w, plan0[k]);
                    turned[k] = true;
                    order[i].first = horizontalLength(plan0[k], pb.rh, w);
                }
                return plan0[k];
            };
            LevelCandidate shortest{std::numeric_limits<double>::infinity(), DubinsWord::LSL, 0.0, false, 0, 0};
            auto consider = [&](const LevelCandidate &c) {
                if (c.length < shortest.length || (c.length == shortest.length && c.rank < shortest.rank))
                    shortest = c;
            };
            // the length beyond which a bound prunes
            auto prune = [&] { return shortest.length * (1.0 + kBoundMargin); };
            auto pruned = [&](double bound) { return bound > prune(); };
            // the root at level of each CSC word (levelRoots() finds it too) before the climbs on
            // the straight, which are then no shorter
            for (int i = 0; i < 6 && std::abs(dz) <= tol; ++i)
                if (!isCCC(order[i].second) && std::isfinite(order[i].first))
                {
                    turnsOf(i);
                    consider({order[i].first, order[i].second, 0.0, false, i, i});
                }
            // the climb on the straight flies the plan view at the positions: its horizontal length
            for (int i = 0; i < 6; ++i)
            {
                const auto &[L0, w] = order[i];
                if (isCCC(w) || !std::isfinite(L0) || climbBound(L0, dz) >= shortest.length)
                    continue;
                // its straight (the turns' angles are found for the path built)
                const Turns &t = plan0[static_cast<int>(w)];
                LevelRoot r;
                if (levelStraightRoot(pb, h, L0 - t.mid, t.mid, dz, tol, r, climbs[static_cast<int>(w)]))
                    consider({r.length, w, r.gamma, true, i, 6 + i});
            }
            for (int i = 0; i < 6; ++i)
            {
                const auto &[L0, w] = order[i];
                if (isCCC(w))
                {
                    for (double gamma : levelThreeTurnRoots(pb, h, w, tol, order[0].first, prune()))
                    {
                        const LevelBalance b = levelBalance(pb, h, w, gamma);
                        consider({(h.r1 + h.r2) * std::abs(gamma) + b.Lh / b.e.cos, w, gamma, false, i, i});
                    }
                    continue;
                }
                std::array<double, 4> at{};
                bool edge = false;
                const int splits = levelSplits(pb, h, w, at, edge);
                // the plan view moves no faster than its ends, which the transitions move by the
                // horizontal length they fly, and jumps by a whole turn at most at each split;
                // past an edge of an inner tangent's existence nothing links it to L0
                const double B = std::isfinite(L0) && !edge ? L0 - twoPi * pb.rh * splits : 0.0;
                if (pruned(climbBound(B, dz)))
                    continue;
                // the straight's direction at the positions is all levelRoots() takes of the turns
                const Turns &t0 = plan0[static_cast<int>(w)];
                for (const LevelRoot &r : levelRoots(pb, h, w, splits, at, L0, t0, tol, prune()))
                    consider({r.length, w, r.gamma, false, i, i});
            }
            if (!std::isfinite(shortest.length))
                return steep;
            if (shortest.onStraight)
            {
                const StraightClimb &c = climbs[static_cast<int>(shortest.word)];
                best = buildStraightClimb(pb, shortest.word, turnsOf(shortest.index), shortest.gamma, c);
            }
            else
            {
                Plan plan;
                plan.gamma = shortest.gamma;
                plan.R = pb.rh;
                plan.word = shortest.word;
                best = build(pb, plan);
            }
            if (!best.ok())
            {
                best = DubinsAirplanePath();
                scannedLowCase(pb, scale, best);
            }
            return steep;
        }
    }  // namespace
}  // namespace csc3d

#endif
