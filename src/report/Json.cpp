// The JSON of every result: numbers, vehicles, configurations, paths of both families, the
// flyability check, samples, a planned mission and a flight (include/csc3d/report/Json.h).
#include "csc3d/report/Json.h"

#include "csc3d/core/PathFamily.h"
#include "csc3d/core/Units.h"
#include "csc3d/report/FlightOutput.h"
#include "csc3d/report/MissionOutput.h"

#include <cmath>
#include <limits>
#include <string>

namespace csc3d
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

    nlohmann::json configurationArray(const Configuration &c)
    {
        return nlohmann::json::array({jsonNumber(c.position.x()), jsonNumber(c.position.y()),
                                      jsonNumber(c.position.z()), jsonNumber(c.direction.x()),
                                      jsonNumber(c.direction.y()), jsonNumber(c.direction.z())});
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

    nlohmann::json samplesJson(const std::vector<PathPoint> &samples)
    {
        nlohmann::json j = nlohmann::json::array();
        for (const PathPoint &p : samples)
            j.push_back(nlohmann::json::array({jsonNumber(p.position.x()), jsonNumber(p.position.y()),
                                               jsonNumber(p.position.z()), jsonNumber(p.tangent.x()),
                                               jsonNumber(p.tangent.y()), jsonNumber(p.tangent.z())}));
        return j;
    }

    nlohmann::json pieceJson(const FlyablePath &path)
    {
        const bool airplane = path.family == PathFamily::DubinsAirplane;
        nlohmann::json j = airplane ? dubinsAirplaneJson(path.dubinsAirplane) : pathJson(path.csc);
        j["family"] = pathFamilyName(path.family);
        j["start"] = configurationArray(path.start());
        j["goal"] = configurationArray(path.goal());
        return j;
    }

    nlohmann::json windPathJson(const WindPath &path, DirectionKind directions)
    {
        nlohmann::json j;
        j["wind"] = jsonVector(path.wind);
        j["airspeed"] = jsonNumber(path.airspeed);
        j["directions"] = directionKindName(directions);
        j["status"] = windStatusName(path.status);
        j["iterations"] = path.iterations;
        j["time"] = jsonNumber(path.time());
        j["air_length"] = jsonNumber(path.ok() ? path.airLength() : std::numeric_limits<double>::infinity());
        j["ground_length"] = jsonNumber(path.groundLength());
        if (path.ok())
        {
            const Configuration g0 = path.groundStart(), g1 = path.groundGoal();
            j["crab_angle_deg"] = {jsonNumber(radToDeg(crabAngle(path.air.start().direction, g0.direction))),
                                   jsonNumber(radToDeg(crabAngle(path.air.goal().direction, g1.direction)))};
            j["ground_start"] = configurationArray(g0);
            j["ground_goal"] = configurationArray(g1);
        }
        else
            j["crab_angle_deg"] = j["ground_start"] = j["ground_goal"] = nullptr;
        j["air_path"] = pieceJson(path.air);
        return j;
    }

    nlohmann::json segmentJson(const SegmentReport &s)
    {
        nlohmann::json j;
        j["segment"] = s.index + 1;
        j["from"] = s.from;
        j["to"] = s.to;
        j["method"] = methodName(s.method);
        if ((s.method == SegmentMethod::Variant || s.method == SegmentMethod::WiderTurn) &&
            s.pieces.front().family == PathFamily::DubinsAirplane)
            j["variant"] = s.pieces.front().dubinsAirplane.wordName();
        else if (s.method == SegmentMethod::Variant || s.method == SegmentMethod::WiderTurn)
            j["variant"] = variantName(s.variant);
        else
            j["variant"] = nullptr;
        j["family"] = pathFamilyName(s.family);
        j["k"] = jsonNumber(s.scale);
        j["length"] = s.ok() ? jsonNumber(s.length) : nlohmann::json(nullptr);
        j["time_ms"] = jsonNumber(s.timeMs);
        j["separation"] = jsonNumber(s.separation);
        j["closer_than_4rv"] = s.closerThan4rv;
        j["max_pitch_deg"] = s.ok() ? jsonNumber(radToDeg(s.maxPitch)) : nlohmann::json(nullptr);
        j["planner"] = s.planner.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.planner);
        j["flags"] = flagTexts(s);
        j["attempts"] = attemptTexts(s);
        j["failure"] = s.ok() ? nlohmann::json(nullptr) : nlohmann::json(failureText(s));
        j["flyability"] = s.ok() ? flyabilityJson(s.flyability) : nlohmann::json(nullptr);
        nlohmann::json pieces = nlohmann::json::array();
        for (const FlyablePath &p : s.pieces)
            pieces.push_back(pieceJson(p));
        j["pieces"] = std::move(pieces);
        return j;
    }

    nlohmann::json reportJson(const MissionReport &report)
    {
        nlohmann::json j;
        j["radius_model"] = report.radiusModelName();
        j["family"] = pathFamilyName(report.family);
        j["max_pitch_deg"] = report.maxPitch < halfPi ? jsonNumber(radToDeg(report.maxPitch)) : nlohmann::json(nullptr);
        nlohmann::json segments = nlohmann::json::array();
        for (const SegmentReport &s : report.segments)
            segments.push_back(segmentJson(s));
        j["segments"] = std::move(segments);
        j["total_length"] = jsonNumber(report.totalLength);
        j["total_time_ms"] = jsonNumber(report.totalTimeMs);
        j["ok"] = report.ok();
        j["failures"] = report.failures();
        j["unflyable"] = report.unflyable();
        j["wind"] = jsonVector(report.wind);
        j["directions"] = directionKindName(report.directions);
        j["tracking_clearance"] = jsonNumber(report.trackingClearance);
        j["planning_load_factor"] = jsonNumber(report.planningLoadFactor);
        j["flight_time"] = jsonNumber(report.flightTime());
        return j;
    }

    nlohmann::json figuresJson(const FlightFigures &f, const World &world)
    {
        nlohmann::json j;
        j["time"] = jsonNumber(f.time);
        j["max_cross_track"] = jsonNumber(f.maxCrossTrack);
        j["rms_cross_track"] = jsonNumber(f.rmsCrossTrack);
        j["max_load_factor"] = jsonNumber(f.maxLoadFactor);
        j["max_demanded_load_factor"] = jsonNumber(f.maxDemandedLoadFactor);
        j["saturated_time"] = jsonNumber(f.saturatedTime);
        j["max_airframe_load_factor"] = jsonNumber(f.maxAirframeLoadFactor);
        j["max_roll_rate"] = jsonNumber(f.maxRollRate);
        j["max_angle_of_attack"] = jsonNumber(f.maxAngleOfAttack);
        j["min_airspeed"] = jsonNumber(f.minAirspeed);
        j["max_airspeed"] = jsonNumber(f.maxAirspeed);
        j["min_clearance"] = jsonNumber(f.minClearance);
        j["clear"] = f.clear;
        j["hit"] = f.clear ? nlohmann::json(nullptr) : nlohmann::json(world.hitName(f.hit));
        j["hit_time"] = f.clear ? nlohmann::json(nullptr) : jsonNumber(f.hitTime);
        return j;
    }

    nlohmann::json flightJson(const FlightReport &flight, const MissionReport &plan, const World &world)
    {
        nlohmann::json j;
        j["radius_model"] = plan.radiusModelName();
        j["end"] = flightEndName(flight.end);
        j["ok"] = flight.ok();
        j["path_length"] = jsonNumber(flight.pathLength);
        j["chord_deviation"] = jsonNumber(flight.chordDeviation);
        j["limits"] = {{"load_factor", jsonNumber(flight.limits.maxLoadFactor)},
                       {"bank_deg", jsonNumber(radToDeg(flight.limits.maxBank))},
                       {"pitch_deg", jsonNumber(radToDeg(flight.limits.maxPitch))},
                       {"roll_rate_deg_s", jsonNumber(radToDeg(flight.limits.maxRollRate))}};
        nlohmann::json segments = nlohmann::json::array();
        for (const FlightFigures &f : flight.segments)
        {
            nlohmann::json s = figuresJson(f, world);
            s["segment"] = f.index + 1;
            s["from"] = f.index < plan.segments.size() ? plan.segments[f.index].from : std::string();
            s["to"] = f.index < plan.segments.size() ? plan.segments[f.index].to : std::string();
            segments.push_back(std::move(s));
        }
        j["segments"] = std::move(segments);
        j["total"] = figuresJson(flight.total, world);
        return j;
    }
}  // namespace csc3d
