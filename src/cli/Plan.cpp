// "csc3d plan": a mission file in; the per-segment table (or JSON), CSV samples and a picture out.
#include "Plan.h"

#include "Arguments.h"
#include "Json.h"
#include "Limits.h"

#include "csc3d/core/Format.h"
#include "csc3d/core/Units.h"
#include "csc3d/report/MissionOutput.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <utility>

namespace csc3d::cli
{
    namespace
    {
        const std::set<std::string> &flagOptions()
        {
            static const std::set<std::string> names{"--fixed-radius", "--compare", "--json", "--no-planner"};
            return names;
        }

        const std::set<std::string> &valuedOptions()
        {
            static const std::set<std::string> names = [] {
                std::set<std::string> n{"--csv",    "--spacing", "--plot",      "--planner",    "--time-limit",
                                        "--max-scale", "--seed", "--family", "--wind", "--clearance", "--load-margin"};
                n.insert(exportOptionNames().begin(), exportOptionNames().end());
                return n;
            }();
            return names;
        }

        void printHeader(std::ostream &out, const PlanArguments &arguments, const Mission &mission)
        {
            const Vehicle &v = mission.vehicle;
            const World &w = mission.world;
            out << "mission: " << arguments.mission << '\n';
            out << "vehicle: airspeed " << v.airspeed() << " m/s, load factor " << v.loadFactor() << ", g "
                << v.gravity() << " m/s^2; rh " << fixedText(v.rh(), 3) << " m, rv " << fixedText(v.rv(), 3) << " m\n";
            out << "world: " << w.size() << (w.size() == 1 ? " obstacle" : " obstacles");
            if (w.hasBounds())
                out << ", bounds [" << w.boundsMin().x() << ", " << w.boundsMin().y() << ", " << w.boundsMin().z()
                    << "] .. [" << w.boundsMax().x() << ", " << w.boundsMax().y() << ", " << w.boundsMax().z() << "]";
            if (w.minAltitude() > 0.0)
                out << ", minimum altitude " << w.minAltitude() << " m";
            if (mission.safetyMargin > 0.0)
                out << ", safety margin " << mission.safetyMargin << " m";
            out << '\n';
            const std::size_t segments = mission.waypoints.size() - 1;
            out << "waypoints: " << mission.waypoints.size() << " (" << segments
                << (segments == 1 ? " segment)\n" : " segments)\n");
        }

        void printReport(std::ostream &out, const MissionReport &report)
        {
            out << '\n'
                << "radius model: " << report.radiusModelName()
                << (report.radii == RadiusModel::Kind::Fixed ? " (rv in every plane)" : " (r(psi) of each arc's plane)")
                << '\n';
            printMissionTable(out, report);
        }
    }  // namespace

    MissionPlannerOptions PlanArguments::plannerOptions() const
    {
        MissionPlannerOptions o;
        o.radii = fixedRadius ? RadiusModel::Kind::Fixed : RadiusModel::Kind::PlaneDependent;
        o.planner = planner;
        o.plannerTimeLimit = timeLimit;
        o.maxScale = maxScale;
        o.tryPlanner = !noPlanner;
        o.family = family;
        o.wind = wind;
        o.trackingClearance = clearance.value_or(0.0);
        o.loadMargin = loadMargin.value_or(0.0);
        if (maxPitch)
            o.maxPitch = *maxPitch;
        return o;
    }

    namespace
    {
        /** The value of option \e name as a file name (not empty), if given. */
        std::optional<std::string> fileOption(const OptionWords &words, const char *name, const char *expected)
        {
            const auto it = words.values.find(name);
            if (it == words.values.end())
                return std::nullopt;
            if (it->second.empty())
                throw ArgumentError(name, std::string("value is empty; expected ") + expected);
            return it->second;
        }

        /** The number of option \e name when given (else \e value unchanged), checked by
            \e ok; \e rule says what is wrong otherwise. */
        template <typename Ok>
        void numberOption(const OptionWords &words, const char *name, double &value, Ok ok, const std::string &rule)
        {
            const auto it = words.values.find(name);
            if (it == words.values.end())
                return;
            value = parseNumber(it->second, it->first);
            if (!ok(value))
                throw ArgumentError(name, rule);
        }

