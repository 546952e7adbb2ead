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

    /** Passes on the message of a core std::invalid_argument as one line. */
    std::string coreMessage(const std::exception &e)
    {
        std::string m = e.what();
        for (char &c : m)
            if (c == '\n' || c == '\r')
                c = ' ';
        return m.empty() ? std::string("invalid value") : m;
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

}  // namespace csc3d::cli
