#include "Solve.h"

#include "Json.h"
#include "Limits.h"
#include "Text.h"

#include "csc3d/core/Bounds.h"
#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/Flyability.h"
#include "csc3d/core/PathFamily.h"

#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

namespace csc3d::cli
{
    namespace
    {
        const std::set<std::string> &valuedOptions()
        {
            static const std::set<std::string> names{"--start",        "--goal",  "--airspeed", "--load-factor",
                                                     "--gravity",      "--fixed-radius", "--radii", "--samples",
                                                     "--family",       "--wind"};
            return names;
        }
        /** After the table: the CSV of --samples, or why there are none. */
        void printSamplesAfterTable(std::ostream &out, const SolveArguments &arguments, bool ok,
                                    const std::vector<PathPoint> &samples, const char *none)
        {
            if (!arguments.samples)
                return;
            out << '\n';
            if (ok)
                printSamplesCsv(out, samples);
            else
                out << "samples: none (" << none << ")\n";
        }

        /** "csc3d solve --family NAME" for a family other than csc: the path solveFlyable()
            finds within the default pitch bound, and its flyability check. */
        int runFlyable(const SolveArguments &arguments, std::ostream &out)
        {
            const FlyableOptions options;
            const FlyablePath path = solveFlyable(arguments.vehicle, arguments.radiusModel(), arguments.start,
                                                  arguments.goal, arguments.family, options);
            FlyabilityOptions check;
            check.maxPitch = options.maxPitch;
            const FlyabilityReport flyability =
                path.ok() ? checkFlyability(arguments.vehicle, path, check) : FlyabilityReport{FlyabilityViolation::BadInput};
            std::vector<PathPoint> samples;
            if (arguments.samples && path.ok())
                samples = evenlySpacedSamples([&path](double s) { return path.sample(s); }, path.length(),
                                              *arguments.samples);
            if (arguments.json)
            {
                out << flyableSolveJson(arguments, options.maxPitch, path, flyability,
                                        arguments.samples ? &samples : nullptr)
                           .dump(2)
                    << '\n';
                return 0;
            }
            printFlyableReport(out, arguments, options.maxPitch, path, flyability);
            printSamplesAfterTable(out, arguments, path.ok(), samples, "no path");
            return 0;
        }

        /** "csc3d solve --wind W": the minimum-time path of the family in the wind, its air
            path's report and flyability check, then the wind's figures. */
        int runInWind(const SolveArguments &arguments, std::ostream &out)
        {
            WindOptions options;
            options.directions = arguments.directions;
            if (arguments.family == PathFamily::CSC)
                options.flyable.maxPitch = halfPi;
            const WindPath path = solveFlyableInWind(arguments.vehicle, arguments.radiusModel(), arguments.start,
                                                     arguments.goal, arguments.family, *arguments.wind, options);
            FlyabilityOptions check;
            check.maxPitch = options.flyable.maxPitch;
            const FlyabilityReport flyability = path.ok() ? checkFlyability(arguments.vehicle, path.air, check)
                                                          : FlyabilityReport{FlyabilityViolation::BadInput};
            std::vector<PathPoint> samples;
            if (arguments.samples && path.ok())
                samples = evenlySpacedSamples([&path](double s) { return path.sample(s); }, path.airLength(),
                                              *arguments.samples);
            if (arguments.json)
            {
                nlohmann::json j = flyableSolveJson(arguments, options.flyable.maxPitch, path.air, flyability,
                                                    arguments.samples ? &samples : nullptr);
                j["wind"] = windPathJson(path, arguments.directions);
                out << j.dump(2) << '\n';
                return 0;
            }
            printFlyableReport(out, arguments, options.flyable.maxPitch, path.air, flyability);
            printWindReport(out, arguments, path);
            printSamplesAfterTable(out, arguments, path.ok(), samples, windStatusName(path.status));
            return 0;
        }

        /** The vehicle of --airspeed, --load-factor and --gravity (the defaults of the others). */
        Vehicle parseVehicle(std::map<std::string, std::string> &values)
        {
            const Vehicle defaults;
            double airspeed = defaults.airspeed();
            double loadFactor = defaults.loadFactor();
            double gravity = defaults.gravity();
            if (auto it = values.find("--airspeed"); it != values.end())
                airspeed = parseNumber(it->second, it->first);
            if (auto it = values.find("--load-factor"); it != values.end())
                loadFactor = parseNumber(it->second, it->first);
            if (auto it = values.find("--gravity"); it != values.end())
                gravity = parseNumber(it->second, it->first);
            // The vehicle checks its values; try each one beside the defaults of the others so
            // that the error names the option at fault.
            const std::pair<const char *, Vehicle (*)(double, const Vehicle &)> checks[] = {
                {"--airspeed", [](double v, const Vehicle &d) { return Vehicle(v, d.loadFactor(), d.gravity()); }},
                {"--load-factor", [](double v, const Vehicle &d) { return Vehicle(d.airspeed(), v, d.gravity()); }},
                {"--gravity", [](double v, const Vehicle &d) { return Vehicle(d.airspeed(), d.loadFactor(), v); }}};
            const double given[] = {airspeed, loadFactor, gravity};
            for (int k = 0; k < 3; ++k)
            {
                try
                {
                    (void)checks[k].second(given[k], defaults);
                }
                catch (const std::invalid_argument &e)
                {
                    throw ArgumentError(checks[k].first, coreMessage(e));
                }
            }
            try
            {
                return Vehicle(airspeed, loadFactor, gravity);
            }
            catch (const std::invalid_argument &e)
            {
                throw ArgumentError("--airspeed/--load-factor/--gravity", coreMessage(e));
            }
        }

