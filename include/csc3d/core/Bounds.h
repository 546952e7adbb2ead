#ifndef CSC3D_CORE_BOUNDS_H
#define CSC3D_CORE_BOUNDS_H

/** \file
    \brief The bounds of the core's inputs: the points one call may sample along a path, and
    the separation and coordinates the solvers' tolerances serve. Each is checked at the edge,
    before any allocation, and refused with a std::invalid_argument that names the argument and
    the bound (docs/guarantees.md, "Bounds"). Part of csc3d::core. */

#include "csc3d/core/Configuration.h"

#include <cstddef>
#include <string>
#include <string_view>

namespace csc3d
{
    /** \brief The bounds of the path interfaces (docs/guarantees.md lists them with the
        measurements behind the solver's two). */
    struct PathBounds
    {
        /** \brief The most points one call returns or writes along a path or a mission: a
            sample count, or a length over a spacing (the ends of the pieces on top). One point
            is 48 bytes in memory and about 150 in a CSV line, so 48 MB or 150 MB at most. */
        static constexpr std::size_t maxSamples = 1000000;
        /** \brief The most points a flyability check takes at its spacing (480 MB): the
            default spacing of 0.5 m over the longest path of maxSeparation with its turns. */
        static constexpr std::size_t maxCheckedSamples = 10000000;
        /** \brief The largest separation |goal - start| the solvers take, metres. Within it
            every solver's closure tolerance (1e-13 of the separation) stays above the
            rounding of the positions it closes on (docs/guarantees.md, "Bounds"). */
        static constexpr double maxSeparation = 500000.0;
        /** \brief The largest magnitude of a coordinate of a position the solvers take,
            metres: UTM and Earth-centred coordinates fit, and a double there rounds to 1.5e-8 m. */
        static constexpr double maxCoordinate = 100000000.0;
    };

    /** \brief Checks that \e points (a count, or a length over a spacing: a double, so that
        an overflowing count is caught) is at most PathBounds::maxSamples.
        \throws std::invalid_argument "<argument> = <value> gives <points> points, more than
        the PathBounds::maxSamples = 1000000 one call returns" (\e value as the caller states it). */
    void checkSampleCount(double points, const std::string &argument, const std::string &value);

    /** \brief Checks a spacing of points along \e length metres: positive and finite, and
        length / spacing at most PathBounds::maxSamples.
        \throws std::invalid_argument naming \e argument, the spacing and the bound. */
    void checkSpacing(double spacing, double length, const std::string &argument);

    /** \brief Checks that a pair is within what the solvers serve: every coordinate within
        PathBounds::maxCoordinate of 0 and |goal - start| at most PathBounds::maxSeparation.
        Every solver calls it first (CSCSolver::solve(), solveShortest(), ScaledPairSolver,
        solveDubinsAirplane(), so solveFlyable()); values that are not finite pass, for the
        solvers report those as a status (CSCStatus::Degenerate, DubinsAirplaneStatus::InvalidInput).
        \throws std::invalid_argument "<what>: start and goal are 1e+300 m apart, more than the
        PathBounds::maxSeparation = 500000 m the solvers serve" (or the coordinate's; no
        "<what>: " when \e what is empty). The same object as both ends checks its position. */
    void checkPairInRange(const Configuration &start, const Configuration &goal, std::string_view what);
}  // namespace csc3d

#endif
