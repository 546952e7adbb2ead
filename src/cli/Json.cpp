#include "Json.h"

#include <cmath>

namespace csc3d::cli
{
    nlohmann::json jsonNumber(double value)
    {
        if (!std::isfinite(value))
            return nullptr;
        return value;
    }

    nlohmann::json jsonVector(const Eigen::Vector3d &v)
    {
        return nlohmann::json::array({jsonNumber(v.x()), jsonNumber(v.y()), jsonNumber(v.z())});
    }

    nlohmann::json vehicleJson(const Vehicle &vehicle)
    {
        return {{"airspeed", jsonNumber(vehicle.airspeed())},
                {"load_factor", jsonNumber(vehicle.loadFactor())},
                {"gravity", jsonNumber(vehicle.gravity())},
                {"rh", jsonNumber(vehicle.rh())},
                {"rv", jsonNumber(vehicle.rv())}};
    }

    nlohmann::json configurationJson(const Configuration &configuration)
    {
        return {{"position", jsonVector(configuration.position)}, {"direction", jsonVector(configuration.direction)}};
    }

    nlohmann::json pathJson(const CSCPath &path)
    {
        nlohmann::json j;
        j["variant"] = variantName(path.variant);
        j["arcs"] = nlohmann::json::array(
            {arcSenseName(firstArcSense(path.variant)), arcSenseName(secondArcSense(path.variant))});
        j["status"] = statusName(path.status);
        j["length"] = jsonNumber(path.length());
        j["r1"] = jsonNumber(path.r1());
        j["r2"] = jsonNumber(path.r2());
        j["theta1"] = jsonNumber(path.theta1);
        j["theta2"] = jsonNumber(path.theta2);
        j["straight"] = jsonNumber(path.straight);
        j["direction"] = jsonVector(path.direction);
        j["tangent_points"] = nlohmann::json::array({jsonVector(path.tangentPoint1()), jsonVector(path.tangentPoint2())});
        j["centres"] = nlohmann::json::array({jsonVector(path.arc1.centre), jsonVector(path.arc2.centre)});
        j["residual"] = jsonNumber(path.residual);
        j["iterations"] = path.iterations;
        return j;
    }

    nlohmann::json samplesJson(const std::vector<PathPoint> &samples)
    {
        nlohmann::json j = nlohmann::json::array();
        for (const PathPoint &p : samples)
            j.push_back(nlohmann::json::array({jsonNumber(p.position.x()), jsonNumber(p.position.y()),
                                               jsonNumber(p.position.z()), jsonNumber(p.tangent.x()),
                                               jsonNumber(p.tangent.y()), jsonNumber(p.tangent.z())}));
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
        j["existence_assured"] = separation > 4.0 * model.maxRadius();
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
