// Nanoseconds per CSC solve, beside OMPL's 2D DubinsStateSpace::distance on random pairs in the
// same binary and the same run (the baseline: these machines are shared and noisy, so only
// ratios measured together mean anything). After the usual Google Benchmark table it prints
// each row's ratio to the Dubins row and the solver's target.
//
//   bench_solver [--benchmark_filter=...] [--benchmark_repetitions=N]
//
// Rows: BM_Solve_<model> (the four variants, CSCSolver::solve), BM_SolveShortest_<model> (the
// shortest variant only, CSCSolver::solveShortest), models PlaneDependent (r(psi), the paper's),
// Fixed (rv in every plane), Given (rh, rv). Pairs 4 rv to 2 km apart (the paper's assumption),
// except: _Far, pairs beyond the solver's multi-start range (SolverOptions::multiStartSeparation
// times the largest radius, 5 rv by default; closer pairs get several starts per variant);
// _Close, pairs 0.5 rv to 4 rv apart; _Fast, the solver's fast mode. Counters: found (share of
// pairs with a path), iters (Newton iterations per variant, all starts).
#include "BenchCommon.h"
#include "BenchDubins.h"

#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/Units.h"

#include <vector>

using namespace csc3d_bench;

namespace
{
    void shortestLoop(benchmark::State &state, const csc3d::RadiusModel &model, double minSep, double maxSep)
    {
        const csc3d::CSCSolver solver(model);
        const std::vector<csc3d::Configuration> c = configs(poses(7, csc3d::degToRad(60.0), minSep, maxSep));
        std::size_t i = 0, ok = 0;
        for (auto _ : state)
        {
            const csc3d::CSCPath s = solver.solveShortest(c[2 * i], c[2 * i + 1]);
            ok += s.ok();
            benchmark::DoNotOptimize(s.straight);
            i = (i + 1) % kPairs;
        }
        state.counters["found"] = benchmark::Counter(static_cast<double>(ok) / state.iterations());
    }

    void solveLoop(benchmark::State &state, const csc3d::RadiusModel &model, double minSep, double maxSep,
                   const csc3d::SolverOptions &options = csc3d::SolverOptions())
    {
        const csc3d::CSCSolver solver(model, options);
        const std::vector<csc3d::Configuration> c = configs(poses(7, csc3d::degToRad(60.0), minSep, maxSep));
        std::size_t i = 0, ok = 0, iterations = 0;
        for (auto _ : state)
        {
            const csc3d::CSCSolution s = solver.solve(c[2 * i], c[2 * i + 1]);
            ok += s.ok();
            for (const csc3d::CSCPath &p : s.variants)
                iterations += static_cast<std::size_t>(p.iterations);
            benchmark::DoNotOptimize(s.shortestIndex);
            i = (i + 1) % kPairs;
        }
        state.counters["found"] = benchmark::Counter(static_cast<double>(ok) / state.iterations());
        // Newton iterations per variant (all starts), mean over the solves
        state.counters["iters"] = benchmark::Counter(static_cast<double>(iterations) / (4.0 * state.iterations()));
    }

    // pairs beyond 4 rv (458 m) up to the box size, as a planner's long edges
    void BM_Solve_PlaneDependent(benchmark::State &state)
    {
        solveLoop(state, variableRadius(), 4.0 * vehicle().rv(), 2000.0);
    }
    void BM_Solve_Fixed(benchmark::State &state)
    {
        solveLoop(state, fixedRadius(), 4.0 * vehicle().rv(), 2000.0);
    }
    void BM_Solve_Given(benchmark::State &state)
    {
        solveLoop(state, csc3d::RadiusModel::given(vehicle().rh(), vehicle().rv()), 4.0 * vehicle().rv(), 2000.0);
    }
    // pairs beyond the solver's multi-start range (SolverOptions::multiStartSeparation times
    // the largest radius, 5 rv by default): one start per variant
    double farSeparation() { return csc3d::SolverOptions().multiStartSeparation * vehicle().rv(); }
    void BM_Solve_PlaneDependent_Far(benchmark::State &state)
    {
        solveLoop(state, variableRadius(), farSeparation(), 2000.0);
    }
    // the same in the fast mode: each variant's one Newton run from unit(D), what a root costs
    // with no search at all
    void BM_Solve_PlaneDependent_Far_Fast(benchmark::State &state)
    {
        solveLoop(state, variableRadius(), farSeparation(), 2000.0, fastMode());
    }
    void BM_SolveShortest_PlaneDependent_Far(benchmark::State &state)
    {
        shortestLoop(state, variableRadius(), farSeparation(), 2000.0);
    }
    // pairs closer than 4 rv, where the solver screens the sphere for several roots
    void BM_Solve_PlaneDependent_Close(benchmark::State &state)
    {
        solveLoop(state, variableRadius(), 0.5 * vehicle().rv(), 4.0 * vehicle().rv());
    }

    // the shortest variant only, as CSCStateSpace::distance needs it
    void BM_SolveShortest_PlaneDependent(benchmark::State &state)
    {
        shortestLoop(state, variableRadius(), 4.0 * vehicle().rv(), 2000.0);
    }
    void BM_SolveShortest_Fixed(benchmark::State &state)
    {
        shortestLoop(state, fixedRadius(), 4.0 * vehicle().rv(), 2000.0);
    }
    void BM_SolveShortest_PlaneDependent_Close(benchmark::State &state)
    {
        shortestLoop(state, variableRadius(), 0.5 * vehicle().rv(), 4.0 * vehicle().rv());
    }
}  // namespace

BENCHMARK(BM_OMPL_Dubins_Distance);
BENCHMARK(BM_Solve_PlaneDependent);
BENCHMARK(BM_Solve_Fixed);
BENCHMARK(BM_Solve_Given);
BENCHMARK(BM_Solve_PlaneDependent_Far);
BENCHMARK(BM_Solve_PlaneDependent_Far_Fast);
BENCHMARK(BM_Solve_PlaneDependent_Close);
BENCHMARK(BM_SolveShortest_PlaneDependent);
BENCHMARK(BM_SolveShortest_Fixed);
BENCHMARK(BM_SolveShortest_PlaneDependent_Far);
BENCHMARK(BM_SolveShortest_PlaneDependent_Close);

int main(int argc, char **argv)
{
    return runMain(argc, argv, [](const RatioReporter &r) {
        r.printRatiosTo("BM_OMPL_Dubins_Distance", "OMPL DubinsStateSpace::distance");
        r.printRatios({{"BM_Solve_PlaneDependent", "BM_Solve_Fixed"},
                       {"BM_SolveShortest_PlaneDependent", "BM_Solve_PlaneDependent"},
                       {"BM_SolveShortest_Fixed", "BM_Solve_Fixed"},
                       {"BM_Solve_PlaneDependent", "BM_Solve_PlaneDependent_Far"},
                       {"BM_Solve_PlaneDependent_Close", "BM_Solve_PlaneDependent"}},
                      "other ratios, same run");
        r.printTargets({{"four-variant plane-dependent solve / Dubins distance", "BM_Solve_PlaneDependent",
                         "BM_OMPL_Dubins_Distance", 1.5},
                        {"  the same, pairs beyond the multi-start range only", "BM_Solve_PlaneDependent_Far",
                         "BM_OMPL_Dubins_Distance", 1.5}});
    });
}
