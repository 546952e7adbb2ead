#ifndef CSC3D_OMPL_BOUNDED_RRTSTAR_H
#define CSC3D_OMPL_BOUNDED_RRTSTAR_H

#include "csc3d/ompl/NearestNeighborsCSC.h"

#include <ompl/base/Cost.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/Planner.h>
#include <ompl/base/StateSampler.h>
#include <ompl/util/RandomNumbers.h>

#include <cstddef>
#include <memory>
#include <vector>

namespace csc3d
{
    namespace ompl
    {
        class CSCStateSpace;

        /** \brief RRT* (k-nearest, with delayed collision checking) for a CSCStateSpace, that
            solves a pair only where a lower bound of its CSC length cannot rule it out.

            Each iteration of OMPL's RRT* asks the exact distance of every pair between the new
            state and its k = ceil(k_rrt ln(n + 1)) nearest neighbours, both ways; in this
            5-dimensional space k exceeds the tree below about 1,700 states, so that is 2 n
            solved pairs an iteration. Most of them cannot change the tree: a neighbour \e x is
            a better parent for the new state \e q only when cost(x) + L(x, q) beats the parent
            found so far, and \e q rewires \e x only when cost(q) + L(q, x) < cost(x). This
            planner runs the same iteration and decides both from
            CSCStateSpace::distanceLowerBound() first, and otherwise from
            CSCStateSpace::distanceWithin() with the bound the decision needs:
            - choosing the parent, the neighbours are taken in increasing cost(x) + bound, each
              solved only up to the cost of the state it extends from (and the range), and
              motions are checked in increasing exact cost until one is valid: the parent of
              OMPL's RRT*, found without solving the neighbours that cannot beat it;
            - rewiring, a neighbour is solved only when cost(q) + bound(q, x) < cost(x), and only
              up to that margin.
            With setUseBounds(false) it solves every pair exactly and decides alike: the same
            tree, from the same random numbers (what the tests check).

            It differs from OMPL's RRT* in three ways, all of them about the direction of a CSC
            motion: the range limits each edge's length in the direction it is flown (OMPL's
            RRT* measures a rewiring edge the other way); a neighbour whose motion toward the new
            state was found invalid may still be rewired from it (OMPL's RRT* takes the one
            motion's invalidity for the other's); and the neighbours are rewired in the order of
            their insertion into the tree, not of their distance, which needs no distance to be
            known (a rewiring lowers the costs of the rewired state's descendants, so the order
            can matter). Its nearest neighbours are always the exact
            NearestNeighborsCSC. It optimizes path length only (a PathLengthOptimizationObjective
            such as the CSCPathLengthObjective of configure()), without OMPL's options for
            pruning, informed or rejection sampling, which this non-metric space does not
            support (docs/ompl.md). */
        class BoundedRRTstar : public ::ompl::base::Planner
        {
        public:
            /** \brief A planner for \e si, whose state space must be a CSCStateSpace (checked by
                setup()). */
            explicit BoundedRRTstar(const ::ompl::base::SpaceInformationPtr &si);
            ~BoundedRRTstar() override;

            /** \brief Runs iterations until \e ptc or until a path satisfies the objective. */
            ::ompl::base::PlannerStatus solve(const ::ompl::base::PlannerTerminationCondition &ptc) override;

            /** \brief Forgets the tree and the solutions. */
            void clear() override;

            /** \brief Sets the range, the nearest neighbours and the objective up.
                \throws ompl::Exception when the state space is not a CSCStateSpace or the
                objective is not path length. */
            void setup() override;

            /** \brief The tree: its start vertices, the best goal vertex, and every edge, from
                parent to child, weighted by its CSC length. */
            void getPlannerData(::ompl::base::PlannerData &data) const override;

            /** \brief Sets the probability of sampling the goal (0.05 by default).
                \throws ompl::Exception unless it is in [0, 1]. */
            void setGoalBias(double goalBias);
            /** \brief The probability of sampling the goal. */
            double getGoalBias() const { return goalBias_; }

