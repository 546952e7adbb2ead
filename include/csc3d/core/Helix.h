#ifndef CSC3D_CORE_HELIX_H
#define CSC3D_CORE_HELIX_H

/** \file
    \brief A helix about a vertical axis: a turn flown at a constant flight-path angle, the
    climbing (or descending) turn of a Dubins-airplane path. Part of csc3d::core.

    Its horizontal projection is a circle of radius r about the axis, and its height changes by
    climb = tan(gamma) metres for each metre turned horizontally, so after turning through phi
    the point is centre + r (cos(phi) radial + sin(phi) startTangent) + r phi climb z and the unit
    tangent is (cos(phi) startTangent - sin(phi) radial + climb z) / sqrt(1 + climb^2). Its
    principal normal is horizontal (it points at the axis), so the plane of the turn at every
    point has psi = 0 and a radius of curvature r (1 + climb^2) = r / cos^2(gamma): a helix of
    horizontal radius rh is flyable at every climb angle (docs/method.md section 1). */

#include "csc3d/core/CSCPath.h"

#include <Eigen/Core>

namespace csc3d
{
    /** \brief A helix about a vertical axis; unlike a CircularArc it may turn more than once. */
    struct Helix
    {
        /** \brief The point of the axis at the start height. */
        Eigen::Vector3d centre{Eigen::Vector3d::Zero()};
        /** \brief Horizontal unit vector from the axis to the start point. */
        Eigen::Vector3d radial{Eigen::Vector3d::UnitY()};
        /** \brief Horizontal unit vector of the start's direction of turn (orthogonal to
            radial): the horizontal part of the start tangent. */
        Eigen::Vector3d startTangent{Eigen::Vector3d::UnitX()};
        /** \brief Horizontal radius, metres. */
        double radius{0.0};
        /** \brief Angle turned about the axis, radians, >= 0 (several turns allowed). */
        double angle{0.0};
        /** \brief tan of the flight-path angle: metres of height gained per metre of horizontal
            travel (negative descends). */
        double climb{0.0};

        /** \brief Horizontal distance travelled, radius * angle. */
        double horizontalLength() const { return radius * angle; }
        /** \brief Length along the helix, radius * angle * sqrt(1 + climb^2). */
        double length() const;
        /** \brief Height gained from start to end, radius * angle * climb. */
        double heightGain() const { return radius * angle * climb; }
        /** \brief The flight-path angle, atan(climb). */
        double flightPathAngle() const;
        /** \brief Radius of curvature, radius * (1 + climb^2) (the same at every point). */
        double curvatureRadius() const { return radius * (1.0 + climb * climb); }
        /** \brief +1 when it turns counter-clockwise seen from above (a left turn), -1 when
            clockwise (a right turn). */
        double turnSign() const;
        /** \brief Point after turning through \e phi radians about the axis (not clamped). */
        Eigen::Vector3d point(double phi) const;
        /** \brief Unit tangent after turning through \e phi radians (not clamped). */
        Eigen::Vector3d tangent(double phi) const;
        /** \brief Position and unit tangent after length \e s along the helix, clamped to
            [0, length()]. */
        PathPoint at(double s) const;
        /** \brief The circular arc of its horizontal projection at the start height, for the
            first min(angle, 2 pi) radians (every horizontal position the helix reaches). */
        CircularArc horizontalArc() const;
    };

    /** \brief The length along \e helix of its first point outside the box [lo, hi]
        (strictly), or +infinity when it stays inside. Exact: the horizontal coordinates repeat
        every turn, so their first exit lies on the first turn (firstArcExit() of
        horizontalArc()), and the height is linear in the length. */
    double firstBoxExit(const Helix &helix, const Eigen::Vector3d &lo, const Eigen::Vector3d &hi);

    /** \brief The helix that starts at \e position flying horizontally along \e heading (a
        horizontal unit vector or any nonzero horizontal vector, normalised) and climbs at
        \e climb (tan of the flight-path angle), turning left (\e left true) or right with
        horizontal radius \e radius through \e angle radians.
        \throws std::invalid_argument unless radius > 0, angle >= 0, heading horizontal and
        nonzero, and every value finite. */
    Helix makeHelix(const Eigen::Vector3d &position, const Eigen::Vector3d &heading, bool left, double radius,
                    double angle, double climb);
}  // namespace csc3d

#endif
