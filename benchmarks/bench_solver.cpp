// Nanoseconds per four-variant CSC solve, beside OMPL's 2D DubinsStateSpace::distance on random
// pairs in the same binary and the same run (the baseline: these machines are shared and noisy,
// so only ratios measured together mean anything). After the usual Google Benchmark table it
// prints each row's ratio to the Dubins row.
//
//   bench_solver [--benchmark_filter=...] [--benchmark_repetitions=N]
#include "csc3d/CSCSolver.h"

#include <benchmark/benchmark.h>
#include <ompl/base/spaces/DubinsStateSpace.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace
{
    constexpr int kPairs = 4096;
    const double kPi = 3.14159265358979323846;

    struct Pose
    {
        double x, y, z, heading, pitch;
    };

    /** Random poses in a 2 km box; pitch up to +-maxPitch; consecutive poses form the pairs. */
    std::vector<Pose> poses(std::uint64_t seed, double maxPitch, double minSep, double maxSep)
    {
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> u(-1000, 1000), h(-kPi, kPi), g(-maxPitch, maxPitch),
            s(minSep, maxSep), z(-1, 1);
        std::vector<Pose> out;
        for (int i = 0; i < kPairs; ++i)
        {
            const Pose a{u(rng), u(rng), u(rng), h(rng), g(rng)};
            // the goal at a chosen separation, in a random direction
            const double zz = z(rng), phi = h(rng), r = std::sqrt(1 - zz * zz), d = s(rng);
            out.push_back(a);
            out.push_back({a.x + d * r * std::cos(phi), a.y + d * r * std::sin(phi), a.z + d * zz, h(rng), g(rng)});
        }
        return out;
    }

    csc3d::Configuration config(const Pose &p)
    {
        return csc3d::Configuration::fromHeadingPitch({p.x, p.y, p.z}, p.heading, p.pitch);
    }

    const csc3d::Vehicle &vehicle()
    {
        static const csc3d::Vehicle v;
        return v;
    }

    void shortestLoop(benchmark::State &state, const csc3d::RadiusModel &model, double minSep, double maxSep)
    {
        const csc3d::CSCSolver solver(model);
        const std::vector<Pose> p = poses(7, 60.0 * kPi / 180.0, minSep, maxSep);
        std::vector<csc3d::Configuration> c;
        for (const Pose &q : p)
            c.push_back(config(q));
        std::size_t i = 0;
        for (auto _ : state)
        {
            const csc3d::CSCPath s = solver.solveShortest(c[2 * i], c[2 * i + 1]);
            benchmark::DoNotOptimize(s.straight);
            i = (i + 1) % kPairs;
        }
    }

    void solveLoop(benchmark::State &state, const csc3d::RadiusModel &model, double minSep, double maxSep)
    {
        const csc3d::CSCSolver solver(model);
        const std::vector<Pose> p = poses(7, 60.0 * kPi / 180.0, minSep, maxSep);
        std::vector<csc3d::Configuration> c;
        for (const Pose &q : p)
            c.push_back(config(q));
        std::size_t i = 0, ok = 0;
        for (auto _ : state)
        {
            const csc3d::CSCSolution s = solver.solve(c[2 * i], c[2 * i + 1]);
            ok += s.ok();
            benchmark::DoNotOptimize(s.shortestIndex);
            i = (i + 1) % kPairs;
        }
        state.counters["found"] = benchmark::Counter(static_cast<double>(ok) / state.iterations());
    }

    // pairs beyond 4 rv (458 m) up to the box size, as a planner's long edges
    void BM_Solve_PlaneDependent(benchmark::State &state)
    {
        solveLoop(state, csc3d::RadiusModel::planeDependent(vehicle()), 4.0 * vehicle().rv(), 2000.0);
    }
    void BM_Solve_Fixed(benchmark::State &state)
    {
        solveLoop(state, csc3d::RadiusModel::fixed(vehicle().rv()), 4.0 * vehicle().rv(), 2000.0);
    }
    void BM_Solve_Given(benchmark::State &state)
    {
        solveLoop(state, csc3d::RadiusModel::given(vehicle().rh(), vehicle().rv()), 4.0 * vehicle().rv(), 2000.0);
    }
    // pairs closer than 4 rv, where the solver screens the sphere for several roots
    void BM_Solve_PlaneDependent_Close(benchmark::State &state)
    {
        solveLoop(state, csc3d::RadiusModel::planeDependent(vehicle()), 0.5 * vehicle().rv(), 4.0 * vehicle().rv());
    }

    // the shortest variant only, as CSCStateSpace::distance needs it
    void BM_SolveShortest_PlaneDependent(benchmark::State &state)
    {
        shortestLoop(state, csc3d::RadiusModel::planeDependent(vehicle()), 4.0 * vehicle().rv(), 2000.0);
    }
    void BM_SolveShortest_Fixed(benchmark::State &state)
    {
        shortestLoop(state, csc3d::RadiusModel::fixed(vehicle().rv()), 4.0 * vehicle().rv(), 2000.0);
    }
    void BM_SolveShortest_PlaneDependent_Close(benchmark::State &state)
    {
        shortestLoop(state, csc3d::RadiusModel::planeDependent(vehicle()), 0.5 * vehicle().rv(), 4.0 * vehicle().rv());
    }

    // the baseline: OMPL's 2D Dubins distance, with rh, on the same poses' (x, y, heading)
    void BM_OMPL_Dubins_Distance(benchmark::State &state)
    {
        auto space = std::make_shared<ompl::base::DubinsStateSpace>(vehicle().rh());
        const std::vector<Pose> p = poses(7, 0.0, 4.0 * vehicle().rv(), 2000.0);
        std::vector<ompl::base::State *> s;
        for (const Pose &q : p)
        {
            ompl::base::State *st = space->allocState();
            auto *se2 = st->as<ompl::base::SE2StateSpace::StateType>();
            se2->setXY(q.x, q.y);
            se2->setYaw(q.heading);
            s.push_back(st);
        }
        std::size_t i = 0;
        for (auto _ : state)
        {
            benchmark::DoNotOptimize(space->distance(s[2 * i], s[2 * i + 1]));
            i = (i + 1) % kPairs;
        }
        for (ompl::base::State *st : s)
            space->freeState(st);
    }

    /** Console output as usual, and the mean time of each row kept for the ratio table. */
    class RatioReporter : public benchmark::ConsoleReporter
    {
    public:
        std::map<std::string, double> ns;
        void ReportRuns(const std::vector<Run> &runs) override
        {
            for (const Run &r : runs)
                if (r.run_type == Run::RT_Iteration || r.aggregate_name == "median")
                    ns[r.run_name.function_name] = r.GetAdjustedRealTime();
            ConsoleReporter::ReportRuns(runs);
        }
    };
}  // namespace

BENCHMARK(BM_OMPL_Dubins_Distance);
BENCHMARK(BM_Solve_PlaneDependent);
BENCHMARK(BM_Solve_Fixed);
BENCHMARK(BM_Solve_Given);
BENCHMARK(BM_Solve_PlaneDependent_Close);
BENCHMARK(BM_SolveShortest_PlaneDependent);
BENCHMARK(BM_SolveShortest_Fixed);
BENCHMARK(BM_SolveShortest_PlaneDependent_Close);

int main(int argc, char **argv)
{
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    RatioReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    const auto base = reporter.ns.find("BM_OMPL_Dubins_Distance");
    if (base != reporter.ns.end() && base->second > 0)
    {
        std::printf("\nratio to OMPL DubinsStateSpace::distance (%.1f ns), same run:\n", base->second);
        for (const auto &kv : reporter.ns)
            std::printf("  %-34s %10.1f ns  %7.2fx\n", kv.first.c_str(), kv.second, kv.second / base->second);
    }
    benchmark::Shutdown();
    return 0;
}
