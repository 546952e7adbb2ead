// csc3d::ompl::CSCStateSpace::distance and interpolate, cold (a pair not in the space's
// per-thread cache of solved pairs) and warm (a pair just solved), beside OMPL's 2D
// DubinsStateSpace distance and interpolate on the (x, y, heading) share of the same random
// poses, in the same binary and the same run. After the Google Benchmark table it prints each
// row's ratio to DubinsStateSpace::distance and the two targets of the state space.
//
//   bench_space [--benchmark_filter=...] [--benchmark_repetitions=N]
//
// Rows:
//   BM_OMPL_Dubins_Distance, BM_OMPL_Dubins_Interpolate   the baseline (turning radius rh)
//   BM_Solve_PlaneDependent               the core's four-variant solve of the same pairs
//   BM_Space_Distance_Cold[_Fixed]        distance on 4096 pairs in turn: every call solves
//   BM_Space_Distance_Warm[_Fixed]        distance on a pair in the cache
//   BM_Space_Interpolate_Cold[_Fixed]     interpolate on 4096 pairs in turn: every call solves
//   BM_Space_Interpolate_Warm[_Fixed]     interpolate on 4 pairs just solved (in the cache)
//   BM_Space_DistanceThenInterpolate      what a planner's extension does: distance(a, b) on a
//                                         cold pair, then interpolate(a, b, t)
// (no suffix: the variable-radius space, r(psi) of each arc's plane; _Fixed: rv in every plane.)
// The pairs are those of bench_solver: separation 4 rv to 2 km, pitch within +-60 degrees.
#include "BenchCommon.h"
#include "BenchDubins.h"
#include "BenchProblems.h"

#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/Units.h"
#include "csc3d/ompl/CSCStateSpace.h"

#include <ompl/base/State.h>

#include <memory>
#include <vector>

using namespace csc3d_bench;
using csc3d_bench::baseline::BM_Solve_PlaneDependent;
using csc3d::ompl::CSCStateSpace;

namespace
{
    /** A CSC state space (bounds: the box the poses lie in) and the pairs as its states. */
    class SpacePairs
    {
    public:
        explicit SpacePairs(const csc3d::RadiusModel &model)
          : pairs_(boxed(model), poses(7, csc3d::degToRad(60.0), 4.0 * vehicle().rv(), 2000.0)),
            out_(pairs_.space().allocState())
        {
        }
        ~SpacePairs() { pairs_.space().freeState(out_); }
        SpacePairs(const SpacePairs &) = delete;
        SpacePairs &operator=(const SpacePairs &) = delete;

        const CSCStateSpace &space() const { return pairs_.space(); }
        const ompl::base::State *from(std::size_t i) const { return pairs_.from(i); }
        const ompl::base::State *to(std::size_t i) const { return pairs_.to(i); }
        /** StatePairs::next(): the pair after \e i, every pair new to the cache on each pass. */
        std::size_t next(std::size_t i) const { return pairs_.next(i); }
        ompl::base::State *out() const { return out_; }
        double outX() const { return out_->as<CSCStateSpace::StateType>()->getX(); }

    private:
        static std::shared_ptr<CSCStateSpace> boxed(const csc3d::RadiusModel &model)
        {
            auto space = std::make_shared<CSCStateSpace>(model);
            space->setBounds(Eigen::Vector3d::Constant(-4000.0), Eigen::Vector3d::Constant(4000.0));
            space->setup();
            return space;
        }
        StatePairs<CSCStateSpace> pairs_;
        ompl::base::State *out_;
    };

    void distanceCold(benchmark::State &state, const csc3d::RadiusModel &model)
    {
        const SpacePairs p(model);
        std::size_t i = 0, connected = 0;
        const double noPath = p.space().noPathDistance();
        for (auto _ : state)
        {
            const double d = p.space().distance(p.from(i), p.to(i));
            connected += d < noPath;
            benchmark::DoNotOptimize(d);
            i = p.next(i);
        }
        state.counters["connected"] = benchmark::Counter(static_cast<double>(connected) / state.iterations());
    }

    void distanceWarm(benchmark::State &state, const csc3d::RadiusModel &model)
    {
        const SpacePairs p(model);
        benchmark::DoNotOptimize(p.space().distance(p.from(0), p.to(0)));
        for (auto _ : state)
            benchmark::DoNotOptimize(p.space().distance(p.from(0), p.to(0)));
    }

