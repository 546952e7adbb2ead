#include "csc3d/world/World.h"

#include "csc3d/core/Bounds.h"
#include "csc3d/world/PathCollisionChecker.h"

#include "WorldChecks.h"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/collision_object.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <mutex>
#include <sstream>
#include <stdexcept>

namespace csc3d
{
    namespace
    {
        std::intptr_t indexOf(const fcl::CollisionObjectd *o)
        {
            return reinterpret_cast<std::intptr_t>(o->getUserData()) - 1;  // -1: the query
        }

        bool collectCallback(fcl::CollisionObjectd *o1, fcl::CollisionObjectd *o2, void *data)
        {
            auto *out = static_cast<std::vector<int> *>(data);
            std::intptr_t i = indexOf(o1);
            if (i < 0)
                i = indexOf(o2);
            if (i >= 0)
                out->push_back(static_cast<int>(i));
            return false;  // keep going: collect them all
        }

        struct DistanceData
        {
            const std::vector<Obstacle> *obstacles;
            Eigen::Vector3d p;
            double best{kInf};
            int nearest{-1};
        };

        bool distanceCallback(fcl::CollisionObjectd *o1, fcl::CollisionObjectd *o2, void *data, double &dist)
        {
            auto *d = static_cast<DistanceData *>(data);
            std::intptr_t i = indexOf(o1);
            if (i < 0)
                i = indexOf(o2);
            if (i < 0)
                return false;
            const double s = (*d->obstacles)[static_cast<std::size_t>(i)].signedDistance(d->p);
            if (s < d->best)
            {
                d->best = s;
                d->nearest = static_cast<int>(i);
            }
            dist = std::max(d->best, 0.0);
            return d->best < 0.0;  // inside an obstacle: that answers the query
        }

        /** A query object for the broad phase: a box covering [lo, hi]. */
        fcl::CollisionObjectd makeQuery(const Eigen::Vector3d &lo, const Eigen::Vector3d &hi)
        {
            auto box = std::make_shared<fcl::Boxd>(hi - lo);
            fcl::Transform3d tf = fcl::Transform3d::Identity();
            tf.translation() = 0.5 * (lo + hi);
            return fcl::CollisionObjectd(box, tf);
        }
    }  // namespace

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
    // The broad phase

    struct World::BroadPhase
    {
        fcl::DynamicAABBTreeCollisionManagerd manager;
        std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
        /** Objects made but not yet in the manager; the tree is built in bulk on the next query. */
        std::atomic<bool> dirty{false};
        std::mutex mutex;

        void add(const Obstacle &o, std::size_t index)
        {
            auto cyl = std::make_shared<fcl::Cylinderd>(o.radius, o.height);
            fcl::Transform3d tf = fcl::Transform3d::Identity();
            tf.translation() = Eigen::Vector3d(o.centre.x(), o.centre.y(), 0.5 * o.height);
            auto obj = std::make_unique<fcl::CollisionObjectd>(cyl, tf);
            obj->setUserData(reinterpret_cast<void *>(static_cast<std::intptr_t>(index) + 1));
            objects.push_back(std::move(obj));
            dirty.store(true, std::memory_order_release);
        }

        /** Builds the tree if objects were added since the last query. */
        const fcl::DynamicAABBTreeCollisionManagerd &ready()
        {
            if (dirty.load(std::memory_order_acquire))
            {
                std::lock_guard<std::mutex> lock(mutex);
                if (dirty.load(std::memory_order_relaxed))
                {
                    manager.clear();
                    std::vector<fcl::CollisionObjectd *> all;
                    all.reserve(objects.size());
                    for (auto &o : objects)
                        all.push_back(o.get());
                    manager.registerObjects(all);  // bulk build of a balanced tree
                    manager.setup();
                    dirty.store(false, std::memory_order_release);
                }
            }
            return manager;
        }
    };

    // ---------------------------------------------------------------------------------------
    // World

    World::World()
      : broad_(std::make_unique<BroadPhase>())
      , lo_(Eigen::Vector3d::Constant(-kInf))
      , hi_(Eigen::Vector3d::Constant(kInf))
    {
    }

    World::World(const World &other)
      : obstacles_(other.obstacles_)
      , broad_(std::make_unique<BroadPhase>())
      , hasBounds_(other.hasBounds_)
      , lo_(other.lo_)
      , hi_(other.hi_)
      , minAltitude_(other.minAltitude_)
    {
        rebuild();
    }

    World::World(World &&other) noexcept = default;

