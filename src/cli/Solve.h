#ifndef CSC3D_SRC_CLI_SOLVE_H
#define CSC3D_SRC_CLI_SOLVE_H

#include "Arguments.h"

#include <ostream>
#include <string>
#include <vector>

namespace csc3d::cli
{
    /** \brief Runs "csc3d solve" with validated \e arguments: solves the four variants and
        writes the table (and CSV samples) or the JSON object to \e out.
        \returns the exit status, 0.
        \throws std::exception on an internal error. */
    int runSolve(const SolveArguments &arguments, std::ostream &out);

    /** \brief Parses \e args (the words after "solve") and runs the subcommand; "--help"
        prints solveUsage() to \e out.
        \returns the exit status, 0.
        \throws ArgumentError on a bad command line, other std::exception on an internal error. */
    int solveCommand(const std::vector<std::string> &args, std::ostream &out);
}  // namespace csc3d::cli

#endif
