// The README's scene: a hall and a tower across the way from a level start at (200, 200, 100),
// heading 0, to a level goal at (1600, 1500, 400), heading pi/2, above a minimum altitude of
// 50 m, in the 2 km box of the examples. Shared by demo_08_ompl_path_families and the
// world_ompl family tests, which plan in it; README.md and the package consumer spell it out.
#ifndef CSC3D_DEMOS_README_SCENE_H
#define CSC3D_DEMOS_README_SCENE_H

#include "csc3d/core/Units.h"
#include "csc3d/ompl/CSCStateSpace.h"
#include "csc3d/world/World.h"

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/SimpleSetup.h>

#include <memory>

namespace csc3d_demo
{
    /** The two buildings and the minimum altitude of the README's scene. */
    inline std::shared_ptr<csc3d::World> readmeWorld()
    {
        auto world = std::make_shared<csc3d::World>();
        world->addBuilding("hall", {900, 850}, 300, 700, 10);
        world->addCylinder("tower", {1300, 1250}, 60, 900);
        world->setMinAltitude(50);
        return world;
    }

    /** Sets the README's start and goal states, in \e space, on \e ss. */
    inline void setReadmeStartAndGoal(::ompl::geometric::SimpleSetup &ss,
                                      const std::shared_ptr<csc3d::ompl::CSCStateSpace> &space)
    {
        ::ompl::base::ScopedState<csc3d::ompl::CSCStateSpace> start(space), goal(space);
        start->setXYZ(200, 200, 100);
        start->setHeading(0.0);
        start->setPitch(0.0);
        goal->setXYZ(1600, 1500, 400);
        goal->setHeading(csc3d::halfPi);
        goal->setPitch(0.0);
        ss.setStartAndGoalStates(start, goal);
    }
}  // namespace csc3d_demo

#endif
