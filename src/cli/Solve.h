#ifndef CSC3D_SRC_CLI_SOLVE_H
#define CSC3D_SRC_CLI_SOLVE_H

#include "Arguments.h"

#include "csc3d/core/Configuration.h"
#include "csc3d/core/PathFamily.h"
#include "csc3d/core/RadiusModel.h"
#include "csc3d/core/Vehicle.h"
#include "csc3d/core/Wind.h"

#include <array>
#include <cstddef>
#include <optional>

#include <ostream>
#include <string>
#include <vector>

namespace csc3d::cli
{
    /** \brief The parsed and validated arguments of "csc3d solve". */
    struct SolveArguments
    {
        /** \brief True when --help was given: print the usage of solve and nothing else. When
            set, the other fields are defaults and meaningless. */
        bool help{false};
        /** \brief --start, with the direction normalised. */
        Configuration start;
        /** \brief --goal, with the direction normalised. */
        Configuration goal;
        /** \brief The vehicle of --airspeed, --load-factor, --gravity. */
        Vehicle vehicle;
        /** \brief Which radius model was asked for: plane-dependent (the default),
            --fixed-radius (Fixed) or --radii (Given). */
        RadiusModel::Kind radiusChoice{RadiusModel::Kind::PlaneDependent};
        /** \brief The radius of --fixed-radius (meaningful for RadiusModel::Kind::Fixed). */
        double fixedRadius{0.0};
        /** \brief The radii of --radii (meaningful for RadiusModel::Kind::Given). */
        std::array<double, 2> radii{{0.0, 0.0}};
        /** \brief --samples N, if given. */
        std::optional<std::size_t> samples;
        /** \brief --json: print one JSON object instead of a table. */
        bool json{false};
        /** \brief --family NAME: csc (the default: the four variants), dubins-airplane or
            shortest-flyable (the path solveFlyable() finds). */
        PathFamily family{PathFamily::CSC};
        /** \brief --wind WX,WY,WZ, if given: the minimum-time path of the family in that
            steady wind (docs/wind.md). */
        std::optional<Eigen::Vector3d> wind;
        /** \brief --heading: the directions are air headings, not ground courses (with --wind). */
        DirectionKind directions{DirectionKind::GroundCourse};

        /** \brief The radius model these arguments ask for. Does not throw for arguments that
            parseSolveArguments() returned. */
        RadiusModel radiusModel() const;
    };

    /** \brief Parses the arguments of "csc3d solve" (those after the word "solve"). Options take
        their value either as the next word ("--start 0,0,0,1,0,0") or after '='
        ("--start=0,0,0,1,0,0"). "--help" or "-h" anywhere makes the result a help request.
        \throws ArgumentError naming the argument at fault: unknown option, missing value,
        repeated option, missing --start or --goal, malformed or wrong-length number list, zero
        direction, airspeed <= 0, load factor <= 1, gravity <= 0, both --fixed-radius and
        --radii, non-positive radius, bad --samples. */
    SolveArguments parseSolveArguments(const std::vector<std::string> &args);

    /** \brief The usage text of "csc3d solve" (for "csc3d solve --help"). */
    std::string solveUsage();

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
