#ifndef CSC3D_PATH_CHECK_H
#define CSC3D_PATH_CHECK_H

#include <limits>
#include <string>

namespace csc3d
{
    /** \brief The answer of a whole-path validity check (collision, ground, bounds). */
    struct PathCheckResult
    {
        /** \brief True when no point of the path is invalid. */
        bool valid{true};
        /** \brief Arc length of the first invalid point (infinity when valid). */
        double firstInvalidLength{std::numeric_limits<double>::infinity()};
        /** \brief Piece holding that point: 0 first arc, 1 straight, 2 second arc; -1 when valid. */
        int piece{-1};
        /** \brief What the path hits: an obstacle's name, "ground", "min_altitude" or "bounds". */
        std::string obstacle;
    };
}  // namespace csc3d

#endif
