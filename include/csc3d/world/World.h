#ifndef CSC3D_WORLD_WORLD_H
#define CSC3D_WORLD_WORLD_H

#include "csc3d/core/CSCPath.h"
#include "csc3d/core/DubinsAirplanePath.h"
#include "csc3d/core/Helix.h"
#include "csc3d/core/PathFamily.h"
#include "csc3d/core/PathCheck.h"
#include "csc3d/core/Wind.h"
#include "csc3d/core/WindPieces.h"
#include "csc3d/world/Obstacle.h"

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace csc3d
{
    /** \brief The world a vehicle flies in: the ground at z = 0 with an optional minimum
        altitude, optional axis-aligned workspace bounds, and vertical cylinders (buildings and
        plain cylinders) found through an FCL dynamic AABB tree broad phase (docs/method.md section 9).

        Validity, precisely. With tol = kTolerance (1e-9 m):
        - obstacles are closed and grown by tol: a point collides with an obstacle when
          Obstacle::contains(p, tol) holds, so touching a cylinder counts as a collision;
        - the floor, max(0, minAltitude()), and the bounds are closed sets checked with a slack
          of tol: a point is valid when z >= floor - tol and it lies in the bounds grown by tol
          (so that a waypoint placed exactly on the floor or on a face of the bounds is valid
          despite rounding).

        isStateValid() and checkPath() apply the same rule; checkPath() tests every point of a
        CSC path, not samples (see PathCollisionChecker.h for how). Queries are const and
        thread-safe; adding obstacles is not safe concurrently with queries. A copy shares the
        obstacles and their broad phase with the original until either adds an obstacle, so
        copying a world of a million obstacles costs nothing. */
    class World
    {
    public:
        /** \brief Contact tolerance in metres (see the class description). */
        static constexpr double kTolerance = 1e-9;
        /** \brief The most, in metres, by which the ground path of a WindPath strays from the
            chords checkPath(const WindPath &) tests it by: each chord is checked against the
            world grown by its own bound, at most this (docs/wind.md, "The ground path against
            the world", measures its cost): csc3d::kWindChordTolerance of csc3d/core/WindPieces.h. */
        static constexpr double kWindChordTolerance = csc3d::kWindChordTolerance;

        /** \brief An empty world: ground at z = 0, no minimum altitude, unbounded. */
        World();
        /** \brief Copy (shares the obstacles until either world adds one). */
        World(const World &other);
        /** \brief Move. */
        World(World &&other) noexcept;
        /** \brief Copy assignment (shares the obstacles until either world adds one). */
        World &operator=(const World &other);
        /** \brief Move assignment. */
        World &operator=(World &&other) noexcept;
        /** \brief Destructor. */
        ~World();

        /** \brief Sets the workspace bounds to the box [lo, hi].
            \throws std::invalid_argument unless every component is finite and lo < hi. */
        void setBounds(const Eigen::Vector3d &lo, const Eigen::Vector3d &hi);
        /** \brief Removes the bounds (an unbounded workspace). */
        void clearBounds();
        /** \brief True when bounds are set. */
        bool hasBounds() const { return hasBounds_; }
        /** \brief Lower corner of the bounds (-infinity when unbounded). */
        const Eigen::Vector3d &boundsMin() const { return lo_; }
        /** \brief Upper corner of the bounds (+infinity when unbounded). */
        const Eigen::Vector3d &boundsMax() const { return hi_; }

        /** \brief Sets the minimum altitude (0 by default: the ground itself).
            \throws std::invalid_argument unless finite and >= 0. */
        void setMinAltitude(double altitude);
        /** \brief The minimum altitude. */
        double minAltitude() const { return minAltitude_; }
        /** \brief The lowest valid z: max(0, minAltitude()). */
        double floor() const { return minAltitude_ > 0.0 ? minAltitude_ : 0.0; }
        /** \brief What a path below the floor hits: HitKind::MinAltitude when a positive
            minimum altitude is set, HitKind::Ground otherwise. */
        HitKind floorKind() const { return minAltitude_ > 0.0 ? HitKind::MinAltitude : HitKind::Ground; }

        /** \brief Adds a building with a square base of side \e side centred at \e centre,
            \e height tall, enclosed by a cylinder of radius side / sqrt(2) + margin. Returns its
            index in obstacles().
            \throws std::invalid_argument naming the building unless side > 0, height > 0,
            margin >= 0, all finite, and the name is not empty. */
        std::size_t addBuilding(const std::string &name, const Eigen::Vector2d &centre, double side,
                                double height, double margin = 0.0);
        /** \brief Adds a vertical cylinder of radius \e radius from z = 0 to \e height. Returns
            its index in obstacles().
            \throws std::invalid_argument naming the cylinder unless radius > 0, height > 0, all
            finite, and the name is not empty. */
        std::size_t addCylinder(const std::string &name, const Eigen::Vector2d &centre, double radius,
                                double height);

        /** \brief All obstacles, in the order added. */
        const std::vector<Obstacle> &obstacles() const;
        /** \brief Number of obstacles. */
        std::size_t size() const;
        /** \brief The obstacle called \e name, or nullptr. */
        const Obstacle *findObstacle(const std::string &name) const;

        /** \brief True when \e p is valid: not in (or touching) an obstacle, not below the
            floor, inside the bounds. */
        bool isStateValid(const Eigen::Vector3d &p) const;
        /** \brief Why \e p is invalid: an obstacle (with its index), the ground, the minimum
            altitude or the bounds (a non-finite \e p is out of bounds); HitKind::None when \e p
            is valid. */
        Hit collidingWith(const Eigen::Vector3d &p) const;
        /** \brief How reports name what was hit: the obstacle's name for HitKind::Obstacle
            (with a valid \e obstacle index), hitKindName(\e kind) otherwise. */
        std::string hitName(HitKind kind, int obstacle = -1) const;
        /** \brief hitName() of \e hit's kind and obstacle. */
        std::string hitName(const Hit &hit) const { return hitName(hit.kind, hit.obstacle); }
        /** \brief Signed clearance of \e p: the Euclidean distance to the nearest invalid
            region (obstacles, the floor, the faces of the bounds), computed analytically for the
            candidates found by the FCL broad phase; negative inside an obstacle, below the floor
            or outside the bounds (minus the depth of penetration). +infinity in an empty
            unbounded world. */
        double clearance(const Eigen::Vector3d &p) const;
        /** \brief Signed distance from \e p to the nearest obstacle only (+infinity when there
            are none); \e nearest, when given, receives its index (or -1). An obstacle containing
            \e p gives minus its penetration depth. */
        double obstacleDistance(const Eigen::Vector3d &p, int *nearest = nullptr) const;

        /** \brief Exact check of every point of \e path (both arcs and the straight segment),
            piece by piece; the answer gives the first invalid arc length, its piece and what is
            hit. Guarantees: a path with any point inside or touching an obstacle, below the
            floor by more than kTolerance or outside the bounds by more than kTolerance is
            invalid; a path reported invalid has a point in an obstacle grown by
            kTolerance + 2e-10 m (or beyond the floor or bounds by kTolerance). Candidates come
            from the FCL broad phase (the bounding box of each piece); the tests are analytic
            (PathCollisionChecker.h). A path that is not ok() is reported invalid at length 0,
            piece 0, with HitKind::UnsolvedPath; one with non-finite fields with
            HitKind::NonFinitePath. */
        PathCheckResult checkPath(const CSCPath &path) const;
        /** \brief Exact check of every point of one arc; lengths are measured along the arc and
            the piece is 0. */
        PathCheckResult checkArc(const CircularArc &arc) const;
        /** \brief Exact check of every point of the segment from \e a to \e b; lengths are
            measured from \e a and the piece is 0. */
        PathCheckResult checkSegment(const Eigen::Vector3d &a, const Eigen::Vector3d &b) const;
        /** \brief Exact check of every point of one helix (the climbing turn of a
            Dubins-airplane path); lengths are measured along the helix and the piece is 0. A
            helix with a non-finite field is reported invalid at 0 with
            HitKind::NonFinitePath. */
        PathCheckResult checkHelix(const Helix &helix) const;
        /** \brief Exact check of every point of a Dubins-airplane path (docs/dubins-airplane.md):
            its transitions as circular arcs, its helices and its straight climbs, with the same
            guarantees as checkPath(const CSCPath &). The piece of the result is the index in
            path.pieces; a path that is not ok() is reported invalid at length 0, piece 0, with
            HitKind::UnsolvedPath, one with a non-finite piece with HitKind::NonFinitePath. */
        PathCheckResult checkPath(const DubinsAirplanePath &path) const;
        /** \brief checkPath() of the path of either family that \e path holds. */
        PathCheckResult checkPath(const FlyablePath &path) const;
        /** \brief Exact, conservative check of every point of the ground path of \e path, the
            air path carried by the wind (docs/wind.md, "The ground path against the world"). The ground
            point at air arc length s is g(s) = q(s) + W s / va, q the air path, so g'' = q'':
            on a piece of curvature kappa, g strays from the chord between g(s) and g(s + h) by
            at most delta = kappa h^2 / 8 at the same fraction of the chord. Each piece of the
            air path is cut into chords short enough that delta <= kWindChordTolerance (a
            straight piece, whose ground image is straight, is one chord with delta = 0), and
            each chord is tested exactly (as checkSegment()) against the world grown by its
            delta: every obstacle by delta in radius and height, the floor raised by delta, the
            bounds shrunk by delta, on top of kTolerance; candidates come from the broad phase,
            one query for every few chords. A chord clear of the grown world proves the ground
            path clear of the world, so:
            - a path with any ground point inside or touching an obstacle, below the floor by
              more than kTolerance or outside the bounds by more than kTolerance is invalid;
            - a path reported invalid at s has every ground point before s valid, and its ground
              point at s is in an obstacle grown by kTolerance + 2 kWindChordTolerance (or
              within 2 kWindChordTolerance of being beyond the floor or the bounds by
              kTolerance): the check is conservative by at most 2 kWindChordTolerance.
            firstInvalidLength is an \e air arc length (the s of g(s), not a length along the
            ground track), and the piece is that of the air path (as checkPath(const
            FlyablePath &)). With a calm wind (exactly zero), an ok() path gives
            checkPath(path.air) exactly. A path that is not ok() (or whose air path is not) is
            reported invalid at length 0, piece 0, with HitKind::UnsolvedPath; one with a
            non-finite wind, an airspeed that is not positive and finite or a non-finite field or
            curvature of its air path with HitKind::NonFinitePath.
            \throws std::invalid_argument, before any work, when the path needs more chords
            than PathBounds::maxCheckedSamples (an arc of radius r and angle theta takes
            theta sqrt(r / (8 kWindChordTolerance)) of them: about 1.9 a metre of arc at
            r = 34.6 m). */
        PathCheckResult checkPath(const WindPath &path) const;
        /** \brief checkPath() against obstacle \e obstacle alone (an index in obstacles()),
            without the broad phase, the floor, the bounds or any other obstacle: the first point
            of \e path in that obstacle grown by kTolerance, by the same exact test checkPath()
            applies to each candidate. So a hit here means checkPath() finds the path invalid
            (at that point or before it). For asking whether a path still hits what a
            neighbouring path hit. A valid result for an index out of range; the path must be
            ok() with finite fields (else as checkPath()). */
        PathCheckResult checkPathAgainst(const FlyablePath &path, int obstacle) const;

        /** \brief Indices of the obstacles whose axis-aligned bounding box overlaps the box
            [lo, hi], found through the FCL broad phase (in no particular order). */
        std::vector<int> candidates(const Eigen::Vector3d &lo, const Eigen::Vector3d &hi) const;

    private:
        struct Store;
        /** Appends \e o to the obstacles, copying them first if another world shares them. */
        std::size_t add(Obstacle o);
        // The checks of a path and of its pieces: against the whole world when \e only is
        // negative, else against obstacle \e only alone (checkPathAgainst()).
        PathCheckResult checkPathIn(const CSCPath &path, int only) const;
        PathCheckResult checkPathIn(const DubinsAirplanePath &path, int only) const;
        void checkArcPiece(const CircularArc &arc, int piece, double offset, PathCheckResult &r, int only = -1) const;
        void checkSegmentPiece(const Eigen::Vector3d &a, const Eigen::Vector3d &d, double len, int piece,
                               double offset, PathCheckResult &r, int only = -1) const;
        void checkHelixPiece(const Helix &helix, int piece, double offset, PathCheckResult &r, int only = -1) const;

        /** The obstacles and their broad phase, shared by copies; never null. */
        std::shared_ptr<Store> store_;
        bool hasBounds_{false};
        Eigen::Vector3d lo_, hi_;
        double minAltitude_{0.0};
    };
}  // namespace csc3d

#endif
