// Internal to DubinsAirplaneSolver.cpp, which includes it once: the climb on the straight, the low case by the scan, and the steep cases: an enlarged radius, whole helix turns or an intermediate turn (docs/dubins-airplane.md sections 3 and 4).
// Its functions keep internal linkage (an unnamed namespace), so that the compiler treats them as
// it did when they were one file with the solver; nothing else may include it.
#ifndef CSC3D_SRC_CORE_DUBINS_AIRPLANE_STEEP_H
#define CSC3D_SRC_CORE_DUBINS_AIRPLANE_STEEP_H

#include "DubinsAirplaneBuild.h"
#include "DubinsPlanView.h"

namespace csc3d
{
    namespace
    {
        /** A steep case's horizontal length is matched to this times max(1, Ln). */
        constexpr double kSteepTolerance = 1e-9;
        /** The angles of an intermediate turn are found to this many steep tolerances. */
        constexpr double kIntermediateTolerance = 10.0;
        /** A shallower climb's gamma and an enlarged radius close to this times max(1, Ln). */
        constexpr double kShallowerTolerance = 1e-7;

        /** The straight segment of a climb on the straight (docs/dubins-airplane.md sections 1
            and 3), of horizontal length \e Ls: it pulls up or pushes over from the start pitch to
            \e gamma, flies straight at \e gamma, and turns to the goal pitch. \e straight is the
            horizontal length left between the two transitions (negative when they do not fit),
            \e rise the height the transitions climb; \e o1, \e o2 what each moves the position
            by, forward (x) and up (z); \e sin and \e cos those of gamma. */
        struct StraightClimb
        {
            double straight, rise;
            Eigen::Vector3d o1, o2;
            double sin, cos;
            /** The transitions' signed radii (signedTransitionRadius()). */
            double r1, r2;
        };

        /** The straight climb from the sine \e sg and cosine \e cg of gamma and the transitions'
            signed radii \e r1 and \e r2 (signedTransitionRadius()). */
        StraightClimb straightClimb(const Problem &pb, double Ls, double sg, double cg, double r1, double r2)
        {
            const Eigen::Vector3d ex = Eigen::Vector3d::UnitX();
            const Eigen::Vector3d o1 = transitionOffset(r1, ex, pb.sinG1, pb.cosG1, sg, cg);
            const Eigen::Vector3d o2 = transitionOffset(r2, ex, sg, cg, pb.sinG2, pb.cosG2);
            return {Ls - o1.x() - o2.x(), o1.z() + o2.z(), o1, o2, sg, cg, r1, r2};
        }

        StraightClimb straightClimb(const Problem &pb, double Ls, double gamma)
        {
            return straightClimb(pb, Ls, std::sin(gamma), std::cos(gamma),
                                 signedTransitionRadius(pb.vehicle, pb.g1, gamma),
                                 signedTransitionRadius(pb.vehicle, gamma, pb.g2));
        }

        /** The height the straight of \e c climbs (tan gamma from the sine and cosine it holds)
            minus the height \e H it must climb; NaN when the two transitions do not fit. */
        double straightClimbMismatch(const StraightClimb &c, double H)
        {
            if (c.straight < 0.0)
                return std::numeric_limits<double>::quiet_NaN();
            return c.rise + c.straight * (c.sin / c.cos) - H;
        }

        double straightClimbMismatch(const Problem &pb, double Ls, double H, double gamma)
        {
            return straightClimbMismatch(straightClimb(pb, Ls, gamma), H);
        }

        /** The path of word \e w (turns \e t of the horizontal Dubins path between the
            configurations) with its turns flown at the end pitches and the straight segment at
            \e gamma, joined to them by transitions on the straight; \e c is straightClimb() of
            its straight at gamma. */
        DubinsAirplanePath buildStraightClimb(const Problem &pb, DubinsWord w, const Turns &t, double gamma,
                                              const StraightClimb &c)
        {
            DubinsAirplanePath path;
            path.word = path.restWord = w;
            path.altitudeCase = DubinsAltitudeCase::Low;
            path.gamma = gamma;
            path.horizontalRadius = pb.rh;
            path.climbOnStraight = true;
            path.status = DubinsAirplaneStatus::NoPathWithinPitch;
            // The pieces are chained in closed form: the first turn ends where the straight's
            // direction u touches its circle, and the rest moves along u; closeOnGoal() samples
            // the end of the last piece from there.
            const int s1 = firstSense(w);
            const double R = pb.rh;
            const Eigen::Vector3d u(t.u.x(), t.u.y(), 0.0), ez = Eigen::Vector3d::UnitZ();
            auto along = [&](const Eigen::Vector3d &o) -> Eigen::Vector3d { return o.x() * u + o.z() * ez; };
            PieceWriter out{path, pb.p0, pb.chi1};
            const DubinsAirplanePiece turn1 = PieceWriter::helixPiece(R, pb.g1, s1, t.a1);
            const Eigen::Vector2d c1 = centreOf(pb.p0.head<2>(), pb.head1, s1, R);
            out.add(turn1, Eigen::Vector3d(c1.x() + s1 * R * u.y(), c1.y() - s1 * R * u.x(),
                                           pb.p0.z() + turn1.length * pb.sinG1));
            out.add(transitionPiece(out.pos, out.chi, pb.g1, gamma, c.r1), out.pos + along(c.o1));
            const DubinsAirplanePiece straight = PieceWriter::straightPiece(gamma, std::max(0.0, c.straight), c.cos);
            out.add(straight, out.pos + straight.length * (c.cos * u + c.sin * ez));
            out.add(transitionPiece(out.pos, out.chi, gamma, pb.g2, c.r2), out.pos + along(c.o2));
            out.addLast(PieceWriter::helixPiece(R, pb.g2, lastSense(w), t.a2));
            closeOnGoal(pb, path);
            return path;
        }