        /** \e value rounded up to two significant digits. */
        double roundUpTwoDigits(double value)
        {
            const double unit = std::pow(10.0, std::floor(std::log10(value)) - 1.0);
            return std::ceil(value / unit * (1.0 - 1e-12)) * unit;
        }

        /** The seed of --seed: an integer from 1 to 999999999. */
        unsigned long parseSeed(const std::string &t)
        {
            bool digits = !t.empty() && t.size() <= 9;
            for (char c : t)
                digits = digits && c >= '0' && c <= '9';
            if (!digits || std::stoul(t) == 0)
                throw ArgumentError("--seed", "expected an integer from 1 to 999999999");
            return std::stoul(t);
        }

        /** The planner of --planner: one of availablePlanners(). */
        std::string parsePlanner(const std::string &name)
        {
            const std::vector<std::string> names = availablePlanners();
            bool known = false;
            std::string list;
            for (const std::string &n : names)
            {
                known = known || n == name;
                list += (list.empty() ? "" : ", ") + n;
            }
            if (names.empty())
                throw ArgumentError("--planner", "unknown planner '" + name +
                                                     "': this build has no planner fallback (built without OMPL)");
            if (!known)
                throw ArgumentError("--planner", "unknown planner '" + name + "' (available: " + list + ")");
            return name;
        }

        /** The mission file and the flags of \e words into \e result. */
        void readFileAndFlags(const OptionWords &words, PlanArguments &result)
        {
            if (words.positional.empty())
                throw ArgumentError("plan", "missing the mission file (csc3d plan MISSION.yaml)");
            if (words.positional.size() > 1)
                throw ArgumentError(words.positional[1], "unexpected argument (one mission file only)");
            result.mission = words.positional[0];
            result.fixedRadius = words.flags.count("--fixed-radius") != 0;
            result.compare = words.flags.count("--compare") != 0;
            result.json = words.flags.count("--json") != 0;
            result.noPlanner = words.flags.count("--no-planner") != 0;
            if (result.fixedRadius && result.compare)
                throw ArgumentError("--fixed-radius", "cannot be combined with --compare (which plans both)");
        }

        /** The valued options of \e words into \e result (after readFileAndFlags()). */
        void readValues(const OptionWords &words, PlanArguments &result)
        {
            result.csv = fileOption(words, "--csv", "a file name");
            result.exports = readExportArguments(words);
            result.plot = fileOption(words, "--plot", "a file name FILE.png");
            if (words.values.count("--spacing") && !result.csv)
                throw ArgumentError("--spacing", "needs --csv");
            numberOption(words, "--spacing", result.spacing, [](double v) { return v > 0.0; }, "must be positive");
            numberOption(words, "--time-limit", result.timeLimit, [](double v) { return v > 0.0; },
                         "must be positive (seconds)");
            numberOption(words, "--time-limit", result.timeLimit, [](double v) { return v <= maxTimeLimit; },
                         "must be at most " + significantText(maxTimeLimit) + " (seconds per planner run)");
            numberOption(words, "--max-scale", result.maxScale, [](double v) { return v >= 1.0; },
                         "must be at least 1 (1: no wider turn)");
            numberOption(words, "--max-scale", result.maxScale, [](double v) { return v <= maxMaxScale; },
                         "must be at most " + significantText(maxMaxScale));
            if (auto it = words.values.find("--seed"); it != words.values.end())
                result.seed = parseSeed(it->second);
            if (auto it = words.values.find("--planner"); it != words.values.end())
            {
                if (result.noPlanner)
                    throw ArgumentError("--planner", "cannot be combined with --no-planner");
                result.planner = parsePlanner(it->second);
            }
            if (auto it = words.values.find("--family"); it != words.values.end())
            {
                result.family = parseFamily(it->second);
                if (result.family != PathFamily::CSC && (result.fixedRadius || result.compare))
                    throw ArgumentError("--family", std::string(pathFamilyName(result.family)) +
                                                        " cannot be combined with " +
                                                        (result.fixedRadius ? "--fixed-radius" : "--compare") +
                                                        " (the fixed radius rv is a CSC baseline; the "
                                                        "Dubins-airplane path flies the vehicle's own radii)");
            }
            if (auto it = words.values.find("--wind"); it != words.values.end())
            {
                const std::vector<double> w = parseNumberList(it->second, 3, "--wind", "WX,WY,WZ");
                result.wind = Eigen::Vector3d(w[0], w[1], w[2]);
            }
            readMarginOptions(words, result);
        }
    }  // namespace

