// A planned mission as a ground station and an autopilot take it (docs/autopilot.md): the path
// cut into waypoints, a QGroundControl plan file, the MAVLink waypoint text format and a table of
// path setpoints.
#include "csc3d/report/AutopilotOutput.h"

#include "csc3d/core/Format.h"
#include "csc3d/flight/Flight.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <stdexcept>
#include <string>

namespace csc3d
{
    namespace
    {
        /** MAVLink's MAV_CMD_NAV_WAYPOINT, and the frames the exports write. */
        constexpr int kNavWaypoint = 16;
        constexpr int kFrameGlobal = 0;
        constexpr int kFrameGlobalRelativeAlt = 3;
        constexpr int kFrameLocalEnu = 4;
        /** MAVLink's MAV_TYPE_FIXED_WING and MAV_AUTOPILOT_GENERIC, for the plan file. */
        constexpr int kFixedWing = 1;
        constexpr int kGenericAutopilot = 0;
        /** Points closer than this along the path, metres, are one (a piece of no length, which a
            planner's pieces may have, would export a waypoint twice). */
        constexpr double kSameArcLength = 1e-6;
        /** Simpson intervals a step of ground distance is integrated over in wind. */
        constexpr int kDistanceIntervals = 8;

        /** The steps a span of \e length and curvature \e k is cut into. */
        double stepsOf(const PathSpan &span, const ExportOptions &o)
        {
            const double h = o.spacing > 0.0             ? o.spacing
                             : span.curvature > 0.0      ? std::sqrt(8.0 * o.chordTolerance / span.curvature)
                                                         : std::numeric_limits<double>::infinity();
            return std::max(1.0, std::ceil(span.length / h));
        }

        void checkOptions(const ExportOptions &o)
        {
            if (!std::isfinite(o.spacing) || o.spacing < 0.0)
                throw std::invalid_argument("export spacing " + significantText(o.spacing) +
                                            " m: it must be finite and positive (0: by the chord tolerance)");
            if (o.spacing == 0.0 && (!std::isfinite(o.chordTolerance) || !(o.chordTolerance > 0.0)))
                throw std::invalid_argument("export chord tolerance " + significantText(o.chordTolerance) +
                                            " m: it must be finite and positive");
        }

        /** The refusal of an export of \e count points, with the least setting that fits. */
        [[noreturn]] void tooMany(double count, const ExportOptions &o, double length, std::size_t spans)
        {
            const double room = static_cast<double>(ExportLimits::maxPoints) - static_cast<double>(spans) - 1.0;
            std::string fits;
            if (o.spacing > 0.0)
                fits = "a spacing of at least " + significantText(length / std::max(1.0, room), 3) + " m";
            else  // the steps of a curved span go as 1 / sqrt(tolerance)
                fits = "a chord tolerance of at least " +
                       significantText(o.chordTolerance * std::pow(count / std::max(1.0, room), 2.0), 3) + " m";
            throw std::invalid_argument("the export would write " + significantText(count, 3) + " points, more than " +
                                        std::to_string(ExportLimits::maxPoints) + "; " + fits + " fits");
        }

        /** The export point of the air path \e path at air arc length \e s in \e wind at
            \e airspeed: its ground point (csc3d::groundPoint()) and the ground path's curvature. */
        ExportPoint exportPointAt(const ReferencePath &path, double s, const Eigen::Vector3d &wind, double airspeed)
        {
            const PathSample a = path.at(s);
            ExportPoint p;
            if (wind.isZero(0.0))
            {
                p.position = a.position;
                p.tangent = a.tangent;
                p.curvature = a.curvature;
                return p;
            }
            const PathPoint g = groundPoint({a.position, a.tangent}, s, wind, airspeed);
            // g(s) = q(s) + W s / va: g' = t + W / va, g'' = the air curvature vector; per ground arc
            // length the tangent's derivative is the part of g'' normal to it over |g'|^2
            const double speed = (a.tangent + wind / airspeed).norm();
            p.position = g.position;
            p.tangent = g.tangent;
            p.curvature = (a.curvature - a.curvature.dot(p.tangent) * p.tangent) / (speed * speed);
            return p;
        }

        /** The ground distance flown between air arc lengths \e a and \e b in the drift \e w. */
        double groundDistance(const ReferencePath &path, double a, double b, const Eigen::Vector3d &w)
        {
            if (w.isZero(0.0))
                return b - a;
            const double h = (b - a) / kDistanceIntervals;
            double sum = 0.0;
            for (int k = 0; k <= kDistanceIntervals; ++k)
            {
                const double weight = (k == 0 || k == kDistanceIntervals) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
                sum += weight * (path.at(a + h * k).tangent + w).norm();
            }
            return sum * h / 3.0;
        }

        /** Position columns: latitude, longitude and the height above the origin, with a frame;
            the local x, y, z without. */
        Eigen::Vector3d coordinates(const ExportPoint &p, const std::optional<GeoFrame> &frame)
        {
            if (!frame)
                return p.position;
            const GeoPoint g = frame->toGeographic(p.position);
            return {g.latitude, g.longitude, g.altitude - frame->origin().altitude};
        }
    }  // namespace

