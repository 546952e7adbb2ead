#include "Json.h"

#include "csc3d/core/PathFamily.h"
#include "csc3d/core/Units.h"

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

    nlohmann::json dubinsAirplaneJson(const DubinsAirplanePath &path)
    {
        nlohmann::json j;
        j["family"] = pathFamilyName(PathFamily::DubinsAirplane);
        j["word"] = path.wordName();
        j["status"] = dubinsStatusName(path.status);
        j["length"] = jsonNumber(path.length());
        j["altitude_case"] = altitudeCaseName(path.altitudeCase);
        j["gamma"] = jsonNumber(path.gamma);
        j["horizontal_radius"] = jsonNumber(path.horizontalRadius);
        j["helix_turns"] = path.helixTurns;
        j["climb_on_straight"] = path.climbOnStraight;
        nlohmann::json pieces = nlohmann::json::array();
        for (const DubinsAirplanePiece &q : path.pieces)
        {
            nlohmann::json p;
            p["kind"] = dubinsPieceKindName(q.kind);
            p["start"] = jsonVector(q.start);
            p["heading"] = jsonNumber(q.heading);
            p["start_pitch"] = jsonNumber(q.startPitch);
            p["end_pitch"] = jsonNumber(q.endPitch);
            p["radius"] = jsonNumber(q.radius);
            p["sense"] = q.sense;
            p["turn"] = jsonNumber(q.turn);
            p["length"] = jsonNumber(q.length);
            pieces.push_back(std::move(p));
        }
        j["pieces"] = std::move(pieces);
        return j;
    }

    nlohmann::json flyabilityJson(const FlyabilityReport &report)
    {
        nlohmann::json j;
        j["flyable"] = report.flyable();
        j["violation"] = flyabilityViolationName(report.violation);
        j["s"] = jsonNumber(report.s);
        j["measured"] = jsonNumber(report.measured);
        j["allowed"] = jsonNumber(report.allowed);
        j["min_radius_ratio"] = jsonNumber(report.minRadiusRatio);
        j["max_pitch_deg"] = jsonNumber(radToDeg(report.maxAbsPitch));
        return j;
    }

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
