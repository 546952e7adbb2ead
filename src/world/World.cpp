#include "csc3d/world/World.h"

#include "csc3d/core/Bounds.h"
#include "csc3d/world/PathCollisionChecker.h"

#include "BroadPhase.h"
#include "WorldChecks.h"


#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace csc3d
{
    // ---------------------------------------------------------------------------------------
    // Obstacle

    bool Obstacle::contains(const Eigen::Vector3d &p, double grow) const
    {
        if (p.z() < -grow || p.z() > height + grow)
            return false;
        const double dx = p.x() - centre.x(), dy = p.y() - centre.y();
        const double R = radius + grow;
        return dx * dx + dy * dy <= R * R;
    }

    double Obstacle::signedDistance(const Eigen::Vector3d &p) const
    {
        const double rho = std::hypot(p.x() - centre.x(), p.y() - centre.y());
        const double dr = rho - radius;
        if (dr <= 0.0 && p.z() >= 0.0 && p.z() <= height)
            return -std::min({-dr, p.z(), height - p.z()});
        const double dz = std::max({0.0, -p.z(), p.z() - height});
        const double h = std::max(dr, 0.0);
        return std::sqrt(h * h + dz * dz);
    }

    // ---------------------------------------------------------------------------------------
    // The store

    struct World::Store
    {
        std::vector<Obstacle> obstacles;
        world_detail::BroadPhase broad;

        Store() = default;
        explicit Store(const std::vector<Obstacle> &o) : obstacles(o) {}

        /** The store of a world with no obstacles, shared by every such world. */
        static const std::shared_ptr<Store> &empty()
        {
            static const std::shared_ptr<Store> none = std::make_shared<Store>();
            return none;
        }
    };

    // ---------------------------------------------------------------------------------------
    // World

    World::World()
      : store_(Store::empty())
      , lo_(Eigen::Vector3d::Constant(-kInf))
      , hi_(Eigen::Vector3d::Constant(kInf))
    {
    }

    World::World(const World &other) = default;

    World::World(World &&other) noexcept
      : store_(std::exchange(other.store_, Store::empty()))
      , hasBounds_(other.hasBounds_)
      , lo_(other.lo_)
      , hi_(other.hi_)
      , minAltitude_(other.minAltitude_)
    {
    }

    World &World::operator=(const World &other) = default;

    World &World::operator=(World &&other) noexcept
    {
        if (this != &other)
        {
            store_ = std::exchange(other.store_, Store::empty());
            hasBounds_ = other.hasBounds_;
            lo_ = other.lo_;
            hi_ = other.hi_;
            minAltitude_ = other.minAltitude_;
        }
        return *this;
    }

    World::~World() = default;

    const std::vector<Obstacle> &World::obstacles() const { return store_->obstacles; }

    std::size_t World::size() const { return store_->obstacles.size(); }

    std::size_t World::add(Obstacle o)
    {
        if (store_.use_count() > 1)  // shared with a copy (or the empty store): this world's own from now on
            store_ = std::make_shared<Store>(store_->obstacles);
        store_->obstacles.push_back(std::move(o));
        store_->broad.invalidate();
        return store_->obstacles.size() - 1;
    }

    void World::setBounds(const Eigen::Vector3d &lo, const Eigen::Vector3d &hi)
    {
        if (!lo.allFinite() || !hi.allFinite())
            throw std::invalid_argument("world bounds: every component must be a finite number");
        for (int k = 0; k < 3; ++k)
            if (!(lo[k] < hi[k]))
                throw std::invalid_argument("world bounds: min must be below max on every axis (axis " +
                                            std::string(1, "xyz"[k]) + ")");
        lo_ = lo;
        hi_ = hi;
        hasBounds_ = true;
    }

    void World::clearBounds()
    {
        lo_ = Eigen::Vector3d::Constant(-kInf);
        hi_ = Eigen::Vector3d::Constant(kInf);
        hasBounds_ = false;
    }

    void World::setMinAltitude(double altitude)
    {
        if (!finite(altitude) || altitude < 0.0)
            throw std::invalid_argument("world min_altitude: must be a finite number >= 0");
        minAltitude_ = altitude;
    }

    namespace
    {
        /** Checks the name and centre every obstacle has; returns the "<kind> '<name>': " prefix. */
        std::string checkObstacle(const char *kind, const std::string &name, const Eigen::Vector2d &centre)
        {
            if (name.empty())
                throw std::invalid_argument(std::string(kind) + ": the name must not be empty");
            const std::string what = std::string(kind) + " '" + name + "': ";
            if (!centre.allFinite())
                throw std::invalid_argument(what + "center must be finite");
            return what;
        }
    }  // namespace

    std::size_t World::addBuilding(const std::string &name, const Eigen::Vector2d &centre, double side, double height,
                                   double margin)
    {
        const std::string what = checkObstacle("building", name, centre);
        if (!finite(side) || side <= 0.0)
            throw std::invalid_argument(what + "side must be a positive number");
        if (!finite(height) || height <= 0.0)
            throw std::invalid_argument(what + "height must be a positive number");
        if (!finite(margin) || margin < 0.0)
            throw std::invalid_argument(what + "safety margin must be a number >= 0");
        Obstacle o;
        o.kind = Obstacle::Kind::Building;
        o.name = name;
        o.centre = centre;
        o.side = side;
        o.margin = margin;
        o.radius = side / std::sqrt(2.0) + margin;
        if (!finite(o.radius))
            throw std::invalid_argument(what + "side / sqrt(2) + safety margin overflows");
        o.height = height;
        return add(std::move(o));
    }

    std::size_t World::addCylinder(const std::string &name, const Eigen::Vector2d &centre, double radius, double height)
    {
        const std::string what = checkObstacle("cylinder", name, centre);
        if (!finite(radius) || radius <= 0.0)
            throw std::invalid_argument(what + "radius must be a positive number");
        if (!finite(height) || height <= 0.0)
            throw std::invalid_argument(what + "height must be a positive number");
        Obstacle o;
        o.kind = Obstacle::Kind::Cylinder;
        o.name = name;
        o.centre = centre;
        o.radius = radius;
        o.height = height;
        return add(std::move(o));
    }

    const Obstacle *World::findObstacle(const std::string &name) const
    {
        for (const Obstacle &o : obstacles())
            if (o.name == name)
                return &o;
        return nullptr;
    }

    std::vector<int> World::candidates(const Eigen::Vector3d &lo, const Eigen::Vector3d &hi) const
    {
        std::vector<int> out;
        store_->broad.collide(store_->obstacles, lo, hi, out);
        return out;
    }

    Hit World::collidingWith(const Eigen::Vector3d &p) const
    {
        if (!p.allFinite())
            return {HitKind::Bounds};
        if (p.z() < floor() - kTolerance)
            return {floorKind()};
        for (int k = 0; k < 3; ++k)
            if (p[k] < lo_[k] - kTolerance || p[k] > hi_[k] + kTolerance)
                return {HitKind::Bounds};
        const double g = kTolerance + kBroadPhaseSlack;
        for (int i : candidates(p.array() - g, p.array() + g))
            if (obstacles()[static_cast<std::size_t>(i)].contains(p, kTolerance))
                return {HitKind::Obstacle, i};
        return {};
    }

    std::string World::hitName(HitKind kind, int obstacle) const
    {
        if (kind == HitKind::Obstacle && obstacle >= 0 && static_cast<std::size_t>(obstacle) < obstacles().size())
            return obstacles()[static_cast<std::size_t>(obstacle)].name;
        return hitKindName(kind);
    }

    bool World::isStateValid(const Eigen::Vector3d &p) const
    {
        return !collidingWith(p);
    }

    double World::obstacleDistance(const Eigen::Vector3d &p, int *nearest) const
    {
        int found = -1;
        const double d = store_->broad.distance(store_->obstacles, p, found);
        if (nearest)
            *nearest = found;
        return d;
    }

    double World::clearance(const Eigen::Vector3d &p) const
    {
        double d = p.z() - floor();
        for (int k = 0; k < 3; ++k)
            d = std::min({d, p[k] - lo_[k], hi_[k] - p[k]});
        return std::min(d, obstacleDistance(p));
    }

    // ---------------------------------------------------------------------------------------
    // Path checks

    void World::checkArcPiece(const CircularArc &arc, int piece, double offset, PathCheckResult &r, int only) const
    {
        FirstHit first;
        if (only >= 0)
            first.keep(firstArcHit(arc, obstacles()[static_cast<std::size_t>(only)], kTolerance, first.best),
                       {HitKind::Obstacle, only});
        else
        {
            first.keep(firstArcBelow(arc, 2, floor() - kTolerance), {floorKind()});
            if (hasBounds_)
                first.keep(firstArcExit(arc, (lo_.array() - kTolerance).matrix(), (hi_.array() + kTolerance).matrix()),
                           {HitKind::Bounds});
        }
        if (only < 0 && !obstacles().empty())
        {
            Eigen::Vector3d lo, hi;
            arcBoundingBox(arc, lo, hi);
            const double g = kTolerance + kBroadPhaseSlack;
            for (int i : candidates(lo.array() - g, hi.array() + g))
            {
                const Obstacle &o = obstacles()[static_cast<std::size_t>(i)];
                first.keep(firstArcHit(arc, o, kTolerance, first.best), {HitKind::Obstacle, i});
            }
        }
        if (first.best < kInf)
            keepFirst(r, offset + first.best, piece, first.what);
    }

    void World::checkSegmentPiece(const Eigen::Vector3d &a, const Eigen::Vector3d &d, double len, int piece,
                                  double offset, PathCheckResult &r, int only) const
    {
        FirstHit first;
        if (only >= 0)
            first.keep(firstSegmentHit(a, d, len, obstacles()[static_cast<std::size_t>(only)], kTolerance, first.best),
                       {HitKind::Obstacle, only});
        else
        {
            const Eigen::Vector3d up = Eigen::Vector3d::Constant(kInf);
            first.keep(firstSegmentExit(a, d, len, Eigen::Vector3d(-kInf, -kInf, floor() - kTolerance), up),
                       {floorKind()});
            if (hasBounds_)
                first.keep(firstSegmentExit(a, d, len, (lo_.array() - kTolerance).matrix(),
                                            (hi_.array() + kTolerance).matrix()),
                           {HitKind::Bounds});
        }
        if (only < 0 && !obstacles().empty())
        {
            const Eigen::Vector3d b = a + len * d;
            const double g = kTolerance + kBroadPhaseSlack;
            for (int i : candidates(a.cwiseMin(b).array() - g, a.cwiseMax(b).array() + g))
            {
                const Obstacle &o = obstacles()[static_cast<std::size_t>(i)];
                first.keep(firstSegmentHit(a, d, len, o, kTolerance, first.best), {HitKind::Obstacle, i});
            }
        }
        if (first.best < kInf)
            keepFirst(r, offset + first.best, piece, first.what);
    }

    void World::checkHelixPiece(const Helix &helix, int piece, double offset, PathCheckResult &r, int only) const
    {
        if (only >= 0)
        {
            const double s = firstHelixHit(helix, obstacles()[static_cast<std::size_t>(only)], kTolerance, kInf);
            if (s < kInf)
                keepFirst(r, offset + s, piece, {HitKind::Obstacle, only});
            return;
        }
        // Horizontally the helix is its horizontal arc (within one turn it reaches every
        // position it ever will); its height is linear in the length along it.
        const double L = helix.length();
        const CircularArc base = helix.horizontalArc();
        const double perHorizontal = helix.horizontalLength() > 0.0 ? L / helix.horizontalLength() : 1.0;
        const Eigen::Vector3d a = helix.point(0.0), b = helix.point(helix.angle);
        const double dz = L > 0.0 ? (b.z() - a.z()) / L : 0.0;
        FirstHit first;
        first.keep(firstSegmentExit(Eigen::Vector3d(0, 0, a.z()), Eigen::Vector3d(0, 0, dz), L,
                                    Eigen::Vector3d(-kInf, -kInf, floor() - kTolerance), Eigen::Vector3d::Constant(kInf)),
                   {floorKind()});
        if (hasBounds_)
        {
            const Eigen::Vector3d lo = (lo_.array() - kTolerance).matrix(), hi = (hi_.array() + kTolerance).matrix();
            first.keep(firstSegmentExit(Eigen::Vector3d(0, 0, a.z()), Eigen::Vector3d(0, 0, dz), L,
                                        Eigen::Vector3d(-kInf, -kInf, lo.z()), Eigen::Vector3d(kInf, kInf, hi.z())),
                       {HitKind::Bounds});
            for (int k = 0; k < 2; ++k)
                first.keep(perHorizontal * base.radius * firstAngleOutside(base, k, lo[k], hi[k]), {HitKind::Bounds});
        }
        if (!obstacles().empty())
        {
            Eigen::Vector3d lo, hi;
            arcBoundingBox(base, lo, hi);
            lo.z() = std::min(a.z(), b.z());
            hi.z() = std::max(a.z(), b.z());
            const double g = kTolerance + kBroadPhaseSlack;
            for (int i : candidates(lo.array() - g, hi.array() + g))
            {
                const Obstacle &o = obstacles()[static_cast<std::size_t>(i)];
                first.keep(firstHelixHit(helix, o, kTolerance, first.best), {HitKind::Obstacle, i});
            }
        }
        if (first.best < kInf)
            keepFirst(r, offset + first.best, piece, first.what);
    }

    PathCheckResult World::checkHelix(const Helix &helix) const
    {
        PathCheckResult r;
        if (!helix.centre.allFinite() || !helix.radial.allFinite() || !helix.startTangent.allFinite() ||
            !finite(helix.radius) || !finite(helix.angle) || !finite(helix.climb) || !finite(helix.length()))
        {
            keepFirst(r, 0.0, 0, {HitKind::NonFinitePath});
            return r;
        }
        checkHelixPiece(helix, 0, 0.0, r);
        return r;
    }

    PathCheckResult World::checkPath(const DubinsAirplanePath &path) const { return checkPathIn(path, -1); }

    PathCheckResult World::checkPathIn(const DubinsAirplanePath &path, int only) const
    {
        PathCheckResult r;
        if (!path.ok())
        {
            keepFirst(r, 0.0, 0, {HitKind::UnsolvedPath});
            return r;
        }
        if (!finiteFields(path))
        {
            keepFirst(r, 0.0, 0, {HitKind::NonFinitePath});
            return r;
        }
        double offset = 0.0;
        for (std::size_t i = 0; i < path.pieces.size() && r.valid; ++i)
        {
            const DubinsAirplanePiece &p = path.pieces[i];
            const int piece = static_cast<int>(i);
            switch (p.kind)
            {
                case DubinsPieceKind::Transition:
                    checkArcPiece(p.transitionArc(), piece, offset, r, only);
                    break;
                case DubinsPieceKind::Helix:
                    checkHelixPiece(p.helix(), piece, offset, r, only);
                    break;
                case DubinsPieceKind::Straight:
                    checkSegmentPiece(p.start, p.at(0.0).tangent, p.length, piece, offset, r, only);
                    break;
            }
            offset += p.length;
        }
        return r;
    }

    PathCheckResult World::checkPath(const FlyablePath &path) const
    {
        return path.family == PathFamily::DubinsAirplane ? checkPath(path.dubinsAirplane) : checkPath(path.csc);
    }

    PathCheckResult World::checkPathAgainst(const FlyablePath &path, int obstacle) const
    {
        if (obstacle < 0 || static_cast<std::size_t>(obstacle) >= obstacles().size())
            return PathCheckResult();
        return path.family == PathFamily::DubinsAirplane ? checkPathIn(path.dubinsAirplane, obstacle)
                                                         : checkPathIn(path.csc, obstacle);
    }

    PathCheckResult World::checkArc(const CircularArc &arc) const
    {
        PathCheckResult r;
        if (!arc.centre.allFinite() || !arc.radial.allFinite() || !arc.startTangent.allFinite() ||
            !finite(arc.radius) || !finite(arc.angle))
        {
            keepFirst(r, 0.0, 0, {HitKind::NonFinitePath});
            return r;
        }
        checkArcPiece(arc, 0, 0.0, r);
        return r;
    }

    PathCheckResult World::checkSegment(const Eigen::Vector3d &a, const Eigen::Vector3d &b) const
    {
        PathCheckResult r;
        if (!a.allFinite() || !b.allFinite())
        {
            keepFirst(r, 0.0, 0, {HitKind::NonFinitePath});
            return r;
        }
        const Eigen::Vector3d ab = b - a;
        const double len = ab.norm();
        const Eigen::Vector3d d = len > 0.0 ? Eigen::Vector3d(ab / len) : Eigen::Vector3d::UnitX();
        checkSegmentPiece(a, d, len, 0, 0.0, r);
        return r;
    }

    PathCheckResult World::checkPath(const CSCPath &path) const { return checkPathIn(path, -1); }

    PathCheckResult World::checkPathIn(const CSCPath &path, int only) const
    {
        PathCheckResult r;
        if (!path.ok())
        {
            keepFirst(r, 0.0, 0, {HitKind::UnsolvedPath});
            return r;
        }
        const CircularArc &a1 = path.arc1, &a2 = path.arc2;
        if (!finiteFields(path))
        {
            keepFirst(r, 0.0, 0, {HitKind::NonFinitePath});
            return r;
        }
        const double l1 = a1.length();
        checkArcPiece(a1, 0, 0.0, r, only);
        if (!r.valid)
            return r;
        const Eigen::Vector3d p1 = arcPoint(a1, a1.radius > 0.0 ? a1.angle : 0.0);
        checkSegmentPiece(p1, path.direction, std::max(0.0, path.straight), 1, l1, r, only);
        if (!r.valid)
            return r;
        checkArcPiece(a2, 2, l1 + std::max(0.0, path.straight), r, only);
        return r;
    }
}  // namespace csc3d
