#ifndef CSC3D_OMPL_NEAREST_NEIGHBORS_CSC_H
#define CSC3D_OMPL_NEAREST_NEIGHBORS_CSC_H

#include "csc3d/core/Configuration.h"
#include "csc3d/ompl/CSCStateSpace.h"

#include <ompl/base/State.h>
#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>
#include <utility>
#include <vector>

namespace csc3d
{
    namespace ompl
    {
        namespace detail
        {
            /** \brief The OMPL state an element of a nearest-neighbour structure stands for: the
                element itself when it is a state, else its \e state member (the Motion of
                OMPL's tree planners). */
            template <typename T, typename = void>
            struct ElementState
            {
                static constexpr bool available = false;
            };

            template <typename T>
            struct ElementState<T, std::enable_if_t<std::is_convertible<T, const ::ompl::base::State *>::value>>
            {
                static constexpr bool available = true;
                static const ::ompl::base::State *get(const T &e) { return e; }
            };

            template <typename T>
            struct ElementState<T *, std::void_t<decltype(std::declval<T *>()->state)>>
            {
                static constexpr bool available =
                    std::is_convertible<decltype(std::declval<T *>()->state), const ::ompl::base::State *>::value;
                static const ::ompl::base::State *get(T *e) { return e->state; }
            };
        }  // namespace detail

        /** \brief Exact nearest neighbours in a CSCStateSpace, whose distance is asymmetric and
            not a metric (so OMPL would give planners its approximate NearestNeighborsSqrtApprox).
            Every query returns exactly what a search over all elements returns, in the order of
            (distance, order of insertion), while it calls the distance function only where a
            lower bound cannot rule an element out: candidates are taken in increasing Euclidean
            distance between positions, each is bounded from below by
            CSCStateSpace::distanceLowerBound(), and the distance is computed only while that
            bound does not exceed the k-th best distance found (or the radius).

            As every OMPL structure it asks distance(stored element, query), the argument order
            OMPL planners rely on, through the space's bounded distance
            (CSCStateSpace::distanceWithin()). The elements must stand for states allocated by a
            CSCStateSpace: either the states themselves (\e _T convertible to const State *), or
            pointers to a type with a \e state member (the Motion of RRT, RRT*, RRTConnect and
            the other tree planners). The lower bound holds for the space's own distance; a
            planner that sets another distance function must not use this structure. csc3d::
            ompl::configure() installs it in the planners where it applies (docs/ompl.md).
            Queries are const and may run concurrently; add, remove and clear may not run
            alongside anything else. */
        template <typename _T>
        class NearestNeighborsCSC : public ::ompl::NearestNeighbors<_T>
        {
            static_assert(detail::ElementState<_T>::available,
                          "NearestNeighborsCSC: the element type must be a state of a CSCStateSpace or a pointer to a "
                          "type with a 'state' member");

        public:
            /** \brief An empty structure. */
            NearestNeighborsCSC() = default;
            ~NearestNeighborsCSC() override = default;

            /** \brief True: nearestK and nearestR report their results sorted by distance. */
            bool reportsSortedResults() const override { return true; }

            /** \brief Removes every element. */
            void clear() override
            {
                elements_.clear();
                entries_.clear();
            }

            /** \brief Adds \e data. */
            void add(const _T &data) override
            {
                elements_.push_back(data);
                entries_.push_back(entryOf(data));
            }

            /** \brief Adds every element of \e data. */
            void add(const std::vector<_T> &data) override
            {
                for (const _T &d : data)
                    add(d);
            }

            /** \brief Removes the first element equal to \e data; false when there is none. */
            bool remove(const _T &data) override
            {
                const auto it = std::find(elements_.begin(), elements_.end(), data);
                if (it == elements_.end())
                    return false;
                const auto i = static_cast<std::size_t>(it - elements_.begin());
                elements_.erase(it);
                entries_.erase(entries_.begin() + static_cast<std::ptrdiff_t>(i));
                return true;
            }

            /** \brief The element nearest to \e data (the first inserted among equals).
                \throws ompl::Exception when the structure is empty. */
            _T nearest(const _T &data) const override
            {
                std::vector<_T> nbh;
                nearestK(data, 1, nbh);
                if (nbh.empty())
                    throw ::ompl::Exception("NearestNeighborsCSC: no elements to search");
                return nbh.front();
            }

            /** \brief The \e k nearest elements to \e data, nearest first. */
            void nearestK(const _T &data, std::size_t k, std::vector<_T> &nbh) const override
            {
                search(data, k, std::numeric_limits<double>::infinity(), nbh);
            }

            /** \brief Every element within distance \e radius of \e data, nearest first. */
            void nearestR(const _T &data, double radius, std::vector<_T> &nbh) const override
            {
                search(data, elements_.size(), radius, nbh);
            }

            /** \brief The number of elements. */
            std::size_t size() const override { return elements_.size(); }

            /** \brief Every element, in order of insertion. */
            void list(std::vector<_T> &data) const override { data = elements_; }

