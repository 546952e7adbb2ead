// Internal to DubinsAirplaneSolver.cpp, which includes it once: a pair's problem, the height balance of a word at a flight-path angle, the bounded 1-D root search, and the building of a path from a plan (docs/dubins-airplane.md sections 2 and 3).
// Its functions keep internal linkage (an unnamed namespace), so that the compiler treats them as
// it did when they were one file with the solver; nothing else may include it.
#ifndef CSC3D_SRC_CORE_DUBINS_AIRPLANE_BUILD_H
#define CSC3D_SRC_CORE_DUBINS_AIRPLANE_BUILD_H

#include "DubinsPlanView.h"
#include "csc3d/core/DubinsAirplaneSolver.h"

#include <algorithm>
#include <limits>
#include <vector>

namespace csc3d
{
    namespace
    {
        /** The transition from pitch \e from to \e to at the radius |r| (\e r signed as by
            signedTransitionRadius(), or not). */
        DubinsAirplanePiece transitionPiece(const Eigen::Vector3d &start, double heading, double from, double to,
                                            double r)
        {
            DubinsAirplanePiece p;
            p.kind = DubinsPieceKind::Transition;
            p.start = start;
            p.heading = heading;
            p.startPitch = from;
            p.endPitch = to;
            p.radius = std::abs(r);
            p.sense = to >= from ? 1 : -1;
            p.length = p.radius * std::abs(to - from);
            return p;
        }

        DubinsAirplanePiece transitionPiece(const Vehicle &v, const Eigen::Vector3d &start, double heading,
                                            double from, double to)
        {
            return transitionPiece(start, heading, from, to, transitionRadius(v, from, to));
        }

        /** What one solve works on. */
        struct Problem
        {
            const Vehicle &vehicle;
            Eigen::Vector3d p0, pf;
            double chi1, g1, chi2, g2;
            double gmax, rh;
            int scan;
            /** The horizontal unit vectors of the two headings, and the sines and cosines of the
                two end pitches: what endsFor() needs for every gamma, computed once. */
            Eigen::Vector3d h1{Eigen::Vector3d::UnitX()}, h2{Eigen::Vector3d::UnitX()};
            double sinG1{0.0}, cosG1{1.0}, sinG2{0.0}, cosG2{1.0};
            /** The two headings with their normals, for the plan view. */
            Heading head1{0.0, Eigen::Vector2d::UnitY()}, head2{0.0, Eigen::Vector2d::UnitY()};
        };

        /** The end of the start transition (P) and the start of the goal transition (Q) for
            the flight-path angle \e gamma between them. */
        struct Ends
        {
            Eigen::Vector3d P, Q;
            /** sin gamma and cos gamma. */
            double sin, cos;
        };

        /** What a transition of signed radius \e r (positive: a pull-up) from the pitch of sine
            \e sinFrom and cosine \e cosFrom to that of \e sinTo and \e cosTo moves the position by,
            along the heading \e h and up. */
        Eigen::Vector3d transitionOffset(double r, const Eigen::Vector3d &h, double sinFrom, double cosFrom, double sinTo,
                                         double cosTo)
        {
            return r * (sinTo - sinFrom) * h + r * (cosFrom - cosTo) * Eigen::Vector3d::UnitZ();
        }

        /** The radius of a transition from pitch \e from to \e to (transitionRadius()), signed
            positive for a pull-up: the sense of transitionPiece(). */
        double signedTransitionRadius(const Vehicle &v, double from, double to)
        {
            return (to >= from ? 1.0 : -1.0) * transitionRadius(v, from, to);
        }

        /** The ends for the flight-path angle \e gamma, the transitions' signed radii \e r1 and
            \e r2 given (signedTransitionRadius()): the ends of transitionPiece() in closed form,
            from the sines and cosines of their pitches (DubinsAirplanePiece::at() with
            s = length). */
        Ends endsFor(const Problem &pb, double gamma, double r1, double r2)
        {
            const double sg = std::sin(gamma), cg = std::cos(gamma);
            Ends e;
            e.sin = sg;
            e.cos = cg;
            e.P = pb.p0 + transitionOffset(r1, pb.h1, pb.sinG1, pb.cosG1, sg, cg);
            e.Q = pb.pf - transitionOffset(r2, pb.h2, sg, cg, pb.sinG2, pb.cosG2);
            return e;
        }

        Ends endsFor(const Problem &pb, double gamma)
        {
            return endsFor(pb, gamma, signedTransitionRadius(pb.vehicle, pb.g1, gamma),
                           signedTransitionRadius(pb.vehicle, gamma, pb.g2));
        }

