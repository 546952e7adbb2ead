#include "PairCache.h"

#include <cstring>

namespace csc3d
{
    namespace ompl
    {
        PairCache::PairCache() : sets_(kSets), next_(kSets, 0) {}

        std::size_t PairCache::setOf(std::uint64_t key, const StateValues &a, const StateValues &b)
        {
            std::uint64_t h = key * 0x9E3779B97F4A7C15ull;
            for (const StateValues *v : {&a, &b})
                for (double x : *v)
                {
                    std::uint64_t bits;
                    std::memcpy(&bits, &x, sizeof bits);
                    h = (h ^ bits) * 0x100000001B3ull;
                    h ^= h >> 29;
                }
            return static_cast<std::size_t>(h % kSets);
        }

        const CSCConnection *PairCache::find(std::uint64_t key, const StateValues &a, const StateValues &b) const
        {
            for (const Entry &e : sets_[setOf(key, a, b)])
                if (e.key == key && e.from == a && e.to == b)
                    return &e.connection;
            return nullptr;
        }

        void PairCache::insert(std::uint64_t key, const StateValues &a, const StateValues &b, const CSCConnection &c)
        {
            const std::size_t s = setOf(key, a, b);
            Entry &e = sets_[s][next_[s]];
            next_[s] = static_cast<std::uint8_t>((next_[s] + 1) % kWays);
            e.key = key;
            e.from = a;
            e.to = b;
            e.connection = c;
        }

        PairCache &PairCache::forThisThread()
        {
            thread_local PairCache cache;
            return cache;
        }
    }  // namespace ompl
}  // namespace csc3d
