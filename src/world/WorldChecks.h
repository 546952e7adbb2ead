// Internal to csc3d::world: what World.cpp and WindPathCheck.cpp share, the tolerances of the
// broad phase, the first hit along a piece and the finiteness of a path's fields. Internal
// linkage (an unnamed namespace); nothing outside src/world includes it.
#ifndef CSC3D_SRC_WORLD_WORLD_CHECKS_H
#define CSC3D_SRC_WORLD_WORLD_CHECKS_H

#include "csc3d/core/CSCPath.h"
#include "csc3d/core/DubinsAirplanePath.h"
#include "csc3d/core/PathCheck.h"

#include <cmath>
#include <limits>
#include <vector>

namespace csc3d
{
    namespace
    {
        constexpr double kInf = std::numeric_limits<double>::infinity();
        /** Broad-phase boxes are grown by this much beyond the contact tolerance, so that the
            rounding of FCL's AABBs can never drop a candidate. */
        constexpr double kBroadPhaseSlack = 1e-6;

        inline bool finite(double v) { return std::isfinite(v); }

        inline void keepFirst(PathCheckResult &r, double s, int piece, Hit what)
        {
            if (s < r.firstInvalidLength)
            {
                r.valid = false;
                r.firstInvalidLength = s;
                r.piece = piece;
                r.hit = what.kind;
                r.obstacle = what.obstacle;
            }
        }

        /** The first hit along a piece: the smallest arc length offered and what is there. */
        struct FirstHit
        {
            double best{kInf};
            Hit what;
            void keep(double s, Hit hit)
            {
                if (s < best)
                {
                    best = s;
                    what = hit;
                }
            }
        };

        /** Every field the check of a CSC path reads is finite. */
        inline bool finiteFields(const CSCPath &path)
        {
            const CircularArc &a1 = path.arc1, &a2 = path.arc2;
            return a1.centre.allFinite() && a1.radial.allFinite() && a1.startTangent.allFinite() &&
                   a2.centre.allFinite() && a2.radial.allFinite() && a2.startTangent.allFinite() && finite(a1.radius) &&
                   finite(a1.angle) && finite(a2.radius) && finite(a2.angle) && path.direction.allFinite() &&
                   finite(path.straight);
        }

        /** Every field the check of a Dubins-airplane path reads is finite. */
        inline bool finiteFields(const DubinsAirplanePath &path)
        {
            for (const DubinsAirplanePiece &p : path.pieces)
                if (!p.start.allFinite() || !finite(p.heading) || !finite(p.startPitch) || !finite(p.endPitch) ||
                    !finite(p.radius) || !finite(p.turn) || !finite(p.length))
                    return false;
            return true;
        }
    }  // namespace
}  // namespace csc3d

#endif
