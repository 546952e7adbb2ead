// Plan a climbing turn round two buildings with RRT* in the variable-radius CSC state space.
#include <csc3d/core/Vehicle.h>
#include <csc3d/ompl/Plugin.h>
#include <csc3d/world/World.h>
#include <csc3d/world_ompl/FCLValidityChecker.h>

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

    // The buildings, as FCL cylinders: a square hall (centre, side, height, safety margin in m)
    // and a round tower (centre, radius, height), both in the way.
    auto world = std::make_shared<csc3d::World>();
    world->addBuilding("hall", {900, 850}, 300, 700, 10);
    world->addCylinder("tower", {1300, 1250}, 60, 900);
    world->setMinAltitude(50);
    // States and, through the CSC motion validator, every flown curve are checked exactly.
    ss.setStateValidityChecker(std::make_shared<csc3d::ompl::FCLValidityChecker>(ss.getSpaceInformation(), world));

    // The CSC motion validator, the CSC path-length objective, exact nearest neighbours and
    // the motion directions this planner needs (set the validity checker first).
    csc3d::ompl::configure(ss, std::make_shared<og::RRTstar>(ss.getSpaceInformation()));

    ob::ScopedState<CSCStateSpace> start(space), goal(space);
    start->setXYZ(200, 200, 100);
    start->setHeading(0.0);  // east, level
    start->setPitch(0.0);
    goal->setXYZ(1600, 1500, 400);
    goal->setHeading(M_PI / 2);  // north, level
    goal->setPitch(0.0);
    ss.setStartAndGoalStates(start, goal);

    if (ss.solve(2.0) != ob::PlannerStatus::EXACT_SOLUTION)
    {
        std::cout << "No exact solution" << std::endl;
        return 1;
    }
    const og::PathGeometric &path = ss.getSolutionPath();
    std::cout << "Found a path of " << path.length() << " m through " << path.getStateCount() << " states\n";

    // The distance is asymmetric: check each edge as it is flown, from state i to state i + 1.
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
    {
        const csc3d::ompl::CSCConnection edge = space->connect(path.getState(i), path.getState(i + 1));
        if (!edge.connected() || (edge.kind == csc3d::ompl::CSCConnection::Kind::Path &&
                                  !world->checkPath(edge.path).valid))
        {
            std::cout << "Edge " << i << " is not flyable" << std::endl;
            return 1;
        }
    }
    std::cout << "Every edge flies clear of the buildings" << std::endl;

    // Densify along the CSC curves (a state every ~50 m), e.g. for plotting.
    og::PathGeometric dense = path;
    dense.interpolate(static_cast<unsigned int>(path.length() / 50.0));
    std::cout << dense.getStateCount() << " states at ~50 m spacing" << std::endl;
    return 0;
}
