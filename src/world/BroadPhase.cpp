// The broad phase: FCL boxes around groups of neighbouring obstacles in an FCL dynamic AABB tree.
#include "BroadPhase.h"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision_object.h>

#include <algorithm>
#include <limits>

namespace csc3d
{
    namespace world_detail
    {
        namespace
        {
            /** A leaf's box is grown by this much (metres) beyond its obstacles' boxes, so that
                rounding in FCL's box arithmetic cannot leave an obstacle out of it; the
                obstacles themselves are tested exactly. */
            constexpr double kLeafSlack = 1e-3;

            /** The box FCL gives an fcl::Cylinder of the obstacle placed at half its height. */
            fcl::AABBd boxOf(const Obstacle &o)
            {
                const double half = 0.5 * o.height;
                return fcl::AABBd(Eigen::Vector3d(o.centre.x() - o.radius, o.centre.y() - o.radius, half - half),
                                  Eigen::Vector3d(o.centre.x() + o.radius, o.centre.y() + o.radius, half + half));
            }

            /** The low 32 bits of \e v spread to the even bits of the result (a Morton code's half). */
            std::uint64_t spread(std::uint64_t v)
            {
                v &= 0xffffffffULL;
                v = (v | (v << 16)) & 0x0000ffff0000ffffULL;
                v = (v | (v << 8)) & 0x00ff00ff00ff00ffULL;
                v = (v | (v << 4)) & 0x0f0f0f0f0f0f0f0fULL;
                v = (v | (v << 2)) & 0x3333333333333333ULL;
                v = (v | (v << 1)) & 0x5555555555555555ULL;
                return v;
            }

            /** The obstacles' indices in the Morton order of their centres. */
            std::vector<std::uint32_t> mortonOrder(const std::vector<Obstacle> &obstacles)
            {
                Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
                for (const Obstacle &o : obstacles)
                {
                    lo = lo.cwiseMin(o.centre);
                    hi = hi.cwiseMax(o.centre);
                }
                const Eigen::Vector2d span = (hi - lo).cwiseMax(Eigen::Vector2d::Constant(1e-300));
                constexpr double cells = 4294967295.0;  // 2^32 - 1 cells an axis
                std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(obstacles.size());
                for (std::size_t i = 0; i < obstacles.size(); ++i)
                {
                    const Eigen::Vector2d t = ((obstacles[i].centre - lo).array() / span.array()).min(1.0).max(0.0);
                    const auto x = static_cast<std::uint64_t>(t.x() * cells), y = static_cast<std::uint64_t>(t.y() * cells);
                    keyed[i] = {spread(x) | (spread(y) << 1), static_cast<std::uint32_t>(i)};
                }
                std::sort(keyed.begin(), keyed.end());
                std::vector<std::uint32_t> order(obstacles.size());
                for (std::size_t i = 0; i < keyed.size(); ++i)
                    order[i] = keyed[i].second;
                return order;
            }
        }  // namespace

        struct BroadPhase::Tree
        {
            fcl::DynamicAABBTreeCollisionManagerd manager;
            /** The leaves' FCL objects; a leaf's user data is its index + 1 (0: the query). */
            std::vector<std::unique_ptr<fcl::CollisionObjectd>> leaves;
            /** Obstacle indices, leaf by leaf: leaf k holds order[first[k]] to order[first[k + 1] - 1]. */
            std::vector<std::uint32_t> order, first;

            explicit Tree(const std::vector<Obstacle> &obstacles) : order(mortonOrder(obstacles))
            {
                for (std::size_t begin = 0; begin < order.size(); begin += kLeafObstacles)
                {
                    const std::size_t end = std::min(order.size(), begin + kLeafObstacles);
                    fcl::AABBd box = boxOf(obstacles[order[begin]]);
                    for (std::size_t i = begin + 1; i < end; ++i)
                        box += boxOf(obstacles[order[i]]);
                    const Eigen::Vector3d grow = Eigen::Vector3d::Constant(kLeafSlack);
                    fcl::Transform3d tf = fcl::Transform3d::Identity();
                    tf.translation() = 0.5 * (box.min_ + box.max_);
                    auto leaf = std::make_unique<fcl::CollisionObjectd>(
                        std::make_shared<fcl::Boxd>(box.max_ - box.min_ + 2.0 * grow), tf);
                    leaf->setUserData(reinterpret_cast<void *>(static_cast<std::intptr_t>(leaves.size()) + 1));
                    leaves.push_back(std::move(leaf));
                    first.push_back(static_cast<std::uint32_t>(begin));
                }
                first.push_back(static_cast<std::uint32_t>(order.size()));
                std::vector<fcl::CollisionObjectd *> all;
                all.reserve(leaves.size());
                for (auto &leaf : leaves)
                    all.push_back(leaf.get());
                manager.registerObjects(all);  // bulk build of a balanced tree
                manager.setup();
            }