    void readMarginOptions(const OptionWords &words, PlanArguments &result)
    {
        if (words.values.count("--clearance"))
        {
            double c = 0.0;
            numberOption(words, "--clearance", c, [](double v) { return v >= 0.0 && v <= maxClearance; },
                         "must be from 0 to " + significantText(maxClearance) + " m");
            result.clearance = c;
        }
        if (words.values.count("--load-margin"))
        {
            double d = 0.0;
            numberOption(words, "--load-margin", d, [](double v) { return v >= 0.0 && v < 1.0; },
                         "must be at least 0 and below 1 (the load factor planned with is eta minus it)");
            result.loadMargin = d;
        }
    }

    void checkSpacing(double spacing, double length)
    {
        const double samples = length / spacing;
        if (!(samples > static_cast<double>(maxSamples)))
            return;
        double least = roundUpTwoDigits(length / static_cast<double>(maxSamples));
        while (length / least > static_cast<double>(maxSamples))
            least = std::nextafter(least, HUGE_VAL);
        char text[256];
        std::snprintf(text, sizeof text, "%g samples over %.1f m, at most %zu; use a spacing of at least %g m",
                      samples, length, maxSamples, least);
        throw ArgumentError("--spacing " + significantText(spacing), text);
    }

    PlanArguments parsePlanArguments(const std::vector<std::string> &args)
    {
        PlanArguments result;
        if (helpRequested(args))
        {
            result.help = true;
            return result;
        }
        const OptionWords words = splitOptions(args, flagOptions(), valuedOptions(), true);
        readFileAndFlags(words, result);
        readValues(words, result);
        return result;
    }

