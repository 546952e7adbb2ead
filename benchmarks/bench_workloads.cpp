// Fixed workloads of the planners' hot path, to count their instructions under callgrind
// (scripts/instructions.sh) and to compare two builds' answers (scripts/compare-lengths.sh).
// On a shared machine a time drifts by a fifth within minutes; an instruction count does not,
// so two builds of the solver compare to a tenth of a per cent. Each workload prints a
// checksum of what it computed (a sum of lengths, counts, or RRT*'s iterations and best cost),
// the same for two builds that compute the same.
//
//   bench_workloads box N             CSCStateSpace::distance on the first N pairs of
//                                     BM_Distance_Box (bench_planning)
//   bench_workloads far N             the same on the pairs of BM_Distance_Box_Far (4 rv to 2 km)
//   bench_workloads close N           the same on the pairs of BM_Distance_Box_Close (0.1 to 4 rv)
//   bench_workloads band LO HI N      the same on pairs in the box LO to HI rv apart (HI <= 17),
//                                     the separation uniform in the band (posesInBox)
//   bench_workloads city N            N plans of the city mission (e_city.yaml) without the
//                                     planner fallback (BM_Mission_e_city), loaded once
//   bench_workloads rrt N             N iterations of RRT* in bench_planning's empty box,
//                                     variable radius, NearestNeighborsCSC, OMPL seed 1
//   bench_workloads bounded-rrt N     the same with csc3d's BoundedRRTstar
//   bench_workloads lengths LO HI N SEED
//                                     one line a pair of bench_solver's poses (pitch within
//                                     +-30 degrees) LO to HI rv apart: the core solver's four
//                                     variants' lengths and its shortest path within a 60 degree
//                                     pitch bound (-1 where there is none), to 17 digits
//   bench_workloads tails SEED N      the sub-path property on the paths of N pairs uniform in
//                                     the box (pitch within +-30 degrees, seed SEED): from six
//                                     points along each path (5, 20, 40, 60, 80, 95 %), the space's
//                                     distance to the goal against the rest of the path; prints,
//                                     for the first arc, the straight and the second arc, the
//                                     tails asked and those with no path as short (a search that
//                                     misses the rest of a path it found)
//
// N = 0 sets the workload up and stops: its count is the start-up that instructions.sh
// subtracts (a workload's last argument is its N). Bad arguments print the usage and exit with status 2.
#include "BenchCommon.h"
#include "BenchMissions.h"
#include "BenchProblems.h"

#include "csc3d/core/ArcGeometry.h"
#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/Units.h"
#include "csc3d/mission/MissionPlanner.h"
#include "csc3d/mission/Mission.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

using namespace csc3d_bench;

namespace
{
    /** The most pairs, plans or iterations a workload takes: a bound on its run time. */
    constexpr long kMaxCount = 1000000;
    /** The widest band of separations (in rv) whose pairs fit in the box often enough to be drawn. */
    constexpr double kMaxBand = 17.0;

    int usage()
    {
        std::fprintf(stderr,
                     "usage: bench_workloads box N | far N | close N | band LO HI N | city N | rrt N | bounded-rrt N\n"
                     "                       | lengths LO HI N SEED | tails SEED N\n"
                     "  N: 0 to %ld (0: set up only); LO, HI: separations in rv, 0 <= LO < HI, HI <= %g\n"
                     "  for band (pairs inside the box), HI <= 1000 for lengths; SEED: 0 to 2^32 - 1\n",
                     kMaxCount, kMaxBand);
        return 2;
    }

    /** Parses a whole argument as a number in [lo, hi]; false where it is not one. */
    bool parse(const char *text, double lo, double hi, double &out)
    {
        errno = 0;
        char *end = nullptr;
        const double v = std::strtod(text, &end);
        if (end == text || *end != '\0' || errno != 0 || !(v >= lo && v <= hi))
            return false;
        out = v;
        return true;
    }

    /** A count of pairs, plans or iterations: a whole number in [0, kMaxCount]. */
    bool parseCount(const char *text, long &out)
    {
        double v;
        if (!parse(text, 0.0, static_cast<double>(kMaxCount), v) || v != static_cast<double>(static_cast<long>(v)))
            return false;
        out = static_cast<long>(v);
        return true;
    }

    /** A seed: a whole number in [0, 2^32 - 1]. */
    bool parseSeed(const char *text, unsigned long &out)
    {
        double v;
        if (!parse(text, 0.0, 4294967295.0, v) || v != static_cast<double>(static_cast<unsigned long>(v)))
            return false;
        out = static_cast<unsigned long>(v);
        return true;
    }

