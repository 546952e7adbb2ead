#ifndef CSC3D_MISSION_MISSION_PLANNER_H
#define CSC3D_MISSION_MISSION_PLANNER_H

/** \file
    \brief Waypoint missions (docs/method.md section 10): one collision-free path through a sequence of
    waypoints, segment by segment, with the paper's fallbacks and a sampling planner beyond
    them; the report of what was done for every segment is in MissionReport.h. Link
    csc3d::mission. */

#include "csc3d/mission/MissionReport.h"
#include "csc3d/core/ArcGeometry.h"
#include "csc3d/core/CSCPath.h"
#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/Configuration.h"
#include "csc3d/core/DubinsAirplanePath.h"
#include "csc3d/core/Flyability.h"
#include "csc3d/core/PathFamily.h"
#include "csc3d/mission/Mission.h"
#include "csc3d/core/RadiusModel.h"
#include "csc3d/core/Vehicle.h"
#include "csc3d/world/World.h"

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace csc3d
{
    /** \brief Settings of a MissionPlanner. The defaults are those of `csc3d plan`. */
    struct MissionPlannerOptions
    {
        /** \brief Which radii the mission is planned with: RadiusModel::Kind::PlaneDependent,
            the paper's method (each arc has the radius r(psi) of its own plane), or
            RadiusModel::Kind::Fixed, the conventional baseline (rv, the only radius flyable in
            every plane, in every plane; docs/method.md section 8). */
        RadiusModel::Kind radii{RadiusModel::Kind::PlaneDependent};
        /** \brief Solver settings for every CSC path. */
        SolverOptions solver{};
        /** \brief The family of every path of the mission (PathFamily::CSC, the paper's, by
            default). The other families need plane-dependent radii (the Dubins-airplane path
            is the vehicle's) and a pitch bound below pi/2: see MissionPlanner::pitchBound(). */
        PathFamily family{PathFamily::CSC};

        /** \brief Try the other CSC variants, in order of length, when the shortest collides. */
        bool tryOtherVariants{true};

        /** \brief Try widening the turns (k > 1) when no variant at the vehicle's radii clears. */
        bool tryWiderTurn{true};
        /** \brief Largest turn-radius scale k tried. */
        double maxScale{3.0};
        /** \brief Step of the scan over k from 1 to maxScale; the first step that clears is then
            refined by bisection. */
        double scaleStep{0.05};
        /** \brief Tolerance of the bisection on k: the k reported clears, and some k less than
            this below it does not. */
        double scaleTolerance{1e-3};

        /** \brief Run the sampling planner when neither of the fallbacks above clears. */
        bool tryPlanner{true};
        /** \brief The stock OMPL planner: one of availablePlanners(). RRTConnect, collecting
            plannerSolutions solutions, was chosen by measurement: as short as the optimizing
            planners given 1 s, in a tenth of the time (demos/05_mission_planners.cpp,
            docs/mission.md). */
        std::string planner{"RRTConnect"};
        /** \brief Wall-clock limit of one planner run, seconds. */
        double plannerTimeLimit{5.0};
        /** \brief The planner keeps searching for other solutions until this many have been
            found or the time limit is reached, and the shortest (after shortcutting) is kept.
            1 returns the first solution found. */
        int plannerSolutions{4};
        /** \brief Bound on the flight-path angle of the states the planner samples and of every
            point of its pieces, radians (60 degrees; raised to the steeper of the two waypoints
            of a segment when they are steeper). */
        double plannerMaxPitch{defaultMaxPitch};
        /** \brief Margin around the two waypoints of a segment that bounds the planner's
            search, in multiples of rv, when the world has no bounds (a world's bounds are used
            as they are). */
        double plannerMarginRv{6.0};
        /** \brief Shortcut the planner's chain: the shortest chain through a subsequence of its
            states whose CSC pieces all clear (an exact shortest path over the states). */
        bool shortcut{true};
        /** \brief Then refine it: nodes every refineStepRv * rv along the chain, and the
            shortest chain over them whose pieces clear (never longer than before; 0: no
            refinement). */
        double refineStepRv{0.5};

        /** \brief Bound on the flight-path angle at every point of every path, radians; pi/2
            (the default) is no bound, as in the paper. Paths steeper than this are treated as
            colliding. */
        double maxPitch{halfPi};

        /** \brief The steady wind to plan for, m/s (docs/wind.md); unset: the mission's own
            (Mission::wind) when the planner is made from a mission, calm otherwise. In wind the
            variants and the wider turn are the minimum-time paths of the family
            (windCandidates()), checked on the ground (World::checkPath(const WindPath &)); the
            planner fallback searches in still air, and its states are joined by pieces in the
            wind, each checked on the ground. */
        std::optional<Eigen::Vector3d> wind;
        /** \brief What the waypoints' directions mean in wind; unset: the mission's own
            (Mission::directions), ground courses otherwise. */
        std::optional<DirectionKind> directions;

        /** \brief A clearance the planned paths keep, metres, beyond every obstacle's safety
            margin, above the floor and inside the bounds: room for the guidance's tracking
            error (docs/wind.md measures it). 0 (the default) plans against the world as it is. */
        double trackingClearance{0.0};
        /** \brief Plan with the load factor eta - loadMargin (> 1), so that every turn is wider
            than the vehicle's tightest and the guidance keeps authority for wind; the
            flyability check and the flight keep eta. 0 by default. */
        double loadMargin{0.0};

        /** \brief Silence OMPL's console messages other than errors while the planner runs
            (its log level is raised for the run, then restored). */
        bool quietPlanner{true};

        /** \brief Called with a one-line message when a planner run has taken more than a
            second, and once a second after that (for a progress line on stderr). May be
            empty. */
        std::function<void(const std::string &)> progress;
    };

    /** \brief Plans paths through waypoints (docs/method.md section 10). For each consecutive pair, in
        this order, the first that clears the world (World::checkPath(), every point):
        1. the shortest CSC variant; then the other variants in order of length;
        2. the smallest turn-radius scale k in (1, maxScale] (both arcs k r(psi), or k rv
           with RadiusModel::Kind::Fixed) whose shortest variant clears, found by a scan in steps of
           scaleStep and a bisection to scaleTolerance;
        3. a stock OMPL planner in the CSC state space (csc3d::ompl::CSCStateSpace with the
           world's FCLValidityChecker and the exact CSCMotionValidator) within a time limit;
           its solution is shortcut and rebuilt as a chain of CSC pieces, each re-checked.
        With MissionPlannerOptions::family other than PathFamily::CSC the same three stages run
        on the paths of that family (SegmentMethod; docs/mission.md, "Path families in a
        mission"), all within pitchBound(). Every planned segment is then checked for
        flyability (SegmentReport::flyability).
        Pairs closer than 4 rv go through the same steps (the solver tries several starts
        for them, and the planner joins pairs that have no CSC path at all) and are flagged.
        Every segment starts exactly at its first waypoint's configuration and ends exactly
        at the next one's, so the path is continuous in position and direction. A segment
        that cannot be joined is reported with a message naming its waypoints and why; the
        other segments are planned all the same.

        plan() and planSegment() are const; concurrent calls are safe, except that with
        MissionPlannerOptions::quietPlanner each planner run sets OMPL's global log level and
        restores it afterwards. */
    class MissionPlanner
    {
    public:
        /** \brief A planner for \e vehicle flying in \e world.
            \throws std::invalid_argument when an option is out of range (maxScale < 1,
            scaleStep or scaleTolerance not positive, plannerTimeLimit not positive,
            plannerSolutions < 1, a pitch bound outside (0, pi/2], an unknown planner,
            radii RadiusModel::Kind::Given; with a family other than PathFamily::CSC, fixed
            radii or both pitch bounds pi/2). */
        MissionPlanner(const Vehicle &vehicle, World world, MissionPlannerOptions options = {});
        /** \brief A planner for the vehicle and world of \e mission. */
        explicit MissionPlanner(const Mission &mission, MissionPlannerOptions options = {});
        /** \brief Destructor. */
        ~MissionPlanner();
        /** \brief Move constructor. */
        MissionPlanner(MissionPlanner &&) noexcept;
        /** \brief Move assignment. */
        MissionPlanner &operator=(MissionPlanner &&) noexcept;

        /** \brief The vehicle. */
        const Vehicle &vehicle() const { return vehicle_; }
        /** \brief The vehicle the paths are planned for: vehicle() with the load factor lowered
            by MissionPlannerOptions::loadMargin. */
        const Vehicle &planningVehicle() const { return planningVehicle_; }
        /** \brief The world. */
        const World &world() const { return *world_; }
        /** \brief The options. */
        const MissionPlannerOptions &options() const { return options_; }
        /** \brief The wind planned for (options().wind, or the mission's, or calm). */
        const Eigen::Vector3d &wind() const { return wind_; }
        /** \brief What the waypoints' directions mean in it. */
        DirectionKind directions() const { return directions_; }

        /** \brief The radius model of turn-radius scale \e k: k r(psi) of the planning vehicle,
            or k rv in every plane with RadiusModel::Kind::Fixed. */
        RadiusModel radiusModel(double k = 1.0) const;

        /** \brief The bound on |flight-path angle| every path of the mission keeps and the
            flyability check applies, radians. With PathFamily::CSC, MissionPlannerOptions::maxPitch
            (pi/2, no bound, by default: the paper's paths). With the other families, which need
            a bound below pi/2, maxPitch when it is below pi/2 and plannerMaxPitch (60 degrees
            by default) otherwise; with PathFamily::ShortestFlyable the CSC candidates keep it
            too. (The planner fallback keeps the smaller of this and plannerMaxPitch, raised to
            a steeper waypoint.) */
        double pitchBound() const;
        /** \brief The climb and descent bounds every path keeps: pitchBound() and the vehicle's
            own limits (Vehicle::pitchLimits(); a mission file's max_climb and max_descent). */
        PitchLimits pitchLimits() const { return planningVehicle_.pitchLimits(pitchBound()); }

        /** \brief Plans every segment of \e waypoints (at least two).
            \throws std::invalid_argument with fewer than two waypoints. */
        MissionReport plan(const std::vector<Waypoint> &waypoints) const;
        /** \brief Plans the waypoints of \e mission (its vehicle and world must be this
            planner's). */
        MissionReport plan(const Mission &mission) const { return plan(mission.waypoints); }

        /** \brief Plans one segment from \e from to \e to; \e index goes into the report. */
        SegmentReport planSegment(const Waypoint &from, const Waypoint &to, std::size_t index = 0) const;

    private:
        class SegmentPlanning;  // the fallback stages of planSegment()
        Vehicle vehicle_;
        std::shared_ptr<const World> world_;
        MissionPlannerOptions options_;
        Eigen::Vector3d wind_{Eigen::Vector3d::Zero()};
        DirectionKind directions_{DirectionKind::GroundCourse};
        Vehicle planningVehicle_;
        std::shared_ptr<const World> planningWorld_;  // the world grown by the tracking clearance
    };


    /** \brief The stock OMPL planners MissionPlannerOptions::planner accepts (empty when the
        library was built without OMPL). */
    std::vector<std::string> availablePlanners();

    /** \brief True when the library was built with the OMPL planner fallback. */
    bool hasPlannerFallback();

    /** \brief Seeds the random numbers of the planner fallback (OMPL's global seed), so that a
        program planning the same missions in the same order gets the same paths. Takes effect
        only before the first planner run of the process (OMPL's rule); later calls, and a seed
        of 0, are ignored. Returns true when the seed was set. */
    bool setPlannerSeed(unsigned long seed);

    /** \brief The seed "csc3d plan" and the Python module give setPlannerSeed() unless told
        otherwise, so that runs repeat. */
    constexpr unsigned long defaultPlannerSeed = 1;
}  // namespace csc3d

#endif