        /** One way to build a path: the flight-path angle, the horizontal radius, the word,
            whole helix turns and where, an intermediate turn through psi. */
        struct Plan
        {
            DubinsAltitudeCase altitudeCase{DubinsAltitudeCase::Low};
            double gamma{0.0};
            double R{0.0};
            DubinsWord word{DubinsWord::LSL};
            int turns{0};
            bool turnsAtStart{true};
            bool intermediate{false};
            bool intermediateAtEnd{false};
            /** The word flown after (before) the partial turn psi with an intermediate turn. */
            DubinsWord restWord{DubinsWord::LSL};
            double psi{0.0};
        };

        /** The height balance of a word at a flight-path angle: \e f the height still to climb
            between P and Q minus what the word climbs at gamma with its extra helix turns (NaN:
            no path), the word's plan view \e t and the ends \e e. */
        struct Balance
        {
            double f;
            Turns t;
            Ends e;
        };

        /** The height a path between the ends \e e climbs beyond what a plan view \e Lh long
            climbs at their flight-path angle: the function whose root is gamma. */
        double heightBalance(const Ends &e, double Lh) { return (e.Q.z() - e.P.z()) - Lh * (e.sin / e.cos); }

        /** balanceOf() between the ends \e e. */
        Balance balanceOf(const Problem &pb, DubinsWord w, int turns, const Ends &e)
        {
            Balance b{std::numeric_limits<double>::quiet_NaN(), Turns(), e};
            if (dubins2D(b.e.P.head<2>(), pb.head1, b.e.Q.head<2>(), pb.head2, pb.rh, w, b.t))
                b.f = heightBalance(b.e, horizontalLength(b.t, pb.rh, w) + twoPi * turns * pb.rh);
            return b;
        }

        Balance balanceOf(const Problem &pb, DubinsWord w, int turns, double gamma)
        {
            return balanceOf(pb, w, turns, endsFor(pb, gamma));
        }

        /** balanceOf(pb, w, turns, gamma).f: the function whose root is gamma. */
        double heightMismatch(const Problem &pb, DubinsWord w, int turns, double gamma)
        {
            return balanceOf(pb, w, turns, gamma).f;
        }

        /** Bisection of f on [a, b], f(a) = fa and f(b) of opposite signs; appends the root to
            \e out when |f| there is at most \e tol (a sign change across a jump is no root). */
        template <class F>
        void bisect(const F &f, double a, double b, double fa, double tol, std::vector<double> &out)
        {
            for (int it = 0; it < 200 && b - a > 1e-15 * std::max(1.0, std::abs(a)); ++it)
            {
                const double m = 0.5 * (a + b), fm = f(m);
                if (!std::isfinite(fm))
                    return;
                if (fm == 0.0)
                {
                    a = b = m;
                    break;
                }
                if ((fm > 0.0) == (fa > 0.0))
                {
                    a = m;
                    fa = fm;
                }
                else
                    b = m;
            }
            const double fa2 = f(a), fb2 = f(b);
            const double r = std::abs(fa2) <= std::abs(fb2) ? a : b;
            if (std::min(std::abs(fa2), std::abs(fb2)) <= tol)
                out.push_back(r);
        }

