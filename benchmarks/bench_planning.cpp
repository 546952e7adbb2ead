// What a planner spends its time on, beside OMPL's 2D DubinsStateSpace in the same run:
//
//  1. CSCStateSpace::distance on cold pairs (every pair new to the space's cache), states uniform
//     in a 2000 x 2000 x 1000 m box, heading uniform, pitch within +-30 degrees: all pairs, pairs
//     4 rv to 2 km apart, and close pairs 0.1 rv to 4 rv apart (what RRT* rewiring and PRM
//     connection ask). Baseline: DubinsStateSpace(rh)::distance on random SE2 pairs.
//     Where OMPL has them (1.7 and later, CSC3D_OMPL_HAS_AIRPLANE_SPACES), OMPL's 3D Dubins
//     airplane spaces OwenStateSpace, VanaStateSpace and VanaOwenStateSpace (turning radius rh in
//     every plane, |pitch| <= 60 degrees) on the pairs of BM_Distance_Box, and after the table
//     their path lengths on those pairs against the CSC path's (median and 10 / 90 % of the
//     ratio). On older OMPL these rows are not compiled.
//  2. Nearest-neighbour queries in trees of n random states: NearestNeighborsCSC (exact) against
//     OMPL's NearestNeighborsSqrtApprox (what OMPL gives a non-metric space), with the distance
//     calls per query as a counter.
//  3. After the table, RRT* for 1 s (single thread) in the empty box and in the city (segment 0
//     of demos/missions/e_city.yaml), from (200, 200, 100) heading 0 to (1600, 1500, 400) heading
//     pi/2 in the box: iterations and best cost with the variable-radius space (exact and OMPL's
//     default nearest neighbours), the fixed-radius space, and DubinsStateSpace(rh) in 2D (the
//     same problem without altitude), median of --rrt-runs runs (default 3), each run in a child
//     process with its own OMPL seed. Then OMPL's other tree planners that run for the whole
//     time (Informed RRT*, SORRT*, AIT*): iterations with Dubins 2D and the variable-radius
//     space, exact and fast.
//
//   bench_planning [--benchmark_filter=...] [--rrt-runs N] [--rrt-time SECONDS] [--no-rrt]
#include "BenchCommon.h"
#include "BenchDubins.h"
#include "BenchProblems.h"

#include "csc3d/core/PathFamily.h"
#include "csc3d/ompl/CSCStateSpace.h"
#include "csc3d/ompl/Compat.h"
#include "csc3d/world_ompl/FCLValidityChecker.h"
#include "csc3d/ompl/NearestNeighborsCSC.h"
#include "csc3d/ompl/Setup.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/datastructures/NearestNeighborsSqrtApprox.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#if CSC3D_OMPL_HAS_AIRPLANE_SPACES
#include <ompl/base/spaces/OwenStateSpace.h>
#include <ompl/base/spaces/VanaOwenStateSpace.h>
#include <ompl/base/spaces/VanaStateSpace.h>
#endif

#include <algorithm>
#include <cmath>
#include <random>
#include <cstdlib>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

