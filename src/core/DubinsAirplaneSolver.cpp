#include "csc3d/core/DubinsAirplaneSolver.h"

#include "csc3d/core/Bounds.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

// The construction of docs/dubins-airplane.md. Every search is a bounded scan followed by a
// bounded bisection, so nothing here loops without bound; a root is accepted only when the
// function is small there (a sign change across a jump of a Dubins length is not a root), and a
// path only when sampling its end closes on the goal.
namespace csc3d
{
    namespace
    {
        constexpr double twoPi = 2.0 * pi;
        /** Coordinates and separations beyond this are refused: the path's arithmetic would
            lose every digit of the vehicle's radii. */
        constexpr double kMaxCoordinate = 1e12;
        /** More whole helix turns than this are not built (the climb would be absurd, and the
            count must stay an int): such a pair has no path within the bound. */
        constexpr double kMaxHelixTurns = 1e6;
        /** A turn of the horizontal path within this of a whole turn is no turn (rounding). */
        constexpr double kAngleSnap = 1e-10;

        double mod2pi(double a)
        {
            a = std::fmod(a, twoPi);
            if (a < 0.0)
                a += twoPi;
            if (a >= twoPi - kAngleSnap)
                a = 0.0;
            return a;
        }

        int firstSense(DubinsWord w)
        {
            switch (w)
            {
                case DubinsWord::LSL:
                case DubinsWord::LSR:
                case DubinsWord::LRL:
                    return 1;
                default:
                    return -1;
            }
        }

        int lastSense(DubinsWord w)
        {
            switch (w)
            {
                case DubinsWord::LSL:
                case DubinsWord::RSL:
                case DubinsWord::LRL:
                    return 1;
                default:
                    return -1;
            }
        }

        bool isCCC(DubinsWord w) { return w == DubinsWord::RLR || w == DubinsWord::LRL; }

        DubinsWord cscWord(int s1, int s2)
        {
            if (s1 > 0)
                return s2 > 0 ? DubinsWord::LSL : DubinsWord::LSR;
            return s2 > 0 ? DubinsWord::RSL : DubinsWord::RSR;
        }

        constexpr std::array<DubinsWord, 6> kWords{DubinsWord::LSL, DubinsWord::RSR, DubinsWord::LSR,
                                                   DubinsWord::RSL, DubinsWord::RLR, DubinsWord::LRL};

        /** The horizontal Dubins path of one word: turning angles a1, a2 (radians) and the
            middle piece, a straight length (CSC) or the middle turn's angle (CCC). */
        struct Turns
        {
            double a1{0.0}, mid{0.0}, a2{0.0};
        };

        /** Centre of the circle of sense \e s (+1 left) through \e p with heading \e chi:
            p + s R (-sin chi, cos chi). */
        Eigen::Vector2d centreOf(const Eigen::Vector2d &p, double chi, int s, double R)
        {
            return p + s * R * Eigen::Vector2d(-std::sin(chi), std::cos(chi));
        }

        /** Heading at point \e p of the circle of sense \e s about \e c:
            p = c + s R (sin chi, -cos chi). */
        double headingOnCircle(const Eigen::Vector2d &c, const Eigen::Vector2d &p, int s)
        {
            const Eigen::Vector2d r = p - c;
            return std::atan2(s * r.x(), -s * r.y());
        }