    World &World::operator=(const World &other)
    {
        if (this != &other)
        {
            World copy(other);
            *this = std::move(copy);
        }
        return *this;
    }

    World &World::operator=(World &&other) noexcept = default;

    World::~World() = default;

    void World::rebuild()
    {
        broad_ = std::make_unique<BroadPhase>();
        for (std::size_t i = 0; i < obstacles_.size(); ++i)
            broad_->add(obstacles_[i], i);
    }

    void World::registerLast()
    {
        if (!broad_)
            broad_ = std::make_unique<BroadPhase>();
        broad_->add(obstacles_.back(), obstacles_.size() - 1);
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
        obstacles_.push_back(std::move(o));
        registerLast();
        return obstacles_.size() - 1;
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
        obstacles_.push_back(std::move(o));
        registerLast();
        return obstacles_.size() - 1;
    }

    const Obstacle *World::findObstacle(const std::string &name) const
    {
        for (const Obstacle &o : obstacles_)
            if (o.name == name)
                return &o;
        return nullptr;
    }

    std::vector<int> World::candidates(const Eigen::Vector3d &lo, const Eigen::Vector3d &hi) const
    {
        std::vector<int> out;
        if (obstacles_.empty())
            return out;
        const auto &manager = broad_->ready();
        fcl::CollisionObjectd query = makeQuery(lo, hi);
        manager.collide(&query, &out, collectCallback);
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
            if (obstacles_[static_cast<std::size_t>(i)].contains(p, kTolerance))
                return {HitKind::Obstacle, i};
        return {};
    }

    std::string World::hitName(HitKind kind, int obstacle) const
    {
        if (kind == HitKind::Obstacle && obstacle >= 0 && static_cast<std::size_t>(obstacle) < obstacles_.size())
            return obstacles_[static_cast<std::size_t>(obstacle)].name;
        return hitKindName(kind);
    }

    bool World::isStateValid(const Eigen::Vector3d &p) const
    {
        return !collidingWith(p);
    }

    double World::obstacleDistance(const Eigen::Vector3d &p, int *nearest) const
    {
        if (nearest)
            *nearest = -1;
        if (obstacles_.empty())
            return kInf;
        const auto &manager = broad_->ready();
        fcl::CollisionObjectd query = makeQuery(p, p);
        DistanceData data{&obstacles_, p};
        manager.distance(&query, &data, distanceCallback);
        if (nearest)
            *nearest = data.nearest;
        return data.best;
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
            first.keep(firstArcHit(arc, obstacles_[static_cast<std::size_t>(only)], kTolerance, first.best),
                       {HitKind::Obstacle, only});
        else
        {
            first.keep(firstArcBelow(arc, 2, floor() - kTolerance), {floorKind()});
            if (hasBounds_)
                first.keep(firstArcExit(arc, (lo_.array() - kTolerance).matrix(), (hi_.array() + kTolerance).matrix()),
                           {HitKind::Bounds});
        }
        if (only < 0 && !obstacles_.empty())
        {
            Eigen::Vector3d lo, hi;
            arcBoundingBox(arc, lo, hi);
            const double g = kTolerance + kBroadPhaseSlack;
            for (int i : candidates(lo.array() - g, hi.array() + g))
            {
                const Obstacle &o = obstacles_[static_cast<std::size_t>(i)];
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
            first.keep(firstSegmentHit(a, d, len, obstacles_[static_cast<std::size_t>(only)], kTolerance, first.best),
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
        if (only < 0 && !obstacles_.empty())
        {
            const Eigen::Vector3d b = a + len * d;
            const double g = kTolerance + kBroadPhaseSlack;
            for (int i : candidates(a.cwiseMin(b).array() - g, a.cwiseMax(b).array() + g))
            {
                const Obstacle &o = obstacles_[static_cast<std::size_t>(i)];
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
            const double s = firstHelixHit(helix, obstacles_[static_cast<std::size_t>(only)], kTolerance, kInf);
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
        if (!obstacles_.empty())
        {
            Eigen::Vector3d lo, hi;
            arcBoundingBox(base, lo, hi);
            lo.z() = std::min(a.z(), b.z());
            hi.z() = std::max(a.z(), b.z());
            const double g = kTolerance + kBroadPhaseSlack;
            for (int i : candidates(lo.array() - g, hi.array() + g))
            {
                const Obstacle &o = obstacles_[static_cast<std::size_t>(i)];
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
        if (obstacle < 0 || static_cast<std::size_t>(obstacle) >= obstacles_.size())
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
