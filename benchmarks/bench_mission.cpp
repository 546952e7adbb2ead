// Whole missions end to end (csc3d::MissionPlanner::plan: every segment's variants, the other
// variants and the wider-turn fallback, each path checked exactly against the world) without
// the planner fallback, for every mission in demos/missions and for random missions, and how
// the time grows with the number of buildings and of waypoints; beside OMPL's
// DubinsStateSpace::distance and the core's four-variant solve in the same run. After the
// Google Benchmark table it prints each row's ratio to the Dubins row, the target, and the
// growth of the scaling families as a fitted exponent (time ~ N^k).
//
//   bench_mission [--benchmark_filter=...] [--benchmark_repetitions=N] [missions directory]
//
// Rows:
//   BM_OMPL_Dubins_Distance, BM_Solve_PlaneDependent   baselines
//   BM_Mission_<file>              plan() of demos/missions/<file>.yaml, variable radius,
//                                  without the planner fallback (segments that only the
//                                  planner gets through count as failed: counter "failed")
//   BM_Mission_<file>_Fixed        the same with rv in every plane
//   BM_Mission_e_city_LoadAndPlan  parsing the YAML file and building the world, then plan()
//   BM_Mission_e_city_SingleStart  plan() with the solver's single start everywhere
//                                  (SolverOptions::multiStartSeparation = 0)
//   BM_MissionSegment_e_city/K     segment K of the city alone (planSegment; label: its method)
//   BM_WiderTurnSolve_{MultiStart,SingleStart}_e_city/K
//                                  one solve of segment K at turn-radius scale k = 3 (the last
//                                  step of the wider-turn scan), with the solver's several
//                                  starts for pairs closer than multiStartSeparation k rv (5 k rv
//                                  by default), and with one start
//   BM_Mission_Buildings/N         random missions of 10 waypoints in the 2 km box among N
//                                  random buildings (N = 10..5000; denser with N)
//   BM_Mission_Waypoints/N         random missions of N waypoints (N = 2..200) among 500 random
//                                  buildings
// A scaling row cycles through 8 random missions (fixed seeds), each planned 4 times: its time
// is the mean time of one mission. Counters, per mission: seg (segments), failed, fallback
// (segments not joined by their shortest variant: another variant or a wider turn).
#include "BenchCommon.h"
#include "BenchDubins.h"
#include "BenchMissions.h"
#include "BenchWorlds.h"

#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/Units.h"
#include "csc3d/mission/MissionPlanner.h"
#include "csc3d/mission/Mission.h"

#include <algorithm>
#include <cstdio>
#include <dirent.h>
#include <map>
#include <memory>
#include <string>
#include <vector>

#ifndef CSC3D_MISSIONS_DIR
#define CSC3D_MISSIONS_DIR "demos/missions"
#endif

using namespace csc3d_bench;
using csc3d_bench::baseline::BM_Solve_PlaneDependent;

namespace
{
    /** The mission of the city target: (e), e_city.yaml (city.yaml when there is no (e)). */
    std::string cityMission = "e_city";

    struct Tally
    {
        std::size_t missions{0}, segments{0}, failed{0}, fallback{0};

        void add(const csc3d::MissionReport &r)
        {
            ++missions;
            segments += r.segments.size();
            failed += r.failures();
            for (const csc3d::SegmentReport &s : r.segments)
                fallback += s.ok() && !(s.method == csc3d::SegmentMethod::Variant && s.shortestVariant);
        }

        void report(benchmark::State &state) const
        {
            const double m = missions ? static_cast<double>(missions) : 1.0;
            state.counters["seg"] = static_cast<double>(segments) / m;
            state.counters["failed"] = static_cast<double>(failed) / m;
            state.counters["fallback"] = static_cast<double>(fallback) / m;
        }
    };

    /** Plans \e missions[i % size] at iteration i: the time per iteration is the mean over the
        missions when the iteration count is a multiple of their number. */
    void planLoop(benchmark::State &state, const csc3d::MissionPlanner &planner,
                  const std::vector<std::vector<csc3d::Waypoint>> &missions)
    {
        Tally tally;
        std::size_t i = 0;
        for (auto _ : state)
        {
            const csc3d::MissionReport r = planner.plan(missions[i]);
            benchmark::DoNotOptimize(r.totalLength);
            tally.add(r);
            i = (i + 1) % missions.size();
        }
        tally.report(state);
    }

