#ifndef CSC3D_WORLD_PATH_COLLISION_CHECKER_H
#define CSC3D_WORLD_PATH_COLLISION_CHECKER_H

/** \file
    \brief The exact tests behind World::checkPath(): where a straight segment or a circular arc
    first enters a (grown) vertical cylinder, or first crosses a coordinate plane.

    How exactness is guaranteed.
    - Segment against cylinder: closed form. The horizontal distance to the axis is a
      quadratic in the segment parameter t and z is linear in t, so the set of t where the
      point lies in the cylinder grown by g (radius + g, -g <= z <= height + g) is one interval,
      computed directly; its lower end is the first hit. The closest approach is computed from
      the perpendicular vector itself, so rounding is of the order of 1e-16 times the
      coordinates (about 1e-12 m in a city kilometres wide), far below World::kTolerance.
    - Arc against cylinder: branch and bound on the turning angle. A sub-arc of angle w <= pi/2
      lies within its sagitta s = r (1 - cos(w / 2)) of its chord, so if the chord misses the
      cylinder grown by g + s (the segment test above) the sub-arc misses the cylinder grown by
      g: such a sub-arc is proven free. Otherwise the sub-arc is halved, left half first,
      until its start point is inside (a witness) or its sagitta is below kArcLeafSagitta
      (1e-10 m), where it is reported as a hit. Hence "free" is a proof (no point of the arc is
      in the cylinder grown by g), and "hit" means some point of the arc is in the cylinder
      grown by g + 2e-10 m. The search depth is logarithmic: a grazing pass costs a few dozen
      segment tests, a clear miss one or two.
    - Helix against cylinder: the same branch and bound. A helix's height is linear in the
      angle turned, so a piece turning w strays from the chord point at the same fraction only
      horizontally, by the error of linear interpolation of a circle, at most r w^2 / 8 (r its
      horizontal radius); that bound takes the place of the sagitta.
    - Arc against a plane z = level (floor, bounds): closed form, firstArcBelow and
      firstArcAbove of the core (csc3d/core/ArcGeometry.h). A helix's horizontal coordinates are
      those of its horizontal arc (Helix::horizontalArc) and its height is linear.

    The first hit reported on an arc is located on the chord of its leaf (a leaf spans an arc
    length of about sqrt(8 r 1e-10), 0.3 mm for r = 100 m): every point of the arc before it
    is outside the cylinder grown by g, to rounding, and the point reported is in the cylinder
    grown by g + 2 kArcLeafSagitta. */

#include "csc3d/core/ArcGeometry.h"
#include "csc3d/core/CSCPath.h"
#include "csc3d/core/Helix.h"
#include "csc3d/world/Obstacle.h"

#include <Eigen/Core>
#include <limits>

namespace csc3d
{
    /** \brief A sub-arc whose sagitta is below this (metres) and which may touch the grown
        cylinder is reported as a hit (see the file description). */
    constexpr double kArcLeafSagitta = 1e-10;

    /** \brief First parameter t in [0, min(length, limit)] at which a + t d lies in
        \e obstacle grown by \e grow (Obstacle::contains), or +infinity when there is none.
        \e d should be a unit vector (then t is a length); a zero \e length tests the point a. */
    double firstSegmentHit(const Eigen::Vector3d &a, const Eigen::Vector3d &d, double length,
                           const Obstacle &obstacle, double grow,
                           double limit = std::numeric_limits<double>::infinity());

    /** \brief First arc length s in [0, min(arc.length(), limit)] at which \e arc lies in
        \e obstacle grown by \e grow, or +infinity when there is none (branch and bound, see the
        file description). \e tests, when given, is increased by the number of segment tests
        made. A degenerate arc (radius or angle 0) is its start point. */
    double firstArcHit(const CircularArc &arc, const Obstacle &obstacle, double grow,
                       double limit = std::numeric_limits<double>::infinity(), long *tests = nullptr);

    /** \brief First length s along \e helix in [0, min(helix.length(), limit)] at which it lies
        in \e obstacle grown by \e grow, or +infinity when there is none (branch and bound, see
        the file description; the same guarantees as firstArcHit). \e tests, when given, is
        increased by the number of segment tests made. A degenerate helix (radius or angle 0)
        is its start point. */
    double firstHelixHit(const Helix &helix, const Obstacle &obstacle, double grow,
                         double limit = std::numeric_limits<double>::infinity(), long *tests = nullptr);
}  // namespace csc3d

#endif