            /** The leaf that o1 or o2 is (the other is the query), or -1. */
            static std::intptr_t leafOf(const fcl::CollisionObjectd *o1, const fcl::CollisionObjectd *o2)
            {
                const std::intptr_t i = reinterpret_cast<std::intptr_t>(o1->getUserData()) - 1;
                return i >= 0 ? i : reinterpret_cast<std::intptr_t>(o2->getUserData()) - 1;
            }
        };

        namespace
        {
            /** A query object for the tree: a box covering [lo, hi]. */
            fcl::CollisionObjectd makeQuery(const Eigen::Vector3d &lo, const Eigen::Vector3d &hi)
            {
                auto box = std::make_shared<fcl::Boxd>(hi - lo);
                fcl::Transform3d tf = fcl::Transform3d::Identity();
                tf.translation() = 0.5 * (lo + hi);
                return fcl::CollisionObjectd(box, tf);
            }

            template <class Tree>
            struct Query
            {
                const Tree *tree;
                const std::vector<Obstacle> *obstacles;
                fcl::AABBd box;
                std::vector<int> *out;
                Eigen::Vector3d p;
                double best{std::numeric_limits<double>::infinity()};
                int nearest{-1};

                /** The obstacle indices of \e leaf. */
                template <class F>
                void forEach(std::intptr_t leaf, F &&f) const
                {
                    const auto k = static_cast<std::size_t>(leaf);
                    for (std::uint32_t i = tree->first[k]; i < tree->first[k + 1]; ++i)
                        f(static_cast<int>(tree->order[i]));
                }
            };
        }  // namespace

        BroadPhase::BroadPhase() = default;
        BroadPhase::~BroadPhase() = default;

        const BroadPhase::Tree &BroadPhase::ready(const std::vector<Obstacle> &obstacles) const
        {
            if (dirty_.load(std::memory_order_acquire))
            {
                std::lock_guard<std::mutex> lock(mutex_);
                if (dirty_.load(std::memory_order_relaxed))
                {
                    tree_ = std::make_unique<Tree>(obstacles);
                    dirty_.store(false, std::memory_order_release);
                }
            }
            return *tree_;
        }

        void BroadPhase::collide(const std::vector<Obstacle> &obstacles, const Eigen::Vector3d &lo,
                                 const Eigen::Vector3d &hi, std::vector<int> &out) const
        {
            if (obstacles.empty())
                return;
            const Tree &tree = ready(obstacles);
            fcl::CollisionObjectd query = makeQuery(lo, hi);
            Query<Tree> q{&tree, &obstacles, query.getAABB(), &out, {}};
            const auto callback = [](fcl::CollisionObjectd *o1, fcl::CollisionObjectd *o2, void *data) {
                auto *q = static_cast<Query<Tree> *>(data);
                const std::intptr_t leaf = Tree::leafOf(o1, o2);
                if (leaf >= 0)
                    q->forEach(leaf, [q](int i) {
                        if (boxOf((*q->obstacles)[static_cast<std::size_t>(i)]).overlap(q->box))
                            q->out->push_back(i);
                    });
                return false;  // keep going: collect them all
            };
            tree.manager.collide(&query, &q, callback);
        }

        double BroadPhase::distance(const std::vector<Obstacle> &obstacles, const Eigen::Vector3d &p, int &nearest) const
        {
            nearest = -1;
            if (obstacles.empty())
                return std::numeric_limits<double>::infinity();
            const Tree &tree = ready(obstacles);
            fcl::CollisionObjectd query = makeQuery(p, p);
            Query<Tree> q{&tree, &obstacles, query.getAABB(), nullptr, p};
            const auto callback = [](fcl::CollisionObjectd *o1, fcl::CollisionObjectd *o2, void *data, double &dist) {
                auto *q = static_cast<Query<Tree> *>(data);
                const std::intptr_t leaf = Tree::leafOf(o1, o2);
                if (leaf < 0)
                    return false;
                q->forEach(leaf, [q](int i) {
                    const double s = (*q->obstacles)[static_cast<std::size_t>(i)].signedDistance(q->p);
                    if (s < q->best)
                    {
                        q->best = s;
                        q->nearest = i;
                    }
                });
                dist = std::max(q->best, 0.0);
                return q->best < 0.0;  // inside an obstacle: that answers the query
            };
            tree.manager.distance(&query, &q, callback);
            nearest = q.nearest;
            return q.best;
        }
    }  // namespace world_detail
}  // namespace csc3d
