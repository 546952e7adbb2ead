// csc3d: the command-line program. Dispatches on the subcommand; see Arguments.h for the
// options, Solve.h for "solve", Plan.h for "plan" and Fly.h for "fly".

#include "Arguments.h"
#include "Fly.h"
#include "Plan.h"
#include "Solve.h"

#include <exception>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#ifndef CSC3D_VERSION
#define CSC3D_VERSION "unknown"
#endif

namespace
{
    /** A subcommand: its name, what it does and what runs it (writing its output to the
        stream). */
    struct Subcommand
    {
        csc3d::cli::CommandSummary line;
        int (*run)(const std::vector<std::string> &args, std::ostream &out);
    };

    const Subcommand subcommands[] = {
        {{"solve", "the four CSC paths between two configurations"}, &csc3d::cli::solveCommand},
        {{"plan", "a collision-free path through the waypoints of a mission file"}, &csc3d::cli::planCommand},
        {{"fly", "plan a mission, fly it with a point-mass model and report how well"}, &csc3d::cli::flyCommand},
    };

    /** The program's usage, listing the subcommands. */
    std::string usage()
    {
        std::vector<csc3d::cli::CommandSummary> lines;
        for (const Subcommand &s : subcommands)
            lines.push_back(s.line);
        return csc3d::cli::programUsage(lines);
    }

    /** Makes \e text safe to print as (part of) one line: control characters become '?'. */
    std::string oneLine(std::string text)
    {
        for (char &c : text)
            if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
                c = '?';
        return text;
    }

    /** Runs the program; output goes to \e out, which is written to stdout only on success so
        that nothing reaches stdout when the command line is bad. */
    int run(const std::vector<std::string> &args, std::ostream &out)
    {
        if (args.empty())
            throw csc3d::cli::ArgumentError("command", "missing (try 'csc3d --help')");
        const std::string &first = args[0];
        if (first == "--help" || first == "-h" || first == "help")
        {
            out << usage();
            return 0;
        }
        if (first == "--version")
        {
            out << "csc3d " << CSC3D_VERSION << '\n';
            return 0;
        }
        for (const Subcommand &s : subcommands)
            if (first == s.line.name)
                return s.run(std::vector<std::string>(args.begin() + 1, args.end()), out);
        if (!first.empty() && first[0] == '-')
            throw csc3d::cli::ArgumentError(first, "unknown option (try 'csc3d --help')");
        throw csc3d::cli::ArgumentError(first, "unknown subcommand (try 'csc3d --help')");
    }
}  // namespace

int main(int argc, char **argv)
{
    const std::vector<std::string> args(argv + (argc > 0 ? 1 : 0), argv + argc);
    std::ostringstream out;
    int status = 0;
    try
    {
        status = run(args, out);
    }
    catch (const csc3d::cli::ArgumentError &e)
    {
        std::cerr << "csc3d: " << oneLine(e.argument()) << ": " << oneLine(e.message()) << std::endl;
        return 2;
    }
    catch (const std::exception &e)
    {
        std::cerr << "csc3d: internal error: " << oneLine(e.what()) << std::endl;
        return 1;
    }
    catch (...)
    {
        std::cerr << "csc3d: internal error" << std::endl;
        return 1;
    }
    std::cout << out.str();
    std::cout.flush();
    if (!std::cout)
    {
        std::cerr << "csc3d: error writing the output" << std::endl;
        return 1;
    }
    return status;
}