using namespace csc3d_bench;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    /** The pairs of BM_Distance_Box and its bands in \e space. */
    using BoxPairs = StatePairs<CSCStateSpace>;

    /** The box's space, in the solver's fast mode when \e fast (SolverOptions::exactShortest). */
    std::shared_ptr<CSCStateSpace> boxSpaceIn(bool fast)
    {
        auto space = boxSpace(variableRadius());
        csc3d::SolverOptions o;
        o.exactShortest = !fast;
        space->setSolverOptions(o);
        return space;
    }

    void distanceCold(benchmark::State &state, double minSep, double maxSep, bool fast = false)
    {
        const BoxPairs p(boxSpaceIn(fast), uniformPairs(23, kPairs, minSep, maxSep));
        std::size_t i = 0, connected = 0;
        for (auto _ : state)
        {
            const double d = p.space().distance(p.from(i), p.to(i));
            connected += d < p.space().noPathDistance();
            benchmark::DoNotOptimize(d);
            i = p.next(i);
        }
        state.counters["connected"] = benchmark::Counter(static_cast<double>(connected) / state.iterations());
    }

    void BM_Distance_Box(benchmark::State &state) { distanceCold(state, 0.0, 1e9); }
    // (the separation of close pairs is uniform in the band, the first pose uniform in the box)
    void BM_Distance_Box_Far(benchmark::State &state) { distanceCold(state, 4.0 * vehicle().rv(), 2000.0); }
    void BM_Distance_Box_Close(benchmark::State &state)
    {
        distanceCold(state, 0.1 * vehicle().rv(), 4.0 * vehicle().rv());
    }
    void BM_Distance_Box_Fast(benchmark::State &state) { distanceCold(state, 0.0, 1e9, true); }
    void BM_Distance_Box_Far_Fast(benchmark::State &state)
    {
        distanceCold(state, 4.0 * vehicle().rv(), 2000.0, true);
    }
    void BM_Distance_Box_Close_Fast(benchmark::State &state)
    {
        distanceCold(state, 0.1 * vehicle().rv(), 4.0 * vehicle().rv(), true);
    }

    /** The fast mode's distance over the exact one on the pairs of a band (those both join):
        the share longer, median, 99th percentile and largest excess; and pairs only one joins. */
    void printFastExcess(const char *band, double minSep, double maxSep)
    {
        const BoxPairs exact(boxSpaceIn(false), uniformPairs(23, kPairs, minSep, maxSep));
        const BoxPairs fast(boxSpaceIn(true), uniformPairs(23, kPairs, minSep, maxSep));
        std::vector<double> excess;
        int onlyOne = 0;
        for (std::size_t i = 0; i < exact.size(); ++i)
        {
            const double e = exact.space().distance(exact.from(i), exact.to(i));
            const double f = fast.space().distance(fast.from(i), fast.to(i));
            const bool je = e < exact.space().noPathDistance(), jf = f < fast.space().noPathDistance();
            if (je && jf)
                excess.push_back(f / e - 1.0);
            else
                onlyOne += je != jf ? 1 : 0;
        }
        std::sort(excess.begin(), excess.end());
        const std::size_t n = excess.size();
        const auto longer = std::count_if(excess.begin(), excess.end(), [](double x) { return x > 1e-9; });
        std::printf("  %-34s %5zu pairs  longer %6.2f %%  excess median %.4f %%, 99th percentile %.4f %%, largest %.2f %%;"
                    " joined by one mode only: %d\n",
                    band, n, n ? 100.0 * static_cast<double>(longer) / static_cast<double>(n) : 0.0,
                    n ? 100.0 * excess[n / 2] : 0.0, n ? 100.0 * excess[(99 * n) / 100] : 0.0,
                    n ? 100.0 * excess.back() : 0.0, onlyOne);
    }

    double median(std::vector<double> v)
    {
        std::sort(v.begin(), v.end());
        return v.empty() ? 0.0 : v[v.size() / 2];
    }