        /** Roots of f on [lo, hi]: a scan of n intervals, each sign change bisected; and at
            each sample where f comes closest to zero without changing sign (a local minimum of
            |f| on the scan), the extremum between its neighbours found by golden-section
            search: when it reaches the other sign, the two roots on either side are bisected
            too (two roots closer than the scan's spacing). A root is kept when |f| there is at
            most \e tol. \e skip(a, b) true: no root in [a, b] is wanted (neither searched nor
            sampled where nothing wanted needs it), and none in any interval that holds it. */
        template <class F, class Skip>
        std::vector<double> roots(const F &f, double lo, double hi, int n, double tol, const Skip &skip)
        {
            std::vector<double> out;
            std::vector<double> x(n + 1), y(n + 1, std::numeric_limits<double>::quiet_NaN());
            std::vector<char> wanted(n, 0);
            for (int i = 0; i <= n; ++i)
                x[i] = i == n ? hi : lo + (hi - lo) * static_cast<double>(i) / n;
            for (int i = 0; i < n; ++i)
                wanted[i] = !skip(x[i], x[i + 1]);
            // a sample is taken where an interval that a bisection (its own two) or a
            // golden-section search (the two either side of a sample beside it) may search is
            // wanted; the rest stay NaN, which neither searches
            for (int i = 0; i <= n; ++i)
            {
                bool need = false;
                for (int j = std::max(0, i - 2); j <= std::min(n - 1, i + 1); ++j)
                    need = need || wanted[j];
                if (!need)
                    continue;
                y[i] = f(x[i]);
                if (y[i] == 0.0)
                    out.push_back(x[i]);
            }
            for (int i = 0; i < n; ++i)
            {
                if (!std::isfinite(y[i]) || !std::isfinite(y[i + 1]) || y[i] == 0.0 || y[i + 1] == 0.0 ||
                    (y[i] > 0.0) == (y[i + 1] > 0.0) || skip(x[i], x[i + 1]))
                    continue;
                bisect(f, x[i], x[i + 1], y[i], tol, out);
            }
            const double invPhi = 0.5 * (std::sqrt(5.0) - 1.0);
            for (int i = 1; i < n; ++i)
            {
                const double y0 = y[i - 1], y1 = y[i], y2 = y[i + 1];
                if (!std::isfinite(y0) || !std::isfinite(y1) || !std::isfinite(y2) || y1 == 0.0)
                    continue;
                const double sg = y1 > 0.0 ? 1.0 : -1.0;
                if (!(sg * y0 > 0.0 && sg * y2 > 0.0 && sg * y1 <= sg * y0 && sg * y1 <= sg * y2) ||
                    skip(x[i - 1], x[i + 1]))
                    continue;
                // minimise g = sg f on [x[i-1], x[i+1]]
                double a = x[i - 1], b = x[i + 1];
                double c = b - invPhi * (b - a), d = a + invPhi * (b - a);
                double gc = sg * f(c), gd = sg * f(d);
                bool broken = !std::isfinite(gc) || !std::isfinite(gd);
                for (int it = 0; it < 80 && !broken && b - a > 1e-15 * std::max(1.0, std::abs(a)); ++it)
                {
                    if (gc < gd)
                    {
                        b = d;
                        d = c;
                        gd = gc;
                        c = b - invPhi * (b - a);
                        gc = sg * f(c);
                        broken = !std::isfinite(gc);
                    }
                    else
                    {
                        a = c;
                        c = d;
                        gc = gd;
                        d = a + invPhi * (b - a);
                        gd = sg * f(d);
                        broken = !std::isfinite(gd);
                    }
                    if (std::min(gc, gd) <= 0.0)
                        break;
                }
                if (broken)
                    continue;
                const double m = gc < gd ? c : d, gm = std::min(gc, gd);
                if (gm == 0.0)
                    out.push_back(m);
                else if (gm < 0.0)
                {
                    bisect(f, x[i - 1], m, y0, tol, out);
                    bisect(f, m, x[i + 1], sg * gm, tol, out);
                }
            }
            return out;
        }

        template <class F>
        std::vector<double> roots(const F &f, double lo, double hi, int n, double tol)
        {
            return roots(f, lo, hi, n, tol, [](double, double) { return false; });
        }

        /** The heading after a piece. */
        double headingAfter(const DubinsAirplanePiece &p)
        {
            return p.kind == DubinsPieceKind::Helix ? p.heading + p.sense * p.turn : p.heading;
        }

        /** Appends pieces to a path in flight order, each from where the last one ended. */
        struct PieceWriter
        {
            /** The most pieces a path has: two transitions, up to four turns (an intermediate
                one among them) and a straight, reserved at once. */
            static constexpr std::size_t kMostPieces = 8;

            PieceWriter(DubinsAirplanePath &p, const Eigen::Vector3d &from, double heading)
              : path(p), pos(from), chi(heading)
            {
                path.pieces.reserve(kMostPieces);
            }

            DubinsAirplanePath &path;
            /** Where the next piece starts, and its heading. */
            Eigen::Vector3d pos;
            double chi;

            void add(DubinsAirplanePiece p)
            {
                p.start = pos;
                p.heading = chi;
                add(p, p.end().position);
            }
            /** add() of a piece whose end, \e end, the caller knows in closed form. */
            void add(DubinsAirplanePiece p, const Eigen::Vector3d &end)
            {
                p.start = pos;
                p.heading = chi;
                pos = end;
                chi = headingAfter(p);
                if (p.length > 0.0)
                    path.pieces.push_back(p);
            }
            /** add() of the last piece: where it ends is for closeOnGoal() to sample. */
            void addLast(DubinsAirplanePiece p)
            {
                p.start = pos;
                p.heading = chi;
                if (p.length > 0.0)
                    path.pieces.push_back(p);
            }
            /** A turn of horizontal radius \e R through \e turn radians at the flight-path angle
                \e pitch. */
            static DubinsAirplanePiece helixPiece(double R, double pitch, int sense, double turn)
            {
                DubinsAirplanePiece p;
                p.kind = DubinsPieceKind::Helix;
                p.startPitch = p.endPitch = pitch;
                p.radius = R;
                p.sense = sense;
                p.turn = turn;
                p.length = R * turn / levelCos(pitch);
                return p;
            }
            void helix(double R, double pitch, int sense, double turn) { add(helixPiece(R, pitch, sense, turn)); }
            /** A straight climb at \e pitch over the horizontal length \e horizontal. */
            static DubinsAirplanePiece straightPiece(double pitch, double horizontal)
            {
                return straightPiece(pitch, horizontal, levelCos(pitch));
            }
            /** straightPiece() from the cosine \e cosPitch of the pitch. */
            static DubinsAirplanePiece straightPiece(double pitch, double horizontal, double cosPitch)
            {
                DubinsAirplanePiece p;
                p.kind = DubinsPieceKind::Straight;
                p.startPitch = p.endPitch = pitch;
                p.length = horizontal / cosPitch;
                return p;
            }
            void straight(double pitch, double horizontal) { add(straightPiece(pitch, horizontal)); }
            void transition(const Vehicle &v, double from, double to) { add(transitionPiece(v, pos, chi, from, to)); }
        };

