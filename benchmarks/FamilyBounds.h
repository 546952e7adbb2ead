// What a lower bound on the CSC path would have to see for shortest-flyable to leave the CSC
// solve out (issue #36; benchmarks/RESULTS.md, "Why shortest-flyable costs the CSC search"),
// measured by bench_families on its own pairs after its table:
//
//  - the CSC path's excess over the Dubins-airplane path, per pair: a bound rules the CSC solve
//    out only on the pairs where it comes within that excess of the CSC length;
//  - the bound every flyable path keeps, B = sqrt(D^2 + dz^2) (D OMPL's 2D Dubins distance at rh):
//    the pairs where it reaches the Dubins-airplane length;
//  - the CSC solver's own closed-form bound (CSCSolver::lengthLowerBound()): the same count, and
//    how far below the CSC length it is;
//  - shortest-flyable timed pair by pair, pairs closer than 4 rv apart from the rest.
#ifndef CSC3D_BENCH_FAMILY_BOUNDS_H
#define CSC3D_BENCH_FAMILY_BOUNDS_H

#include "BenchCommon.h"
#include "FamilyComparison.h"

#include <ompl/base/spaces/DubinsStateSpace.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

namespace csc3d_bench
{
    /** What bench_families measures of the bounds on its pairs. */
    struct FamilyBoundView
    {
        /** \brief Pairs that both the CSC and the Dubins-airplane family join, and of those the
            pairs where the CSC path is the shorter. */
        int both{0}, cscShorter{0};
        /** \brief The largest separation of a pair the CSC path wins, in rv. */
        double largestWin{0.0};
        /** \brief Per pair of both: the CSC length minus the Dubins-airplane length (m). */
        std::vector<double> excess;
        /** \brief Pairs where B and the solver's bound reach the Dubins-airplane length. */
        int planViewReaches{0}, solverBoundReaches{0};
        /** \brief Per pair of both: the CSC length minus the solver's bound (m). */
        std::vector<double> solverShortfall;
        /** \brief Pairs closer than 4 rv apart, and shortest-flyable's mean time (ns) on those and
            on the rest, timed one pair at a time. */
        int close{0}, pairs{0};
        double closeNs{0.0}, farNs{0.0};
        /** \brief Pairs where shortest-flyable in the fast mode has the exact mode's length. */
        int fastSame{0};
    };

    /** OMPL's 2D Dubins distance at rh between the positions and headings of \e pair. */
    inline double planViewDistance(const ompl::base::DubinsStateSpace &space, ompl::base::State *a,
                                   ompl::base::State *b, const csc3d_families::LevelPair &pair)
    {
        auto set = [](ompl::base::State *s, const csc3d::Configuration &c) {
            auto *se2 = s->as<ompl::base::SE2StateSpace::StateType>();
            se2->setXY(c.position.x(), c.position.y());
            se2->setYaw(std::atan2(c.direction.y(), c.direction.x()));
        };
        set(a, pair.start);
        set(b, pair.goal);
        return space.distance(a, b);
    }