    std::string planUsage()
    {
        // the names, wrapped to 80 columns under the text of the option
        std::string planners;
        std::size_t column = 31;  // after "one of: "
        for (const std::string &n : availablePlanners())
        {
            if (!planners.empty())
            {
                const bool wrap = column + 2 + n.size() > 80;
                planners += wrap ? ",\n                       " : ", ";
                column = wrap ? 23 : column + 2;
            }
            planners += n;
            column += n.size();
        }
        if (planners.empty())
            planners = "none: built without OMPL";
        const MissionPlannerOptions d;
        std::ostringstream o;
        o << "Usage: csc3d plan MISSION.yaml [options]\n"
             "\n"
             "Plans a path through the waypoints of a mission file (vehicle, buildings and\n"
             "waypoints; see docs/mission.md). For each pair of consecutive waypoints, the\n"
             "first of these that clears every obstacle: the shortest CSC variant, the other\n"
             "variants in order of length, the smallest wider turn k r(psi) (k > 1), and a\n"
             "sampling planner in the CSC state space. Prints one line per segment: method,\n"
             "variant, k, radii, length and compute time.\n"
             "\n"
             "Radius model (default: r(psi) of each arc's plane, the vehicle's own):\n"
             "  --fixed-radius       plan with rv, the vertical-plane radius, in every plane\n"
             "                       (the conventional, fixed-radius path)\n"
             "  --compare            plan with both and print the lengths side by side with\n"
             "                       the saving of the variable-radius path in %\n"
             "\n"
             "Fallbacks:\n"
             "  --max-scale K        largest turn-radius scale tried (default "
          << d.maxScale << "; 1: none; at most " << maxMaxScale
          << ")\n"
             "  --planner NAME       the sampling planner (default "
          << d.planner << ")\n                       one of: " << planners
          << "\n"
             "  --time-limit S       seconds per planner run (default "
          << d.plannerTimeLimit << "; at most " << maxTimeLimit
          << ")\n"
             "  --no-planner         stop after the wider turn\n"
             "  --family NAME        the paths: csc (default, the paper's), dubins-airplane\n"
             "                       or shortest-flyable (the shorter of the two); the\n"
             "                       others keep a pitch bound of "
          << radToDeg(d.plannerMaxPitch)
          << " deg (docs/mission.md)\n"
             "  --seed N             seed of the planner's random numbers (default 1)\n"
             "  --clearance M        keep M metres beyond every safety margin, above the floor\n"
             "                       and inside the bounds, for the tracking error (default 0;\n"
             "                       at most "
          << maxClearance
          << ")\n"
             "  --load-margin D      plan with the load factor eta - D, wider turns that leave\n"
             "                       the guidance authority (default 0)\n"
             "  --wind WX,WY,WZ      plan for a steady wind in m/s, slower than the airspeed,\n"
             "                       in place of the mission's own (wind:): the minimum-time\n"
             "                       paths flown relative to the air (docs/wind.md); the\n"
             "                       planner fallback plans in still air and is not run\n"
             "\n"
             "Output:\n"
             "  --json               print one JSON object instead of the tables\n"
             "  --csv FILE           write points s,x,y,z,tx,ty,tz,segment,piece along the\n"
             "                       path to FILE\n"
             "  --spacing M          spacing of those points in m (default 1); refused when\n"
             "                       the planned length / M exceeds "
          << maxSamples
          << "\n"
             "  --plot FILE.png      draw the mission with gnuplot: a 3D view, a top and a\n"
             "                       side view; with --compare the fixed-radius path beside\n"
          << exportUsage()
          << "  -h, --help           show this help and exit\n"
             "\n"
             "The JSON object: {\"mission\", \"vehicle\", \"radius_model\", \"segments\": [{\"segment\",\n"
             "\"from\", \"to\", \"method\", \"variant\", \"k\", \"length\", \"time_ms\", \"separation\",\n"
             "\"closer_than_4rv\", \"max_pitch_deg\", \"planner\", \"flags\", \"attempts\", \"failure\",\n"
             "\"pieces\"}], \"total_length\", \"total_time_ms\", \"ok\", \"failures\"}; with --compare\n"
             "also \"compare\" (the fixed-radius report) and \"saving_percent\". Each piece is a\n"
             "CSC path as 'csc3d solve --json' writes it, with \"start\" and \"goal\" as\n"
             "[x, y, z, vx, vy, vz]: enough to rebuild it. Also \"family\", \"max_pitch_deg\"\n"
             "and \"unflyable\" on the report, \"family\" and \"flyability\" on each segment\n"
             "and \"family\" on each piece (a Dubins-airplane piece has its \"word\" and\n"
             "\"pieces\").\n"
             "\n"
             "A progress line goes to stderr when a planner runs for more than a second.\n"
             "\n"
             "Exit status: 0 when every segment was planned, 3 when some segment has no path\n"
             "(the report names it and says why), 2 on a bad command line or mission file,\n"
             "1 when the picture cannot be drawn or on an internal error.\n";
        return o.str();
    }

    void checkOutputFile(const std::string &file, const char *option)
    {
        std::error_code ec;
        const std::filesystem::path parent = std::filesystem::absolute(file, ec).parent_path();
        if (ec || !std::filesystem::is_directory(parent, ec) || std::filesystem::is_directory(file, ec))
            throw ArgumentError(option, "cannot write '" + file + "'");
    }

    PlannedMission planMission(const PlanArguments &arguments, const Mission &mission)
    {
        setPlannerSeed(arguments.seed);
        if (arguments.wind)
        {
            try
            {
                checkWind(*arguments.wind, mission.vehicle.airspeed());
            }
            catch (const std::invalid_argument &e)
            {
                throw ArgumentError("--wind", e.what());
            }
        }
        MissionPlannerOptions options = arguments.plannerOptions();
        if (!(mission.vehicle.loadFactor() - options.loadMargin > 1.0))
            throw ArgumentError("--load-margin", "leaves a load factor of " +
                                                     significantText(mission.vehicle.loadFactor() - options.loadMargin, 5) +
                                                     ", not above 1");
        options.progress = [](const std::string &message) { std::cerr << "csc3d: " << message << std::endl; };
        PlannedMission planned;
        planned.report = MissionPlanner(mission, options).plan(mission);
        if (arguments.compare)
        {
            MissionPlannerOptions f = options;
            f.radii = RadiusModel::Kind::Fixed;
            planned.fixedReport = MissionPlanner(mission, f).plan(mission);
        }
        return planned;
    }