    std::vector<ExportPoint> exportPoints(const MissionReport &report, const ExportOptions &options)
    {
        checkOptions(options);
        const ReferencePath path = missionPath(report);  // throws for a failed segment or a piece that is not CSC
        const std::vector<PathSpan> spans = path.spans();
        double count = 1.0;
        for (const PathSpan &span : spans)
            count += stepsOf(span, options);
        if (!(count <= static_cast<double>(ExportLimits::maxPoints)))
            tooMany(count, options, path.length(), spans.size());

        const double va = report.vehicle.airspeed();
        const Eigen::Vector3d w = report.wind / va;
        std::vector<ExportPoint> out;
        out.reserve(static_cast<std::size_t>(count));
        double distance = 0.0, last = 0.0;
        auto add = [&](double s, std::size_t segment) {
            if (!out.empty() && !(s - last > kSameArcLength))
                out.pop_back();  // a piece of no length: one point, the later one
            distance += groundDistance(path, last, s, w);
            last = s;
            ExportPoint p = exportPointAt(path, s, report.wind, va);
            p.distance = distance;
            p.time = s / va;
            p.segment = segment;
            out.push_back(p);
        };
        for (const PathSpan &span : spans)
        {
            const int n = static_cast<int>(stepsOf(span, options));
            for (int j = 0; j < n; ++j)
                add(span.start + span.length * j / n, span.segment);
        }
        add(path.length(), spans.empty() ? 0 : spans.back().segment);
        return out;
    }

    void writeQgcPlan(std::ostream &out, const std::vector<ExportPoint> &points, double airspeed,
                      const std::optional<GeoFrame> &frame)
    {
        nlohmann::json items = nlohmann::json::array();
        for (std::size_t i = 0; i < points.size(); ++i)
        {
            const Eigen::Vector3d c = coordinates(points[i], frame);
            items.push_back({{"type", "SimpleItem"},
                             {"command", kNavWaypoint},
                             {"frame", frame ? kFrameGlobalRelativeAlt : kFrameLocalEnu},
                             {"params", {0, 0, 0, nullptr, c.x(), c.y(), c.z()}},
                             {"autoContinue", true},
                             {"doJumpId", i + 1},
                             {"Altitude", c.z()},
                             {"AltitudeMode", 1},
                             {"AMSLAltAboveTerrain", nullptr}});
        }
        const nlohmann::json home = frame ? nlohmann::json::array({frame->origin().latitude, frame->origin().longitude,
                                                                   frame->origin().altitude})
                                          : nlohmann::json::array({0.0, 0.0, 0.0});
        const nlohmann::json plan = {{"fileType", "Plan"},
                                     {"version", 1},
                                     {"groundStation", "csc3d"},
                                     {"geoFence", {{"circles", nlohmann::json::array()},
                                                   {"polygons", nlohmann::json::array()},
                                                   {"version", 2}}},
                                     {"rallyPoints", {{"points", nlohmann::json::array()}, {"version", 2}}},
                                     {"mission", {{"version", 2},
                                                  {"firmwareType", kGenericAutopilot},
                                                  {"vehicleType", kFixedWing},
                                                  {"cruiseSpeed", airspeed},
                                                  {"hoverSpeed", airspeed},
                                                  {"globalPlanAltitudeMode", 1},
                                                  {"plannedHomePosition", home},
                                                  {"items", items}}}};
        out << plan.dump(2) << '\n';
    }

    void writeWaypointList(std::ostream &out, const std::vector<ExportPoint> &points, const std::optional<GeoFrame> &frame)
    {
        const int digits = frame ? 10 : 4;
        auto line = [&](std::size_t index, int current, int coordinateFrame, const Eigen::Vector3d &c) {
            out << index << '\t' << current << '\t' << coordinateFrame << '\t' << kNavWaypoint << "\t0\t0\t0\t0\t"
                << std::fixed << std::setprecision(digits) << c.x() << '\t' << c.y() << '\t' << std::setprecision(4)
                << c.z() << "\t1\n"
                << std::defaultfloat;
        };
        out << "QGC WPL 110\n";
        if (frame)
            line(0, 1, kFrameGlobal,
                 {frame->origin().latitude, frame->origin().longitude, frame->origin().altitude});
        else
            line(0, 1, kFrameLocalEnu, Eigen::Vector3d::Zero());
        for (std::size_t i = 0; i < points.size(); ++i)
            line(i + 1, 0, frame ? kFrameGlobalRelativeAlt : kFrameLocalEnu, coordinates(points[i], frame));
    }

    void writeSetpointTable(std::ostream &out, const std::vector<ExportPoint> &points,
                            const std::optional<GeoFrame> &frame)
    {
        out << "distance,time,x,y,z," << (frame ? "lat,lon,alt," : "") << "tx,ty,tz,kx,ky,kz,curvature,segment\n";
        out << std::setprecision(12);
        for (const ExportPoint &p : points)
        {
            out << p.distance << ',' << p.time << ',' << p.position.x() << ',' << p.position.y() << ','
                << p.position.z() << ',';
            if (frame)
            {
                const GeoPoint g = frame->toGeographic(p.position);
                out << g.latitude << ',' << g.longitude << ',' << g.altitude << ',';
            }
            out << p.tangent.x() << ',' << p.tangent.y() << ',' << p.tangent.z() << ',' << p.curvature.x() << ','
                << p.curvature.y() << ',' << p.curvature.z() << ',' << p.curvature.norm() << ',' << p.segment + 1
                << '\n';
        }
    }
}  // namespace csc3d
