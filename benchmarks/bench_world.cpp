// The exact collision check of whole CSC paths (World::checkPath: both arcs and the straight
// segment, every point, FCL broad phase then analytic tests) in worlds of random buildings, and
// how it grows with the number of buildings; beside OMPL's DubinsStateSpace::distance and the
// core's four-variant solve in the same run. After the Google Benchmark table it prints each
// row's ratio to the Dubins row, the target, and the growth of the scaling families as a
// fitted exponent (time ~ N^k).
//
//   bench_world [--benchmark_filter=...] [--benchmark_repetitions=N]
//
// The paths: shortest plane-dependent CSC paths between random pairs in a 2 km x 2 km box,
// 100 m to 500 m up, 4 rv to 2 km apart, pitch within +-30 degrees (arcs may dip to the
// ground). The worlds: buildings of side 20 m to 40 m and height 20 m to 250 m (5 m margin)
// at random in a square centred on the box (BenchWorlds.h).
//
// Rows:
//   BM_OMPL_Dubins_Distance, BM_Solve_PlaneDependent   baselines
//   BM_PathCheck_Empty                 no buildings: the ground test alone
//   BM_PathCheck_20Buildings           20 buildings in the 2 km box, every path in turn
//   BM_PathCheck_500Buildings          500 buildings in the 2 km box (the target's world)
//   BM_PathCheck_500Buildings_Free     the same world, only the paths that are clear (the
//                                      whole path must be proven free: the costliest answer)
//   BM_PathCheck_Buildings/N           N buildings in the 2 km box (denser with N): N = 10..5000
//   BM_PathCheck_Buildings_Free/N      the same, only the clear paths
//   BM_PathCheck_CityArea/N            N buildings at the density of 500 in the 2 km box, so
//                                      the city grows with N (N = 10..5000): beyond N = 500 the
//                                      paths see the same buildings, and the rest costs only
//                                      the broad phase
//   BM_StateValid_500Buildings         World::isStateValid of a point
//   BM_Clearance_500Buildings          World::clearance of a point
#include "BenchCommon.h"
#include "BenchDubins.h"
#include "BenchWorlds.h"

#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/Units.h"
#include "csc3d/world/World.h"

#include <map>
#include <memory>
#include <vector>

using namespace csc3d_bench;
using csc3d_bench::baseline::BM_Solve_PlaneDependent;

namespace
{
    void checkLoop(benchmark::State &state, const csc3d::World &world, const std::vector<csc3d::CSCPath> &paths)
    {
        if (paths.empty())
        {
            state.SkipWithError("no paths");
            return;
        }
        std::size_t i = 0, valid = 0;
        for (auto _ : state)
        {
            const csc3d::PathCheckResult r = world.checkPath(paths[i]);
            valid += r.valid;
            benchmark::DoNotOptimize(r.firstInvalidLength);
            i = (i + 1) % paths.size();
        }
        state.counters["valid"] = benchmark::Counter(static_cast<double>(valid) / state.iterations());
        state.counters["paths"] = static_cast<double>(paths.size());
    }

    const csc3d::World &boxWorld(int n)
    {
        static std::map<int, std::unique_ptr<csc3d::World>> worlds;
        auto &w = worlds[n];
        if (!w)
            w = std::make_unique<csc3d::World>(randomCity(n, 2000.0));
        return *w;
    }

    void BM_PathCheck_Empty(benchmark::State &state) { checkLoop(state, csc3d::World(), flightPaths()); }
    void BM_PathCheck_20Buildings(benchmark::State &state) { checkLoop(state, boxWorld(20), flightPaths()); }
    void BM_PathCheck_500Buildings(benchmark::State &state) { checkLoop(state, boxWorld(500), flightPaths()); }
    void BM_PathCheck_500Buildings_Free(benchmark::State &state)
    {
        checkLoop(state, boxWorld(500), freePaths(boxWorld(500), flightPaths()));
    }

