#ifndef CSC3D_REPORT_JSON_H
#define CSC3D_REPORT_JSON_H

/** \file
    \brief The JSON of every result, one home for the format: numbers, vehicles,
    configurations, the paths of both families, the flyability check, samples, a planned mission
    and a flight. What "csc3d solve", "csc3d plan" and "csc3d fly" print with --json and what the
    Python module's to_dict() gives. Part of csc3d::report. */

#include "csc3d/core/CSCPath.h"
#include "csc3d/core/Configuration.h"
#include "csc3d/core/DubinsAirplanePath.h"
#include "csc3d/core/Flyability.h"
#include "csc3d/core/PathFamily.h"
#include "csc3d/core/Vehicle.h"
#include "csc3d/core/Wind.h"
#include "csc3d/flight/Flight.h"
#include "csc3d/mission/MissionPlanner.h"
#include "csc3d/world/World.h"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <vector>

namespace csc3d
{
/** \brief A number as JSON: the value itself when finite (written at full, round-trip
        precision), null when it is NaN or infinite. */
    nlohmann::json jsonNumber(double value);

/** \brief A vector as a JSON array [x, y, z] (non-finite components as null). */
    nlohmann::json jsonVector(const Eigen::Vector3d &v);

/** \brief {"airspeed", "load_factor", "gravity", "rh", "rv"} of \e vehicle. */
    nlohmann::json vehicleJson(const Vehicle &vehicle);

/** \brief {"position": [x, y, z], "direction": [x, y, z]} of \e configuration. */
    nlohmann::json configurationJson(const Configuration &configuration);

    /** \brief A configuration as the array [x, y, z, vx, vy, vz] (non-finite values as
        null): the compact form of a mission's pieces, where configurationJson() is the form of
        "csc3d solve". */
    nlohmann::json configurationArray(const Configuration &configuration);

/** \brief One CSC path: {"variant", "arcs": [first, second] ("short"/"long"), "status"
        (csc3d::statusName()), "length", "r1", "r2", "theta1", "theta2" (radians), "straight",
        "direction", "tangent_points": [P1, P2], "centres": [O1, O2], "residual", "iterations"}.
        Non-finite numbers (e.g. the length of a path that is not ok) are null. */
    nlohmann::json pathJson(const CSCPath &path);

/** \brief One Dubins-airplane path: {"family": "dubins-airplane", "word" (as flown,
        DubinsAirplanePath::wordName()), "status" (csc3d::dubinsStatusName()), "length",
        "altitude_case", "gamma" (radians), "horizontal_radius", "helix_turns", "pieces": [{"kind"
        ("transition", "helix", "straight"), "start", "heading", "start_pitch", "end_pitch",
        "radius", "sense", "turn", "length"}]}. Non-finite numbers are null. */
    nlohmann::json dubinsAirplaneJson(const DubinsAirplanePath &path);

/** \brief The flyability check \e report: {"flyable", "violation"
        (csc3d::flyabilityViolationName()), "s", "measured", "allowed", "min_radius_ratio",
        "max_pitch_deg"}. */
    nlohmann::json flyabilityJson(const FlyabilityReport &report);

/** \brief Points along a path as [[x, y, z, tx, ty, tz], ...]. */
    nlohmann::json samplesJson(const std::vector<PathPoint> &samples);

/** \brief One piece of a planned segment: the core's path object (pathJson() of a CSC
        path, dubinsAirplaneJson() of a Dubins-airplane path) with "family" (pathFamilyName())
        and "start" and "goal" as [x, y, z, vx, vy, vz]. */
    nlohmann::json pieceJson(const FlyablePath &path);

/** \brief A path in wind: {"wind" [wx, wy, wz], "airspeed", "directions" ("course" or
        "heading"), "status" (windStatusName()), "iterations", "time" (s), "air_length",
        "ground_length", "crab_angle_deg" [at the start, at the goal], "ground_start",
        "ground_goal" ([x, y, z, vx, vy, vz], the courses), "air_path" (pieceJson() of the
        air-relative path)}. */
    nlohmann::json windPathJson(const WindPath &path, DirectionKind directions);

/** \brief One segment: {"segment" (1-based), "from", "to", "method", "variant" (null for
        planner and failed segments), "k", "length", "time_ms", "separation",
        "closer_than_4rv", "max_pitch_deg", "planner", "flags", "attempts", "failure",
        "pieces"}, and "family" (the family planned with) and "flyability" (flyabilityJson(),
        null when failed). "variant" is the word of a Dubins-airplane piece. */
    nlohmann::json segmentJson(const SegmentReport &segment);

/** \brief A whole report: {"radius_model", "segments", "total_length", "total_time_ms",
        "ok", "failures"}, and "family", "max_pitch_deg" (the bound of the paths and the
        flyability check; null for none) and "unflyable" (planned segments that fail the
        check). */
    nlohmann::json reportJson(const MissionReport &report);

    /** \brief The figures of one flown segment (or of the whole flight): {"time",
        "max_cross_track", "rms_cross_track", "max_load_factor", "max_demanded_load_factor",
        "saturated_time", "min_clearance" (null when infinite), "clear", "hit" (name or null),
        "hit_time" (or null)}. */
    nlohmann::json figuresJson(const FlightFigures &figures, const World &world);

/** \brief One flight as JSON: {"radius_model", "end", "ok", "path_length",
        "chord_deviation", "limits": {load_factor, bank_deg, pitch_deg}, "segments": [{"segment"
        (1-based), "from", "to", "time", "max_cross_track", "rms_cross_track",
        "max_load_factor", "max_demanded_load_factor", "saturated_time", "min_clearance"
        (null when infinite), "clear", "hit" (name or null), "hit_time" (or null)}], "total" (the
        same keys but segment, from and to)}. */
    nlohmann::json flightJson(const FlightReport &flight, const MissionReport &plan, const World &world);
}  // namespace csc3d

#endif
