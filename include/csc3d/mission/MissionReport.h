#ifndef CSC3D_MISSION_MISSION_REPORT_H
#define CSC3D_MISSION_MISSION_REPORT_H

/** \file
    \brief What MissionPlanner reports of a mission, as data: for every segment the method that
    joined it, its pieces, what was tried and why it was not taken, its remarks and, when it
    failed, why; and the totals. csc3d::report writes it as text, CSV, JSON and pictures. Link
    csc3d::mission. */

#include "csc3d/core/CSCPath.h"
#include "csc3d/core/Configuration.h"
#include "csc3d/core/DubinsAirplanePath.h"
#include "csc3d/core/Flyability.h"
#include "csc3d/core/PathCheck.h"
#include "csc3d/core/PathFamily.h"
#include "csc3d/core/RadiusModel.h"
#include "csc3d/core/Units.h"
#include "csc3d/core/Wind.h"
#include "csc3d/world/World.h"

#include <cstddef>
#include <limits>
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
            (both arcs k r(psi); the Dubins-airplane path of RadiusModel::turningVehicle()). */
        WiderTurn,
        /** \brief A chain of pieces of the family found by a sampling planner in the CSC state
            space (CSCStateSpace::setPathFamily()). */
        Planner,
        /** \brief No path was found: see SegmentReport::failure and failureText(). */
        Failed
    };

    /** \brief "variant", "wider-turn", "planner" or "failed". */
    const char *methodName(SegmentMethod method);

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
            Hits,
            /** \brief Paths of the family exist in the wind, but none whose flight time meets the
                moving goal (WindStatus::NoTimeRoot, docs/wind.md section 2). */
            NoTimeInWind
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
        /** \brief Arc length of the first invalid point, metres, for Kind::Hits (in wind, the
            air arc length: the point is reached at time at / airspeed). */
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
        NotBuilt,
        /** \brief The planner plans in still air and is not run in wind. */
        NotInWind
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
        /** \brief The steady wind the segment was planned for, m/s (zero: calm). In wind the
            pieces are air-relative paths, each starting where it starts on the ground: the
            ground position at air arc length s into a piece is the air path's plus
            wind s / airspeed. */
        Eigen::Vector3d wind{Eigen::Vector3d::Zero()};
        /** \brief The airspeed the segment is flown at, m/s. */
        double airspeed{0.0};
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
        /** \brief The flight time of the segment, seconds: length over the airspeed. */
        double time() const { return airspeed > 0.0 ? length / airspeed : 0.0; }
        /** \brief Position and tangent on the ground at (air) arc length \e s from the segment's
            start, clamped to [0, length]; in wind the ground point of the air path and the unit
            ground velocity (WindPath::sample()). \e piece, when given, receives the index of the
            piece. Requires ok(). */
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
        /** \brief The steady wind the mission was planned for, m/s (zero: calm). */
        Eigen::Vector3d wind{Eigen::Vector3d::Zero()};
        /** \brief What the waypoints' directions meant in it. */
        DirectionKind directions{DirectionKind::GroundCourse};
        /** \brief The clearance the paths keep beyond the safety margins, metres
            (MissionPlannerOptions::trackingClearance). */
        double trackingClearance{0.0};
        /** \brief The load factor the paths were planned with (eta less
            MissionPlannerOptions::loadMargin). */
        double planningLoadFactor{0.0};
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
        /** \brief The flight time of the planned segments, seconds (SegmentReport::time()). */
        double flightTime() const;
        /** \brief Number of planned segments whose path fails the flyability check
            (SegmentReport::flyability). */
        std::size_t unflyable() const;
        /** \brief "plane-dependent" or "fixed". */
        const char *radiusModelName() const { return RadiusModel::kindName(radii); }
    };
}  // namespace csc3d

#endif