            /** \brief Distances computed by all queries so far (for benchmarks). */
            std::size_t distanceCalls() const { return distanceCalls_.load(std::memory_order_relaxed); }
            /** \brief Queries answered so far. */
            std::size_t queries() const { return queries_.load(std::memory_order_relaxed); }

        private:
            /** What a query needs of an element without calling the distance function. */
            struct Entry
            {
                const CSCStateSpace *space{nullptr};
                Configuration configuration;
                bool finite{false};
            };

            static Entry entryOf(const _T &e)
            {
                Entry entry;
                const ::ompl::base::State *s = detail::ElementState<_T>::get(e);
                if (s == nullptr)
                    return entry;
                const auto *st = s->as<CSCStateSpace::StateType>();
                entry.space = st->space();
                const Eigen::Vector3d p = st->getPosition();
                entry.finite = p.allFinite() && std::isfinite(st->getHeading()) && std::isfinite(st->getPitch());
                if (entry.finite)
                    entry.configuration = Configuration(p, st->direction());
                return entry;
            }

            /** distance(element, query), exact when it is at most \e limit (else at least
                that): the space's bounded distance where both carry the same space, the
                distance function otherwise. */
            double distance(const _T &element, const Entry &e, const _T &query, const Entry &q, double limit) const
            {
                if (e.space == nullptr || e.space != q.space || !std::isfinite(limit))
                    return this->distFun_(element, query);
                // a little above the limit, so that a distance equal to it is exact (ties)
                const double bound = limit * (1.0 + 1e-12) + 1e-9;
                return e.space->distanceWithin(detail::ElementState<_T>::get(element),
                                               detail::ElementState<_T>::get(query), bound);
            }

            /** The \e k nearest within \e radius, sorted by (distance, index). */
            void search(const _T &data, std::size_t k, double radius, std::vector<_T> &nbh) const
            {
                nbh.clear();
                queries_.fetch_add(1, std::memory_order_relaxed);
                const std::size_t n = elements_.size();
                if (k == 0 || n == 0)
                    return;
                const Entry q = entryOf(data);
                // Candidates in increasing Euclidean distance (a lower bound of every CSC
                // distance); an element whose bound cannot be had is a candidate at bound 0.
                std::vector<std::pair<double, std::size_t>> order(n);
                for (std::size_t i = 0; i < n; ++i)
                {
                    const Entry &e = entries_[i];
                    const double d = q.finite && e.finite
                                         ? (e.configuration.position - q.configuration.position).norm()
                                         : 0.0;
                    order[i] = {std::isfinite(d) ? d : 0.0, i};
                }
                const auto later = [](const std::pair<double, std::size_t> &a, const std::pair<double, std::size_t> &b) {
                    return a.first > b.first || (a.first == b.first && a.second > b.second);
                };
                std::make_heap(order.begin(), order.end(), later);

                // the best found so far: a max-heap on (distance, index) of at most k entries
                std::vector<std::pair<double, std::size_t>> best;
                best.reserve(std::min(k, n) + 1);
                const auto worseFirst = [](const std::pair<double, std::size_t> &a,
                                           const std::pair<double, std::size_t> &b) {
                    return a.first < b.first || (a.first == b.first && a.second < b.second);
                };
                // an element qualifies when its distance is at most this (ties go by index)
                auto limit = [&] { return best.size() < k ? radius : std::min(radius, best.front().first); };
                for (auto end = order.end(); end != order.begin();)
                {
                    std::pop_heap(order.begin(), end, later);
                    --end;
                    const auto [euclidean, i] = *end;
                    if (euclidean > limit())
                        break;  // every element left is at least this far
                    const Entry &e = entries_[i];
                    if (e.space != nullptr && e.finite && q.finite &&
                        e.space->distanceLowerBound(e.configuration, q.configuration) > limit())
                        continue;
                    distanceCalls_.fetch_add(1, std::memory_order_relaxed);
                    const double dist = distance(elements_[i], e, data, q, limit());
                    if (!(dist <= radius))
                        continue;
                    const std::pair<double, std::size_t> item{dist, i};
                    if (best.size() < k)
                    {
                        best.push_back(item);
                        std::push_heap(best.begin(), best.end(), worseFirst);
                    }
                    else if (worseFirst(item, best.front()))
                    {
                        std::pop_heap(best.begin(), best.end(), worseFirst);
                        best.back() = item;
                        std::push_heap(best.begin(), best.end(), worseFirst);
                    }
                }
                std::sort_heap(best.begin(), best.end(), worseFirst);
                nbh.reserve(best.size());
                for (const auto &b : best)
                    nbh.push_back(elements_[b.second]);
            }

            std::vector<_T> elements_;
            std::vector<Entry> entries_;
            mutable std::atomic<std::size_t> distanceCalls_{0};
            mutable std::atomic<std::size_t> queries_{0};
        };
    }  // namespace ompl
}  // namespace csc3d

#endif