#if CSC3D_OMPL_HAS_AIRPLANE_SPACES
    // ------------------------------------------------------------------ OMPL's 3D Dubins airplanes

    /** The poses of BoxPairs (BM_Distance_Box: uniform in the box, pitch within +-30 degrees) as
        states of one of OMPL's 3D Dubins airplane spaces, with the turning radius rh of the
        default vehicle (in every plane: these spaces have one radius) and the bound on the pitch
        of boxSpace() (CSCStateSpace's default, 60 degrees), as their constructors take them.
        OwenStateSpace has no pitch (its paths start and end level): the poses' pitch is left
        out there. */
    template <class Space>
    StatePairs<Space> airplanePairs()
    {
        auto space = std::make_shared<Space>(vehicle().rh(), CSCStateSpace::defaultMaxPitch);
        ob::RealVectorBounds b(3);
        for (int i = 0; i < 3; ++i)
        {
            b.setLow(i, boxLow()[i]);
            b.setHigh(i, boxHigh()[i]);
        }
        space->setBounds(b);
        space->setup();
        std::vector<ob::State *> states;
        for (const Pose &q : uniformPairs(23, kPairs, 0.0, 1e9))
        {
            ob::State *st = space->allocState();
            auto *s = st->as<typename Space::StateType>();
            (*s)[0] = q.x;
            (*s)[1] = q.y;
            (*s)[2] = q.z;
            s->yaw() = q.heading;
            if constexpr (!std::is_same<Space, ob::OwenStateSpace>::value)
                s->pitch() = q.pitch;
            states.push_back(st);
        }
        return StatePairs<Space>(space, std::move(states));
    }

    template <class Space>
    void airplaneDistance(benchmark::State &state)
    {
        const auto p = airplanePairs<Space>();
        std::size_t i = 0;
        for (auto _ : state)
        {
            benchmark::DoNotOptimize(p.space().distance(p.from(i), p.to(i)));
            i = (i + 1) % kPairs;
        }
    }

    void BM_OMPL_Owen_Distance(benchmark::State &state) { airplaneDistance<ob::OwenStateSpace>(state); }

    /** csc3d's path of \e family (solveFlyable() within the same 60 degree bound) on the pairs of
        BM_OMPL_Owen_Distance, level as Owen's states are: the level pairs of issue #36's
        Dubins-airplane and shortest-flyable rows other than bench_families' (|dz| up to 1000 m
        here, 300 m there). */
    void familyDistanceLevel(benchmark::State &state, csc3d::PathFamily family)
    {
        const csc3d::RadiusModel model = variableRadius();
        std::vector<csc3d::Configuration> c;
        for (const Pose &q : uniformPairs(23, kPairs, 0.0, 1e9))
            c.push_back(csc3d::Configuration::fromHeadingPitch({q.x, q.y, q.z}, q.heading, 0.0));
        csc3d::FlyableOptions options;
        options.maxPitch = CSCStateSpace::defaultMaxPitch;
        std::size_t i = 0;
        for (auto _ : state)
        {
            const csc3d::FlyablePath p = csc3d::solveFlyable(vehicle(), model, c[2 * i], c[2 * i + 1], family, options);
            benchmark::DoNotOptimize(p.length());
            i = (i + 1) % kPairs;
        }
    }
    void BM_DubinsAirplane_Distance_Level(benchmark::State &state)
    {
        familyDistanceLevel(state, csc3d::PathFamily::DubinsAirplane);
    }
    void BM_ShortestFlyable_Distance_Level(benchmark::State &state)
    {
        familyDistanceLevel(state, csc3d::PathFamily::ShortestFlyable);
    }
    void BM_OMPL_Vana_Distance(benchmark::State &state) { airplaneDistance<ob::VanaStateSpace>(state); }
    void BM_OMPL_VanaOwen_Distance(benchmark::State &state) { airplaneDistance<ob::VanaOwenStateSpace>(state); }

    /** The path lengths of one airplane space on the pairs of BM_Distance_Box against the
        variable-radius CSC path's (\e csc, < 0 where the CSC space has no path): one line of
        the table of printAirplaneLengths(). */
    template <class Space>
    void printAirplaneLengths(const char *name, const std::vector<double> &csc)
    {
        const auto p = airplanePairs<Space>();
        std::vector<double> ratios;
        std::size_t found = 0;
        for (std::size_t i = 0; i < static_cast<std::size_t>(kPairs); ++i)
        {
            const auto path = p.space().getPath(p.from(i), p.to(i));
            if (!path)
                continue;
            ++found;
            if (csc[i] > 0.0)
                ratios.push_back(path->length() / csc[i]);
        }
        std::sort(ratios.begin(), ratios.end());
        const auto at = [&ratios](double q) {
            return ratios.empty() ? 0.0 : ratios[static_cast<std::size_t>(q * static_cast<double>(ratios.size() - 1))];
        };
        std::cout << "  " << std::left << std::setw(22) << name << std::right << std::setw(6) << found << " / "
                  << kPairs << std::setw(12) << ratios.size() << std::fixed << std::setprecision(3) << std::setw(10)
                  << median(ratios) << std::setw(9) << at(0.1) << std::setw(9) << at(0.9) << std::defaultfloat
                  << "\n";
    }

    /** After the table: the path lengths of OMPL's airplane spaces on the pairs of
        BM_Distance_Box, as ratios to the variable-radius CSC path's length on the same pair. */
    void printAirplaneLengths()
    {
        const BoxPairs p(boxSpace(variableRadius()), uniformPairs(23, kPairs, 0.0, 1e9));
        std::vector<double> csc;
        std::size_t found = 0;
        for (std::size_t i = 0; i < static_cast<std::size_t>(kPairs); ++i)
        {
            const double d = p.space().distance(p.from(i), p.to(i));
            const bool ok = d < p.space().noPathDistance();
            found += ok;
            csc.push_back(ok ? d : -1.0);
        }
        std::cout << "\npath length / the CSC path's (variable radius), on the " << kPairs
                  << " pairs of BM_Distance_Box; OMPL's spaces with the turning radius rh = " << std::setprecision(5)
                  << vehicle().rh() << std::defaultfloat << " m in every plane, |pitch| <= "
                  << csc3d::radToDeg(CSCStateSpace::defaultMaxPitch)
                  << " deg (OwenStateSpace: level at both ends):\n"
                  << "  space                  path found   both found    median     10 %     90 %\n"
                  << "  " << std::left << std::setw(22) << "CSC variable radius" << std::right << std::setw(6) << found
                  << " / " << kPairs << "\n";
        printAirplaneLengths<ob::OwenStateSpace>("OwenStateSpace", csc);
        printAirplaneLengths<ob::VanaStateSpace>("VanaStateSpace", csc);
        printAirplaneLengths<ob::VanaOwenStateSpace>("VanaOwenStateSpace", csc);
    }
