#ifndef CSC3D_MISSION_MISSION_PLANNER_H
#define CSC3D_MISSION_MISSION_PLANNER_H

/** \file
    \brief Waypoint missions (docs/method.md section 10): one collision-free path through a sequence of
    waypoints, segment by segment, with the paper's fallbacks and a sampling planner beyond
    them, and a report of what was done for every segment. Link csc3d::mission. */

#include "csc3d/core/ArcGeometry.h"
#include "csc3d/core/CSCPath.h"
#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/Configuration.h"
#include "csc3d/core/DubinsAirplanePath.h"
#include "csc3d/core/Flyability.h"
#include "csc3d/core/PathFamily.h"
#include "csc3d/world/Mission.h"
#include "csc3d/core/RadiusModel.h"
#include "csc3d/core/Vehicle.h"
#include "csc3d/world/World.h"

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace csc3d
{
    /** \brief How a segment of a mission was joined. */
    enum class SegmentMethod
    {
        /** \brief A path at the vehicle's own radii: the shortest CSC variant, or when that
            collides the next in order of length that clears (PathFamily::CSC); the
            Dubins-airplane path (PathFamily::DubinsAirplane); the first of both families'
            candidates in order of length that clears (PathFamily::ShortestFlyable). */
        Variant,
        /** \brief The shortest path of the family with every radius widened k times, k > 1
            (both arcs k r(psi); the Dubins-airplane path of Vehicle::withRadiiScaled(k)). */
        WiderTurn,
        /** \brief A chain of pieces of the family found by a sampling planner in the CSC state
            space (CSCStateSpace::setPathFamily()). */
        Planner,
        /** \brief No path was found: see SegmentReport::failure and failureText(). */
        Failed
    };

    /** \brief "variant", "wider-turn", "planner" or "failed". */
    const char *methodName(SegmentMethod method);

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

        /** \brief Silence OMPL's console messages other than errors while the planner runs
            (its log level is raised for the run, then restored). */
        bool quietPlanner{true};

        /** \brief Called with a one-line message when a planner run has taken more than a
            second, and once a second after that (for a progress line on stderr). May be
            empty. */
        std::function<void(const std::string &)> progress;
    };

    /** \brief Why a candidate path of a segment was not taken. */
    struct PathProblem
    {
        /** \brief The kind of problem. */
        enum class Kind
        {
            /** \brief None: the path is acceptable. */
            None,
            /** \brief The CSC solver found no path (see status). */
            Unsolved,
            /** \brief The Dubins-airplane construction found no path (see airplaneStatus). */
            AirplaneUnsolved,
            /** \brief Its flight-path angle goes beyond MissionPlannerOptions::maxPitch (see
                pitch). */
            TooSteep,
            /** \brief It hits the world (see hit, obstacle and at). */
            Hits
        };

        /** \brief The kind of problem. */
        Kind kind{Kind::None};
        /** \brief The solver's status, for Kind::Unsolved. */
        CSCStatus status{CSCStatus::Ok};
        /** \brief The Dubins-airplane construction's status, for Kind::AirplaneUnsolved. */
        DubinsAirplaneStatus airplaneStatus{DubinsAirplaneStatus::Solved};
        /** \brief The largest |flight-path angle| of the path, radians, for Kind::TooSteep. */
        double pitch{0.0};
        /** \brief What the path hits first, for Kind::Hits. */
        HitKind hit{HitKind::None};
        /** \brief Index in World::obstacles() of the obstacle hit (-1 unless hit is
            HitKind::Obstacle). */
        int obstacle{-1};
        /** \brief Arc length of the first invalid point, metres, for Kind::Hits. */
        double at{0.0};

        /** \brief True when there is a problem. */
        explicit operator bool() const { return kind != Kind::None; }
    };

    /** \brief Why the planner fallback found no path. */
    enum class PlannerFailure
    {
        /** \brief It found one (no failure). */
        None,
        /** \brief The planner asked for is not one of availablePlanners(). */
        UnknownPlanner,
        /** \brief A waypoint lies outside the planner's search box. */
        OutsideSearchBox,
        /** \brief Every solution found was rebuilt as pieces that did not clear the world
            (Attempt::rejected of them). */
        PiecesDoNotClear,
        /** \brief No solution within the time limit (Attempt::seconds). */
        TimeLimit,
        /** \brief The planner stopped without a solution before the time limit, after
            Attempt::seconds. */
        GaveUp,
        /** \brief The library was built without the planner fallback (without OMPL). */
        NotBuilt
    };

    /** \brief The fallback stages of a segment, in the order they are tried. */
    enum class FallbackStage
    {
        /** \brief The paths at the vehicle's own radii (k = 1): the CSC variants, the
            Dubins-airplane path, or both (SegmentMethod::Variant). */
        Variant,
        /** \brief Wider turns, k > 1. */
        WiderTurn,
        /** \brief The sampling planner. */
        Planner
    };

    /** \brief One thing tried for a segment that did not give its path. */
    struct Attempt
    {
        /** \brief The stage it belongs to. */
        FallbackStage stage{FallbackStage::Variant};
        /** \brief The family of the path tried (FallbackStage::Variant and
            FallbackStage::WiderTurn): PathFamily::CSC or PathFamily::DubinsAirplane; for
            FallbackStage::Planner the family of the pieces it looked for (the mission's). */
        PathFamily family{PathFamily::CSC};
        /** \brief The variant tried (FallbackStage::Variant, family PathFamily::CSC). */
        CSCVariant variant{CSCVariant::ShortShort};
        /** \brief The word of the Dubins-airplane path tried (family PathFamily::DubinsAirplane);
            why it was not taken, and its status where it was not found, are in problem. */
        DubinsFlownWord airplaneWord;
        /** \brief Length of the variant tried, metres (FallbackStage::Variant, when solved). */
        double length{0.0};
        /** \brief The largest turn-radius scale k tried (FallbackStage::WiderTurn). */
        double scale{1.0};
        /** \brief Why the path tried was not taken: the variant's (FallbackStage::Variant) or
            the shortest path's at the largest k (FallbackStage::WiderTurn). */
        PathProblem problem;
        /** \brief Why the planner found no path (FallbackStage::Planner). */
        PlannerFailure plannerFailure{PlannerFailure::None};
        /** \brief Solutions whose pieces did not clear (PlannerFailure::PiecesDoNotClear). */
        int rejected{0};
        /** \brief The time limit (PlannerFailure::TimeLimit) or the time spent
            (PlannerFailure::GaveUp), seconds. */
        double seconds{0.0};
    };

    /** \brief A remark on a segment, for the notes of the table. */
    struct SegmentFlag
    {
        /** \brief The kind of remark. */
        enum class Kind
        {
            /** \brief The waypoints are closer than 4 rv. */
            CloserThan4rv,
            /** \brief The shortest path at k = 1 (variant, or airplaneWord when family is
                PathFamily::DubinsAirplane) was not taken (problem says why). */
            ShortestRejected,
            /** \brief No path of the family exists at k = 1 (no CSC variant; or no
                Dubins-airplane path, problem says why). */
            NoVariantAtUnitScale,
            /** \brief The planner's chain has pieces pieces. */
            Pieces
        };

        /** \brief The kind of remark. */
        Kind kind{Kind::CloserThan4rv};
        /** \brief The family of the shortest path (Kind::ShortestRejected). */
        PathFamily family{PathFamily::CSC};
        /** \brief The shortest variant (Kind::ShortestRejected, family PathFamily::CSC). */
        CSCVariant variant{CSCVariant::ShortShort};
        /** \brief The word of the shortest Dubins-airplane path (Kind::ShortestRejected, family
            PathFamily::DubinsAirplane). */
        DubinsFlownWord airplaneWord;
        /** \brief Why it was not taken (Kind::ShortestRejected; for Kind::NoVariantAtUnitScale
            of a Dubins-airplane path, why it was not found). */
        PathProblem problem;
        /** \brief Number of pieces (Kind::Pieces). */
        std::size_t pieces{0};
    };

    /** \brief Why a segment has no path. */
    struct SegmentFailure
    {
        /** \brief The kind of failure. */
        enum class Kind
        {
            /** \brief None: the segment was planned. */
            None,
            /** \brief One of its waypoints is not a valid position (see goal and hit). */
            InvalidWaypoint,
            /** \brief Every fallback stage was tried in vain (see SegmentReport::attempts). */
            NoPath
        };

        /** \brief The kind of failure. */
        Kind kind{Kind::None};
        /** \brief For Kind::InvalidWaypoint: false when the start waypoint is invalid, true
            when the goal is. */
        bool goal{false};
        /** \brief For Kind::InvalidWaypoint: what the waypoint's position hits. */
        Hit hit;
    };

    /** \brief What was done for one segment (a consecutive pair of waypoints). */
    struct SegmentReport
    {
        /** \brief 0-based index of the segment in the mission. */
        std::size_t index{0};
        /** \brief Name of the start waypoint. */
        std::string from;
        /** \brief Name of the goal waypoint. */
        std::string to;
        /** \brief The start waypoint's configuration. */
        Configuration start;
        /** \brief The goal waypoint's configuration. */
        Configuration goal;
        /** \brief How the segment was joined (SegmentMethod::Failed when it was not). */
        SegmentMethod method{SegmentMethod::Failed};
        /** \brief The family the segment was planned with (MissionPlannerOptions::family); each
            piece says its own (FlyablePath::family: with PathFamily::ShortestFlyable, a CSC or
            a Dubins-airplane path). */
        PathFamily family{PathFamily::CSC};
        /** \brief The variant of the single piece of a variant or wider-turn segment when it
            is a CSC path (for a Dubins-airplane piece, its word: pieces.front().dubinsAirplane). */
        CSCVariant variant{CSCVariant::ShortShort};
        /** \brief True when that path is the shortest candidate at its k (the shortest of the
            four variants; the only Dubins-airplane path; the shortest of both families'
            candidates). */
        bool shortestVariant{false};
        /** \brief The turn-radius scale k (1 unless the method is wider-turn). */
        double scale{1.0};
        /** \brief The pieces, start to goal, each a path of the family (a CSC path or a
            Dubins-airplane path, FlyablePath::family): one for variant and wider-turn, one or
            more for planner, none when failed. Piece i ends exactly where piece i + 1 starts. */
        std::vector<FlyablePath> pieces;
        /** \brief Total length of the pieces, metres (0 when failed). */
        double length{0.0};
        /** \brief Wall-clock time spent on planning the segment, milliseconds (the flyability
            check after it is not counted). */
        double timeMs{0.0};
        /** \brief Distance between the two waypoints. */
        double separation{0.0};
        /** \brief True when the waypoints are closer than 4 rv, where a CSC path is not
            assured (docs/method.md section 7). */
        bool closerThan4rv{false};
        /** \brief Largest |flight-path angle| over every point of the pieces, radians
            (maxAbsPitch(FlyablePath)). */
        double maxPitch{0.0};
        /** \brief The flyability check of the whole path of the segment, every piece and every
            join (checkChainFlyability()), for the mission's vehicle at the pitch bound
            MissionPlanner::pitchBound(); FlyabilityViolation::BadInput when failed (no path). */
        FlyabilityReport flyability{FlyabilityViolation::BadInput};
        /** \brief The planner that was run (empty when none ran). */
        std::string planner;
        /** \brief States of the planner's solution before shortcutting (0 when none ran). */
        std::size_t plannerStates{0};
        /** \brief Remarks for the table, in order (closer than 4 rv, the shortest variant
            not taken and why, ...); MissionOutput.h renders them. */
        std::vector<SegmentFlag> flags;
        /** \brief Each thing tried that did not clear, in order. */
        std::vector<Attempt> attempts;
        /** \brief Why the segment has no path (SegmentFailure::Kind::None unless failed). */
        SegmentFailure failure;
        /** \brief The world the segment was planned in: the obstacle indices of flags,
            attempts and failure index its obstacles(). */
        std::shared_ptr<const World> world;

        /** \brief True unless the method is SegmentMethod::Failed. */
        bool ok() const { return method != SegmentMethod::Failed; }
        /** \brief Smallest radius over the pieces (0 when failed): the arcs' radii r1, r2 of a
            CSC piece; of a Dubins-airplane piece the horizontal radius of its helices and the
            radii of its transition arcs (pieceRadii()); 0 too when no piece has a radius (a
            Dubins-airplane path that is one straight climb). */
        double minRadius() const;
        /** \brief Largest radius over the pieces, as minRadius() (0 when failed). */
        double maxRadius() const;
        /** \brief Position and tangent at arc length \e s from the segment's start, clamped to
            [0, length]; \e piece, when given, receives the index of the piece. Requires ok(). */
        PathPoint sample(double s, std::size_t *piece = nullptr) const;
    };

    /** \brief The whole mission: one report per segment, and totals. */
    struct MissionReport
    {
        /** \brief The vehicle. */
        Vehicle vehicle;
        /** \brief Which radii were used (MissionPlannerOptions::radii). */
        RadiusModel::Kind radii{RadiusModel::Kind::PlaneDependent};
        /** \brief The family of the paths (MissionPlannerOptions::family). */
        PathFamily family{PathFamily::CSC};
        /** \brief The pitch bound of the paths and of the flyability check, radians
            (MissionPlanner::pitchBound()). */
        double maxPitch{halfPi};
        /** \brief One per consecutive pair of waypoints, in order. */
        std::vector<SegmentReport> segments;
        /** \brief Sum of the lengths of the segments that were planned. */
        double totalLength{0.0};
        /** \brief Wall-clock time of the whole mission, milliseconds. */
        double totalTimeMs{0.0};

        /** \brief True when every segment was planned. */
        bool ok() const;
        /** \brief Number of segments that failed. */
        std::size_t failures() const;
        /** \brief Number of segments joined with \e method. */
        std::size_t count(SegmentMethod method) const;
        /** \brief Number of planned segments whose path fails the flyability check
            (SegmentReport::flyability). */
        std::size_t unflyable() const;
        /** \brief "plane-dependent" or "fixed". */
        const char *radiusModelName() const { return RadiusModel::kindName(radii); }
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
        /** \brief The world. */
        const World &world() const { return *world_; }
        /** \brief The options. */
        const MissionPlannerOptions &options() const { return options_; }

        /** \brief The radius model of turn-radius scale \e k: k r(psi) of the vehicle, or k rv
            in every plane with RadiusModel::Kind::Fixed. */
        RadiusModel radiusModel(double k = 1.0) const;

        /** \brief The bound on |flight-path angle| every path of the mission keeps and the
            flyability check applies, radians. With PathFamily::CSC, MissionPlannerOptions::maxPitch
            (pi/2, no bound, by default: the paper's paths). With the other families, which need
            a bound below pi/2, maxPitch when it is below pi/2 and plannerMaxPitch (60 degrees
            by default) otherwise; with PathFamily::ShortestFlyable the CSC candidates keep it
            too. (The planner fallback keeps the smaller of this and plannerMaxPitch, raised to
            a steeper waypoint.) */
        double pitchBound() const;

        /** \brief Plans every segment of \e waypoints (at least two).
            \throws std::invalid_argument with fewer than two waypoints. */
        MissionReport plan(const std::vector<Waypoint> &waypoints) const;
        /** \brief Plans the waypoints of \e mission (its vehicle and world must be this
            planner's). */
        MissionReport plan(const Mission &mission) const { return plan(mission.waypoints); }

        /** \brief Plans one segment from \e from to \e to; \e index goes into the report. */
        SegmentReport planSegment(const Waypoint &from, const Waypoint &to, std::size_t index = 0) const;

    private:
        struct Impl;  // the steps of planSegment()
        Vehicle vehicle_;
        std::shared_ptr<const World> world_;
        MissionPlannerOptions options_;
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
