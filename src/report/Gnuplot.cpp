// The gnuplot every picture of the reports is drawn with: finding it, running a script, and the
// pieces every script shares (Gnuplot.h).
#include "Gnuplot.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace csc3d
{
    namespace
    {
        /** Escapes \e text for a single-quoted shell word. */
        std::string shellQuoted(const std::string &text)
        {
            std::string q = "'";
            for (char c : text)
            {
                if (c == '\'')
                    q += "'\\''";
                else
                    q += c;
            }
            return q + "'";
        }
    }  // namespace

    namespace report_detail
    {
        std::string quoted(const std::string &text)
        {
            std::string q = "\"";
            for (char c : text)
            {
                if (c == '"' || c == '\\')
                    q += '\\';
                if (static_cast<unsigned char>(c) >= 0x20)
                    q += c;
            }
            return q + "\"";
        }

        void writeTerminal(std::ostream &o, const PlotOptions &options, const std::string &png)
        {
            o << "if (strstrt(GPVAL_TERMINALS, \"pngcairo\") > 0) {\n"
              << "  set terminal pngcairo size " << options.width << "," << options.height
              << " font \"Sans,10\" noenhanced\n"
              << "} else {\n"
              << "  set terminal png size " << options.width << "," << options.height << " noenhanced\n"
              << "}\n";
            o << "set output " << quoted(png) << "\n";
        }

        void datablock(std::ostream &o, const std::string &name, const std::string &data)
        {
            o << name << " << EOD\n" << data << "EOD\n";
        }
    }  // namespace report_detail

    std::string findGnuplot()
    {
        if (const char *env = std::getenv("CSC3D_GNUPLOT"); env && *env)
            return access(env, X_OK) == 0 ? std::string(env) : std::string();
        const char *path = std::getenv("PATH");
        if (!path)
            return std::string();
        std::string dirs = path;
        std::size_t from = 0;
        while (from <= dirs.size())
        {
            const std::size_t colon = dirs.find(':', from);
            std::string dir = dirs.substr(from, colon == std::string::npos ? std::string::npos : colon - from);
            if (dir.empty())
                dir = ".";
            const std::string candidate = dir + "/gnuplot";
            if (access(candidate.c_str(), X_OK) == 0)
                return candidate;
            if (colon == std::string::npos)
                break;
            from = colon + 1;
        }
        return std::string();
    }

    std::string gnuplotInstallHint()
    {
        return "gnuplot is not installed; install it with 'sudo apt-get install gnuplot-nox' (Debian/Ubuntu) "
               "or run scripts/install-deps.sh";
    }

    void runGnuplot(const std::string &script)
    {
        const std::string gnuplot = findGnuplot();
        if (gnuplot.empty())
            throw PlotError(gnuplotInstallHint());
        char scriptName[] = "/tmp/csc3d-plot-XXXXXX";
        const int fd = mkstemp(scriptName);
        if (fd < 0)
            throw PlotError("cannot create a temporary file for the gnuplot script");
        close(fd);
        const std::string errorName = std::string(scriptName) + ".err";
        {
            std::ofstream f(scriptName);
            f << script;
            if (!f)
            {
                std::remove(scriptName);
                throw PlotError(std::string("cannot write the gnuplot script to ") + scriptName);
            }
        }
        const std::string command =
            shellQuoted(gnuplot) + " " + shellQuoted(scriptName) + " </dev/null >/dev/null 2>" + shellQuoted(errorName);
        const int status = std::system(command.c_str());
        std::string errors;
        {
            std::ifstream e(errorName);
            std::ostringstream all;
            all << e.rdbuf();
            errors = all.str();
        }
        std::remove(scriptName);
        std::remove(errorName.c_str());
        if (status != 0)
        {
            while (!errors.empty() && (errors.back() == '\n' || errors.back() == ' '))
                errors.pop_back();
            throw PlotError("gnuplot failed" + (errors.empty() ? std::string() : ": " + errors));
        }
    }
}  // namespace csc3d
