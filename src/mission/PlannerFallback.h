// The third fallback of a mission segment: a stock OMPL planner in the CSC state space.
// Internal to csc3d::mission (PlannerFallback.cpp is built only with OMPL).
#ifndef CSC3D_MISSION_PLANNER_FALLBACK_H
#define CSC3D_MISSION_PLANNER_FALLBACK_H

#include "csc3d/CSCPath.h"
#include "csc3d/CSCSolver.h"
#include "csc3d/Configuration.h"
#include "csc3d/PathFamily.h"
#include "csc3d/Vehicle.h"
#include "csc3d/mission/MissionPlanner.h"
#include "csc3d/Units.h"
#include "csc3d/RadiusModel.h"
#include "csc3d/world/World.h"

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace csc3d
{
    namespace mission_detail
    {
        /** The best collision-free path of a family between two configurations, as the
            mission needs it: the shortest whose flight-path angle stays within a bound and which
            clears the world. */
        struct PieceFinder
        {
            /** The world checked against. */
            const World *world{nullptr};
            /** The solver (its radius model) of the CSC paths. */
            const CSCSolver *solver{nullptr};
            /** The vehicle of the Dubins-airplane paths. */
            const Vehicle *vehicle{nullptr};
            /** The family of the pieces. */
            PathFamily family{PathFamily::CSC};
            /** The bound on the flight-path angle, radians (pi/2 or more: no bound; below pi/2
                for the families other than PathFamily::CSC). */
            double maxPitch{halfPi};

            /** The shortest path of the family from \e a to \e b within the pitch bound that
                clears the world: the shortest such CSC variant (CSCSolver::solveShortest), the
                Dubins-airplane path when it clears, or the shorter of the two that clear; a path
                that is not ok when there is none. */
            FlyablePath find(const Configuration &a, const Configuration &b) const;
        };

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

        /** The shortest chain through a subsequence of \e states (first and last always kept)
            whose consecutive pairs \e finder joins: a shortest path over the states. Empty when
            the first and last cannot be joined at all. */
        std::vector<FlyablePath> shortestChain(const std::vector<Configuration> &states, const PieceFinder &finder,
                                               bool shortcut);
        /** Improves a chain of pieces locally: nodes at the piece boundaries and every \e step
            metres along the pieces, then the shortest chain over those nodes whose edges are
            either \e finder's pieces or the original pieces between consecutive boundaries (so
            the result is never longer than \e chain). Repeated up to \e rounds times while it
            shortens the chain by more than 0.1 %. */
        std::vector<FlyablePath> refineChain(std::vector<FlyablePath> chain, const PieceFinder &finder, double step,
                                             int rounds);
    }  // namespace mission_detail
}  // namespace csc3d

#endif