    /** \e n waypoints in the flight box, each valid in \e world and 4 rv to 1 km from the one
        before, level to +-10 degrees. */
    std::vector<csc3d::Waypoint> randomWaypoints(const csc3d::World &world, int n, std::uint64_t seed)
    {
        std::mt19937_64 rng(seed);
        const Eigen::Vector3d lo = flightBoxMin(), hi = flightBoxMax();
        std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y()), uz(lo.z(), hi.z()),
            h(-csc3d::pi, csc3d::pi), g(-csc3d::degToRad(10.0), csc3d::degToRad(10.0)), s(4.0 * vehicle().rv(), 1000.0), z(-0.3, 0.3);
        std::vector<csc3d::Waypoint> out;
        Eigen::Vector3d p;
        do
            p = Eigen::Vector3d(ux(rng), uy(rng), uz(rng));
        while (!world.isStateValid(p));
        while (static_cast<int>(out.size()) < n)
        {
            csc3d::Waypoint w;
            w.name = "W" + std::to_string(out.size() + 1);
            w.configuration = csc3d::Configuration::fromHeadingPitch(p, h(rng), g(rng));
            out.push_back(w);
            for (;;)
            {
                const double zz = z(rng), phi = h(rng), r = std::sqrt(1 - zz * zz), d = s(rng);
                const Eigen::Vector3d q = p + d * Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), zz);
                if ((q.array() >= lo.array()).all() && (q.array() <= hi.array()).all() && world.isStateValid(q))
                {
                    p = q;
                    break;
                }
            }
        }
        return out;
    }

    /** Random missions per row of a scaling family: each iteration plans the next of them. */
    constexpr int kMissions = 8;
    /** Iterations of a scaling row (a multiple of kMissions: each mission as often). */
    constexpr int kScalingIterations = 4 * kMissions;

    std::vector<std::vector<csc3d::Waypoint>> randomMissions(const csc3d::World &world, int waypoints)
    {
        std::vector<std::vector<csc3d::Waypoint>> m;
        for (int k = 0; k < kMissions; ++k)
            m.push_back(randomWaypoints(world, waypoints, 21 + static_cast<std::uint64_t>(k)));
        return m;
    }

    void BM_Mission_Buildings(benchmark::State &state)
    {
        const csc3d::World world = randomCity(static_cast<int>(state.range(0)), 2000.0);
        const csc3d::MissionPlanner planner(vehicle(), world, withoutPlanner(csc3d::RadiusModel::Kind::PlaneDependent));
        planLoop(state, planner, randomMissions(world, 10));
    }

    void BM_Mission_Waypoints(benchmark::State &state)
    {
        const csc3d::World world = randomCity(500, 2000.0);
        const csc3d::MissionPlanner planner(vehicle(), world, withoutPlanner(csc3d::RadiusModel::Kind::PlaneDependent));
        planLoop(state, planner, randomMissions(world, static_cast<int>(state.range(0))));
    }

    std::vector<std::string> missionFiles(const std::string &dir)
    {
        std::vector<std::string> stems;
        if (DIR *d = opendir(dir.c_str()))
        {
            while (const dirent *e = readdir(d))
            {
                const std::string name = e->d_name;
                if (name.size() > 5 && name.compare(name.size() - 5, 5, ".yaml") == 0)
                    stems.push_back(name.substr(0, name.size() - 5));
            }
            closedir(d);
        }
        std::sort(stems.begin(), stems.end());
        return stems;
    }

    /** Registers BM_Mission_<stem>, BM_Mission_<stem>_Fixed and the city's load-and-plan row
        for every mission file in \e dir that loads. */
    void registerMissions(const std::string &dir)
    {
        const std::vector<std::string> stems = missionFiles(dir);
        if (std::find(stems.begin(), stems.end(), cityMission) == stems.end())
            cityMission = "city";
        for (const std::string &stem : stems)
        {
            const std::string file = dir + "/" + stem + ".yaml";
            std::shared_ptr<const csc3d::Mission> mission;
            try
            {
                mission = std::make_shared<const csc3d::Mission>(csc3d::Mission::load(file));
            }
            catch (const std::exception &e)
            {
                std::fprintf(stderr, "bench_mission: skipping %s: %s\n", file.c_str(), e.what());
                continue;
            }
            for (csc3d::RadiusModel::Kind mode : {csc3d::RadiusModel::Kind::PlaneDependent, csc3d::RadiusModel::Kind::Fixed})
            {
                const std::string name =
                    "BM_Mission_" + stem + (mode == csc3d::RadiusModel::Kind::Fixed ? "_Fixed" : std::string());
                auto planner = std::make_shared<const csc3d::MissionPlanner>(*mission, withoutPlanner(mode));
                benchmark::RegisterBenchmark(name.c_str(), [mission, planner](benchmark::State &state) {
                    planLoop(state, *planner, {mission->waypoints});
                })->Unit(benchmark::kMicrosecond);
            }
            // Why the wider turn of the city costs what it costs: one solve of the scan at
            // k = 3 for each segment, with the solver's default several starts (a pair closer
            // than multiStartSeparation k rv) and with one start (what a start from the previous k
            // would cost).
            if (stem == cityMission)
                for (bool multi : {true, false})
                {
                    csc3d::SolverOptions so;
                    if (!multi)
                        so.multiStartSeparation = 0.0;
                    auto solver = std::make_shared<const csc3d::CSCSolver>(
                        csc3d::RadiusModel::planeDependent(mission->vehicle, 3.0), so);
                    for (std::size_t k = 0; k + 1 < mission->waypoints.size(); ++k)
                        benchmark::RegisterBenchmark(
                            ((multi ? "BM_WiderTurnSolve_MultiStart_" : "BM_WiderTurnSolve_SingleStart_") + stem +
                             "/" + std::to_string(k + 1))
                                .c_str(),
                            [mission, solver, k](benchmark::State &state) {
                                for (auto _ : state)
                                    benchmark::DoNotOptimize(
                                        solver->solve(mission->waypoints[k].configuration,
                                                      mission->waypoints[k + 1].configuration)
                                            .shortestIndex);
                            });
                }
            // Where the city's time goes: each segment alone.
            if (stem == cityMission)
            {
                auto planner = std::make_shared<const csc3d::MissionPlanner>(
                    *mission, withoutPlanner(csc3d::RadiusModel::Kind::PlaneDependent));
                for (std::size_t k = 0; k + 1 < mission->waypoints.size(); ++k)
                    benchmark::RegisterBenchmark(("BM_MissionSegment_" + stem + "/" + std::to_string(k + 1)).c_str(),
                                                 [mission, planner, k](benchmark::State &state) {
                                                     std::string method;
                                                     for (auto _ : state)
                                                     {
                                                         const csc3d::SegmentReport r = planner->planSegment(
                                                             mission->waypoints[k], mission->waypoints[k + 1], k);
                                                         benchmark::DoNotOptimize(r.length);
                                                         method = csc3d::methodName(r.method);
                                                     }
                                                     state.SetLabel(method);
                                                 })
                        ->Unit(benchmark::kMicrosecond);
            }
            // The city with the solver's single start everywhere (SolverOptions::
            // multiStartSeparation = 0): the cost of the wider-turn scan without the several
            // starts it makes once multiStartSeparation k rv exceeds the separation.
            if (stem == cityMission)
            {
                csc3d::MissionPlannerOptions o = withoutPlanner(csc3d::RadiusModel::Kind::PlaneDependent);
                o.solver.multiStartSeparation = 0.0;
                auto planner = std::make_shared<const csc3d::MissionPlanner>(*mission, o);
                benchmark::RegisterBenchmark(("BM_Mission_" + stem + "_SingleStart").c_str(),
                                             [mission, planner](benchmark::State &state) {
                                                 planLoop(state, *planner, {mission->waypoints});
                                             })
                    ->Unit(benchmark::kMicrosecond);
            }
            if (stem == cityMission)
                benchmark::RegisterBenchmark(("BM_Mission_" + stem + "_LoadAndPlan").c_str(),
                                             [file](benchmark::State &state) {
                                                 for (auto _ : state)
                                                 {
                                                     const csc3d::Mission m = csc3d::Mission::load(file);
                                                     const csc3d::MissionPlanner planner(
                                                         m, withoutPlanner(csc3d::RadiusModel::Kind::PlaneDependent));
                                                     benchmark::DoNotOptimize(planner.plan(m).totalLength);
                                                 }
                                             })
                    ->Unit(benchmark::kMicrosecond);
        }
    }
}  // namespace

