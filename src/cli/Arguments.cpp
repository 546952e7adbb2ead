#include "Arguments.h"

#include "csc3d/core/Bounds.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <system_error>
#include <utility>

namespace csc3d::cli
{
    ArgumentError::ArgumentError(std::string argument, std::string message)
      : std::runtime_error(argument + ": " + message), argument_(std::move(argument)), message_(std::move(message))
    {
    }

    namespace
    {
        /** Quotes user text for an error message, shortening very long text. */
        std::string quoted(const std::string &text)
        {
            constexpr std::size_t maxShown = 40;
            if (text.size() <= maxShown)
                return "'" + text + "'";
            return "'" + text.substr(0, maxShown) + "...'";
        }

        /** Parses a strict decimal number; returns an empty string on success, else what is
            wrong with it (a phrase to follow the quoted text). */
        std::string numberProblem(const std::string &text, double &value)
        {
            if (text.empty())
                return "is empty";
            // Only the characters of a decimal floating-point literal: no blanks (strtod would
            // skip leading ones), no hexadecimal, no "nan"/"inf".
            for (char c : text)
            {
                const bool allowed = (c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.' || c == 'e' || c == 'E';
                if (!allowed)
                    return "is not a number";
            }
            const char *begin = text.c_str();
            char *end = nullptr;
            const double v = std::strtod(begin, &end);
            if (end == begin || end != begin + text.size())
                return "is not a number";
            if (!std::isfinite(v))
                return "is out of range";
            value = v;
            return {};
        }

        /** Passes on the message of a core std::invalid_argument as one line. */
        std::string coreMessage(const std::exception &e)
        {
            std::string m = e.what();
            for (char &c : m)
                if (c == '\n' || c == '\r')
                    c = ' ';
            return m.empty() ? std::string("invalid value") : m;
        }

        const std::set<std::string> &valuedOptions()
        {
            static const std::set<std::string> names{"--start",        "--goal",  "--airspeed", "--load-factor",
                                                     "--gravity",      "--fixed-radius", "--radii", "--samples",
                                                     "--family"};
            return names;
        }
    }  // namespace

    PathFamily parseFamily(const std::string &text)
    {
        try
        {
            return pathFamilyFromName(text);
        }
        catch (const std::invalid_argument &e)
        {
            throw ArgumentError("--family", e.what());
        }
    }

    double parseNumber(const std::string &text, const std::string &argument)
    {
        double value = 0.0;
        const std::string problem = numberProblem(text, value);
        if (!problem.empty())
            throw ArgumentError(argument, text.empty() ? std::string("value is empty") : quoted(text) + " " + problem);
        return value;
    }

    std::vector<double> parseNumberList(const std::string &text, std::size_t count, const std::string &argument,
                                        const std::string &what)
    {
        if (text.empty())
            throw ArgumentError(argument, "value is empty; expected " + what);
        std::vector<std::string> items;
        std::size_t from = 0;
        while (true)
        {
            const std::size_t comma = text.find(',', from);
            items.push_back(text.substr(from, comma == std::string::npos ? std::string::npos : comma - from));
            if (comma == std::string::npos)
                break;
            from = comma + 1;
        }
        std::vector<double> values;
        values.reserve(items.size());
        for (std::size_t i = 0; i < items.size(); ++i)
        {
            double v = 0.0;
            const std::string problem = numberProblem(items[i], v);
            if (!problem.empty())
            {
                std::string msg = "number " + std::to_string(i + 1);
                if (!items[i].empty())
                    msg += " (" + quoted(items[i]) + ")";
                throw ArgumentError(argument, msg + " " + problem + "; expected " + what);
            }
            values.push_back(v);
        }
        if (values.size() != count)
            throw ArgumentError(argument, "expected " + std::to_string(count) + " numbers " + what + ", got " +
                                              std::to_string(values.size()));
        return values;
    }

