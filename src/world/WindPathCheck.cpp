// The ground path of a path in wind against the world (docs/wind.md section 6): chords of the
// air path's ground image, each checked against the world grown by its bound.
#include "csc3d/world/World.h"

#include "csc3d/core/Bounds.h"
#include "csc3d/core/WindPieces.h"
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
        const double chords = windPathChords(path);
        if (std::isinf(chords))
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
