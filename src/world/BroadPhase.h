#ifndef CSC3D_SRC_WORLD_BROAD_PHASE_H
#define CSC3D_SRC_WORLD_BROAD_PHASE_H

// The broad phase of a World's obstacles; internal to csc3d::world, not installed.

#include "csc3d/world/Obstacle.h"

#include <Eigen/Core>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

namespace csc3d
{
    namespace world_detail
    {
        /** \brief Which obstacles a box may touch, and the nearest obstacle to a point, through
            an FCL dynamic AABB tree (docs/method.md section 9, "The broad phase").

            The tree's leaves are FCL boxes, each around kLeafObstacles obstacles that are
            neighbours in the Morton order of their centres; a leaf that a query reaches is
            opened and each of its obstacles tested against the query by its own axis-aligned
            box, the one FCL gives an fcl::Cylinder standing on the ground: [cx - r, cx + r] x
            [cy - r, cy + r] x [0, h]. So collide() finds exactly the obstacles whose box
            overlaps the query's, as a tree of one fcl::Cylinder a leaf does, for about a third
            of its memory (docs/method.md measures both).

            The tree is built in bulk on the first query after obstacles are added (invalidate());
            queries are const and thread-safe. */
        class BroadPhase
        {
        public:
            /** \brief Obstacles a leaf holds (docs/method.md section 9, "The broad phase", measures
                the choice). */
            static constexpr std::size_t kLeafObstacles = 4;

            BroadPhase();
            ~BroadPhase();
            BroadPhase(const BroadPhase &) = delete;
            BroadPhase &operator=(const BroadPhase &) = delete;

            /** \brief Forgets the tree: the obstacles changed. */
            void invalidate() { dirty_.store(true, std::memory_order_release); }

            /** \brief Appends to \e out the indices of the obstacles of \e obstacles whose box
                overlaps (closed) the box [lo, hi] as FCL makes it (an fcl::Box of size hi - lo
                at (lo + hi) / 2), in no particular order. */
            void collide(const std::vector<Obstacle> &obstacles, const Eigen::Vector3d &lo, const Eigen::Vector3d &hi,
                         std::vector<int> &out) const;

            /** \brief The least Obstacle::signedDistance() from \e p over \e obstacles (+infinity
                when there are none); \e nearest receives its index. Stops early at an obstacle
                that contains \e p. */
            double distance(const std::vector<Obstacle> &obstacles, const Eigen::Vector3d &p, int &nearest) const;

        private:
            struct Tree;
            /** The tree of \e obstacles, built if they changed since the last query. */
            const Tree &ready(const std::vector<Obstacle> &obstacles) const;

            mutable std::unique_ptr<Tree> tree_;
            mutable std::atomic<bool> dirty_{true};
            mutable std::mutex mutex_;
        };
    }  // namespace world_detail
}  // namespace csc3d

#endif