    Configuration parseConfiguration(const std::string &text, const std::string &argument)
    {
        const std::vector<double> v = parseNumberList(text, 6, argument, "X,Y,Z,VX,VY,VZ");
        try
        {
            return Configuration(Eigen::Vector3d(v[0], v[1], v[2]), Eigen::Vector3d(v[3], v[4], v[5]));
        }
        catch (const std::invalid_argument &e)
        {
            throw ArgumentError(argument, coreMessage(e));
        }
    }

    std::size_t parseSampleCount(const std::string &text, const std::string &argument)
    {
        if (text.empty())
            throw ArgumentError(argument, "value is empty; expected an integer N >= 2");
        for (char c : text)
            if (c < '0' || c > '9')
                throw ArgumentError(argument, quoted(text) + " is not an integer N >= 2");
        unsigned long long n = 0;
        const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
        if (ec == std::errc::result_out_of_range || n > maxSamples)
            throw ArgumentError(argument, "must be at most " + std::to_string(maxSamples));
        if (ec != std::errc() || ptr != text.data() + text.size())
            throw ArgumentError(argument, quoted(text) + " is not an integer N >= 2");
        if (n < 2)
            throw ArgumentError(argument, "must be at least 2, got " + text);
        return static_cast<std::size_t>(n);
    }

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

    bool helpRequested(const std::vector<std::string> &args)
    {
        for (const std::string &a : args)
            if (a == "--help" || a == "-h")
                return true;
        return false;
    }

    OptionWords splitOptions(const std::vector<std::string> &args, const std::set<std::string> &flags,
                             const std::set<std::string> &valued, bool allowPositional)
    {
        OptionWords words;
        for (std::size_t i = 0; i < args.size(); ++i)
        {
            const std::string &arg = args[i];
            if (arg.size() < 2 || arg[0] != '-')
            {
                if (!allowPositional)
                    throw ArgumentError(arg, "unexpected argument");
                words.positional.push_back(arg);
                continue;
            }
            if (arg.compare(0, 2, "--") != 0)
                throw ArgumentError(arg, "unknown option");
            std::string name = arg, value;
            bool inlineValue = false;
            if (const std::size_t eq = arg.find('='); eq != std::string::npos)
            {
                name = arg.substr(0, eq);
                value = arg.substr(eq + 1);
                inlineValue = true;
            }
            if (flags.count(name))
            {
                if (inlineValue)
                    throw ArgumentError(name, "takes no value");
                if (!words.flags.insert(name).second)
                    throw ArgumentError(name, "given more than once");
                continue;
            }
            if (!valued.count(name))
                throw ArgumentError(name, "unknown option");
            if (!inlineValue)
            {
                if (i + 1 >= args.size() || args[i + 1].compare(0, 2, "--") == 0)
                    throw ArgumentError(name, "missing value");
                value = args[++i];
            }
            if (words.values.count(name))
                throw ArgumentError(name, "given more than once");
            words.values[name] = value;
        }
        return words;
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
        OptionWords words = splitOptions(args, {"--json"}, valuedOptions(), false);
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
            result.vehicle = Vehicle(airspeed, loadFactor, gravity);
        }
        catch (const std::invalid_argument &e)
        {
            throw ArgumentError("--airspeed/--load-factor/--gravity", coreMessage(e));
        }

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
        return result;
    }

    std::string programUsage(const std::vector<CommandSummary> &commands)
    {
        std::string list;
        for (const CommandSummary &c : commands)
        {
            std::string name = c.name;
            name.resize(std::max<std::size_t>(name.size() + 1, 13), ' ');
            list += "  " + name + c.summary + "\n";
        }
        return "Usage: csc3d <command> [options]\n"
               "\n"
               "Variable-radius 3D CSC (arc-straight-arc) paths for fixed-wing MAVs.\n"
               "\n"
               "Commands:\n" +
               list +
               "\n"
               "Options:\n"
               "  -h, --help   show this help and exit\n"
               "  --version    show the version and exit\n"
               "\n"
               "Run 'csc3d <command> --help' for the options of a command.\n";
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
}  // namespace csc3d::cli