#endif

    /** A tree of n random states in the box, as a planner's motions (a state member). */
    struct Motion
    {
        ob::State *state;
    };

    template <template <typename> class NN>
    void nearestQueries(benchmark::State &state)
    {
        const auto space = boxSpace(variableRadius());
        const std::size_t n = static_cast<std::size_t>(state.range(0));
        const int k = static_cast<int>(state.range(1));
        std::vector<Motion> motions;
        for (ob::State *st : statesOf(*space, uniformPairs(29, static_cast<int>(n / 2) + 128, 0.0, 1e9)))
            motions.push_back({st});
        std::size_t calls = 0;
        NN<Motion *> nn;
        nn.setDistanceFunction([&space, &calls](Motion *const &a, Motion *const &b) {
            ++calls;
            return space->distance(a->state, b->state);
        });
        for (std::size_t i = 0; i < n; ++i)
            nn.add(&motions[i]);
        calls = 0;
        std::size_t callsBefore = 0;
        if constexpr (std::is_same<NN<Motion *>, csc3d::ompl::NearestNeighborsCSC<Motion *>>::value)
            callsBefore = nn.distanceCalls();
        std::size_t q = n, queries = 0;
        std::vector<Motion *> out;
        for (auto _ : state)
        {
            if (k == 1)
                benchmark::DoNotOptimize(nn.nearest(&motions[q]));
            else
                nn.nearestK(&motions[q], static_cast<std::size_t>(k), out);
            q = q + 1 < motions.size() ? q + 1 : n;
            if (q == n)  // the queries start over: their pairs new to the space's cache again
                forgetSolvedPairs(*space);
            ++queries;
        }
        // the exact structure computes most distances through the space's bounded distance,
        // not the distance function: it counts them itself
        if constexpr (std::is_same<NN<Motion *>, csc3d::ompl::NearestNeighborsCSC<Motion *>>::value)
            calls = nn.distanceCalls() - callsBefore;
        state.counters["calls/query"] = benchmark::Counter(static_cast<double>(calls) / queries);
        for (Motion &m : motions)
            space->freeState(m.state);
    }

    void BM_NN_Exact(benchmark::State &state) { nearestQueries<csc3d::ompl::NearestNeighborsCSC>(state); }
    void BM_NN_SqrtApprox(benchmark::State &state) { nearestQueries<ompl::NearestNeighborsSqrtApprox>(state); }

    // ------------------------------------------------------------------ RRT* for a time

    struct RrtResult
    {
        double iterations, cost;
    };

    /** One RRT* run (or one of \e tree) of \e seconds; iterations and the best cost found
        (infinity if none). */
    RrtResult rrtStar(const Problem &problem, SpaceKind kind, double seconds, TreePlanner tree)
    {
        RrtStarRun run = rrtStarRun(problem, kind, tree);
        run.setup->solve(seconds);
        const double cost =
            run.setup->haveExactSolutionPath() ? run.bestCost() : std::numeric_limits<double>::infinity();
        return {static_cast<double>(run.iterations()), cost};
    }

    /** One run in a child process with its own OMPL seed: a run that aborts (Debian's OMPL 1.5
        keeps its assertions, and DubinsStateSpace's can fire on rounding) is reported, not fatal.
        False when the run did not finish. */
    bool isolatedRun(const Problem &problem, SpaceKind kind, double seconds, unsigned seed, RrtResult &out,
                     TreePlanner tree = TreePlanner::RRTstar)
    {
        int fds[2];
        if (pipe(fds) != 0)
            return false;
        std::cout.flush();
        const pid_t pid = fork();
        if (pid < 0)
            return false;
        if (pid == 0)
        {
            close(fds[0]);
            // The parent has drawn random numbers already, so OMPL reports that "random number
            // generation already started"; it reseeds its seed generator all the same, and every
            // generator the run creates (planner, samplers) is created after this and draws its
            // seed from it. The message is silenced, not the reseeding.
            const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
            ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
            ompl::RNG::setSeed(seed);
            ompl::msg::setLogLevel(level);
            const RrtResult r = rrtStar(problem, kind, seconds, tree);
            const ssize_t n = write(fds[1], &r, sizeof r);
            _exit(n == static_cast<ssize_t>(sizeof r) ? 0 : 1);
        }
        close(fds[1]);
        RrtResult r{};
        const ssize_t n = read(fds[0], &r, sizeof r);
        close(fds[0]);
        int status = 0;
        waitpid(pid, &status, 0);
        if (n != static_cast<ssize_t>(sizeof r) || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
            return false;
        out = r;
        return true;
    }

    void printRrtStar(int runs, double seconds)
    {
        csc3d::Vehicle cityVehicle;
        std::vector<Problem> problems{rrtBox(), cityProblem(defaultMission(), 0, cityVehicle)};
        std::cout << "\nRRT* for " << seconds << " s, single thread, median of " << runs << " runs:\n";
        for (const Problem &problem : problems)
        {
            std::cout << "  " << problem.description << "\n";
            double dubinsIterations = 0.0;
            for (SpaceKind kind : {SpaceKind::Dubins2D, SpaceKind::VariableExactNN, SpaceKind::VariableDefaultNN,
                                   SpaceKind::FixedExactNN, SpaceKind::VariableBounded, SpaceKind::FixedBounded,
                                   SpaceKind::VariableFastExactNN})
            {
                std::vector<double> iterations, costs;
                int aborted = 0;
                for (int r = 0; r < runs; ++r)
                {
                    RrtResult res;
                    if (isolatedRun(problem, kind, seconds, 20261216u + 7919u * static_cast<unsigned>(r), res))
                    {
                        iterations.push_back(res.iterations);
                        costs.push_back(res.cost);
                    }
                    else
                        ++aborted;
                }
                const double it = median(iterations), cost = median(costs);
                if (kind == SpaceKind::Dubins2D)
                    dubinsIterations = it;
                std::cout << "    " << std::left << std::setw(52) << kindName(kind) << std::right << std::setw(9)
                          << static_cast<long>(it) << " iterations (" << std::fixed << std::setprecision(2)
                          << (dubinsIterations > 0 ? it / dubinsIterations : 0.0) << "x Dubins), best cost "
                          << std::setprecision(1) << cost << " m" << std::defaultfloat;
                if (aborted > 0)
                    std::cout << " (" << aborted << " run(s) aborted inside OMPL, left out)";
                std::cout << "\n";
            }
        }
        std::cout << "  (target: CSC variable radius with NearestNeighborsCSC >= 1x the Dubins iterations)\n";
    }

    /** OMPL's other tree planners that run for the whole time, through configure(), as RRT* above:
        iterations in \e seconds with Dubins 2D and the variable-radius space, exact and fast
        (median of \e runs, each in its own process and seed). */
    void printTreePlanners(int runs, double seconds)
    {
        csc3d::Vehicle cityVehicle;
        const std::vector<Problem> problems{rrtBox(), cityProblem(defaultMission(), 0, cityVehicle)};
        const SpaceKind kinds[] = {SpaceKind::Dubins2D, SpaceKind::VariableExactNN, SpaceKind::VariableFastExactNN};
        std::cout << "\nOther tree planners for " << seconds << " s, iterations (median of " << runs
                  << " runs) and over Dubins 2D with the same planner: Dubins 2D, CSC exact, CSC fast\n";
        for (const Problem &problem : problems)
        {
            std::cout << "  " << problem.description << "\n";
            for (TreePlanner tree : allTreePlanners)
            {
                if (tree == TreePlanner::RRTstar)
                    continue;
                std::cout << "    " << std::left << std::setw(16) << treePlannerName(tree) << std::right;
                double dubins = 0.0;
                int aborted = 0;
                for (SpaceKind kind : kinds)
                {
                    std::vector<double> iterations;
                    for (int r = 0; r < runs; ++r)
                    {
                        RrtResult res;
                        if (isolatedRun(problem, kind, seconds, 20261216u + 7919u * static_cast<unsigned>(r), res, tree))
                            iterations.push_back(res.iterations);
                        else
                            ++aborted;
                    }
                    if (iterations.empty())
                    {
                        std::cout << std::setw(17) << "aborted";  // every run aborted inside OMPL
                        continue;
                    }
                    const double it = median(iterations);
                    if (kind == SpaceKind::Dubins2D)
                        dubins = it;
                    std::cout << std::setw(9) << static_cast<long>(it) << " (" << std::fixed << std::setprecision(2)
                              << (dubins > 0 ? it / dubins : 0.0) << "x)" << std::defaultfloat;
                }
                if (aborted > 0)
                    std::cout << "  (" << aborted << " run(s) aborted inside OMPL, left out)";
                std::cout << "\n";
            }
        }
    }
}  // namespace