    /** The view on \e pairs, whose CSC and Dubins-airplane lengths the table solved already
        (\e csc and \e airplane, infinite without a path). */
    inline FamilyBoundView measureFamilyBounds(const std::vector<csc3d_families::LevelPair> &pairs,
                                               const std::vector<double> &csc, const std::vector<double> &airplane)
    {
        namespace fam = csc3d_families;
        const fam::FamilySpec shortest = fam::familySpecs()[3];
        const csc3d::RadiusModel model = variableRadius();
        const csc3d::CSCSolver solver(model);
        auto dubins = std::make_shared<ompl::base::DubinsStateSpace>(vehicle().rh());
        ompl::base::State *a = dubins->allocState(), *b = dubins->allocState();
        FamilyBoundView v;
        double closeNs = 0.0, farNs = 0.0;
        for (std::size_t i = 0; i < pairs.size(); ++i)
        {
            const fam::LevelPair &pair = pairs[i];
            const Eigen::Vector3d D = pair.goal.position - pair.start.position;
            const bool close = D.norm() < 4.0 * vehicle().rv();
            const auto t0 = std::chrono::steady_clock::now();
            const double exact = fam::solveRow(vehicle(), model, shortest, pair).length();
            const std::chrono::duration<double, std::nano> took = std::chrono::steady_clock::now() - t0;
            (close ? closeNs : farNs) += took.count();
            v.fastSame += fam::solveRow(vehicle(), model, shortest, pair, fastMode()).length() == exact;
            ++v.pairs;
            v.close += close;
            const double c = csc[i], d = airplane[i];
            if (!std::isfinite(c) || !std::isfinite(d))
                continue;
            ++v.both;
            if (c < d)
            {
                ++v.cscShorter;
                v.largestWin = std::max(v.largestWin, D.norm() / vehicle().rv());
            }
            v.excess.push_back(c - d);
            const double plan = planViewDistance(*dubins, a, b, pair);
            v.planViewReaches += std::sqrt(plan * plan + D.z() * D.z()) >= d;
            const double bound = solver.lengthLowerBound(pair.start, pair.goal);
            v.solverBoundReaches += bound >= d;
            v.solverShortfall.push_back(c - bound);
        }
        dubins->freeState(a);
        dubins->freeState(b);
        v.closeNs = v.close > 0 ? closeNs / v.close : 0.0;
        v.farNs = v.pairs > v.close ? farNs / (v.pairs - v.close) : 0.0;
        return v;
    }

    /** The view, and what 5x Owen's time leaves for the CSC solve when both rows were timed. */
    inline void printFamilyBounds(const FamilyBoundView &v, double owenNs, double airplaneNs)
    {
        namespace fam = csc3d_families;
        auto pct = [](const std::vector<double> &x, double p) { return fam::percentile(x, p); };
        std::printf("\nwhat a bound on the CSC path must see for shortest-flyable to leave its solve out "
                    "(%d pairs both families join):\n", v.both);
        std::printf("  the CSC path is the shorter on %d (%.2f %%), none farther apart than %.2f rv\n", v.cscShorter,
                    100.0 * v.cscShorter / std::max(1, v.both), v.largestWin);
        std::printf("  CSC length - Dubins-airplane length: 1st percentile %.3f m, 4th %.3f m, 10th %.3f m, median "
                    "%.3f m\n",
                    pct(v.excess, 0.01), pct(v.excess, 0.04), pct(v.excess, 0.10), pct(v.excess, 0.5));
        std::printf("  B = sqrt(D^2 + dz^2), D the 2D Dubins distance at rh: reaches the Dubins-airplane length on %d "
                    "pairs\n", v.planViewReaches);
        std::printf("  CSCSolver::lengthLowerBound(): reaches it on %d pairs; below the CSC length by %.3f m at the "
                    "4th percentile, %.3f m at the median\n",
                    v.solverBoundReaches, pct(v.solverShortfall, 0.04), pct(v.solverShortfall, 0.5));
        std::printf("  shortest-flyable timed pair by pair: %.1f %% of the pairs closer than 4 rv, %.1f us each; the "
                    "rest %.1f us each\n",
                    100.0 * v.close / std::max(1, v.pairs), 1e-3 * v.closeNs, 1e-3 * v.farNs);
        std::printf("  shortest-flyable in the fast mode: the exact mode's length on %d of %d pairs\n", v.fastSame,
                    v.pairs);
        if (owenNs > 0.0 && airplaneNs > 0.0)
        {
            const double pairNs = (v.close * v.closeNs + (v.pairs - v.close) * v.farNs) / std::max(1, v.pairs);
            const double cscNs = pairNs - airplaneNs;
            const double left = 5.0 * owenNs - airplaneNs;
            std::printf("  5x Owen (%.0f ns) leaves %.0f ns beyond the Dubins-airplane path: the CSC solve "
                        "(%.1f us a pair) on at most %.1f %% of the pairs\n",
                        5.0 * owenNs, left, 1e-3 * cscNs, cscNs > 0.0 ? 100.0 * std::max(0.0, left) / cscNs : 100.0);
        }
    }
}  // namespace csc3d_bench

#endif
