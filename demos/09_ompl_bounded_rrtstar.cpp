// 09: RRT* at the speed of Dubins. The README's scene (a hall and a tower between a level start
// and a level goal 400 m higher) planned for the same time by OMPL's RRT* and by csc3d's
// BoundedRRTstar, in the variable-radius CSC space and in the fixed-radius one (rv in every
// plane). BoundedRRTstar runs the iteration of RRT* but solves a neighbour pair only where a
// lower bound of its CSC length cannot rule it out, so it runs more iterations in the same time
// and, given time, finds shorter paths (docs/ompl.md, "RRT* that solves only the pairs that
// matter"). Printed per planner and space: iterations, the pairs its parent choice and rewiring
// solved and ruled out (BoundedRRTstar), and the best path's length; every edge of that path is
// checked again as it is flown, from state i to state i + 1, against the buildings.
//
//   demo_09_ompl_bounded_rrtstar [seconds] [runs]
//     seconds: planning time per run (default 1)
//     runs:    runs per planner and space, the median reported (default 3)
#include "ReadmeScene.h"
#include "csc3d/core/Vehicle.h"
#include "csc3d/ompl/Plugin.h"
#include "csc3d/world/World.h"
#include "csc3d/world_ompl/FCLValidityChecker.h"

#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <vector>

namespace ob = ompl::base;
namespace og = ompl::geometric;
using csc3d::ompl::BoundedRRTstar;
using csc3d::ompl::CSCStateSpace;

namespace
{
    /** One run's outcome. */
    struct Run
    {
        double iterations{0.0};
        double length{std::numeric_limits<double>::infinity()};  // infinity: no path
        double solved{0.0}, ruledOut{0.0};
        bool edgesClear{true};
    };

    double median(std::vector<double> v)
    {
        std::sort(v.begin(), v.end());
        return v.empty() ? 0.0 : v[v.size() / 2];
    }

    Run plan(bool bounded, bool fixedRadius, double seconds)
    {
        const csc3d::Vehicle vehicle;
        auto space = std::make_shared<CSCStateSpace>(fixedRadius ? csc3d::RadiusModel::fixed(vehicle.rv())
                                                                 : csc3d::RadiusModel::planeDependent(vehicle));
        space->setBounds(Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(2000.0, 2000.0, 1000.0));
        const std::shared_ptr<csc3d::World> world = csc3d_demo::readmeWorld();
        og::SimpleSetup ss(space);
        ss.setStateValidityChecker(std::make_shared<csc3d::ompl::FCLValidityChecker>(ss.getSpaceInformation(), world));
        csc3d_demo::setReadmeStartAndGoal(ss, space);
        ob::PlannerPtr planner;
        if (bounded)
            planner = std::make_shared<BoundedRRTstar>(ss.getSpaceInformation());
        else
            planner = std::make_shared<og::RRTstar>(ss.getSpaceInformation());
        csc3d::ompl::configure(ss, planner);

        Run r;
        const bool exact = ss.solve(seconds) == ob::PlannerStatus::EXACT_SOLUTION && ss.haveExactSolutionPath();
        if (const auto *b = dynamic_cast<const BoundedRRTstar *>(planner.get()))
        {
            r.iterations = b->numIterations();
            r.solved = static_cast<double>(b->numPairsSolved());
            r.ruledOut = static_cast<double>(b->numPairsRuledOut());
        }
        else
            r.iterations = static_cast<const og::RRTstar &>(*planner).numIterations();
        if (!exact)
            return r;
        const og::PathGeometric &path = ss.getSolutionPath();
        r.length = path.length();
        // every edge again, as flown, by the world's exact check of the whole curve
        for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        {
            const csc3d::ompl::CSCConnection c = space->connect(path.getState(i), path.getState(i + 1));
            r.edgesClear = r.edgesClear && c.connected() && world->checkPath(c.path).valid;
        }
        return r;
    }
}  // namespace

int main(int argc, char **argv)
{
    const double seconds = argc > 1 ? std::atof(argv[1]) : 1.0;
    const int runs = argc > 2 ? std::atoi(argv[2]) : 3;
    if (!(seconds > 0.0 && seconds <= 600.0) || runs < 1 || runs > 100)
    {
        std::fprintf(stderr, "usage: %s [seconds in (0, 600]] [runs in 1..100]\n", argv[0]);
        return 2;
    }
    ompl::RNG::setSeed(20261218);
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);

    std::printf("The README's scene, %.3g s per run, median of %d runs\n\n", seconds, runs);
    std::printf("%-18s %-16s %10s %14s %14s %12s  %s\n", "planner", "space", "iterations", "pairs solved",
                "ruled out", "length (m)", "edges as flown");
    for (const bool fixedRadius : {false, true})
        for (const bool bounded : {false, true})
        {
            std::vector<double> iterations, lengths, solved, ruledOut;
            bool clear = true;
            int found = 0;
            for (int i = 0; i < runs; ++i)
            {
                const Run r = plan(bounded, fixedRadius, seconds);
                iterations.push_back(r.iterations);
                lengths.push_back(r.length);
                solved.push_back(r.solved);
                ruledOut.push_back(r.ruledOut);
                clear = clear && r.edgesClear;
                found += r.length < std::numeric_limits<double>::infinity() ? 1 : 0;
            }
            const char *space = fixedRadius ? "fixed rv" : "variable r(psi)";
            if (bounded)
                std::printf("%-18s %-16s %10.0f %14.0f %14.0f %12.1f  %s (%d of %d runs found a path)\n",
                            "BoundedRRTstar", space, median(iterations), median(solved), median(ruledOut),
                            median(lengths), clear ? "clear" : "NOT CLEAR", found, runs);
            else
                std::printf("%-18s %-16s %10.0f %14s %14s %12.1f  %s (%d of %d runs found a path)\n", "OMPL RRTstar",
                            space, median(iterations), "-", "-", median(lengths), clear ? "clear" : "NOT CLEAR", found,
                            runs);
        }
    std::printf("\nThe same iteration, fewer pairs solved: BoundedRRTstar solves a pair only where the\n"
                "lower bound of its CSC length cannot rule it out (docs/ompl.md).\n");
    return 0;
}