BENCHMARK(BM_OMPL_Dubins_Distance);
BENCHMARK(BM_Distance_Box);
BENCHMARK(BM_Distance_Box_Far);
BENCHMARK(BM_Distance_Box_Close);
BENCHMARK(BM_Distance_Box_Fast);
BENCHMARK(BM_Distance_Box_Far_Fast);
BENCHMARK(BM_Distance_Box_Close_Fast);
#if CSC3D_OMPL_HAS_AIRPLANE_SPACES
BENCHMARK(BM_OMPL_Owen_Distance);
BENCHMARK(BM_DubinsAirplane_Distance_Level);
BENCHMARK(BM_ShortestFlyable_Distance_Level);
BENCHMARK(BM_OMPL_Vana_Distance);
BENCHMARK(BM_OMPL_VanaOwen_Distance);
#endif
BENCHMARK(BM_NN_Exact)->Args({1000, 1})->Args({5000, 1})->Args({1000, 20});
BENCHMARK(BM_NN_SqrtApprox)->Args({1000, 1})->Args({5000, 1})->Args({1000, 20});

int main(int argc, char **argv)
{
    int runs = 3;
    double seconds = 1.0;
    bool rrt = true;
    std::vector<char *> rest{argv[0]};
    for (int i = 1; i < argc; ++i)
    {
        if (std::strcmp(argv[i], "--rrt-runs") == 0 && i + 1 < argc)
            runs = std::max(1, std::atoi(argv[++i]));
        else if (std::strcmp(argv[i], "--rrt-time") == 0 && i + 1 < argc)
            seconds = std::max(0.01, std::atof(argv[++i]));
        else if (std::strcmp(argv[i], "--no-rrt") == 0)
            rrt = false;
        else
            rest.push_back(argv[i]);
    }
    int restc = static_cast<int>(rest.size());
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const int rc = runMain(restc, rest.data(), [](const RatioReporter &r) {
        r.printRatiosTo("BM_OMPL_Dubins_Distance", "OMPL DubinsStateSpace::distance");
        // the targets of issue #36
        r.printTargets({{"distance, cold pairs uniform in the box / Dubins distance", "BM_Distance_Box",
                         "BM_OMPL_Dubins_Distance", 10.0},
                        {"the same, pairs 4 rv to 2 km apart", "BM_Distance_Box_Far", "BM_OMPL_Dubins_Distance", 8.0},
                        {"the same, close pairs 0.1 rv to 4 rv apart", "BM_Distance_Box_Close",
                         "BM_OMPL_Dubins_Distance", 40.0},
                        {"fast mode, cold pairs uniform in the box", "BM_Distance_Box_Fast", "BM_OMPL_Dubins_Distance",
                         10.0},
                        {"fast mode, pairs 4 rv to 2 km apart", "BM_Distance_Box_Far_Fast", "BM_OMPL_Dubins_Distance",
                         8.0},
                        {"fast mode, close pairs 0.1 rv to 4 rv apart", "BM_Distance_Box_Close_Fast",
                         "BM_OMPL_Dubins_Distance", 40.0}});
        if (r.has("BM_Distance_Box_Fast"))
        {
            std::printf("\nthe fast mode's distance over the exact mode's, the same pairs:\n");
            printFastExcess("uniform in the box", 0.0, 1e9);
            printFastExcess("4 rv to 2 km apart", 4.0 * vehicle().rv(), 2000.0);
            printFastExcess("0.1 rv to 4 rv apart", 0.1 * vehicle().rv(), 4.0 * vehicle().rv());
        }
#if CSC3D_OMPL_HAS_AIRPLANE_SPACES
        r.printRatios({{"BM_Distance_Box", "BM_OMPL_Owen_Distance"},
                       {"BM_Distance_Box", "BM_OMPL_Vana_Distance"},
                       {"BM_Distance_Box", "BM_OMPL_VanaOwen_Distance"}},
                      "CSCStateSpace::distance / OMPL's 3D Dubins airplane spaces, the same pairs");
        r.printTargets({{"dubins-airplane, the pairs of BM_OMPL_Owen_Distance (level) / Owen",
                         "BM_DubinsAirplane_Distance_Level", "BM_OMPL_Owen_Distance", 3.0},
                        {"shortest-flyable, the same pairs / Owen", "BM_ShortestFlyable_Distance_Level",
                         "BM_OMPL_Owen_Distance", 5.0}});
        if (r.has("BM_OMPL_Owen_Distance") || r.has("BM_OMPL_Vana_Distance") || r.has("BM_OMPL_VanaOwen_Distance"))
            printAirplaneLengths();
#endif
    });
    if (rc == 0 && rrt)
    {
        printRrtStar(runs, seconds);
        printTreePlanners(runs, seconds);
    }
    return rc;
}
