// The mission planner as the mission rows run it (bench_mission, bench_workloads).
#ifndef CSC3D_BENCH_MISSIONS_H
#define CSC3D_BENCH_MISSIONS_H

#include "csc3d/core/RadiusModel.h"
#include "csc3d/mission/MissionPlanner.h"

namespace csc3d_bench
{
    /** The planner's options with radii of kind \e radii and without the planner fallback: the
        mission is flown by its variants and the wider-turn scan alone. */
    inline csc3d::MissionPlannerOptions withoutPlanner(csc3d::RadiusModel::Kind radii)
    {
        csc3d::MissionPlannerOptions o;
        o.radii = radii;
        o.tryPlanner = false;
        return o;
    }
}  // namespace csc3d_bench

#endif
