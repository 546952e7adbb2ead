// Running a built program from a test (the csc3d program, in tests/cli and tests/mission): its
// exit status, standard output and standard error.
#ifndef CSC3D_TESTS_CLI_RUN_H
#define CSC3D_TESTS_CLI_RUN_H

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace csc3d_test
{
    /** What one run of a program produced. */
    struct CliRun
    {
        /** The exit status, -1 when the program did not exit normally or did not start. */
        int status{-1};
        /** Standard output. */
        std::string out;
        /** Standard error. */
        std::string err;
    };

    /** \e s quoted for the shell (between single quotes). */
    inline std::string shellQuote(const std::string &s)
    {
        std::string q = "'";
        for (char c : s)
            q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
        return q + "'";
    }

    /** Runs \e program with \e args, with \e env prepended to the command when it is not empty
        (e.g. "PATH=/x"); stdout through popen, stderr into a temporary file. A program that
        cannot be started is a test failure. */
    inline CliRun runProgram(const std::string &program, const std::vector<std::string> &args,
                             const std::string &env = "")
    {
        const std::string pattern = (std::filesystem::temp_directory_path() / "csc3d_cli_err_XXXXXX").string();
        std::vector<char> name(pattern.begin(), pattern.end());
        name.push_back('\0');
        const int fd = mkstemp(name.data());
        if (fd < 0)
        {
            ADD_FAILURE() << "mkstemp failed";
            return {};
        }
        close(fd);
        const std::string errPath(name.data());

        std::string command = env.empty() ? "" : env + " ";
        command += shellQuote(program);
        for (const std::string &a : args)
            command += " " + shellQuote(a);
        command += " 2>" + shellQuote(errPath);

        CliRun run;
        FILE *pipe = popen(command.c_str(), "r");
        if (!pipe)
        {
            ADD_FAILURE() << "popen failed: " << command;
            std::remove(errPath.c_str());
            return run;
        }
        char buffer[4096];
        std::size_t n;
        while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0)
            run.out.append(buffer, n);
        const int rc = pclose(pipe);
        run.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
        std::ifstream errFile(errPath);
        std::stringstream ss;
        ss << errFile.rdbuf();
        run.err = ss.str();
        std::remove(errPath.c_str());
        return run;
    }
}  // namespace csc3d_test

#endif
