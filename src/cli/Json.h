#ifndef CSC3D_SRC_CLI_JSON_H
#define CSC3D_SRC_CLI_JSON_H

#include "Solve.h"

#include "csc3d/core/CSCPath.h"
#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/Configuration.h"
#include "csc3d/core/DubinsAirplanePath.h"
#include "csc3d/core/Flyability.h"
#include "csc3d/core/PathFamily.h"
#include "csc3d/core/RadiusModel.h"
#include "csc3d/core/Vehicle.h"

#include <Eigen/Core>
#include "csc3d/report/Json.h"

#include <nlohmann/json.hpp>

#include <vector>

namespace csc3d::cli
{
                                /** \brief The result of "csc3d solve --family NAME" for a family other than csc:
        {"vehicle", "family", "max_pitch_deg", "start", "goal", "separation", "path" (pathJson()
        or dubinsAirplaneJson(), with "family"; its status says why when it is not ok),
        "flyability" (flyabilityJson(), null when there is no path)} and, when \e samples is not
        null, "samples" (null when there is no path). */
    nlohmann::json flyableSolveJson(const SolveArguments &arguments, double maxPitch, const FlyablePath &path,
                                    const FlyabilityReport &flyability, const std::vector<PathPoint> *samples);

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
