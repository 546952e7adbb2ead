// The third fallback of a mission segment: a stock OMPL planner in the CSC state space.
// Internal to csc3d::mission (PlannerFallback.cpp is built only with OMPL).
#ifndef CSC3D_SRC_MISSION_PLANNER_FALLBACK_H
#define CSC3D_SRC_MISSION_PLANNER_FALLBACK_H

#include "PieceFinder.h"

#include "csc3d/core/Configuration.h"
#include "csc3d/core/PathFamily.h"
#include "csc3d/core/RadiusModel.h"
#include "csc3d/core/Units.h"
#include "csc3d/core/Vehicle.h"
#include "csc3d/mission/MissionPlanner.h"
#include "csc3d/world/World.h"

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace csc3d
{
    namespace mission_detail
    {
        /** What the planner fallback is asked to do: one segment, planned with the mission's
            options (MissionPlannerOptions: the planner, its limits, the pitch bounds, the
            shortcut and refinement, progress and quiet). */
        struct FallbackRequest
        {
            /** The world, shared with the validity checker. */
            std::shared_ptr<const World> world;
            /** Radii of every CSC piece. */
            RadiusModel model{RadiusModel::fixed(1.0)};
            /** The vehicle (of the Dubins-airplane pieces). */
            Vehicle vehicle;
            /** The mission's options (its family among them). */
            MissionPlannerOptions options;
            /** The mission's pitch bound, radians (MissionPlanner::pitchBound()). */
            double missionPitch{halfPi};
            /** The vehicle's rv, metres: the unit of plannerMarginRv and refineStepRv. */
            double rv{1.0};
            /** The two waypoints. */
            Configuration start, goal;
            /** "W3 -> W4", for progress messages. */
            std::string label;
            /** The wind the pieces are flown in (MissionPlanner::wind()), and what the
                directions mean in it: the planner searches in still air, its states are joined
                by pieces in the wind (PieceFinder), without the refinement along the pieces. */
            Eigen::Vector3d wind{Eigen::Vector3d::Zero()};
            DirectionKind directions{DirectionKind::GroundCourse};
        };

        /** What the planner fallback found. */
        struct FallbackResult
        {
            /** True when pieces holds a chain from start to goal. */
            bool ok{false};
            /** The chain of pieces of the family, each checked exactly. */
            std::vector<FlyablePath> pieces;
            /** States of the planner's solution before shortcutting. */
            std::size_t states{0};
            /** Why not, when not ok. */
            PlannerFailure failure{PlannerFailure::None};
            /** Solutions whose pieces did not clear, with PlannerFailure::PiecesDoNotClear. */
            int rejected{0};
            /** The time limit (PlannerFailure::TimeLimit) or the time spent
                (PlannerFailure::GaveUp), seconds. */
            double seconds{0.0};
        };

        /** Runs the planner. Never throws for valid requests. */
        FallbackResult runPlanner(const FallbackRequest &request);

        /** Sets OMPL's seed once, before any planner ran; false when too late or seed is 0. */
        bool setSeed(unsigned long seed);

        /** The planners runPlanner() accepts. */
        std::vector<std::string> plannerNames();

    }  // namespace mission_detail
}  // namespace csc3d

#endif