        DubinsAirplanePath buildStraightClimb(const Problem &pb, DubinsWord w, const Turns &t, double gamma)
        {
            return buildStraightClimb(pb, w, t, gamma, straightClimb(pb, t.mid, gamma));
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
                if (!dubins2D(e.P.head<2>(), pb.head1, e.Q.head<2>(), pb.head2, R, w, t))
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
            const double tol = kShallowerTolerance * std::max(1.0, Ln);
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

        /** What a steep case must climb: at gamma = side gamma_max between the ends \e e, the
            horizontal length \e Ln, solved to \e tol. */
        struct SteepNeed
        {
            int side;
            double gamma;
            Ends e;
            double Ln, tol;
        };

        /** A word and its horizontal length at rh. */
        using WordLength = std::pair<double, DubinsWord>;

        /** The words shorter than the need, shortest first. */
        std::vector<WordLength> wordsShorterThanNeed(const Problem &pb, const SteepNeed &need)
        {
            std::vector<WordLength> order;
            // no word is shorter than the distance between its ends
            if ((need.e.Q.head<2>() - need.e.P.head<2>()).norm() >= need.Ln - need.tol)
                return order;
            for (DubinsWord w : kWords)
            {
                Turns t;
                if (dubins2D(need.e.P.head<2>(), pb.head1, need.e.Q.head<2>(), pb.head2, pb.rh, w, t))
                {
                    const double Lw = horizontalLength(t, pb.rh, w);
                    if (Lw < need.Ln - need.tol)
                        order.emplace_back(Lw, w);
                }
            }
            std::sort(order.begin(), order.end(), [](const auto &a, const auto &b) { return a.first < b.first; });
            return order;
        }

        /** A plan of \e k whole helix turns at gamma_max: the high case when k >= 1, else medium. */
        Plan steepPlan(const SteepNeed &need, DubinsWord w, int k)
        {
            Plan plan;
            plan.altitudeCase = k >= 1 ? DubinsAltitudeCase::High : DubinsAltitudeCase::Medium;
            plan.gamma = need.gamma;
            plan.word = w;
            plan.turns = k;
            plan.turnsAtStart = need.side > 0;
            return plan;
        }

        /** The first path of \e plan with an intermediate turn (docs/dubins-airplane.md section
            4) on word \e w then \e plan.restWord that closes, or none. */
        DubinsAirplanePath firstIntermediate(const Problem &pb, const SteepNeed &need, Plan plan, DubinsWord w)
        {
            DubinsAirplanePath best;
            for (double psi : intermediateAngles(pb, need.e, w, plan.restWord, plan.turns, plan.intermediateAtEnd,
                                                 need.Ln, kIntermediateTolerance * need.tol))
            {
                plan.psi = psi;
                keep(best, build(pb, plan));
                if (best.ok())
                    break;
            }
            return best;
        }

        /** The paper's cases, for each word shorter than needed: whole helix turns k and the
            radius enlarged (k >= 1, the high case); k turns at rh and an intermediate turn at
            the start or the end for the rest (the medium case when k = 0); the radius enlarged
            without turns. The first that closes. */
        DubinsAirplanePath paperSteepCase(const Problem &pb, const SteepNeed &need, const std::vector<WordLength> &order)
        {
            DubinsAirplanePath best;
            for (const auto &[Lw, w] : order)
            {
                const int k = static_cast<int>(std::floor((need.Ln - Lw) / (twoPi * pb.rh)));
                Plan plan = steepPlan(need, w, k);
                if (k >= 1)
                {
                    const double R = enlargedRadius(pb, need.e, w, k, need.Ln);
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
                    for (bool atEnd : {need.side < 0, need.side > 0})
                    {
                        plan.intermediateAtEnd = atEnd;
                        plan.restWord = atEnd ? cscWord(firstSense(w), -lastSense(w)) : cscWord(-firstSense(w), lastSense(w));
                        best = firstIntermediate(pb, need, plan, w);
                        if (best.ok())
                            return best;
                    }
                    plan.intermediate = false;
                }
                if (k == 0)
                {
                    const double R = enlargedRadius(pb, need.e, w, 0, need.Ln);
                    if (std::isfinite(R))
                    {
                        plan.R = R;
                        keep(best, build(pb, plan));
                        if (best.ok())
                            return best;
                    }
                }
            }
            return best;
        }

        /** Beyond the paper: a partial turn psi on the start circle (either sense) followed by any
            word, or any word followed by a partial turn on the goal circle, still at gamma_max
            and so of the same length. The first that closes. */
        DubinsAirplanePath partialTurnSteepCase(const Problem &pb, const SteepNeed &need, const std::vector<WordLength> &order)
        {
            DubinsAirplanePath best;
            if (order.empty())
                return best;
            const int K = static_cast<int>(std::floor((need.Ln - order.front().first) / (twoPi * pb.rh)));
            for (int k = K; k >= std::max(0, K - 1); --k)
                for (bool atEnd : {need.side < 0, need.side > 0})
                    for (DubinsWord circle : {DubinsWord::LSL, DubinsWord::RSR})
                        for (DubinsWord w2 : kWords)
                        {
                            Plan plan = steepPlan(need, circle, k);
                            plan.R = pb.rh;
                            plan.intermediate = true;
                            plan.intermediateAtEnd = atEnd;
                            plan.restWord = w2;
                            best = firstIntermediate(pb, need, plan, circle);
                            if (best.ok())
                                return best;
                        }
            return best;
        }

        /** The last resort: one or two more whole turns at rh and a shallower gamma (longer);
            the shortest of the first count of turns that closes. */
        DubinsAirplanePath shallowerSteepCase(const Problem &pb, const SteepNeed &need, const std::vector<WordLength> &order)
        {
            DubinsAirplanePath best;
            for (const auto &[Lw, w] : order)
            {
                const int k = static_cast<int>(std::floor((need.Ln - Lw) / (twoPi * pb.rh)));
                for (int extra = k + 1; extra <= k + 2; ++extra)
                {
                    // (a structured binding cannot be captured in C++17, so w is copied)
                    auto f = [&, word = w](double gamma) { return heightMismatch(pb, word, extra, gamma); };
                    const double lo = need.side > 0 ? 0.0 : -pb.gmax, hi = need.side > 0 ? pb.gmax : 0.0;
                    for (double gamma : roots(f, lo, hi, pb.scan, kShallowerTolerance * std::max(1.0, need.Ln)))
                    {
                        Plan plan = steepPlan(need, w, extra);
                        plan.altitudeCase = DubinsAltitudeCase::High;
                        plan.R = pb.rh;
                        plan.gamma = gamma;
                        keep(best, build(pb, plan));
                    }
                    if (best.ok())
                        return best;
                }
            }
            return best;
        }

        /** The medium and high cases at gamma = side gamma_max: the climb (side +1) or descent
            (side -1) that the Dubins path cannot make within the bound. Every path the paper's
            cases and the partial turns give has the same length (the Dubins part climbs the
            rest at gamma_max), so the first one that closes is returned; last, when none
            closes, k + 1 or k + 2 turns at rh and a shallower gamma (longer). */
        DubinsAirplanePath steepCase(const Problem &pb, int side)
        {
            // with level ends the transitions to side gamma_max climb toward the side, so the
            // ends between them are no further apart that way than the configurations
            if (pb.g1 == 0.0 && pb.g2 == 0.0 && !(side * (pb.pf.z() - pb.p0.z()) > 0.0))
                return {};
            SteepNeed need{side, side * pb.gmax, endsFor(pb, side * pb.gmax), 0.0, 0.0};
            const double dz = need.e.Q.z() - need.e.P.z();
            if (!(side * dz > 0.0))
                return {};
            need.Ln = std::abs(dz) / std::tan(pb.gmax);  // horizontal length needed
            need.tol = kSteepTolerance * std::max(1.0, need.Ln);
            if (!std::isfinite(need.Ln) || need.Ln / (twoPi * pb.rh) > kMaxHelixTurns)
                return {};
            const std::vector<WordLength> order = wordsShorterThanNeed(pb, need);
            DubinsAirplanePath best = paperSteepCase(pb, need, order);
            if (!best.ok())
                best = partialTurnSteepCase(pb, need, order);
            if (!best.ok())
                best = shallowerSteepCase(pb, need, order);
            return best;
        }

        /** The low case of any pair by the scan of section 3: every root of every word the scan
            and its refinement find, and the climb on the straight. */
        void scannedLowCase(const Problem &pb, double scale, DubinsAirplanePath &best)
        {
            const double gmax = pb.gmax;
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
                if (isCCC(w) || !dubins2D(pb.p0.head<2>(), pb.head1, pb.pf.head<2>(), pb.head2, pb.rh, w, t) ||
                    (best.ok() && horizontalLength(t, pb.rh, w) >= best.length()))
                    continue;
                const double H = (pb.pf.z() - pb.p0.z()) - pb.rh * (t.a1 * pb.sinG1 / pb.cosG1 + t.a2 * pb.sinG2 / pb.cosG2);
                auto f = [&](double gamma) { return straightClimbMismatch(pb, t.mid, H, gamma); };
                for (double gamma : roots(f, -gmax, gmax, pb.scan, 1e-7 * scale))
                    keep(best, buildStraightClimb(pb, w, t, gamma));
            }
        }
    }  // namespace
}  // namespace csc3d

#endif