        /** --fixed-radius or --radii into \e result, checked. */
        void parseRadiusModel(std::map<std::string, std::string> &values, SolveArguments &result)
        {
            if (auto it = values.find("--fixed-radius"); it != values.end())
            {
                result.radiusChoice = RadiusModel::Kind::Fixed;
                result.fixedRadius = parseNumber(it->second, it->first);
            }
            if (auto it = values.find("--radii"); it != values.end())
            {
                const std::vector<double> r = parseNumberList(it->second, 2, it->first, "R1,R2");
                result.radiusChoice = RadiusModel::Kind::Given;
                result.radii = {{r[0], r[1]}};
            }
            try
            {
                (void)result.radiusModel();
            }
            catch (const std::invalid_argument &e)
            {
                const char *name = result.radiusChoice == RadiusModel::Kind::Fixed   ? "--fixed-radius"
                                   : result.radiusChoice == RadiusModel::Kind::Given ? "--radii"
                                                                                : "--airspeed/--load-factor/--gravity";
                throw ArgumentError(name, coreMessage(e));
            }
        }
    }  // namespace

    RadiusModel SolveArguments::radiusModel() const
    {
        switch (radiusChoice)
        {
            case RadiusModel::Kind::Fixed:
                return RadiusModel::fixed(fixedRadius);
            case RadiusModel::Kind::Given:
                return RadiusModel::given(radii[0], radii[1]);
            case RadiusModel::Kind::PlaneDependent:
                break;
        }
        return RadiusModel::planeDependent(vehicle);
    }

    SolveArguments parseSolveArguments(const std::vector<std::string> &args)
    {
        SolveArguments result;
        if (helpRequested(args))
        {
            result.help = true;
            return result;
        }

        // Pass 1: split into options and values.
        OptionWords words = splitOptions(args, {"--json", "--heading"}, valuedOptions(), false);
        std::map<std::string, std::string> &values = words.values;
        result.json = words.flags.count("--json") != 0;

        // Pass 2: required options and exclusive ones.
        if (values.count("--start") == 0)
            throw ArgumentError("--start", "required option is missing");
        if (values.count("--goal") == 0)
            throw ArgumentError("--goal", "required option is missing");
        if (values.count("--fixed-radius") != 0 && values.count("--radii") != 0)
            throw ArgumentError("--fixed-radius", "cannot be combined with --radii");

        // Pass 3: the values.
        result.start = parseConfiguration(values["--start"], "--start");
        result.goal = parseConfiguration(values["--goal"], "--goal");
        const std::pair<const char *, std::pair<const Configuration *, const Configuration *>> ranges[] = {
            {"--start", {&result.start, &result.start}},
            {"--goal", {&result.goal, &result.goal}},
            {"--goal", {&result.start, &result.goal}}};
        for (const auto &[option, pair] : ranges)
        {
            try
            {
                checkPairInRange(*pair.first, *pair.second, "");
            }
            catch (const std::invalid_argument &e)
            {
                throw ArgumentError(option, coreMessage(e));
            }
        }

        result.vehicle = parseVehicle(values);
        parseRadiusModel(values, result);

        if (auto it = values.find("--samples"); it != values.end())
            result.samples = parseSampleCount(it->second, it->first);
        if (auto it = values.find("--family"); it != values.end())
        {
            result.family = parseFamily(it->second);
            if (result.family != PathFamily::CSC && result.radiusChoice != RadiusModel::Kind::PlaneDependent)
                throw ArgumentError("--family", std::string(pathFamilyName(result.family)) + " cannot be combined with " +
                                                    (result.radiusChoice == RadiusModel::Kind::Fixed ? "--fixed-radius"
                                                                                                     : "--radii") +
                                                    " (the Dubins-airplane path flies the vehicle's own radii)");
        }
        if (auto it = values.find("--wind"); it != values.end())
        {
            const std::vector<double> w = parseNumberList(it->second, 3, it->first, "WX,WY,WZ");
            result.wind = Eigen::Vector3d(w[0], w[1], w[2]);
            try
            {
                checkWind(*result.wind, result.vehicle.airspeed());
            }
            catch (const std::invalid_argument &e)
            {
                throw ArgumentError("--wind", coreMessage(e));
            }
        }
        if (words.flags.count("--heading") != 0)
        {
            if (!result.wind)
                throw ArgumentError("--heading", "only with --wind (in still air a heading is the course)");
            result.directions = DirectionKind::AirHeading;
        }
        return result;
    }