            /** \brief Sets the longest edge, measured in the direction flown (OMPL's default
                range when 0, set by setup(): a fifth of the space's maximum extent).
                \throws ompl::Exception unless it is finite and at least 0. */
            void setRange(double distance);
            /** \brief The longest edge. */
            double getRange() const { return maxDistance_; }

            /** \brief Sets the factor of k_rrt, the neighbour count's coefficient (1.1 by
                default, as in OMPL's RRT*). \throws ompl::Exception unless it is finite and
                above 0. */
            void setRewireFactor(double rewireFactor);
            /** \brief The factor of k_rrt. */
            double getRewireFactor() const { return rewireFactor_; }

            /** \brief Whether pairs are ruled out by lower bounds and solved only as far as a
                decision needs (the default), or every pair is solved in full (the reference the
                tests compare with). */
            void setUseBounds(bool useBounds) { useBounds_ = useBounds; }
            /** \brief Whether lower bounds are used. */
            bool getUseBounds() const { return useBounds_; }

            /** \brief Iterations run so far. */
            unsigned int numIterations() const { return iterations_; }
            /** \brief The cost of the best path found (infinite before the first). */
            ::ompl::base::Cost bestCost() const { return bestCost_; }
            /** \brief Neighbour pairs solved by the parent choice and the rewiring so far (in
                full or up to a bound; the nearest-neighbour queries count their own). */
            std::size_t numPairsSolved() const { return pairsSolved_; }
            /** \brief Neighbour pairs the lower bound ruled out without solving. */
            std::size_t numPairsRuledOut() const { return pairsRuledOut_; }

        private:
            /** A state of the tree. */
            struct Motion
            {
                ::ompl::base::State *state{nullptr};
                Motion *parent{nullptr};
                ::ompl::base::Cost cost;
                ::ompl::base::Cost incCost;
                std::vector<Motion *> children;
                /** The order of insertion into the tree. */
                std::size_t index{0};
            };

            /** The neighbours the new state is joined with, in the order of insertion: the whole
                tree while k is at least its size, else the k nearest (toward the new state). */
            void neighbours(Motion *motion, std::vector<Motion *> &nbh) const;
            /** Gives \e motion its cheapest parent among \e nbh whose motion to it is valid and
                within the range (\e motion's parent on entry is the state it was extended from,
                the one kept when no other is cheaper). */
            void chooseParent(Motion *motion, const std::vector<Motion *> &nbh);
            /** Rewires the neighbours that \e motion gives a cheaper path. True when any was. */
            bool rewire(Motion *motion, const std::vector<Motion *> &nbh);
            /** A lower bound of distance(a, b): the straight line where it reaches \e threshold
                already, else CSCStateSpace::distanceLowerBound(). */
            double lowerBound(const Motion *a, const Motion *b, double threshold) const;
            /** distance(a, b) where it is less than \e bound, else some value at least that
                (exact when bounds are off). */
            double lengthWithin(const Motion *a, const Motion *b, double bound);
            void updateChildCosts(Motion *m);
            void freeMemory();

            const CSCStateSpace *space_{nullptr};
            ::ompl::base::StateSamplerPtr sampler_;
            std::shared_ptr<NearestNeighborsCSC<Motion *>> nn_;
            ::ompl::base::OptimizationObjectivePtr opt_;
            ::ompl::RNG rng_;
            std::vector<Motion *> goalMotions_;
            Motion *bestGoalMotion_{nullptr};
            ::ompl::base::Cost bestCost_;
            double goalBias_{0.05};
            double maxDistance_{0.0};
            double rewireFactor_{1.1};
            double kRrt_{0.0};
            bool useBounds_{true};
            unsigned int iterations_{0};
            std::size_t pairsSolved_{0};
            std::size_t pairsRuledOut_{0};
            std::size_t motionsAdded_{0};
        };
    }  // namespace ompl
}  // namespace csc3d

#endif
