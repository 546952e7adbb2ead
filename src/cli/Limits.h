#ifndef CSC3D_SRC_CLI_LIMITS_H
#define CSC3D_SRC_CLI_LIMITS_H

#include "csc3d/core/Bounds.h"

#include <cstddef>

// The bounds of the options of "csc3d solve" and "csc3d plan" that size the work or the
// output. A value above its bound is refused (exit status 2, one line naming the option and the
// bound) before any output file is opened. docs/guarantees.md lists them. The bounds of
// "csc3d fly" (rate, steps, wind) belong to the flight itself: csc3d::FlightBounds in
// include/csc3d/flight/Flight.h.
namespace csc3d::cli
{
    /** \brief The most points along a path that one run writes: the largest --samples of
        "csc3d solve", and the largest number of points that the --spacing of "csc3d plan"
        may give over the planned length (length / spacing). The library's own bound, so that
        what the command line takes the library takes too. */
    constexpr std::size_t maxSamples = PathBounds::maxSamples;

    /** \brief The largest --time-limit of "csc3d plan", in seconds per planner run. */
    constexpr double maxTimeLimit = 3600.0;

    /** \brief The largest --max-scale of "csc3d plan": the wider-turn scan over k from 1 in
        steps of 0.05 then takes at most 180 steps per segment. */
    constexpr double maxMaxScale = 10.0;

    /** \brief The largest --clearance of "csc3d plan" and "csc3d fly", metres: a tracking
        clearance is metres, not a second safety margin. */
    constexpr double maxClearance = 100.0;

}  // namespace csc3d::cli

#endif
