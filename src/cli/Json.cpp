#include "Json.h"

#include "csc3d/core/PathFamily.h"
#include "csc3d/core/Units.h"

#include <cmath>

namespace csc3d::cli
{
    nlohmann::json flyableSolveJson(const SolveArguments &arguments, double maxPitch, const FlyablePath &path,
                                    const FlyabilityReport &flyability, const std::vector<PathPoint> *samples)
    {
        nlohmann::json j;
        j["vehicle"] = vehicleJson(arguments.vehicle);
        j["family"] = pathFamilyName(arguments.family);
        j["max_pitch_deg"] = jsonNumber(radToDeg(maxPitch));
        j["start"] = configurationJson(arguments.start);
        j["goal"] = configurationJson(arguments.goal);
        j["separation"] = jsonNumber((arguments.goal.position - arguments.start.position).norm());
        nlohmann::json p =
            path.family == PathFamily::DubinsAirplane ? dubinsAirplaneJson(path.dubinsAirplane) : pathJson(path.csc);
        p["family"] = pathFamilyName(path.family);
        j["path"] = std::move(p);
        j["flyability"] = path.ok() ? flyabilityJson(flyability) : nlohmann::json(nullptr);
        if (samples)
            j["samples"] = path.ok() ? samplesJson(*samples) : nlohmann::json(nullptr);
        return j;
    }

    nlohmann::json solveJson(const SolveArguments &arguments, const RadiusModel &model, const CSCSolution &solution,
                             const std::vector<PathPoint> *samples)
    {
        nlohmann::json j;
        j["vehicle"] = vehicleJson(arguments.vehicle);
        j["radius_model"] = model.name();
        j["start"] = configurationJson(arguments.start);
        j["goal"] = configurationJson(arguments.goal);
        const double separation = (arguments.goal.position - arguments.start.position).norm();
        j["separation"] = jsonNumber(separation);
        j["existence_assured"] = pathExistenceAssured(model, arguments.start, arguments.goal);
        nlohmann::json variants = nlohmann::json::array();
        for (const CSCPath &path : solution.variants)
            variants.push_back(pathJson(path));
        j["variants"] = std::move(variants);
        if (solution.shortestIndex >= 0)
            j["shortest"] = solution.shortestIndex;
        else
            j["shortest"] = nullptr;
        if (samples)
        {
            if (solution.ok())
                j["samples"] = samplesJson(*samples);
            else
                j["samples"] = nullptr;
        }
        return j;
    }
}  // namespace csc3d::cli
