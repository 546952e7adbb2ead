#ifndef CSC3D_SRC_CLI_JSON_H
#define CSC3D_SRC_CLI_JSON_H

#include "Arguments.h"

#include "csc3d/core/CSCPath.h"
#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/Configuration.h"
#include "csc3d/core/DubinsAirplanePath.h"
#include "csc3d/core/Flyability.h"
#include "csc3d/core/PathFamily.h"
#include "csc3d/core/RadiusModel.h"
#include "csc3d/core/Vehicle.h"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <vector>

namespace csc3d::cli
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

    /** \brief The result of "csc3d solve --family NAME" for a family other than csc:
        {"vehicle", "family", "max_pitch_deg", "start", "goal", "separation", "path" (pathJson()
        or dubinsAirplaneJson(), with "family"; its status says why when it is not ok),
        "flyability" (flyabilityJson(), null when there is no path)} and, when \e samples is not
        null, "samples" (null when there is no path). */
    nlohmann::json flyableSolveJson(const SolveArguments &arguments, double maxPitch, const FlyablePath &path,
                                    const FlyabilityReport &flyability, const std::vector<PathPoint> *samples);

    /** \brief Points along a path as [[x, y, z, tx, ty, tz], ...]. */
    nlohmann::json samplesJson(const std::vector<PathPoint> &samples);

    /** \brief The whole result of "csc3d solve": {"vehicle", "radius_model", "start", "goal",
        "separation", "existence_assured", "variants" (the four, in CSCVariant order),
        "shortest" (index or null)} and, when \e samples is not null, "samples" (null when no
        variant is ok).
        \param arguments the parsed command line (vehicle, configurations).
        \param model the radius model the solution was computed with.
        \param solution the four variants.
        \param samples the points along the shortest path, or null when --samples was not given. */
    nlohmann::json solveJson(const SolveArguments &arguments, const RadiusModel &model, const CSCSolution &solution,
                             const std::vector<PathPoint> *samples);
}  // namespace csc3d::cli

#endif
