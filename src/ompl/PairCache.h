#ifndef CSC3D_SRC_OMPL_PAIR_CACHE_H
#define CSC3D_SRC_OMPL_PAIR_CACHE_H

// The per-thread cache of the pairs CSCStateSpace::connect() has solved (internal to
// csc3d::ompl, not installed).

#include "csc3d/ompl/CSCStateSpace.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace csc3d
{
    namespace ompl
    {
        /** A state flattened to the five numbers that define it: x, y, z, heading, pitch. */
        using StateValues = std::array<double, 5>;

        /** A hash table of kSets sets of kWays entries each, the least recently inserted of a
            set replaced first. A planner's iteration asks each of its neighbour pairs several
            times (nearest neighbours, cost, motion check, interpolation). OMPL's RRT* takes
            k = 230 ln(n + 1) neighbours in this 5-dimensional space, the whole tree below
            about 1,700 states and some 2,000 beyond: its nearest-neighbour search solves the k
            pairs toward the new state and its cost loop asks them again right after, so the
            table holds several times that many (about 5 MB, allocated on a thread's first
            use). An entry is keyed by the space's cache key (which changes whenever the
            space's settings do) and the two states' values. */
        class PairCache
        {
        public:
            static constexpr std::size_t kSets = 2048;
            static constexpr std::size_t kWays = 4;

            PairCache();

            /** The connection cached for (key, a, b), or null. */
            const CSCConnection *find(std::uint64_t key, const StateValues &a, const StateValues &b) const;

            /** Caches \e c for (key, a, b), replacing the oldest entry of its set. */
            void insert(std::uint64_t key, const StateValues &a, const StateValues &b, const CSCConnection &c);

            /** The calling thread's cache. */
            static PairCache &forThisThread();

        private:
            struct Entry
            {
                std::uint64_t key{0};
                StateValues from{};
                StateValues to{};
                CSCConnection connection;
            };

            static std::size_t setOf(std::uint64_t key, const StateValues &a, const StateValues &b);

            std::vector<std::array<Entry, kWays>> sets_;
            std::vector<std::uint8_t> next_;
        };
    }  // namespace ompl
}  // namespace csc3d

#endif
