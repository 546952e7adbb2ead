#ifndef CSC3D_WORLD_FOOTPRINT_H
#define CSC3D_WORLD_FOOTPRINT_H

/** \file
    \brief A building's footprint (a polygon seen from above) covered by circles that contain it,
    so that the world's cylinders contain the building (docs/autopilot.md section 3). Part of
    csc3d::world. */

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace csc3d
{
    /** \brief The bounds of a footprint. */
    struct FootprintLimits
    {
        /** \brief The most points of one ring (its self-intersection test is quadratic). */
        static constexpr std::size_t maxRingPoints = 10000;
        /** \brief The most circles one footprint is covered by. */
        static constexpr std::size_t maxCircles = 1000;
    };

    /** \brief A circle of the plane. */
    struct CoverCircle
    {
        /** \brief Centre, metres. */
        Eigen::Vector2d centre{Eigen::Vector2d::Zero()};
        /** \brief Radius, metres. */
        double radius{0.0};
    };

    /** \brief What is wrong with a ring, as checkRing() finds it. */
    enum class RingProblem : int
    {
        /** \brief Nothing: a closed simple polygon with area. */
        None = 0,
        /** \brief Fewer than 4 positions (a triangle and its closing point). */
        TooFewPoints,
        /** \brief More than FootprintLimits::maxRingPoints positions. */
        TooManyPoints,
        /** \brief A coordinate is not a finite number. */
        NotFinite,
        /** \brief The last position is not the first (GeoJSON's rings repeat it). */
        NotClosed,
        /** \brief Two edges that are not neighbours meet, or neighbours overlap. */
        SelfIntersecting,
        /** \brief The enclosed area is zero. */
        ZeroArea
    };

    /** \brief "too few points", "too many points", "not finite", "not closed",
        "self-intersecting", "zero area", "none". */
    const char *ringProblemName(RingProblem problem);

    /** \brief Whether \e ring (positions, the last repeating the first) is a closed simple
        polygon with area. */
    RingProblem checkRing(const std::vector<Eigen::Vector2d> &ring);

    /** \brief The smallest circle that contains every point of \e points (Welzl's algorithm,
        in its iterative form, over the points in a fixed shuffled order), its radius grown by a
        relative 1e-12 so that rounding leaves no point outside. Requires at least one point. */
    CoverCircle enclosingCircle(std::vector<Eigen::Vector2d> points);

    /** \brief Circles whose union contains every point of the polygon \e ring (checkRing() ==
        RingProblem::None), none reaching more than \e tolerance beyond the footprint's width:
        the footprint is cut across its principal axis (of its vertices' spread) into equal
        strips of length at most 2 sqrt(t^2 + t W), W its width across the axis, and each strip's
        part is covered by the smallest circle of its vertices and of the boundary's crossings of
        the strip's two lines (which contain that part's convex hull), of radius at most
        W / 2 + t. A tolerance of infinity gives the one smallest circle of the whole footprint;
        at most FootprintLimits::maxCircles circles (the strips grow longer when more would be
        needed). \e tolerance must be positive. */
    std::vector<CoverCircle> coverFootprint(const std::vector<Eigen::Vector2d> &ring, double tolerance);
}  // namespace csc3d

#endif
