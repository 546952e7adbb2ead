// The ground path of a path in wind against the world (docs/wind.md section 6): chords of the
// air path's ground image, each checked against the world grown by its bound.
#include "csc3d/world/World.h"

#include "csc3d/core/Bounds.h"
#include "csc3d/world/PathCollisionChecker.h"

#include "WorldChecks.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace csc3d
{
    namespace
    {
        /** The wind check queries the broad phase once for this many chords (their end points'
            box): few enough that the box stays a few metres wide at the radii flown. */
        constexpr int kWindBlockChords = 16;

        /** The chords of a piece of air arc length \e length and curvature \e curvature: the
            fewest equal ones whose bound curvature h^2 / 8 is at most
            World::kWindChordTolerance, one for a straight piece, none for an empty one (a
            double, so that an overflowing count is caught). */
        double windChords(double length, double curvature)
        {
            if (!(length > 0.0))
                return 0.0;
            if (!(curvature > 0.0))
                return 1.0;
            return std::max(1.0, std::ceil(length * std::sqrt(curvature / (8.0 * World::kWindChordTolerance))));
        }

        /** One piece of the air path of a WindPath: a circular arc or a straight segment of a
            CSC path, or a piece of a Dubins-airplane path; its index in the path, the air arc
            length where it starts, its length and its curvature (|q''|), and the ground point
            at a length along it, its air point carried by the wind's drift W s / va. */
        struct WindPiece
        {
            const CircularArc *arc{nullptr};
            const DubinsAirplanePiece *dubins{nullptr};
            /** Start and unit direction of a straight piece of a CSC path. */
            Eigen::Vector3d start{Eigen::Vector3d::Zero()}, direction{Eigen::Vector3d::UnitX()};
            int index{0};
            double offset{0.0}, length{0.0}, curvature{0.0};
            Eigen::Vector3d wind{Eigen::Vector3d::Zero()};
            double airspeed{1.0};

            Eigen::Vector3d ground(double l) const
            {
                const Eigen::Vector3d q = arc != nullptr      ? arc->positionAt(l)
                                          : dubins != nullptr ? dubins->at(l).position
                                                              : Eigen::Vector3d(start + l * direction);
                return q + wind * ((offset + l) / airspeed);
            }
        };

        /** Calls \e f on each piece of the air path of \e path in flight order, until it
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

        /** The ground image of \e piece, cut into chords and each tested against \e world
            grown by the chord's bound (World::checkPath(const WindPath &)); the first hit is
            kept in \e r. */
        void checkWindPiece(const World &world, const WindPiece &piece, PathCheckResult &r)
        {
            // checkPath(const WindPath &) has bounded the count of every piece
            const long n = static_cast<long>(windChords(piece.length, piece.curvature));
            if (n == 0)
                return;
            const double h = piece.length / static_cast<double>(n);
            // the ground image strays from a chord by at most curvature h^2 / 8 (<= kWindChordTolerance)
            const double delta = piece.curvature > 0.0 ? piece.curvature * h * h / 8.0 : 0.0;
            const double tol = World::kTolerance, grow = tol + delta;
            const Eigen::Vector3d floorLo(-kInf, -kInf, world.floor() - tol + delta);
            const Eigen::Vector3d up = Eigen::Vector3d::Constant(kInf);
            const Eigen::Vector3d lo = (world.boundsMin().array() - tol + delta).matrix(),
                                  hi = (world.boundsMax().array() + tol - delta).matrix();
            const std::vector<Obstacle> &obstacles = world.obstacles();
            std::array<Eigen::Vector3d, kWindBlockChords + 1> points;
            std::array<double, kWindBlockChords + 1> at{};
            std::vector<int> near;
            for (long k0 = 0; k0 < n; k0 += kWindBlockChords)
            {
                const int m = static_cast<int>(std::min<long>(kWindBlockChords, n - k0));
                Eigen::Vector3d boxLo = Eigen::Vector3d::Constant(kInf), boxHi = Eigen::Vector3d::Constant(-kInf);
                for (int j = 0; j <= m; ++j)
                {
                    at[j] = k0 + j == n ? piece.length : h * static_cast<double>(k0 + j);
                    points[j] = piece.ground(at[j]);
                    boxLo = boxLo.cwiseMin(points[j]);
                    boxHi = boxHi.cwiseMax(points[j]);
                }
                if (!boxLo.allFinite() || !boxHi.allFinite())
                {
                    keepFirst(r, 0.0, 0, {HitKind::NonFinitePath});
                    return;
                }
                // the chords lie in their end points' box, so the obstacles they may come within
                // grow of overlap it grown by grow
                if (!obstacles.empty())
                {
                    const double g = grow + kBroadPhaseSlack;
                    near = world.candidates(boxLo.array() - g, boxHi.array() + g);
                }
                for (int j = 0; j < m; ++j)
                {
                    const Eigen::Vector3d &a = points[j];
                    const Eigen::Vector3d ab = points[j + 1] - a;
                    const double len = ab.norm();
                    const Eigen::Vector3d d = len > 0.0 ? Eigen::Vector3d(ab / len) : Eigen::Vector3d::UnitX();
                    FirstHit first;
                    first.keep(firstSegmentExit(a, d, len, floorLo, up), {world.floorKind()});
                    if (world.hasBounds())
                        first.keep(firstSegmentExit(a, d, len, lo, hi), {HitKind::Bounds});
                    for (int i : near)
                        first.keep(firstSegmentHit(a, d, len, obstacles[static_cast<std::size_t>(i)], grow, first.best),
                                   {HitKind::Obstacle, i});
                    if (first.best < kInf)
                    {
                        // the ground point at the same fraction of the chord's air arc length is
                        // within delta of the chord's first point in the grown world
                        const double fraction = len > 0.0 ? std::min(1.0, first.best / len) : 0.0;
                        keepFirst(r, piece.offset + at[j] + fraction * (at[j + 1] - at[j]), piece.index, first.what);
                        return;
                    }
                }
            }
        }
    }  // namespace

    PathCheckResult World::checkPath(const WindPath &path) const
    {
        PathCheckResult r;
        if (!path.ok() || !path.air.ok())
        {
            keepFirst(r, 0.0, 0, {HitKind::UnsolvedPath});
            return r;
        }
        if (!path.wind.allFinite() || !finite(path.airspeed) || !(path.airspeed > 0.0))
        {
            keepFirst(r, 0.0, 0, {HitKind::NonFinitePath});
            return r;
        }
        if (path.wind.isZero(0.0))
            return checkPath(path.air);
        const bool airplane = path.air.family == PathFamily::DubinsAirplane;
        if (airplane ? !finiteFields(path.air.dubinsAirplane) : !finiteFields(path.air.csc))
        {
            keepFirst(r, 0.0, 0, {HitKind::NonFinitePath});
            return r;
        }
        // the work first: the chords every piece takes, before anything is allocated
        double chords = 0.0;
        bool finiteCurvature = true;
        forEachWindPiece(path, [&](const WindPiece &p) {
            if (p.length > 0.0 && !finite(p.curvature))
                finiteCurvature = false;
            chords += windChords(p.length, p.curvature);
            return true;
        });
        if (!finiteCurvature)
        {
            keepFirst(r, 0.0, 0, {HitKind::NonFinitePath});
            return r;
        }
        if (!(chords <= static_cast<double>(PathBounds::maxCheckedSamples)))
        {
            std::ostringstream o;
            o << "World::checkPath(WindPath): the ground path of " << path.air.length() << " m of air arc length needs "
              << chords << " chords at the tolerance of " << kWindChordTolerance
              << " m, more than the PathBounds::maxCheckedSamples = " << PathBounds::maxCheckedSamples
              << " one check takes";
            throw std::invalid_argument(o.str());
        }
        if (chords == 0.0)
        {
            // a path of length 0 is its start point
            checkSegmentPiece(path.air.sample(0.0).position, Eigen::Vector3d::UnitX(), 0.0, 0, 0.0, r);
            return r;
        }
        forEachWindPiece(path, [&](const WindPiece &p) {
            checkWindPiece(*this, p, r);
            return r.valid;
        });
        return r;
    }
}  // namespace csc3d
