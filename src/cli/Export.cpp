// The exports of "csc3d plan" (docs/autopilot.md).
#include "Export.h"

#include "Plan.h"
#include "csc3d/core/Format.h"

#include <fstream>
#include <functional>
#include <stdexcept>
#include <vector>

namespace csc3d::cli
{
    namespace
    {
        std::optional<std::string> fileValue(const OptionWords &words, const char *name)
        {
            const auto it = words.values.find(name);
            if (it == words.values.end())
                return std::nullopt;
            if (it->second.empty())
                throw ArgumentError(name, "value is empty; expected a file name");
            return it->second;
        }

        std::optional<double> positiveValue(const OptionWords &words, const char *name)
        {
            const auto it = words.values.find(name);
            if (it == words.values.end())
                return std::nullopt;
            const double v = parseNumber(it->second, it->first);
            if (!(v > 0.0) || !std::isfinite(v))
                throw ArgumentError(name, "must be a positive number of metres");
            return v;
        }

        void writeFile(const std::string &file, const char *option, const std::function<void(std::ostream &)> &write)
        {
            std::ofstream out(file);
            if (!out)
                throw ArgumentError(option, "cannot write '" + file + "'");
            write(out);
            out.close();
            if (!out)
                throw ArgumentError(option, "error writing '" + file + "'");
        }

        /** The option the refusal of an export names: the setting that sizes it. */
        const char *sizingOption(const ExportArguments &e)
        {
            return e.options.spacing > 0.0 ? "--export-spacing" : "--export-tolerance";
        }
    }  // namespace

    const std::set<std::string> &exportOptionNames()
    {
        static const std::set<std::string> names{"--qgc", "--wpl", "--setpoints", "--export-spacing",
                                                 "--export-tolerance"};
        return names;
    }

    ExportArguments readExportArguments(const OptionWords &words)
    {
        ExportArguments e;
        e.qgc = fileValue(words, "--qgc");
        e.wpl = fileValue(words, "--wpl");
        e.setpoints = fileValue(words, "--setpoints");
        const std::optional<double> spacing = positiveValue(words, "--export-spacing");
        const std::optional<double> tolerance = positiveValue(words, "--export-tolerance");
        if (spacing && tolerance)
            throw ArgumentError("--export-spacing", "cannot be combined with --export-tolerance (give one)");
        if ((spacing || tolerance) && !e.any())
            throw ArgumentError(spacing ? "--export-spacing" : "--export-tolerance", "needs --qgc, --wpl or --setpoints");
        if (spacing)
            e.options.spacing = *spacing;
        if (tolerance)
            e.options.chordTolerance = *tolerance;
        return e;
    }

    void checkExportFiles(const ExportArguments &e)
    {
        if (e.qgc)
            checkOutputFile(*e.qgc, "--qgc");
        if (e.wpl)
            checkOutputFile(*e.wpl, "--wpl");
        if (e.setpoints)
            checkOutputFile(*e.setpoints, "--setpoints");
    }

    void writeExports(const ExportArguments &e, const MissionReport &report, const Mission &mission)
    {
        if (!e.any())
            return;
        const char *first = e.qgc ? "--qgc" : (e.wpl ? "--wpl" : "--setpoints");
        if (!report.ok())
            throw ArgumentError(first, "the mission has segments that were not planned: nothing is exported");
        std::vector<ExportPoint> points;
        try
        {
            points = exportPoints(report, e.options);
        }
        catch (const std::invalid_argument &err)
        {
            const std::string what = err.what();
            throw ArgumentError(what.find("points, more than") != std::string::npos ? sizingOption(e) : first, what);
        }
        const std::optional<GeoFrame> &frame = mission.frame;
        if (e.qgc)
            writeFile(*e.qgc, "--qgc", [&](std::ostream &o) { writeQgcPlan(o, points, mission.vehicle.airspeed(), frame); });
        if (e.wpl)
            writeFile(*e.wpl, "--wpl", [&](std::ostream &o) { writeWaypointList(o, points, frame); });
        if (e.setpoints)
            writeFile(*e.setpoints, "--setpoints", [&](std::ostream &o) { writeSetpointTable(o, points, frame); });
    }

    std::string exportUsage()
    {
        return "  --qgc FILE.plan      write the path as a QGroundControl plan file: waypoints\n"
               "                       (MAV_CMD_NAV_WAYPOINT) in latitude, longitude and altitude\n"
               "                       above the origin when the mission has one, local ENU metres\n"
               "                       otherwise (docs/autopilot.md)\n"
               "  --wpl FILE           the same waypoints in the MAVLink text format, QGC WPL 110\n"
               "  --setpoints FILE.csv the path setpoints: distance, time, position, unit tangent,\n"
               "                       curvature vector and its magnitude, segment\n"
               "  --export-tolerance M waypoints as few as keep every chord within M metres of\n"
               "                       the path (default " +
               significantText(ExportOptions::defaultChordTolerance) +
               ")\n"
               "  --export-spacing M   waypoints at most M metres of path apart, in place of the\n"
               "                       tolerance; an export writes at most " +
               std::to_string(ExportLimits::maxPoints) + " points\n";
    }
}  // namespace csc3d::cli