BENCHMARK(BM_OMPL_Dubins_Distance);
BENCHMARK(BM_Solve_PlaneDependent);
BENCHMARK(BM_Mission_Buildings)
    ->Arg(10)->Arg(20)->Arg(50)->Arg(100)->Arg(200)->Arg(500)->Arg(1000)->Arg(2000)->Arg(5000)
    ->Iterations(kScalingIterations)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Mission_Waypoints)
    ->Arg(2)->Arg(5)->Arg(10)->Arg(20)->Arg(50)->Arg(100)->Arg(200)
    ->Iterations(kScalingIterations)
    ->Unit(benchmark::kMicrosecond);

int main(int argc, char **argv)
{
    // A trailing argument that is not a --benchmark flag is the missions directory.
    std::string dir = CSC3D_MISSIONS_DIR;
    if (argc > 1 && argv[argc - 1][0] != '-')
        dir = argv[--argc];
    registerMissions(dir);
    return runMain(argc, argv, [](const RatioReporter &r) {
        r.printRatiosTo("BM_OMPL_Dubins_Distance", "OMPL DubinsStateSpace::distance");
        r.printRatiosTo("BM_Solve_PlaneDependent", "one four-variant plane-dependent solve");
        const std::string city = "BM_Mission_" + cityMission;
        r.printRatios({{city, city + "_Fixed"}, {city + "_LoadAndPlan", city}, {city + "_SingleStart", city}},
                      "other ratios, same run");
        r.printTargets({{"mission " + cityMission + " end to end, no planner fallback (< 1 ms)", city, "", 1e6},
                        {"the same with the solver's single start (< 1 ms)", city + "_SingleStart", "", 1e6}});
        r.printGrowth("BM_Mission_Buildings", "buildings (10 waypoints, 2 km box)");
        r.printGrowth("BM_Mission_Waypoints", "waypoints (500 buildings)");
    });
}