        /** The horizontal Dubins path of word \e w from (p0, chi0) to (p1, chi1) at radius R,
            from the circles' centres (Owen, Beard and McLain 2014, section II); false when the
            word has no path. */
        bool dubins2D(const Eigen::Vector2d &p0, double chi0, const Eigen::Vector2d &p1, double chi1, double R,
                      DubinsWord w, Turns &t)
        {
            const int s1 = firstSense(w), s2 = lastSense(w);
            const Eigen::Vector2d c1 = centreOf(p0, chi0, s1, R), c2 = centreOf(p1, chi1, s2, R);
            const Eigen::Vector2d D = c2 - c1;
            const double d = D.norm();
            if (!std::isfinite(d))
                return false;
            if (!isCCC(w))
            {
                double thetaU, straight;
                if (s1 == s2)
                {
                    // Outer tangent: the straight segment is parallel to c2 - c1.
                    straight = d;
                    thetaU = d > 1e-12 * std::max(1.0, R) ? std::atan2(D.y(), D.x()) : chi0;
                }
                else
                {
                    // Inner tangent: c2 - c1 = S u + (s2 - s1) R n(u), n the left normal.
                    if (d < 2.0 * R * (1.0 - 1e-14))
                        return false;
                    straight = std::sqrt(std::max(0.0, (d - 2.0 * R) * (d + 2.0 * R)));
                    thetaU = std::atan2(D.y(), D.x()) - std::atan2((s2 - s1) * R, straight);
                }
                t.a1 = mod2pi(s1 * (thetaU - chi0));
                t.mid = straight;
                t.a2 = mod2pi(s2 * (chi1 - thetaU));
                return true;
            }
            // CCC: a middle circle of the opposite sense touching both (centres 2R apart). Of
            // its two places the one whose middle turn is the longer (at least half a turn) is
            // taken: the only CCC path that can be a shortest Dubins path (Dubins 1957).
            if (d > 4.0 * R)
                return false;
            const Eigen::Vector2d u = d > 1e-12 * std::max(1.0, R) ? Eigen::Vector2d(D / d)
                                                                   : Eigen::Vector2d(std::cos(chi0), std::sin(chi0));
            const Eigen::Vector2d n(-u.y(), u.x());
            const double h = std::sqrt(std::max(0.0, 4.0 * R * R - 0.25 * d * d));
            bool found = false;
            double best = -1.0;
            for (int side = -1; side <= 1; side += 2)
            {
                const Eigen::Vector2d c3 = 0.5 * (c1 + c2) + side * h * n;
                const Eigen::Vector2d m1 = 0.5 * (c1 + c3), m2 = 0.5 * (c2 + c3);
                const double chiA = headingOnCircle(c1, m1, s1), chiB = headingOnCircle(c2, m2, s2);
                Turns c;
                c.a1 = mod2pi(s1 * (chiA - chi0));
                c.mid = mod2pi(-s1 * (chiB - chiA));
                c.a2 = mod2pi(s2 * (chi1 - chiB));
                if (c.mid > best)
                {
                    best = c.mid;
                    t = c;
                    found = true;
                }
            }
            return found;
        }

        double horizontalLength(const Turns &t, double R, DubinsWord w)
        {
            return R * (t.a1 + t.a2) + (isCCC(w) ? R * t.mid : t.mid);
        }

        DubinsAirplanePiece transitionPiece(const Vehicle &v, const Eigen::Vector3d &start, double heading,
                                            double from, double to)
        {
            DubinsAirplanePiece p;
            p.kind = DubinsPieceKind::Transition;
            p.start = start;
            p.heading = heading;
            p.startPitch = from;
            p.endPitch = to;
            p.radius = transitionRadius(v, from, to);
            p.sense = to >= from ? 1 : -1;
            p.length = p.radius * std::abs(to - from);
            return p;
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
        };

        /** The end of the start transition (P) and the start of the goal transition (Q) for
            the flight-path angle \e gamma between them. */
        struct Ends
        {
            Eigen::Vector3d P, Q;
        };

        /** What a transition from pitch \e from to \e to along the heading \e h moves the
            position by: the end of transitionPiece() in closed form, from the sines and cosines of
            its pitches (DubinsAirplanePiece::at() with s = length). */
        Eigen::Vector3d transitionOffset(const Vehicle &v, const Eigen::Vector3d &h, double from, double sinFrom,
                                         double cosFrom, double to, double sinTo, double cosTo)
        {
            if (to == from)
                return Eigen::Vector3d::Zero();
            const double r = (to >= from ? 1.0 : -1.0) * transitionRadius(v, from, to);
            return r * (sinTo - sinFrom) * h + r * (cosFrom - cosTo) * Eigen::Vector3d::UnitZ();
        }

