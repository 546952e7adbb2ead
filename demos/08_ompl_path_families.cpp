// 08: the path families in OMPL. The README's scene (a hall and a tower between a level start and
// a level goal 400 m higher) planned by a stock planner in four CSC state spaces that differ only
// in how two states are joined: the conventional CSC path at the fixed radius rv, the paper's CSC
// path at r(psi), the Dubins-airplane path with a continuous flight-path angle, and the shorter of
// those two (CSCStateSpace::setPathFamily()). Every edge of every solution is checked as it is
// flown, from state i to state i + 1, against the buildings (World::checkPath) and for
// flyability (checkFlyability()). A sampling planner given seconds is far from the optimum, so the
// lengths are the planner's as much as the families': demo 07 compares the families pair by pair.
//
//   demo_08_ompl_path_families [seconds] [runs]
//     seconds: RRT* planning time per run (default 2)
//     runs:    runs per space, the shortest solution kept (default 3)
#include "ReadmeScene.h"
#include "csc3d/core/Flyability.h"
#include "csc3d/core/PathFamily.h"
#include "csc3d/core/Units.h"
#include "csc3d/core/Vehicle.h"
#include "csc3d/ompl/Plugin.h"
#include "csc3d/world/World.h"
#include "csc3d/world_ompl/FCLValidityChecker.h"

#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>

namespace ob = ompl::base;
namespace og = ompl::geometric;
using csc3d::PathFamily;
using csc3d::ompl::CSCStateSpace;

namespace
{
    /** One space of the comparison. */
    struct Row
    {
        const char *name;
        bool fixedRadius;
        PathFamily family;
    };

    /** The best of the runs in one space. */
    struct Outcome
    {
        double length{std::numeric_limits<double>::infinity()};
        std::size_t states{0};
        int edges{0}, clear{0}, flyable{0}, airplaneEdges{0};
        double maxPitchDeg{0.0};
    };

    Outcome plan(const Row &row, double seconds, int runs)
    {
        const csc3d::Vehicle vehicle;
        const auto world = csc3d_demo::readmeWorld();
        Outcome best;
        for (int run = 0; run < runs; ++run)
        {
            auto space = std::make_shared<CSCStateSpace>(row.fixedRadius ? csc3d::RadiusModel::fixed(vehicle.rv())
                                                                         : csc3d::RadiusModel::planeDependent(vehicle));
            space->setBounds(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2000, 2000, 1000));
            space->setPathFamily(row.family);
            og::SimpleSetup ss(space);
            ss.setStateValidityChecker(
                std::make_shared<csc3d::ompl::FCLValidityChecker>(ss.getSpaceInformation(), world));
            csc3d::ompl::configure(ss, std::make_shared<og::RRTstar>(ss.getSpaceInformation()));
            csc3d_demo::setReadmeStartAndGoal(ss, space);
            if (ss.solve(seconds) != ob::PlannerStatus::EXACT_SOLUTION)
                continue;
            const og::PathGeometric &path = ss.getSolutionPath();
            if (!(path.length() < best.length))
                continue;
            Outcome o;
            o.length = path.length();
            o.states = path.getStateCount();
            csc3d::FlyabilityOptions check;
            check.maxPitch = space->getMaxPitch();
            for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
            {
                // the edge as it is flown, from state i to state i + 1
                const csc3d::ompl::CSCConnection edge = space->connect(path.getState(i), path.getState(i + 1));
                if (edge.kind != csc3d::ompl::CSCConnection::Kind::Path)
                    continue;
                ++o.edges;
                o.clear += world->checkPath(edge.path).valid ? 1 : 0;
                o.flyable += csc3d::checkFlyability(vehicle, edge.path, check).flyable() ? 1 : 0;
                o.airplaneEdges += edge.path.family == PathFamily::DubinsAirplane ? 1 : 0;
                o.maxPitchDeg = std::max(o.maxPitchDeg, csc3d::radToDeg(csc3d::maxAbsPitch(edge.path)));
            }
            best = o;
        }
        return best;
    }
}  // namespace

int main(int argc, char **argv)
{
    const double seconds = argc > 1 ? std::atof(argv[1]) : 2.0;
    const int runs = argc > 2 ? std::atoi(argv[2]) : 3;
    if (!(seconds > 0.0 && seconds <= 600.0) || runs < 1 || runs > 100)
    {
        std::fprintf(stderr, "usage: %s [seconds in (0, 600]] [runs in 1..100]\n", argv[0]);
        return 2;
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);  // not RRT*'s warning on asymmetric spaces (docs/ompl.md)
    ompl::RNG::setSeed(2014);

    const Row rows[] = {{"csc, fixed rv (conventional)", true, PathFamily::CSC},
                        {"csc (the paper's, r(psi))", false, PathFamily::CSC},
                        {"dubins-airplane", false, PathFamily::DubinsAirplane},
                        {"shortest-flyable", false, PathFamily::ShortestFlyable}};
    std::printf("RRT*, %.1f s per run, best of %d runs; (200, 200, 100) east to (1600, 1500, 400) north, "
                "round a hall and a tower\n\n",
                seconds, runs);
    std::printf("%-30s %10s %8s %7s %7s %9s %9s %10s\n", "space", "length m", "saving", "states", "edges",
                "clear", "flyable", "max pitch");
    double baseline = std::numeric_limits<double>::infinity();
    int failures = 0;
    for (const Row &row : rows)
    {
        const Outcome o = plan(row, seconds, runs);
        if (!std::isfinite(o.length))
        {
            std::printf("%-30s %10s\n", row.name, "no path");
            ++failures;
            continue;
        }
        if (row.fixedRadius)
            baseline = o.length;
        char saving[16] = "-";
        if (std::isfinite(baseline) && !row.fixedRadius)
            std::snprintf(saving, sizeof saving, "%.1f %%", 100.0 * (1.0 - o.length / baseline));
        std::printf("%-30s %10.1f %8s %7zu %7d %4d of %-2d %4d of %-2d %7.1f deg\n", row.name, o.length,
                    saving, o.states, o.edges, o.clear, o.edges, o.flyable, o.edges, o.maxPitchDeg);
        if (row.family == PathFamily::ShortestFlyable)
            std::printf("%-30s (%d of its %d edges are Dubins-airplane paths)\n", "", o.airplaneEdges, o.edges);
        failures += (o.clear != o.edges || o.flyable != o.edges) ? 1 : 0;
    }
    return failures == 0 ? 0 : 1;
}
