#ifndef CSC3D_CORE_WIND_PIECES_H
#define CSC3D_CORE_WIND_PIECES_H

/** \file
    \brief The pieces of a path in wind and the chords its ground image is checked by
    (docs/wind.md, "The ground path against the world"). The ground point at air arc length s
    is g(s) = q(s) + W s / va, q the air path, so g'' = q'': on a piece of curvature kappa, g
    strays from the chord between g(s) and g(s + h) by at most kappa h^2 / 8, at the same
    fraction of the chord. World::checkPath(const WindPath &) and firstBoxExit(const WindPath &)
    both cut a path this way. Part of csc3d::core. */

#include "csc3d/core/ArcGeometry.h"
#include "csc3d/core/DubinsAirplanePath.h"
#include "csc3d/core/Wind.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

namespace csc3d
{
    /** \brief The most, in metres, by which the ground path of a WindPath strays from the
        chords it is checked by (docs/wind.md measures its cost). */
    constexpr double kWindChordTolerance = 1e-3;

    /** \brief The chords of a piece of air arc length \e length and curvature \e curvature: the
        fewest equal ones whose bound curvature h^2 / 8 is at most kWindChordTolerance, one for a
        straight piece, none for an empty one (a double, so that an overflowing count is caught). */
    inline double windChords(double length, double curvature)
    {
        if (!(length > 0.0))
            return 0.0;
        if (!(curvature > 0.0))
            return 1.0;
        return std::max(1.0, std::ceil(length * std::sqrt(curvature / (8.0 * kWindChordTolerance))));
    }

    /** \brief One piece of the air path of a WindPath: a circular arc or a straight segment of a
        CSC path, or a piece of a Dubins-airplane path; its index in the path, the air arc length
        where it starts, its length and its curvature (|q''|), and the ground point at a length
        along it, its air point carried by the wind's drift W s / va. */
    struct WindPiece
    {
        /** \brief The arc of a CSC path, or null. */
        const CircularArc *arc{nullptr};
        /** \brief The piece of a Dubins-airplane path, or null. */
        const DubinsAirplanePiece *dubins{nullptr};
        /** \brief Start of a straight piece of a CSC path. */
        Eigen::Vector3d start{Eigen::Vector3d::Zero()};
        /** \brief Unit direction of a straight piece of a CSC path. */
        Eigen::Vector3d direction{Eigen::Vector3d::UnitX()};
        /** \brief Index of the piece in its path (0, 1, 2 for a CSC path). */
        int index{0};
        /** \brief Air arc length where the piece starts. */
        double offset{0.0};
        /** \brief Air arc length of the piece. */
        double length{0.0};
        /** \brief Curvature of the piece, 1/m (0 for a straight one). */
        double curvature{0.0};
        /** \brief The wind, m/s. */
        Eigen::Vector3d wind{Eigen::Vector3d::Zero()};
        /** \brief The airspeed, m/s. */
        double airspeed{1.0};

        /** \brief The ground point at air arc length \e l from the piece's start. */
        Eigen::Vector3d ground(double l) const
        {
            const Eigen::Vector3d q = arc != nullptr      ? arc->positionAt(l)
                                      : dubins != nullptr ? dubins->at(l).position
                                                          : Eigen::Vector3d(start + l * direction);
            return q + wind * ((offset + l) / airspeed);
        }
    };

    /** \brief Calls \e f on each piece of the air path of \e path in flight order, until it
        returns false. The pieces point into \e path. */
    template <typename F>
    void forEachWindPiece(const WindPath &path, F &&f)
    {
        WindPiece p;
        p.wind = path.wind;
        p.airspeed = path.airspeed;
        if (path.air.family == PathFamily::DubinsAirplane)
        {
            const std::vector<DubinsAirplanePiece> &pieces = path.air.dubinsAirplane.pieces;
            for (std::size_t i = 0; i < pieces.size(); ++i)
            {
                p.dubins = &pieces[i];
                p.index = static_cast<int>(i);
                p.length = pieces[i].length;
                p.curvature = pieces[i].curvature();
                if (!f(static_cast<const WindPiece &>(p)))
                    return;
                p.offset += p.length;
            }
            return;
        }
        const CSCPath &c = path.air.csc;
        const double l1 = c.arc1.length();
        p.arc = &c.arc1;
        p.length = l1;
        p.curvature = c.arc1.radius > 0.0 ? 1.0 / c.arc1.radius : 0.0;
        if (!f(static_cast<const WindPiece &>(p)))
            return;
        p.arc = nullptr;
        p.index = 1;
        p.offset = l1;
        p.length = std::max(0.0, c.straight);
        p.curvature = 0.0;
        p.start = c.arc1.positionAt(l1);
        p.direction = c.direction;
        if (!f(static_cast<const WindPiece &>(p)))
            return;
        p.arc = &c.arc2;
        p.index = 2;
        p.offset = l1 + std::max(0.0, c.straight);
        p.length = c.arc2.length();
        p.curvature = c.arc2.radius > 0.0 ? 1.0 / c.arc2.radius : 0.0;
        f(static_cast<const WindPiece &>(p));
    }

    /** \brief The chords every piece of \e path takes (windChords() summed), infinity when a
        piece with length has a curvature that is not finite: the work a check of its ground
        path does, to bound before any is done. */
    double windPathChords(const WindPath &path);
}  // namespace csc3d

#endif
