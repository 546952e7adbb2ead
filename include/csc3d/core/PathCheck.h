#ifndef CSC3D_CORE_PATH_CHECK_H
#define CSC3D_CORE_PATH_CHECK_H

#include <limits>

namespace csc3d
{
    /** \brief What makes a point or a path invalid. */
    enum class HitKind
    {
        /** \brief Nothing: the point or path is valid. */
        None,
        /** \brief An obstacle of the world (its index is given beside the kind). */
        Obstacle,
        /** \brief The ground (z = 0), when no minimum altitude is set. */
        Ground,
        /** \brief The world's positive minimum altitude. */
        MinAltitude,
        /** \brief A face of the world's bounds (or a non-finite position). */
        Bounds,
        /** \brief The path was not solved (CSCPath::ok() is false). */
        UnsolvedPath,
        /** \brief The path has non-finite fields. */
        NonFinitePath
    };

    /** \brief The reserved word of \e kind as reports write it: "ground", "min_altitude",
        "bounds", "unsolved path", "non-finite path"; "obstacle" and "none" for the others
        (an obstacle is reported by its name, World::hitName()). */
    const char *hitKindName(HitKind kind);

    /** \brief What a point hits: the kind, and for HitKind::Obstacle the obstacle's index in
        World::obstacles(). */
    struct Hit
    {
        /** \brief The kind of hit (HitKind::None when the point is valid). */
        HitKind kind{HitKind::None};
        /** \brief Index of the obstacle hit in World::obstacles(); -1 unless kind is
            HitKind::Obstacle. */
        int obstacle{-1};

        /** \brief True when something is hit. */
        explicit operator bool() const { return kind != HitKind::None; }
    };

    /** \brief The answer of a whole-path validity check (collision, ground, bounds). */
    struct PathCheckResult
    {
        /** \brief True when no point of the path is invalid. */
        bool valid{true};
        /** \brief Arc length of the first invalid point (infinity when valid). */
        double firstInvalidLength{std::numeric_limits<double>::infinity()};
        /** \brief Piece holding that point: for a CSC path 0 first arc, 1 straight, 2 second
            arc; for a Dubins-airplane path the index of its piece; -1 when valid. */
        int piece{-1};
        /** \brief What the path hits first (HitKind::None when valid). */
        HitKind hit{HitKind::None};
        /** \brief Index of the obstacle hit in World::obstacles(); -1 unless hit is
            HitKind::Obstacle. */
        int obstacle{-1};
    };
}  // namespace csc3d

#endif