        Ends endsFor(const Problem &pb, double gamma)
        {
            const double sg = std::sin(gamma), cg = std::cos(gamma);
            Ends e;
            e.P = pb.p0 + transitionOffset(pb.vehicle, pb.h1, pb.g1, pb.sinG1, pb.cosG1, gamma, sg, cg);
            e.Q = pb.pf - transitionOffset(pb.vehicle, pb.h2, gamma, sg, cg, pb.g2, pb.sinG2, pb.cosG2);
            return e;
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

        /** Height still to climb between P and Q minus what the word climbs at gamma with
            \e turns extra helix turns: the function whose root is gamma (NaN: no path). */
        double heightMismatch(const Problem &pb, DubinsWord w, int turns, double gamma)
        {
            const Ends e = endsFor(pb, gamma);
            Turns t;
            if (!dubins2D(e.P.head<2>(), pb.chi1, e.Q.head<2>(), pb.chi2, pb.rh, w, t))
                return std::numeric_limits<double>::quiet_NaN();
            const double Lh = horizontalLength(t, pb.rh, w) + twoPi * turns * pb.rh;
            return (e.Q.z() - e.P.z()) - Lh * std::tan(gamma);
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
            most \e tol. */
        template <class F>
        std::vector<double> roots(const F &f, double lo, double hi, int n, double tol)
        {
            std::vector<double> out;
            std::vector<double> x(n + 1), y(n + 1);
            for (int i = 0; i <= n; ++i)
            {
                x[i] = i == n ? hi : lo + (hi - lo) * static_cast<double>(i) / n;
                y[i] = f(x[i]);
                if (y[i] == 0.0)
                    out.push_back(x[i]);
            }
            for (int i = 0; i < n; ++i)
            {
                if (!std::isfinite(y[i]) || !std::isfinite(y[i + 1]) || y[i] == 0.0 || y[i + 1] == 0.0 ||
                    (y[i] > 0.0) == (y[i + 1] > 0.0))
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
                if (!(sg * y0 > 0.0 && sg * y2 > 0.0 && sg * y1 <= sg * y0 && sg * y1 <= sg * y2))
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

        /** The heading after a piece. */
        double headingAfter(const DubinsAirplanePiece &p)
        {
            return p.kind == DubinsPieceKind::Helix ? p.heading + p.sense * p.turn : p.heading;
        }

        /** Appends pieces to a path in flight order, each from where the last one ended. */
        struct PieceWriter
        {
            DubinsAirplanePath &path;
            /** Where the next piece starts, and its heading. */
            Eigen::Vector3d pos;
            double chi;

            void add(DubinsAirplanePiece p)
            {
                p.start = pos;
                p.heading = chi;
                pos = p.end().position;
                chi = headingAfter(p);
                if (p.length > 0.0)
                    path.pieces.push_back(p);
            }
            /** A turn of horizontal radius \e R through \e turn radians at the flight-path angle
                \e pitch. */
            void helix(double R, double pitch, int sense, double turn)
            {
                DubinsAirplanePiece p;
                p.kind = DubinsPieceKind::Helix;
                p.startPitch = p.endPitch = pitch;
                p.radius = R;
                p.sense = sense;
                p.turn = turn;
                p.length = R * turn / std::cos(pitch);
                add(p);
            }
            /** A straight climb at \e pitch over the horizontal length \e horizontal. */
            void straight(double pitch, double horizontal)
            {
                DubinsAirplanePiece p;
                p.kind = DubinsPieceKind::Straight;
                p.startPitch = p.endPitch = pitch;
                p.length = horizontal / std::cos(pitch);
                add(p);
            }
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
                                               ? Eigen::Vector3d(std::cos(pb.g1) * std::cos(pb.chi1),
                                                                 std::cos(pb.g1) * std::sin(pb.chi1), std::sin(pb.g1))
                                               : end.tangent;
            const Eigen::Vector3d goalDir(std::cos(pb.g2) * std::cos(pb.chi2), std::cos(pb.g2) * std::sin(pb.chi2),
                                          std::sin(pb.g2));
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

        /** The straight segment of a climb on the straight (docs/dubins-airplane.md sections 1
            and 3), of horizontal length \e Ls: it pulls up or pushes over from the start pitch to
            \e gamma, flies straight at \e gamma, and turns to the goal pitch. \e straight is the
            horizontal length left between the two transitions (negative when they do not fit),
            \e rise the height the transitions climb. */
        struct StraightClimb
        {
            double straight, rise;
        };

        StraightClimb straightClimb(const Problem &pb, double Ls, double gamma)
        {
            const double sg = std::sin(gamma), cg = std::cos(gamma);
            const Eigen::Vector3d ex = Eigen::Vector3d::UnitX();
            const Eigen::Vector3d o1 = transitionOffset(pb.vehicle, ex, pb.g1, pb.sinG1, pb.cosG1, gamma, sg, cg);
            const Eigen::Vector3d o2 = transitionOffset(pb.vehicle, ex, gamma, sg, cg, pb.g2, pb.sinG2, pb.cosG2);
            return {Ls - o1.x() - o2.x(), o1.z() + o2.z()};
        }

        /** The height the straight of straightClimb() climbs at \e gamma minus the height \e H it
            must climb; NaN when the two transitions do not fit in \e Ls. */
        double straightClimbMismatch(const Problem &pb, double Ls, double H, double gamma)
        {
            const StraightClimb c = straightClimb(pb, Ls, gamma);
            if (c.straight < 0.0)
                return std::numeric_limits<double>::quiet_NaN();
            return c.rise + c.straight * std::tan(gamma) - H;
        }

        /** The path of word \e w (turns \e t of the horizontal Dubins path between the
            configurations) with its turns flown at the end pitches and the straight segment at
            \e gamma, joined to them by transitions on the straight. */
        DubinsAirplanePath buildStraightClimb(const Problem &pb, DubinsWord w, const Turns &t, double gamma)
        {
            DubinsAirplanePath path;
            path.word = path.restWord = w;
            path.altitudeCase = DubinsAltitudeCase::Low;
            path.gamma = gamma;
            path.horizontalRadius = pb.rh;
            path.climbOnStraight = true;
            path.status = DubinsAirplaneStatus::NoPathWithinPitch;
            PieceWriter out{path, pb.p0, pb.chi1};
            out.helix(pb.rh, pb.g1, firstSense(w), t.a1);
            out.transition(pb.vehicle, pb.g1, gamma);
            out.straight(gamma, std::max(0.0, straightClimb(pb, t.mid, gamma).straight));
            out.transition(pb.vehicle, gamma, pb.g2);
            out.helix(pb.rh, pb.g2, lastSense(w), t.a2);
            closeOnGoal(pb, path);
            return path;
        }

        /** Keeps the shorter of \e best and \e p. */
        void keep(DubinsAirplanePath &best, DubinsAirplanePath &&p)
        {
            if (!p.ok())
                return;
            if (!best.ok() || p.length() < best.length())
                best = std::move(p);
        }

        /** The radius R >= rh at which word \e w plus \e turns whole turns at R has horizontal
            length \e Ln between the ends \e e (NaN when there is none the search brackets). */
        double enlargedRadius(const Problem &pb, const Ends &e, DubinsWord w, int turns, double Ln)
        {
            auto G = [&](double R) {
                Turns t;
                if (!dubins2D(e.P.head<2>(), pb.chi1, e.Q.head<2>(), pb.chi2, R, w, t))
                    return std::numeric_limits<double>::quiet_NaN();
                return horizontalLength(t, R, w) + twoPi * turns * R - Ln;
            };
            double lo = pb.rh, glo = G(lo);
            if (!(glo < 0.0))
                return std::numeric_limits<double>::quiet_NaN();
            double hi = lo, ghi = glo;
            for (int i = 0; i < 64 && ghi < 0.0; ++i)
            {
                lo = hi;
                glo = ghi;
                hi *= 1.5;
                ghi = G(hi);
                if (!std::isfinite(ghi))
                    return std::numeric_limits<double>::quiet_NaN();
            }
            if (!(ghi >= 0.0))
                return std::numeric_limits<double>::quiet_NaN();
            for (int it = 0; it < 200 && hi - lo > 1e-14 * hi; ++it)
            {
                const double m = 0.5 * (lo + hi), gm = G(m);
                if (!std::isfinite(gm))
                    return std::numeric_limits<double>::quiet_NaN();
                (gm < 0.0 ? lo : hi) = m;
            }
            const double gl = G(lo), gh = G(hi);
            const double tol = 1e-7 * std::max(1.0, Ln);
            if (std::abs(gh) <= tol)
                return hi;
            if (std::abs(gl) <= tol)
                return lo;
            return std::numeric_limits<double>::quiet_NaN();
        }

        /** The angles psi of an intermediate turn (docs/dubins-airplane.md section 4) at which
            word \e w with \e turns whole turns has horizontal length \e Ln: at the start, part
            psi of the first turn and then the word from the opposite turn; at the end, the word
            with its last turn reversed up to the point psi before the goal on the last circle. */
        std::vector<double> intermediateAngles(const Problem &pb, const Ends &e, DubinsWord w, DubinsWord w2,
                                               int turns, bool atEnd, double Ln, double tol)
        {
            const int s1 = firstSense(w), s2 = lastSense(w);
            const double R = pb.rh;
            const Eigen::Vector2d c1 = centreOf(e.P.head<2>(), pb.chi1, s1, R);
            const Eigen::Vector2d c2 = centreOf(e.Q.head<2>(), pb.chi2, s2, R);
            auto H = [&](double psi) {
                Turns t;
                bool ok;
                if (!atEnd)
                {
                    const double chi = pb.chi1 + s1 * psi;
                    const Eigen::Vector2d q = c1 + s1 * R * Eigen::Vector2d(std::sin(chi), -std::cos(chi));
                    ok = dubins2D(q, chi, e.Q.head<2>(), pb.chi2, R, w2, t);
                }
                else
                {
                    const double chi = pb.chi2 - s2 * psi;
                    const Eigen::Vector2d q = c2 + s2 * R * Eigen::Vector2d(std::sin(chi), -std::cos(chi));
                    ok = dubins2D(e.P.head<2>(), pb.chi1, q, chi, R, w2, t);
                }
                if (!ok)
                    return std::numeric_limits<double>::quiet_NaN();
                return R * psi + horizontalLength(t, R, w2) + twoPi * turns * R - Ln;
            };
            return roots(H, 0.0, twoPi, pb.scan, tol);
        }

        /** The medium and high cases at gamma = side gamma_max: the climb (side +1) or descent
            (side -1) that the Dubins path cannot make within the bound. Every path these give
            has the same length (the Dubins part climbs the rest at gamma_max), so the first one
            that closes is returned. Tried in turn, for each word shorter than needed (shortest
            first): whole helix turns k and the radius enlarged (k >= 1, the paper's high case);
            k turns at rh and an intermediate turn at the start or the end for the rest (the
            paper's medium case when k = 0); the radius enlarged without turns. Last, when none
            closes: k + 1 or k + 2 turns at rh and a shallower gamma (longer). */
        DubinsAirplanePath steepCase(const Problem &pb, int side)
        {
            DubinsAirplanePath best;
            const double g = side * pb.gmax;
            const Ends e = endsFor(pb, g);
            const double dz = e.Q.z() - e.P.z();
            if (!(side * dz > 0.0))
                return best;
            const double Ln = std::abs(dz) / std::tan(pb.gmax);  // horizontal length needed
            const double tol = 1e-9 * std::max(1.0, Ln);
            if (!std::isfinite(Ln) || Ln / (twoPi * pb.rh) > kMaxHelixTurns)
                return best;

            // Words shorter than needed, in order of their horizontal length at rh.
            std::vector<std::pair<double, DubinsWord>> order;
            for (DubinsWord w : kWords)
            {
                Turns t;
                if (dubins2D(e.P.head<2>(), pb.chi1, e.Q.head<2>(), pb.chi2, pb.rh, w, t))
                {
                    const double Lw = horizontalLength(t, pb.rh, w);
                    if (Lw < Ln - tol)
                        order.emplace_back(Lw, w);
                }
            }
            std::sort(order.begin(), order.end(),
                      [](const auto &a, const auto &b) { return a.first < b.first; });

            for (const auto &[Lw, w] : order)
            {
                const int k = static_cast<int>(std::floor((Ln - Lw) / (twoPi * pb.rh)));
                Plan plan;
                plan.altitudeCase = k >= 1 ? DubinsAltitudeCase::High : DubinsAltitudeCase::Medium;
                plan.gamma = g;
                plan.word = w;
                plan.turns = k;
                plan.turnsAtStart = side > 0;
                if (k >= 1)
                {
                    const double R = enlargedRadius(pb, e, w, k, Ln);
                    if (std::isfinite(R))
                    {
                        plan.R = R;
                        keep(best, build(pb, plan));
                        if (best.ok())
                            return best;
                    }
                }
                if (!isCCC(w))
                {
                    plan.R = pb.rh;
                    plan.intermediate = true;
                    for (bool atEnd : {side < 0, side > 0})
                    {
                        plan.intermediateAtEnd = atEnd;
                        plan.restWord = atEnd ? cscWord(firstSense(w), -lastSense(w))
                                              : cscWord(-firstSense(w), lastSense(w));
                        for (double psi : intermediateAngles(pb, e, w, plan.restWord, k, atEnd, Ln, 10.0 * tol))
                        {
                            plan.psi = psi;
                            keep(best, build(pb, plan));
                            if (best.ok())
                                return best;
                        }
                    }
                    plan.intermediate = false;
                }
                if (k == 0)
                {
                    const double R = enlargedRadius(pb, e, w, 0, Ln);
                    if (std::isfinite(R))
                    {
                        plan.R = R;
                        keep(best, build(pb, plan));
                        if (best.ok())
                            return best;
                    }
                }
            }
            // Beyond the paper: a partial turn psi on the start circle (either sense) followed by
            // any word, or any word followed by a partial turn on the goal circle, still at
            // gamma_max and so of the same length.
            if (!order.empty())
            {
                const int K = static_cast<int>(std::floor((Ln - order.front().first) / (twoPi * pb.rh)));
                for (int k = K; k >= std::max(0, K - 1); --k)
                    for (bool atEnd : {side < 0, side > 0})
                        for (DubinsWord circle : {DubinsWord::LSL, DubinsWord::RSR})
                            for (DubinsWord w2 : kWords)
                            {
                                Plan plan;
                                plan.altitudeCase = k >= 1 ? DubinsAltitudeCase::High : DubinsAltitudeCase::Medium;
                                plan.gamma = g;
                                plan.R = pb.rh;
                                plan.word = circle;
                                plan.turns = k;
                                plan.turnsAtStart = side > 0;
                                plan.intermediate = true;
                                plan.intermediateAtEnd = atEnd;
                                plan.restWord = w2;
                                for (double psi : intermediateAngles(pb, e, circle, w2, k, atEnd, Ln, 10.0 * tol))
                                {
                                    plan.psi = psi;
                                    keep(best, build(pb, plan));
                                    if (best.ok())
                                        return best;
                                }
                            }
            }
            // Last resort: one or two more whole turns at rh and a shallower gamma.
            for (const auto &[Lw, w] : order)
            {
                const int k = static_cast<int>(std::floor((Ln - Lw) / (twoPi * pb.rh)));
                for (int extra = k + 1; extra <= k + 2; ++extra)
                {
                    // (a structured binding cannot be captured in C++17, so w is copied)
                    auto f = [&, word = w](double gamma) { return heightMismatch(pb, word, extra, gamma); };
                    const double lo = side > 0 ? 0.0 : -pb.gmax, hi = side > 0 ? pb.gmax : 0.0;
                    for (double gamma : roots(f, lo, hi, pb.scan, 1e-7 * std::max(1.0, Ln)))
                    {
                        Plan plan;
                        plan.altitudeCase = DubinsAltitudeCase::High;
                        plan.word = w;
                        plan.R = pb.rh;
                        plan.turns = extra;
                        plan.turnsAtStart = side > 0;
                        plan.gamma = gamma;
                        keep(best, build(pb, plan));
                    }
                    if (best.ok())
                        return best;
                }
            }
            return best;
        }

        bool finiteAndBounded(const Eigen::Vector3d &v)
        {
            return v.allFinite() && v.cwiseAbs().maxCoeff() <= kMaxCoordinate;
        }
    }  // namespace

    double transitionRadius(const Vehicle &vehicle, double fromPitch, double toPitch)
    {
        if (toPitch > fromPitch)
        {
            // Pull-up: the principal normal is (-sin g h, cos g), its elevation component
            // cos g is largest at the pitch closest to level.
            const double nearest = (fromPitch <= 0.0 && toPitch >= 0.0)
                                       ? 0.0
                                       : std::min(std::abs(fromPitch), std::abs(toPitch));
            return vehicle.turnRadiusFromSinPsi(std::cos(nearest));
        }
        // Push-over: the principal normal points below the horizontal.
        return vehicle.turnRadiusFromSinPsi(0.0);
    }

    DubinsAirplanePath solveDubinsAirplane(const Vehicle &vehicle, const Configuration &start,
                                           const Configuration &goal, const DubinsAirplaneOptions &options)
    {
        checkPairInRange(start, goal, "solveDubinsAirplane");
        DubinsAirplanePath out;
        out.start = start;
        out.goal = goal;
        out.horizontalRadius = vehicle.rh();
        const double gmax = options.maxPitch;
        const double n1 = start.direction.norm(), n2 = goal.direction.norm();
        if (!(std::isfinite(gmax) && gmax > 0.0 && gmax < halfPi) || !finiteAndBounded(start.position) ||
            !finiteAndBounded(goal.position) || !start.direction.allFinite() || !goal.direction.allFinite() ||
            !(n1 > 0.0) || !(n2 > 0.0) || !std::isfinite(n1) || !std::isfinite(n2))
        {
            out.status = DubinsAirplaneStatus::InvalidInput;
            return out;
        }
        // The path keeps the configurations as given (as a CSCPath does): the construction works
        // on unit copies of their directions.
        const Eigen::Vector3d v1 = start.direction / n1, v2 = goal.direction / n2;
        const double g1 = std::asin(std::clamp(v1.z(), -1.0, 1.0));
        const double g2 = std::asin(std::clamp(v2.z(), -1.0, 1.0));
        if (std::abs(g1) > gmax + 1e-12 || std::abs(g2) > gmax + 1e-12)
        {
            out.status = DubinsAirplaneStatus::EndPitchBeyondBound;
            return out;
        }
        Problem pb{vehicle,
                   out.start.position,
                   out.goal.position,
                   std::atan2(v1.y(), v1.x()),
                   std::clamp(g1, -gmax, gmax),
                   std::atan2(v2.y(), v2.x()),
                   std::clamp(g2, -gmax, gmax),
                   gmax,
                   vehicle.rh(),
                   std::clamp(options.scanPoints, 8, 100000)};
        pb.h1 = Eigen::Vector3d(std::cos(pb.chi1), std::sin(pb.chi1), 0.0);
        pb.h2 = Eigen::Vector3d(std::cos(pb.chi2), std::sin(pb.chi2), 0.0);
        pb.sinG1 = std::sin(pb.g1);
        pb.cosG1 = std::cos(pb.g1);
        pb.sinG2 = std::sin(pb.g2);
        pb.cosG2 = std::cos(pb.g2);
        const double scale = std::max(1.0, (pb.pf - pb.p0).norm());

        DubinsAirplanePath best;
        // Low: gamma within the bound, found per word.
        for (DubinsWord w : kWords)
        {
            auto f = [&](double gamma) { return heightMismatch(pb, w, 0, gamma); };
            std::vector<double> gammas = roots(f, -gmax, gmax, pb.scan, 1e-7 * scale);
            // The pitches of the ends, where a transition vanishes, are tried as roots
            // themselves: there f may have an isolated root that no scan brackets. The rest of a
            // path from a point of its turns is such a pair: at its own gamma the horizontal
            // path is the rest of the turn, and at any other gamma the ends move and the turn
            // wraps round a whole turn.
            for (double gamma : {pb.g1, pb.g2})
                if (std::abs(f(gamma)) <= 1e-7 * scale)
                    gammas.push_back(gamma);
            for (double gamma : gammas)
            {
                Plan plan;
                plan.gamma = gamma;
                plan.R = pb.rh;
                plan.word = w;
                keep(best, build(pb, plan));
            }
        }
        // Low, climbing on the straight: the horizontal Dubins path between the configurations
        // with its turns at the end pitches (no transition before or after a turn) and the rest
        // of the climb on the straight segment. A path is at least as long as its plan view, so
        // a word whose horizontal length is not below the best path so far is not tried.
        for (DubinsWord w : kWords)
        {
            Turns t;
            if (isCCC(w) || !dubins2D(pb.p0.head<2>(), pb.chi1, pb.pf.head<2>(), pb.chi2, pb.rh, w, t) ||
                (best.ok() && horizontalLength(t, pb.rh, w) >= best.length()))
                continue;
            const double H = (pb.pf.z() - pb.p0.z()) - pb.rh * (t.a1 * pb.sinG1 / pb.cosG1 + t.a2 * pb.sinG2 / pb.cosG2);
            auto f = [&](double gamma) { return straightClimbMismatch(pb, t.mid, H, gamma); };
            for (double gamma : roots(f, -gmax, gmax, pb.scan, 1e-7 * scale))
                keep(best, buildStraightClimb(pb, w, t, gamma));
        }
        // Medium and high: too steep for a word at gamma_max.
        keep(best, steepCase(pb, 1));
        keep(best, steepCase(pb, -1));

        if (!best.ok())
        {
            out.status = DubinsAirplaneStatus::NoPathWithinPitch;
            return out;
        }
        best.start = start;
        best.goal = goal;
        return best;
    }

    DubinsAirplanePath solveDubinsAirplane(const Vehicle &vehicle, const Configuration &start,
                                           const Configuration &goal, double maxPitch)
    {
        DubinsAirplaneOptions o;
        o.maxPitch = maxPitch;
        return solveDubinsAirplane(vehicle, start, goal, o);
    }
}  // namespace csc3d