    std::string solveUsage()
    {
        return "Usage: csc3d solve --start X,Y,Z,VX,VY,VZ --goal X,Y,Z,VX,VY,VZ [options]\n"
               "\n"
               "Solves the four variable-radius 3D CSC paths (short-short, short-long,\n"
               "long-short, long-long) from the start configuration to the goal and prints\n"
               "them, the shortest valid one marked with '*'.\n"
               "\n"
               "Configurations (positions in m; directions need not be unit vectors):\n"
               "  --start X,Y,Z,VX,VY,VZ   start position and direction of flight (required)\n"
               "  --goal X,Y,Z,VX,VY,VZ    goal position and direction of flight (required)\n"
               "\n"
               "Vehicle:\n"
               "  --airspeed VA            airspeed in m/s, > 0 (default 15)\n"
               "  --load-factor ETA        maximum load factor, > 1 (default 1.2002)\n"
               "  --gravity G              gravity in m/s^2, > 0 (default 9.81)\n"
               "\n"
               "Radius model (default: plane-dependent, r(psi) of the vehicle in each arc's plane):\n"
               "  --fixed-radius R         one radius R in every plane (R = rv is the flyable\n"
               "                           conventional path)\n"
               "  --radii R1,R2            radius R1 for the first arc and R2 for the second\n"
               "\n"
               "Path family (default csc: the four variants above):\n"
               "  --family NAME            dubins-airplane: the Dubins-airplane path of the\n"
               "                           vehicle; shortest-flyable: the shorter of that and\n"
               "                           the shortest CSC variant, both within a pitch bound\n"
               "                           of 60 deg; prints the path, its pieces and its\n"
               "                           flyability check (\"path\", \"flyability\" in JSON)\n"
               "\n"
               "Wind (docs/wind.md):\n"
               "  --wind WX,WY,WZ          a steady wind in m/s, slower than the airspeed: the\n"
               "                           minimum-time path of the family (the csc family\n"
               "                           without a pitch bound), flown relative to the air\n"
               "                           and carried by the wind; prints the air path, the\n"
               "                           flight time, the air and ground lengths and the crab\n"
               "                           angles (\"wind\" in JSON); --samples are on the ground\n"
               "  --heading                the directions are air headings, not ground courses\n"
               "\n"
               "Output:\n"
               "  --samples N              also give N evenly spaced points x,y,z,tx,ty,tz along\n"
               "                           the shortest valid path, 2 <= N <= " +
               std::to_string(maxSamples) +
               " (CSV after\n"
               "                           the table, or \"samples\" in the JSON)\n"
               "  --json                   print one JSON object instead of the table\n"
               "  -h, --help               show this help and exit\n"
               "\n"
               "Options take their value as the next word or after '=' (--start=0,0,0,1,0,0).\n"
               "\n"
               "The JSON object has the keys \"vehicle\" {airspeed, load_factor, gravity, rh, rv},\n"
               "\"radius_model\", \"start\", \"goal\", \"separation\", \"existence_assured\",\n"
               "\"variants\" (four objects: variant, arcs, status, length, r1, r2, theta1, theta2\n"
               "in radians, straight, direction, tangent_points, centres, residual, iterations),\n"
               "\"shortest\" (index of the shortest valid variant, or null) and, with --samples,\n"
               "\"samples\". Numbers are written at full precision; a value that is not finite\n"
               "(e.g. the length of a variant with no path) is written as null.\n"
               "\n"
               "Exit status: 0 when solved (also when no variant has a path; see the status),\n"
               "2 on a bad command line, 1 on an internal error.\n";
    }
    int runSolve(const SolveArguments &arguments, std::ostream &out)
    {
        if (arguments.wind)
            return runInWind(arguments, out);
        if (arguments.family != PathFamily::CSC)
            return runFlyable(arguments, out);
        const RadiusModel model = arguments.radiusModel();
        const CSCSolver solver(model);
        const CSCSolution solution = solver.solve(arguments.start, arguments.goal);

        std::vector<PathPoint> samples;
        if (arguments.samples && solution.ok())
            samples = solution.shortest().samples(*arguments.samples);

        if (arguments.json)
        {
            const nlohmann::json j = solveJson(arguments, model, solution, arguments.samples ? &samples : nullptr);
            out << j.dump(2) << '\n';
            return 0;
        }
        printSolveTable(out, arguments, model, solution);
        printSamplesAfterTable(out, arguments, solution.ok(), samples, "no variant has a valid path");
        return 0;
    }

    int solveCommand(const std::vector<std::string> &args, std::ostream &out)
    {
        const SolveArguments arguments = parseSolveArguments(args);
        if (arguments.help)
        {
            out << solveUsage();
            return 0;
        }
        return runSolve(arguments, out);
    }
}  // namespace csc3d::cli