    int runPlan(const PlanArguments &arguments, const Mission &mission, std::ostream &out)
    {
        // Fail before planning when an output cannot be made.
        if (arguments.plot && findGnuplot().empty())
            throw ArgumentError("--plot", gnuplotInstallHint());
        if (arguments.csv)  // the file itself is opened after planning, once its size is known to be bounded
            checkOutputFile(*arguments.csv, "--csv");
        checkExportFiles(arguments.exports);

        const PlannedMission planned = planMission(arguments, mission);
        const MissionReport &report = planned.report;
        const MissionReport &fixedReport = planned.fixedReport;

        std::ofstream csv;
        if (arguments.csv)
        {
            checkSpacing(arguments.spacing, report.totalLength);
            csv.open(*arguments.csv);
            if (!csv)
                throw ArgumentError("--csv", "cannot write '" + *arguments.csv + "'");
        }

        if (arguments.json)
        {
            nlohmann::json j;
            j["mission"] = arguments.mission;
            j["vehicle"] = vehicleJson(mission.vehicle);
            const nlohmann::json r = reportJson(report);
            for (auto it = r.begin(); it != r.end(); ++it)
                j[it.key()] = it.value();
            if (arguments.compare)
            {
                j["compare"] = reportJson(fixedReport);
                double v = 0.0, f = 0.0;
                bool all = true;
                for (std::size_t i = 0; i < report.segments.size(); ++i)
                {
                    all = all && report.segments[i].ok() && fixedReport.segments[i].ok();
                    v += report.segments[i].length;
                    f += fixedReport.segments[i].length;
                }
                j["saving_percent"] = all ? jsonNumber(savingPercent(v, f)) : nlohmann::json(nullptr);
            }
            out << j.dump(2) << '\n';
        }
        else
        {
            printHeader(out, arguments, mission);
            printReport(out, report);
            if (arguments.compare)
            {
                printReport(out, fixedReport);
                out << "\nvariable radius r(psi) against fixed radius rv:\n";
                printComparisonTable(out, report, fixedReport);
            }
        }

        if (arguments.csv)
        {
            writeSamplesCsv(csv, report, arguments.spacing);
            csv.close();
            if (!csv)
                throw ArgumentError("--csv", "error writing '" + *arguments.csv + "'");
        }

        if (arguments.exports.any())
        {
            if (report.ok())
                writeExports(arguments.exports, report, mission);
            else
                std::cerr << "csc3d: the mission has segments that were not planned: nothing is exported" << std::endl;
        }

        int status = report.ok() && (!arguments.compare || fixedReport.ok()) ? 0 : 3;
        if (arguments.plot)
        {
            PlotOptions p;
            std::ostringstream title;
            title << mission.file << ": " << std::fixed << std::setprecision(1) << report.totalLength << " m ("
                  << report.radiusModelName() << ")";
            if (arguments.compare)
                title << " against " << fixedReport.totalLength << " m (fixed rv)";
            p.title = title.str();
            if (arguments.compare)
                p.compare = &fixedReport;
            try
            {
                plotMission(mission.world, mission.waypoints, report, *arguments.plot, p);
            }
            catch (const PlotError &e)
            {
                std::cerr << "csc3d: --plot: " << e.what() << std::endl;
                status = 1;
            }
        }
        return status;
    }

    int planCommand(const std::vector<std::string> &args, std::ostream &out)
    {
        const PlanArguments arguments = parsePlanArguments(args);
        if (arguments.help)
        {
            out << planUsage();
            return 0;
        }
        return runPlan(arguments, loadMission(arguments.mission), out);
    }

    Mission loadMission(const std::string &file)
    {
        Mission mission;
        try
        {
            mission = Mission::load(file);
        }
        catch (const MissionError &e)
        {
            throw ArgumentError(e.location(), e.message());
        }
        for (const SkippedFootprint &f : mission.skippedFootprints)
            std::cerr << "csc3d: " << f.file << ": " << f.reason << ": skipped (invalid: skip)" << std::endl;
        return mission;
    }
}  // namespace csc3d::cli