        /** Sets \e path Solved when its pieces end on the goal configuration (1e-6 max(1, L) m in
            position, 1e-8 in direction). */
        void closeOnGoal(const Problem &pb, DubinsAirplanePath &path)
        {
            // Sampled end against the goal.
            const PathPoint end = path.pieces.empty() ? PathPoint{pb.p0, Eigen::Vector3d::Zero()}
                                                      : path.pieces.back().end();
            const Eigen::Vector3d endDir = path.pieces.empty()
                                               ? Eigen::Vector3d(pb.cosG1 * pb.h1.x(), pb.cosG1 * pb.h1.y(), pb.sinG1)
                                               : end.tangent;
            const Eigen::Vector3d goalDir(pb.cosG2 * pb.h2.x(), pb.cosG2 * pb.h2.y(), pb.sinG2);
            double L = 0.0;
            for (const auto &p : path.pieces)
                L += p.length;
            const bool closes = (end.position - pb.pf).norm() <= 1e-6 * std::max(1.0, L) &&
                                (endDir - goalDir).norm() <= 1e-8 && std::isfinite(L);
            if (closes)
                path.status = DubinsAirplaneStatus::Solved;
        }

        /** Builds the pieces of \e plan and checks that they close on the goal; Solved or
            NoPathWithinPitch. */
        DubinsAirplanePath build(const Problem &pb, const Plan &plan)
        {
            DubinsAirplanePath path;
            path.word = plan.word;
            path.altitudeCase = plan.altitudeCase;
            path.gamma = plan.gamma;
            path.horizontalRadius = plan.R;
            path.helixTurns = plan.turns;
            path.helixTurnsAtStart = plan.turnsAtStart;
            path.intermediateTurn = plan.intermediate;
            path.intermediateTurnAtEnd = plan.intermediate && plan.intermediateAtEnd;
            path.restWord = plan.intermediate ? plan.restWord : plan.word;
            path.status = DubinsAirplaneStatus::NoPathWithinPitch;

            PieceWriter out{path, pb.p0, pb.chi1};
            const double g = plan.gamma;
            auto helix = [&](int sense, double turn) { out.helix(plan.R, g, sense, turn); };
            out.transition(pb.vehicle, pb.g1, g);
            const Ends e = endsFor(pb, g);
            DubinsWord w = plan.word;
            const int s1 = firstSense(w), s2 = lastSense(w);
            const double extra = twoPi * plan.turns;
            double extraStart = plan.turnsAtStart ? extra : 0.0, extraEnd = plan.turnsAtStart ? 0.0 : extra;
            Eigen::Vector2d target = e.Q.head<2>();
            double chiTarget = pb.chi2;
            if (plan.intermediate && !plan.intermediateAtEnd)
            {
                // part psi of the first turn, then the word from the opposite turn on
                helix(s1, plan.psi + extraStart);
                extraStart = 0.0;
                w = plan.restWord;
            }
            else if (plan.intermediate)
            {
                // the word up to the point psi before the goal on the last turn's circle
                const Eigen::Vector2d c2 = centreOf(e.Q.head<2>(), pb.chi2, s2, plan.R);
                chiTarget = pb.chi2 - s2 * plan.psi;
                target = c2 + s2 * plan.R * Eigen::Vector2d(std::sin(chiTarget), -std::cos(chiTarget));
                w = plan.restWord;
            }
            Turns t;
            if (!dubins2D(out.pos.head<2>(), out.chi, target, chiTarget, plan.R, w, t))
                return path;
            helix(firstSense(w), t.a1 + extraStart);
            if (isCCC(w))
                helix(-firstSense(w), t.mid);
            else
                out.straight(g, t.mid);
            if (plan.intermediate && plan.intermediateAtEnd)
            {
                helix(lastSense(w), t.a2);
                helix(s2, plan.psi + extraEnd);
            }
            else
                helix(lastSense(w), t.a2 + extraEnd);
            out.transition(pb.vehicle, g, pb.g2);

            closeOnGoal(pb, path);
            return path;
        }
    }  // namespace
}  // namespace csc3d

#endif