    void BM_PathCheck_Buildings(benchmark::State &state)
    {
        checkLoop(state, boxWorld(static_cast<int>(state.range(0))), flightPaths());
    }
    void BM_PathCheck_Buildings_Free(benchmark::State &state)
    {
        const csc3d::World &w = boxWorld(static_cast<int>(state.range(0)));
        checkLoop(state, w, freePaths(w, flightPaths()));
    }
    void BM_PathCheck_CityArea(benchmark::State &state)
    {
        const int n = static_cast<int>(state.range(0));
        const csc3d::World w = randomCity(n, cityExtentAtFixedDensity(n));
        checkLoop(state, w, flightPaths());
    }

    std::vector<Eigen::Vector3d> randomPoints()
    {
        std::vector<Eigen::Vector3d> pts;
        for (const Pose &p : posesInBox(17, kPairs / 2, flightBoxMin() - Eigen::Vector3d(0, 0, 100),
                                        flightBoxMax(), 0.0, 0.0, 1.0))
            pts.emplace_back(p.x, p.y, p.z);
        return pts;
    }

    void BM_StateValid_500Buildings(benchmark::State &state)
    {
        const csc3d::World &w = boxWorld(500);
        const std::vector<Eigen::Vector3d> pts = randomPoints();
        std::size_t i = 0, valid = 0;
        for (auto _ : state)
        {
            valid += w.isStateValid(pts[i]);
            i = (i + 1) % pts.size();
        }
        state.counters["valid"] = benchmark::Counter(static_cast<double>(valid) / state.iterations());
    }

    void BM_Clearance_500Buildings(benchmark::State &state)
    {
        const csc3d::World &w = boxWorld(500);
        const std::vector<Eigen::Vector3d> pts = randomPoints();
        std::size_t i = 0;
        for (auto _ : state)
        {
            benchmark::DoNotOptimize(w.clearance(pts[i]));
            i = (i + 1) % pts.size();
        }
    }

    void buildingCounts(benchmark::internal::Benchmark *b)
    {
        for (int n : {10, 20, 50, 100, 200, 500, 1000, 2000, 5000})
            b->Arg(n);
    }
}  // namespace

BENCHMARK(BM_OMPL_Dubins_Distance);
BENCHMARK(BM_Solve_PlaneDependent);
BENCHMARK(BM_PathCheck_Empty);
BENCHMARK(BM_PathCheck_20Buildings);
BENCHMARK(BM_PathCheck_500Buildings);
BENCHMARK(BM_PathCheck_500Buildings_Free);
BENCHMARK(BM_PathCheck_Buildings)->Apply(buildingCounts);
BENCHMARK(BM_PathCheck_Buildings_Free)->Apply(buildingCounts);
BENCHMARK(BM_PathCheck_CityArea)->Apply(buildingCounts);
BENCHMARK(BM_StateValid_500Buildings);
BENCHMARK(BM_Clearance_500Buildings);

int main(int argc, char **argv)
{
    return runMain(argc, argv, [](const RatioReporter &r) {
        r.printRatiosTo("BM_OMPL_Dubins_Distance", "OMPL DubinsStateSpace::distance");
        r.printRatios({{"BM_PathCheck_20Buildings", "BM_Solve_PlaneDependent"},
                       {"BM_PathCheck_500Buildings", "BM_Solve_PlaneDependent"},
                       {"BM_PathCheck_500Buildings_Free", "BM_Solve_PlaneDependent"},
                       {"BM_PathCheck_500Buildings", "BM_PathCheck_20Buildings"}},
                      "a path check in units of one four-variant solve, same run");
        r.printTargets({{"collision check of one CSC path, 500 buildings (< 20 us)", "BM_PathCheck_500Buildings", "",
                         20000.0},
                        {"the same, clear paths only (< 20 us)", "BM_PathCheck_500Buildings_Free", "", 20000.0}});
        r.printGrowth("BM_PathCheck_Buildings", "buildings in the 2 km box");
        r.printGrowth("BM_PathCheck_Buildings_Free", "buildings in the 2 km box, clear paths");
        r.printGrowth("BM_PathCheck_CityArea", "buildings at a fixed density (the city grows)");
    });
}
