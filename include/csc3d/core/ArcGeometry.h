#ifndef CSC3D_CORE_ARC_GEOMETRY_H
#define CSC3D_CORE_ARC_GEOMETRY_H

/** \file
    \brief The closed-form geometry of a circular arc and of a CSC path made of two arcs and a
    straight segment (docs/method.md section 3): the point and tangent at a turning angle, the
    bounding box, where a coordinate first crosses a level or leaves a range, where a path first
    leaves a box, and the largest |sin(flight-path angle)| (docs/method.md section 2). Part of
    csc3d::core.

    Every coordinate of a point or a tangent of a CircularArc is a sinusoid of the angle phi
    turned: the point is centre + r (cos(phi) radial + sin(phi) startTangent) and the unit
    tangent cos(phi) startTangent - sin(phi) radial, so a coordinate reads
    c + a cos(phi) + b sin(phi) = c + rho cos(phi - alpha), rho = hypot(a, b),
    alpha = atan2(b, a). Its extremes over [0, angle] are the end points and the interior angles
    alpha + k pi; a level is crossed where cos(phi - alpha) = (level - c) / rho. */

#include "csc3d/core/CSCPath.h"
#include "csc3d/core/Configuration.h"
#include "csc3d/core/RadiusModel.h"

#include "csc3d/core/Vehicle.h"

#include <Eigen/Core>
#include <utility>

namespace csc3d
{
    /** \brief Allowance (on |sin(flight-path angle)|) for rounding when a path is compared with
        a bound on the flight-path angle (withinPitch). */
    constexpr double kPitchTolerance = 1e-12;

    /** \brief Allowance (metres) by which a path may leave a box of position bounds before it
        counts as outside: what CSCStateSpace::firstBoundsExit and World::checkPath widen the
        bounds by. */
    constexpr double kBoundsTolerance = 1e-9;

    /** \brief singleArcPath accepts a single arc when the goal direction matches the arc's end
        tangent to this (unit vectors)... */
    constexpr double kSingleArcDirectionTolerance = 1e-8;

    /** \brief ... and the arc's radius is the model's for its plane to this, relative. */
    constexpr double kSingleArcRadiusTolerance = 1e-7;

    /** \brief An interior extreme of a coordinate of an arc within this angle (radians) of the
        arc's end still widens arcBoundingBox: the box is never short by rounding. */
    constexpr double kBoxAngleSlack = 1e-12;

    /** \brief Point of \e arc after turning through \e angle radians:
        centre + radius (cos(angle) radial + sin(angle) startTangent). */
    Eigen::Vector3d arcPoint(const CircularArc &arc, double angle);

    /** \brief Tangent of \e arc after turning through \e angle radians:
        cos(angle) startTangent - sin(angle) radial (unit when radial and startTangent are
        orthonormal). */
    Eigen::Vector3d arcTangent(const CircularArc &arc, double angle);

    /** \brief Point and unit tangent of \e arc after turning through \e angle radians: arcPoint()
        and arcTangent() (normalised) from one sine and cosine, what sampling a path needs. */
    PathPoint arcPathPoint(const CircularArc &arc, double angle);

    /** \brief The tight axis-aligned bounding box [lo, hi] of \e arc: its end points and the
        interior extremes of each coordinate (within kBoxAngleSlack of the ends counts as
        interior). An arc of radius 0 is its centre. */
    void arcBoundingBox(const CircularArc &arc, Eigen::Vector3d &lo, Eigen::Vector3d &hi);

    /** \brief Smallest angle phi in [0, arc.angle] at which coordinate \e axis (0, 1, 2) of
        the point of \e arc is below \e level (strictly), or +infinity. */
    double firstAngleBelow(const CircularArc &arc, int axis, double level);

    /** \brief Smallest angle phi in [0, arc.angle] at which coordinate \e axis (0, 1, 2) of
        the point of \e arc is above \e level (strictly), or +infinity. */
    double firstAngleAbove(const CircularArc &arc, int axis, double level);

    /** \brief Smallest angle phi in [0, arc.angle] at which coordinate \e axis of the point
        of \e arc leaves [lo, hi], or +infinity. */
    double firstAngleOutside(const CircularArc &arc, int axis, double lo, double hi);

    /** \brief firstAngleBelow as an arc length (angle times radius). */
    double firstArcBelow(const CircularArc &arc, int axis, double level);

    /** \brief firstAngleAbove as an arc length (angle times radius). */
    double firstArcAbove(const CircularArc &arc, int axis, double level);

    /** \brief The arc length of the first point of \e arc outside the box [lo, hi]
        (strictly), or +infinity. */
    double firstArcExit(const CircularArc &arc, const Eigen::Vector3d &lo, const Eigen::Vector3d &hi);

    /** \brief The first t in [0, S] at which the straight segment p + t x leaves the box
        [lo, hi] (strictly; infinite faces allowed), or +infinity: 0 when p is outside. */
    double firstSegmentExit(const Eigen::Vector3d &p, const Eigen::Vector3d &x, double S, const Eigen::Vector3d &lo,
                            const Eigen::Vector3d &hi);

    /** \brief The largest |z| of the tangent of \e arc over [0, arc.angle]: the largest
        |sin(flight-path angle)| along it (exact). */
    double maxAbsTangentZ(const CircularArc &arc);

    /** \brief The largest |sin(flight-path angle)| over every point of \e path: its two end
        directions, each arc of positive radius and the straight segment when it has length
        (exact). */
    double maxAbsSinPitch(const CSCPath &path);

    /** \brief The largest |flight-path angle| over every point of \e path, radians (exact):
        asin(maxAbsSinPitch(path)). */
    double maxAbsPitch(const CSCPath &path);

    /** \brief True when no point of \e path is steeper than \e maxPitch radians, to within
        kPitchTolerance on the sine; always true for a bound of pi/2 or more. */
    bool withinPitch(const CSCPath &path, double maxPitch);

    /** \brief The least and the largest sin(flight-path angle) over every point of \e path (its
        end directions, each arc of positive radius, the straight when it has length), exact. */
    std::pair<double, double> sinPitchRange(const CSCPath &path);

    /** \brief True when no point of \e path climbs steeper than limits.climb or descends steeper
        than limits.descent, to within kPitchTolerance on the sine: withinPitch(path,
        limits.climb) when the two are one. */
    bool withinPitch(const CSCPath &path, const PitchLimits &limits);

    /** \brief The arc length of the first point of \e path outside the box [lo, hi]
        (strictly), or +infinity when the whole path is inside. Exact: each arc coordinate is
        solved in closed form, the straight segment linearly. */
    double firstBoxExit(const CSCPath &path, const Eigen::Vector3d &lo, const Eigen::Vector3d &hi);

    /** \brief The single circular arc from \e a to \e b flown at \e model's radius for its
        plane, as a CSCPath with a straight segment of length 0: the limit S -> 0 of a CSC path
        (docs/method.md section 3), which CSCSolver does not report (it requires S > 0). The
        tail of a path from a point on its second arc, and its prefix up to a point on its first
        arc, are such arcs; the arc is the path's second arc when its radius is the model's for
        a last arc, else its first. Returns false, leaving \e out unspecified, unless b's
        position and direction lie on that arc (kSingleArcDirectionTolerance,
        kSingleArcRadiusTolerance, and a closure within 1e-6 of the chord, at least 1e-6 m). */
    bool singleArcPath(const RadiusModel &model, const Configuration &a, const Configuration &b, CSCPath &out);
}  // namespace csc3d

#endif
