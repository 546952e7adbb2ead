// Demo: the same start and goal planned with a stock OMPL planner in the variable-radius CSC
// space (turn radius r(psi) of each arc's plane, the paper's method) and in the conventional
// fixed-radius space (R = rv in every plane, the only radius flyable in every plane), and the
// length saved.
//
//   demo_02_ompl_variable_vs_fixed [planner] [seconds] [runs]
//     planner: RRTstar (default), BITstar, PRMstar, LazyPRMstar, RRTConnect, RRT, KPIECE1, EST,
//              BoundedRRTstar (csc3d's RRT* that solves only the pairs that can change its tree)
//     seconds: planning time per run (default 2)
//     runs:    runs per space; the shortest path of the runs is reported (default 3)
#include "csc3d/core/Units.h"
#include "csc3d/core/Vehicle.h"
#include "csc3d/ompl/Plugin.h"

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <string>

namespace ob = ompl::base;
namespace og = ompl::geometric;
using csc3d::ompl::CSCStateSpace;

namespace
{
    ob::PlannerPtr makePlanner(const std::string &name, const ob::SpaceInformationPtr &si)
    {
        if (name == "RRTstar")
            return std::make_shared<og::RRTstar>(si);
        if (name == "BITstar")
            return std::make_shared<og::BITstar>(si);
        if (name == "PRMstar")
            return std::make_shared<og::PRMstar>(si);
        if (name == "LazyPRMstar")
            return std::make_shared<og::LazyPRMstar>(si);
        if (name == "RRTConnect")
            return std::make_shared<og::RRTConnect>(si);
        if (name == "RRT")
            return std::make_shared<og::RRT>(si);
        if (name == "KPIECE1")
            return std::make_shared<og::KPIECE1>(si);
        if (name == "EST")
            return std::make_shared<og::EST>(si);
        if (name == "BoundedRRTstar")
            return std::make_shared<csc3d::ompl::BoundedRRTstar>(si);
        return nullptr;
    }

    struct Result
    {
        double length{std::numeric_limits<double>::infinity()};
        std::size_t states{0};
        int solved{0};
    };

    // Plans start -> goal in a 2 km x 2 km x 1 km box (50 m minimum altitude) with the given radius
    // model; returns the shortest exact solution of the runs.
    Result plan(const csc3d::RadiusModel &model, const std::string &plannerName, double seconds, int runs,
                double *direct)
    {
        auto space = std::make_shared<CSCStateSpace>(model);
        space->setBounds(Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(2000.0, 2000.0, 1000.0));

        ob::ScopedState<CSCStateSpace> start(space), goal(space);
        start->setXYZ(300.0, 300.0, 100.0);
        start->setHeading(0.0);
        start->setPitch(0.0);
        goal->setXYZ(500.0, 450.0, 700.0);  // 600 m up, 250 m away: a climbing turn
        goal->setHeading(-csc3d::pi);
        goal->setPitch(0.0);
        space->setup();
        const csc3d::ompl::CSCConnection c = space->connect(start.get(), goal.get());
        *direct = c.connected() ? c.length() : -1.0;  // -1: no direct CSC path within the bounds on pitch

        Result best;
        for (int run = 0; run < runs; ++run)
        {
            og::SimpleSetup ss(space);
            ss.setStateValidityChecker(
                [](const ob::State *s) { return s->as<CSCStateSpace::StateType>()->getZ() >= 50.0; });
            ss.setStartAndGoalStates(start, goal);
            csc3d::ompl::configure(ss, makePlanner(plannerName, ss.getSpaceInformation()));
            if (ss.solve(seconds) == ob::PlannerStatus::EXACT_SOLUTION && ss.haveExactSolutionPath())
            {
                ++best.solved;
                const double L = ss.getSolutionPath().length();
                if (L < best.length)
                {
                    best.length = L;
                    best.states = ss.getSolutionPath().getStateCount();
                }
            }
        }
        return best;
    }
}  // namespace

int main(int argc, char **argv)
{
    // Before anything creates a random number generator: repeatable sampling (time-limited
    // planning still varies a little from run to run).
    ompl::RNG::setSeed(20180108);
    // OMPL's RRT* warns that the space is asymmetric; it is handled (see docs/ompl.md).
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);

    const std::string plannerName = argc > 1 ? argv[1] : "RRTstar";
    const double seconds = argc > 2 ? std::atof(argv[2]) : 2.0;
    const int runs = argc > 3 ? std::atoi(argv[3]) : 3;
    if (!(seconds > 0.0) || runs < 1)
    {
        std::cerr << "usage: " << argv[0] << " [planner] [seconds > 0] [runs >= 1]" << std::endl;
        return 2;
    }
    {
        ob::SpaceInformationPtr probe =
            std::make_shared<ob::SpaceInformation>(std::make_shared<CSCStateSpace>(csc3d::RadiusModel::fixed(1.0)));
        if (!makePlanner(plannerName, probe))
        {
            std::cerr << "unknown planner '" << plannerName
                      << "' (RRTstar, BITstar, PRMstar, LazyPRMstar, RRTConnect, RRT, KPIECE1, EST, BoundedRRTstar)"
                      << std::endl;
            return 2;
        }
    }

    const csc3d::Vehicle vehicle;  // the paper's Table 1 vehicle
    std::cout << std::fixed << std::setprecision(1);
    std::cout << "Vehicle: airspeed " << vehicle.airspeed() << " m/s, load factor " << std::setprecision(4)
              << vehicle.loadFactor() << std::setprecision(1) << ": rh = " << vehicle.rh() << " m, rv = " << vehicle.rv()
              << " m\n";
    std::cout << "Start (300, 300, 100) heading east, goal (500, 450, 700) heading west, both level; "
              << "|flight-path angle| <= 60 deg\n";
    std::cout << "Planner " << plannerName << ", " << seconds << " s per run, best of " << runs << " runs\n\n";

    double directVariable = 0.0, directFixed = 0.0;
    const Result variable = plan(csc3d::RadiusModel::planeDependent(vehicle), plannerName, seconds, runs, &directVariable);
    const Result fixed = plan(csc3d::RadiusModel::fixed(vehicle.rv()), plannerName, seconds, runs, &directFixed);

    auto report = [](const char *name, const Result &r, double direct) {
        std::cout << std::left << std::setw(26) << name << std::right;
        if (r.solved > 0)
            std::cout << std::setw(8) << r.length << " m (" << r.states << " states, " << r.solved << " runs solved)";
        else
            std::cout << "no exact solution";
        if (direct >= 0.0)
            std::cout << "; the direct CSC path is " << direct << " m";
        else
            std::cout << "; no direct CSC path (too steep)";
        std::cout << "\n";
    };
    report("variable radius r(psi):", variable, directVariable);
    report("fixed radius rv:", fixed, directFixed);
    if (variable.solved > 0 && fixed.solved > 0)
    {
        const double saving = 100.0 * (fixed.length - variable.length) / fixed.length;
        std::cout << "\nSaving of the variable-radius path: " << fixed.length - variable.length << " m, "
                  << std::setprecision(1) << saving << " %\n";
        return 0;
    }
    std::cout << "\nNo comparison: a planner found no exact solution (try more time)\n";
    return 1;
}