    /** The sum of the distances of \e poses' pairs, and how many have a path. */
    void distances(const std::vector<Pose> &poses)
    {
        const StatePairs<CSCStateSpace> p(boxSpace(variableRadius()), poses);
        double sum = 0.0;
        long connected = 0;
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            const double d = p.space().distance(p.from(i), p.to(i));
            if (d < p.space().noPathDistance())
            {
                sum += d;
                ++connected;
            }
        }
        std::printf("pairs %zu connected %ld length %.17g\n", p.size(), connected, sum);
    }

    void city(long n)
    {
        const csc3d::Mission mission = csc3d::Mission::load(defaultMission());
        const csc3d::MissionPlanner planner(mission, withoutPlanner(csc3d::RadiusModel::Kind::PlaneDependent));
        double sum = 0.0;
        long failed = 0;
        for (long i = 0; i < n; ++i)
        {
            const csc3d::MissionReport r = planner.plan(mission.waypoints);
            sum += r.totalLength;
            failed += static_cast<long>(r.failures());
        }
        std::printf("plans %ld failed segments %ld length %.17g\n", n, failed, sum);
    }

    void rrt(long n, SpaceKind kind)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
        ompl::RNG::setSeed(1);
        RrtStarRun run = rrtStarRun(rrtBox(), kind);
        run.setup->setup();
        if (n > 0)
        {
            ompl::base::IterationTerminationCondition iterations(static_cast<unsigned int>(n));
            run.setup->solve(ompl::base::PlannerTerminationCondition(iterations));
        }
        const bool solved = run.setup->haveExactSolutionPath();
        std::printf("iterations %u cost %.17g\n", run.iterations(), solved ? run.bestCost() : -1.0);
    }

    void lengths(long n, double minSep, double maxSep, unsigned long seed)
    {
        const csc3d::CSCSolver solver(variableRadius());
        const double maxPitch = csc3d::degToRad(60.0);
        const std::vector<Pose> p = poses(seed, csc3d::degToRad(30.0), minSep, maxSep, static_cast<int>(n));
        for (long i = 0; i < n; ++i)
        {
            const csc3d::Configuration a = config(p[2 * i]), b = config(p[2 * i + 1]);
            const csc3d::CSCSolution all = solver.solve(a, b);
            const csc3d::CSCPath limited =
                solver.solveShortest(a, b, [maxPitch](const csc3d::CSCPath &path) { return csc3d::withinPitch(path, maxPitch); });
            std::printf("%ld", i);
            for (const csc3d::CSCPath &v : all.variants)
                std::printf(" %.17g", v.ok() ? v.length() : -1.0);
            std::printf(" %.17g\n", limited.ok() ? limited.length() : -1.0);
        }
    }

    void tails(long n, unsigned long seed)
    {
        const auto space = boxSpace(variableRadius());
        const std::vector<Pose> p = uniformPairs(seed, static_cast<int>(n), 0.0, 1e9);
        ompl::base::State *from = space->allocState(), *to = space->allocState(), *mid = space->allocState();
        std::array<long, 3> asked{}, missed{};
        for (long i = 0; i < n; ++i)
        {
            from->as<CSCStateSpace::StateType>()->setConfiguration(config(p[2 * i]));
            to->as<CSCStateSpace::StateType>()->setConfiguration(config(p[2 * i + 1]));
            const csc3d::ompl::CSCConnection c = space->connect(from, to);
            if (c.kind != csc3d::ompl::CSCConnection::Kind::Path)
                continue;
            const double length = c.path.length();
            for (double f : {0.05, 0.2, 0.4, 0.6, 0.8, 0.95})
            {
                space->interpolate(from, to, f, mid);
                // boxSpace() is of the CSC family: three pieces
                const auto piece = static_cast<std::size_t>(c.path.csc.pieceAt(f * length));
                ++asked[piece];
                missed[piece] += !(space->distance(mid, to) <= (1.0 - f) * length + 1e-6);
            }
        }
        std::printf("tails missed: first arc %ld of %ld, straight %ld of %ld, second arc %ld of %ld\n", missed[0],
                    asked[0], missed[1], asked[1], missed[2], asked[2]);
        for (ompl::base::State *s : {from, to, mid})
            space->freeState(s);
    }
}  // namespace

int main(int argc, char **argv)
{
    if (argc < 2)
        return usage();
    const std::string mode = argv[1];
    const double rv = vehicle().rv();
    long n = 0;
    unsigned long seed = 0;
    double lo = 0.0, hi = 0.0;
    try
    {
        const bool counted = mode == "box" || mode == "far" || mode == "close" || mode == "city" || mode == "rrt" ||
                             mode == "bounded-rrt";
        if (counted && argc == 3 && parseCount(argv[2], n))
        {
            const int pairs = static_cast<int>(n);
            if (mode == "box")
                distances(uniformPairs(23, pairs, 0.0, 1e9));
            else if (mode == "far")
                distances(uniformPairs(23, pairs, 4.0 * rv, 2000.0));
            else if (mode == "close")
                distances(uniformPairs(23, pairs, 0.1 * rv, 4.0 * rv));
            else if (mode == "city")
                city(n);
            else
                rrt(n, mode == "rrt" ? SpaceKind::VariableExactNN : SpaceKind::VariableBounded);
            return 0;
        }
        if (mode == "tails" && argc == 4 && parseSeed(argv[2], seed) && parseCount(argv[3], n))
        {
            tails(n, seed);
            return 0;
        }
        const double widest = mode == "band" ? kMaxBand : 1000.0;
        const bool band = mode == "band" && argc == 5, dump = mode == "lengths" && argc == 6;
        if ((band || dump) && parse(argv[2], 0.0, widest, lo) && parse(argv[3], 0.0, widest, hi) && lo < hi &&
            parseCount(argv[4], n) && (band || parseSeed(argv[5], seed)))
        {
            if (band)
                distances(posesInBox(23, static_cast<int>(n), boxLow(), boxHigh(), csc3d::degToRad(30.0), lo * rv, hi * rv));
            else
                lengths(n, lo * rv, hi * rv, seed);
            return 0;
        }
    }
    catch (const std::exception &e)
    {
        std::fprintf(stderr, "bench_workloads: %s\n", e.what());
        return 1;
    }
    return usage();
}