    void interpolateCold(benchmark::State &state, const csc3d::RadiusModel &model)
    {
        const SpacePairs p(model);
        std::size_t i = 0;
        double t = 0.1;
        for (auto _ : state)
        {
            p.space().interpolate(p.from(i), p.to(i), t, p.out());
            benchmark::DoNotOptimize(p.outX());
            i = p.next(i);
            t = t > 0.85 ? 0.1 : t + 0.07;
        }
    }

    // Four pairs, solved before timing; the space's cache keeps them.
    void interpolateWarm(benchmark::State &state, const csc3d::RadiusModel &model)
    {
        const SpacePairs p(model);
        for (std::size_t i = 0; i < 4; ++i)
            benchmark::DoNotOptimize(p.space().distance(p.from(i), p.to(i)));
        std::size_t i = 0;
        double t = 0.1;
        for (auto _ : state)
        {
            p.space().interpolate(p.from(i), p.to(i), t, p.out());
            benchmark::DoNotOptimize(p.outX());
            i = (i + 1) & 3;
            t = t > 0.85 ? 0.1 : t + 0.07;
        }
    }

    void BM_Space_Distance_Cold(benchmark::State &state) { distanceCold(state, variableRadius()); }
    void BM_Space_Distance_Cold_Fixed(benchmark::State &state) { distanceCold(state, fixedRadius()); }
    void BM_Space_Distance_Warm(benchmark::State &state) { distanceWarm(state, variableRadius()); }
    void BM_Space_Distance_Warm_Fixed(benchmark::State &state) { distanceWarm(state, fixedRadius()); }
    void BM_Space_Interpolate_Cold(benchmark::State &state) { interpolateCold(state, variableRadius()); }
    void BM_Space_Interpolate_Cold_Fixed(benchmark::State &state) { interpolateCold(state, fixedRadius()); }
    void BM_Space_Interpolate_Warm(benchmark::State &state) { interpolateWarm(state, variableRadius()); }
    void BM_Space_Interpolate_Warm_Fixed(benchmark::State &state) { interpolateWarm(state, fixedRadius()); }

    void BM_Space_DistanceThenInterpolate(benchmark::State &state)
    {
        const SpacePairs p(variableRadius());
        std::size_t i = 0;
        for (auto _ : state)
        {
            benchmark::DoNotOptimize(p.space().distance(p.from(i), p.to(i)));
            p.space().interpolate(p.from(i), p.to(i), 0.37, p.out());
            benchmark::DoNotOptimize(p.outX());
            i = p.next(i);
        }
    }
}  // namespace

BENCHMARK(BM_OMPL_Dubins_Distance);
BENCHMARK(BM_OMPL_Dubins_Interpolate);
BENCHMARK(BM_Solve_PlaneDependent);
BENCHMARK(BM_Space_Distance_Cold);
BENCHMARK(BM_Space_Distance_Cold_Fixed);
BENCHMARK(BM_Space_Distance_Warm);
BENCHMARK(BM_Space_Distance_Warm_Fixed);
BENCHMARK(BM_Space_Interpolate_Cold);
BENCHMARK(BM_Space_Interpolate_Cold_Fixed);
BENCHMARK(BM_Space_Interpolate_Warm);
BENCHMARK(BM_Space_Interpolate_Warm_Fixed);
BENCHMARK(BM_Space_DistanceThenInterpolate);

int main(int argc, char **argv)
{
    return runMain(argc, argv, [](const RatioReporter &r) {
        r.printRatiosTo("BM_OMPL_Dubins_Distance", "OMPL DubinsStateSpace::distance");
        r.printRatios({{"BM_Space_Interpolate_Cold", "BM_OMPL_Dubins_Interpolate"},
                       {"BM_Space_Interpolate_Warm", "BM_Space_Distance_Cold"},
                       {"BM_Space_Interpolate_Warm_Fixed", "BM_Space_Distance_Cold_Fixed"},
                       {"BM_Space_Distance_Warm", "BM_Space_Distance_Cold"},
                       {"BM_Space_DistanceThenInterpolate", "BM_Space_Distance_Cold"},
                       {"BM_Space_Distance_Cold", "BM_Space_Distance_Cold_Fixed"},
                       {"BM_Space_Distance_Cold", "BM_Solve_PlaneDependent"}},
                      "other ratios, same run");
        r.printTargets({{"distance on a cold pair (variable radius) / Dubins distance", "BM_Space_Distance_Cold",
                         "BM_OMPL_Dubins_Distance", 1.5},
                        {"interpolate on a pair just solved / cold distance", "BM_Space_Interpolate_Warm",
                         "BM_Space_Distance_Cold", 0.2}});
    });
}
