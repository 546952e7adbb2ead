// Plan a climbing turn for a fixed-wing MAV with RRT* in the variable-radius CSC state space.
#include "csc3d/Units.h"
#include <csc3d/Vehicle.h>
#include <csc3d/ompl/Plugin.h>

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <cmath>
#include <iostream>
#include <memory>

namespace ob = ompl::base;
namespace og = ompl::geometric;
using csc3d::ompl::CSCStateSpace;

int main()
{
    // The space: position in a 2 km box, heading, flight-path angle (|gamma| <= 60 deg);
    // turn radii r(psi) of the paper's vehicle (15 m/s, load factor 1.2002).
    auto space = std::make_shared<CSCStateSpace>(csc3d::RadiusModel::planeDependent(csc3d::Vehicle()));
    space->setBounds(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2000, 2000, 1000));

    og::SimpleSetup ss(space);
    ss.setStateValidityChecker([](const ob::State *s) {
        return s->as<CSCStateSpace::StateType>()->getZ() >= 50.0;  // stay 50 m above ground
    });
    // CSC motion validator + CSC path-length objective, and the planner.
    csc3d::ompl::configure(ss, std::make_shared<og::RRTstar>(ss.getSpaceInformation()));

    ob::ScopedState<CSCStateSpace> start(space), goal(space);
    start->setXYZ(200, 200, 100);
    start->setHeading(0.0);  // east, level
    start->setPitch(0.0);
    goal->setXYZ(1600, 1500, 400);
    goal->setHeading(csc3d::halfPi);  // north, level
    goal->setPitch(0.0);
    ss.setStartAndGoalStates(start, goal);

    if (ss.solve(1.0) != ob::PlannerStatus::EXACT_SOLUTION)
    {
        std::cout << "No exact solution" << std::endl;
        return 1;
    }
    const og::PathGeometric &path = ss.getSolutionPath();
    std::cout << "Found a path of " << path.length() << " m through " << path.getStateCount() << " states:\n";
    path.print(std::cout);
    // Densify along the CSC curves (a state every ~50 m) e.g. for plotting.
    og::PathGeometric dense = path;
    dense.interpolate(static_cast<unsigned int>(path.length() / 50.0));
    std::cout << dense.getStateCount() << " states at ~50 m spacing" << std::endl;
    return 0;
}
