// The exact world check in an OMPL setup, against the installed package: FCLValidityChecker
// (csc3d::world_ompl) calls World::checkPath, so the program must link the world as well.
#include <csc3d/core/CSCSolver.h>
#include <csc3d/core/Vehicle.h>
#include <csc3d/ompl/CSCStateSpace.h>
#include <csc3d/world/World.h>
#include <csc3d/world_ompl/FCLValidityChecker.h>

#include <ompl/base/SpaceInformation.h>

#include <iostream>
#include <memory>

int main()
{
    const csc3d::RadiusModel model = csc3d::RadiusModel::planeDependent(csc3d::Vehicle());
    auto space = std::make_shared<csc3d::ompl::CSCStateSpace>(model);
    space->setBounds(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2000, 2000, 1000));
    auto si = std::make_shared<ompl::base::SpaceInformation>(space);

    auto world = std::make_shared<csc3d::World>();
    world->addBuilding("tower", {1000, 0}, 40, 300);
    csc3d::ompl::FCLValidityChecker checker(si, world);

    // Level flight due east at 100 m runs into the tower.
    const csc3d::CSCPath path = csc3d::CSCSolver(model).solveShortest(
        csc3d::Configuration({0, 0, 100}, {1, 0, 0}), csc3d::Configuration({1900, 0, 100}, {1, 0, 0}));
    const csc3d::PathCheckResult r = checker.checkPath(path);
    if (r.valid)
    {
        std::cout << "The path through the tower was found valid" << std::endl;
        return 1;
    }
    std::cout << "The world check stops the path at s = " << r.firstInvalidLength << " m" << std::endl;
    return 0;
}
