#include "csc3d/ompl/BoundedRRTstar.h"

#include "csc3d/ompl/CSCPathLengthObjective.h"
#include "csc3d/ompl/CSCStateSpace.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/config/SelfConfig.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace csc3d
{
    namespace ompl
    {
        namespace
        {
            /** A neighbour by a cost through it (a lower bound or the exact cost), ties broken
                by its place in the neighbour list. */
            struct Candidate
            {
                double cost;
                std::size_t i;
            };
            /** The heap order that puts the cheapest candidate on top. */
            bool dearer(const Candidate &a, const Candidate &b)
            {
                return a.cost > b.cost || (a.cost == b.cost && a.i > b.i);
            }

            constexpr double kInfinity = std::numeric_limits<double>::infinity();

            /** Logs \e text through OMPL's console at \e level (OMPL's OMPL_INFORM and friends
                name ompl::msg unqualified, which csc3d::ompl would hide). */
            void log(::ompl::msg::LogLevel level, const std::string &text)
            {
                ::ompl::msg::log(__FILE__, __LINE__, level, "%s", text.c_str());
            }
        }  // namespace

        BoundedRRTstar::BoundedRRTstar(const ob::SpaceInformationPtr &si)
          : ob::Planner(si, "BoundedRRTstar"), bestCost_(kInfinity)
        {
            specs_.approximateSolutions = true;
            specs_.optimizingPaths = true;
            specs_.canReportIntermediateSolutions = false;

            Planner::declareParam<double>("range", this, &BoundedRRTstar::setRange, &BoundedRRTstar::getRange,
                                          "0.:1.:10000.");
            Planner::declareParam<double>("goal_bias", this, &BoundedRRTstar::setGoalBias,
                                          &BoundedRRTstar::getGoalBias, "0.:.05:1.");
            Planner::declareParam<double>("rewire_factor", this, &BoundedRRTstar::setRewireFactor,
                                          &BoundedRRTstar::getRewireFactor, "1.0:0.01:2.0");
            Planner::declareParam<bool>("use_bounds", this, &BoundedRRTstar::setUseBounds,
                                        &BoundedRRTstar::getUseBounds, "0,1");

            addPlannerProgressProperty("iterations INTEGER", [this] { return std::to_string(iterations_); });
            addPlannerProgressProperty("best cost REAL", [this] { return std::to_string(bestCost_.value()); });
        }

        BoundedRRTstar::~BoundedRRTstar() { freeMemory(); }

        void BoundedRRTstar::setGoalBias(double goalBias)
        {
            if (!(goalBias >= 0.0 && goalBias <= 1.0))
                throw ::ompl::Exception(getName() + "::setGoalBias: the goal bias must be in [0, 1], not " +
                                        std::to_string(goalBias));
            goalBias_ = goalBias;
        }

        void BoundedRRTstar::setRange(double distance)
        {
            if (!(distance >= 0.0 && std::isfinite(distance)))
                throw ::ompl::Exception(getName() + "::setRange: the range must be finite and at least 0 (0: OMPL's "
                                                    "default), not " +
                                        std::to_string(distance));
            maxDistance_ = distance;
        }

        void BoundedRRTstar::setRewireFactor(double rewireFactor)
        {
            if (!(rewireFactor > 0.0 && std::isfinite(rewireFactor)))
                throw ::ompl::Exception(getName() + "::setRewireFactor: the rewire factor must be finite and above 0, "
                                                    "not " +
                                        std::to_string(rewireFactor));
            rewireFactor_ = rewireFactor;
            const auto dim = static_cast<double>(si_->getStateDimension());
            // OMPL's k_rrt: rewire factor x 2^(d + 1) e (1 + 1/d)
            kRrt_ = rewireFactor_ * std::pow(2.0, dim + 1.0) * std::exp(1.0) * (1.0 + 1.0 / dim);
        }

        void BoundedRRTstar::setup()
        {
            ob::Planner::setup();
            space_ = dynamic_cast<const CSCStateSpace *>(si_->getStateSpace().get());
            if (space_ == nullptr)
                throw ::ompl::Exception(getName() + ": the state space must be a csc3d::ompl::CSCStateSpace, not " +
                                        si_->getStateSpace()->getName());
            ::ompl::tools::SelfConfig sc(si_, getName());
            sc.configurePlannerRange(maxDistance_);
            setRewireFactor(rewireFactor_);

            if (!nn_)
                nn_ = std::make_shared<NearestNeighborsCSC<Motion *>>();
            nn_->setDistanceFunction(
                [this](Motion *const &a, Motion *const &b) { return si_->distance(a->state, b->state); });

            if (!pdef_)
            {
                log(::ompl::msg::LOG_INFO,
                    getName() + ": problem definition is not set, deferring setup completion...");
                setup_ = false;
                return;
            }
            if (!pdef_->hasOptimizationObjective())
                pdef_->setOptimizationObjective(std::make_shared<CSCPathLengthObjective>(si_));
            opt_ = pdef_->getOptimizationObjective();
            if (dynamic_cast<const ob::PathLengthOptimizationObjective *>(opt_.get()) == nullptr)
                throw ::ompl::Exception(getName() +
                                        ": it optimizes path length only (a PathLengthOptimizationObjective), not \"" +
                                        opt_->getDescription() + "\"");
            bestCost_ = opt_->infiniteCost();
        }

        void BoundedRRTstar::clear()
        {
            ob::Planner::clear();
            setup_ = false;  // the range and the objective are set up again
            sampler_.reset();
            freeMemory();
            if (nn_)
                nn_->clear();
            goalMotions_.clear();
            bestGoalMotion_ = nullptr;
            bestCost_ = ob::Cost(kInfinity);
            iterations_ = 0;
            pairsSolved_ = 0;
            pairsRuledOut_ = 0;
            motionsAdded_ = 0;
        }

        void BoundedRRTstar::freeMemory()
        {
            if (!nn_)
                return;
            std::vector<Motion *> motions;
            nn_->list(motions);
            for (Motion *m : motions)
            {
                if (m->state != nullptr)
                    si_->freeState(m->state);
                delete m;
            }
        }

        double BoundedRRTstar::lengthWithin(const Motion *a, const Motion *b, double bound)
        {
            ++pairsSolved_;
            if (!useBounds_ || !std::isfinite(bound))
                return si_->distance(a->state, b->state);
            // a little above the bound, so that a length equal to it is exact (ties)
            return space_->distanceWithin(a->state, b->state, bound * (1.0 + 1e-12) + 1e-9);
        }

        double BoundedRRTstar::lowerBound(const Motion *a, const Motion *b, double threshold) const
        {
            // the straight line first: a lower bound of every path (and of the no-path distance,
            // both states being within the bounds) a hundredth of the cost of the CSC bound
            const Eigen::Vector3d pa = a->state->as<CSCStateSpace::StateType>()->getPosition();
            const Eigen::Vector3d pb = b->state->as<CSCStateSpace::StateType>()->getPosition();
            const double chord = (pa - pb).norm();
            if (std::isfinite(chord) && !(chord < threshold))
                return chord;
            return space_->distanceLowerBound(a->state, b->state);
        }

        void BoundedRRTstar::neighbours(Motion *motion, std::vector<Motion *> &nbh) const
        {
            const std::size_t n = nn_->size();
            const auto k = static_cast<std::size_t>(std::ceil(kRrt_ * std::log(static_cast<double>(n + 1))));
            if (k >= n)
                nn_->list(nbh);  // in the order of insertion
            else
            {
                nn_->nearestK(motion, k, nbh);
                std::sort(nbh.begin(), nbh.end(), [](const Motion *a, const Motion *b) { return a->index < b->index; });
            }
        }

        void BoundedRRTstar::chooseParent(Motion *motion, const std::vector<Motion *> &nbh)
        {
            const Motion *from = motion->parent;
            const double kept = motion->cost.value();  // through the state it was extended from
            // a neighbour x qualifies when cost(x) + L(x, q) < kept and L(x, q) < range; the
            // qualifying ones are checked in increasing (cost, place), the first valid is the parent
            const auto qualifies = [&](const Motion *x, double length) {
                return length < maxDistance_ && x->cost.value() + length < kept;
            };
            const auto adopt = [&](Motion *x, double length) {
                motion->parent = x;
                motion->incCost = ob::Cost(length);
                motion->cost = ob::Cost(x->cost.value() + length);
            };
            std::vector<Candidate> exact;  // a heap, cheapest on top
            std::vector<double> lengths(nbh.size(), kInfinity);
            if (!useBounds_)
            {
                for (std::size_t i = 0; i < nbh.size(); ++i)
                {
                    if (nbh[i] == from)
                        continue;
                    lengths[i] = lengthWithin(nbh[i], motion, kInfinity);
                    if (qualifies(nbh[i], lengths[i]))
                        exact.push_back({nbh[i]->cost.value() + lengths[i], i});
                }
                std::make_heap(exact.begin(), exact.end(), dearer);
                for (; !exact.empty(); exact.pop_back())
                {
                    std::pop_heap(exact.begin(), exact.end(), dearer);
                    const std::size_t i = exact.back().i;
                    if (si_->checkMotion(nbh[i]->state, motion->state))
                        return adopt(nbh[i], lengths[i]);
                }
                return;
            }

            // Branch and bound: the neighbours in increasing cost(x) + lower bound, each solved
            // only up to the length it would need to qualify; an exactly solved one is checked
            // once its cost is below the bound of every neighbour not yet solved.
            std::vector<Candidate> bounded;  // a heap, cheapest on top
            for (std::size_t i = 0; i < nbh.size(); ++i)
            {
                if (nbh[i] == from)
                    continue;
                const double lower =
                    nbh[i]->cost.value() + lowerBound(nbh[i], motion, kept - nbh[i]->cost.value());
                if (lower < kept)
                    bounded.push_back({lower, i});
                else
                    ++pairsRuledOut_;
            }
            std::make_heap(bounded.begin(), bounded.end(), dearer);
            while (true)
            {
                while (!exact.empty() && (bounded.empty() || exact.front().cost < bounded.front().cost))
                {
                    std::pop_heap(exact.begin(), exact.end(), dearer);
                    const std::size_t i = exact.back().i;
                    exact.pop_back();
                    if (si_->checkMotion(nbh[i]->state, motion->state))
                    {
                        pairsRuledOut_ += bounded.size();
                        return adopt(nbh[i], lengths[i]);
                    }
                }
                if (bounded.empty())
                    return;
                std::pop_heap(bounded.begin(), bounded.end(), dearer);
                const std::size_t i = bounded.back().i;
                bounded.pop_back();
                Motion *x = nbh[i];
                lengths[i] = lengthWithin(x, motion, std::min(kept - x->cost.value(), maxDistance_));
                if (qualifies(x, lengths[i]))
                {
                    exact.push_back({x->cost.value() + lengths[i], i});
                    std::push_heap(exact.begin(), exact.end(), dearer);
                }
            }
        }

        bool BoundedRRTstar::rewire(Motion *motion, const std::vector<Motion *> &nbh)
        {
            bool rewired = false;
            for (Motion *x : nbh)
            {
                // a start state keeps cost 0 and no parent
                if (x == motion->parent || x->parent == nullptr)
                    continue;
                // x's cost may have dropped already, through a neighbour rewired before it
                const double margin = x->cost.value() - motion->cost.value();
                if (useBounds_ && !(motion->cost.value() + lowerBound(motion, x, margin) < x->cost.value()))
                {
                    ++pairsRuledOut_;
                    continue;
                }
                const double length = lengthWithin(motion, x, std::min(margin, maxDistance_));
                const double cost = motion->cost.value() + length;
                if (!(length < maxDistance_ && cost < x->cost.value()) || !si_->checkMotion(motion->state, x->state))
                    continue;
                auto &siblings = x->parent->children;
                siblings.erase(std::find(siblings.begin(), siblings.end(), x));
                x->parent = motion;
                x->incCost = ob::Cost(length);
                x->cost = ob::Cost(cost);
                motion->children.push_back(x);
                updateChildCosts(x);
                rewired = true;
            }
            return rewired;
        }

        void BoundedRRTstar::updateChildCosts(Motion *m)
        {
            for (Motion *c : m->children)
            {
                c->cost = opt_->combineCosts(m->cost, c->incCost);
                updateChildCosts(c);
            }
        }

        ob::PlannerStatus BoundedRRTstar::solve(const ob::PlannerTerminationCondition &ptc)
        {
            checkValidity();
            ob::Goal *goal = pdef_->getGoal().get();
            auto *goalSampler = dynamic_cast<ob::GoalSampleableRegion *>(goal);

            while (const ob::State *st = pis_.nextStart())
            {
                auto *m = new Motion;
                m->state = si_->cloneState(st);
                m->cost = opt_->identityCost();
                m->index = motionsAdded_++;
                nn_->add(m);
            }
            if (nn_->size() == 0)
            {
                log(::ompl::msg::LOG_ERROR, getName() + ": There are no valid initial states!");
                return ob::PlannerStatus::INVALID_START;
            }
            if (!sampler_)
                sampler_ = si_->allocStateSampler();
            log(::ompl::msg::LOG_INFO,
                getName() + ": Started planning with " + std::to_string(nn_->size()) + " states.");

            Motion sample;
            sample.state = si_->allocState();
            ob::State *extended = si_->allocState();
            Motion *approximation = nullptr;
            double approximationDistance = kInfinity;
            std::vector<Motion *> nbh;

            while (!ptc)
            {
                ++iterations_;
                if (goalSampler != nullptr && goalMotions_.size() < goalSampler->maxSampleCount() &&
                    rng_.uniform01() < goalBias_ && goalSampler->canSample())
                    goalSampler->sampleGoal(sample.state);
                else
                    sampler_->sampleUniform(sample.state);

                Motion *nearest = nn_->nearest(&sample);
                const ob::State *target = sample.state;
                const double d = si_->distance(nearest->state, sample.state);
                if (d > maxDistance_)
                {
                    si_->getStateSpace()->interpolate(nearest->state, sample.state, maxDistance_ / d, extended);
                    target = extended;
                }
                if (!si_->checkMotion(nearest->state, target))
                    continue;

                auto *motion = new Motion;
                motion->state = si_->cloneState(target);
                motion->parent = nearest;
                motion->incCost = ob::Cost(si_->distance(nearest->state, motion->state));
                motion->cost = opt_->combineCosts(nearest->cost, motion->incCost);
                motion->index = motionsAdded_++;

                neighbours(motion, nbh);
                chooseParent(motion, nbh);
                nn_->add(motion);
                motion->parent->children.push_back(motion);

                bool checkForSolution = rewire(motion, nbh);
                double distanceFromGoal = kInfinity;
                if (goal->isSatisfied(motion->state, &distanceFromGoal))
                {
                    goalMotions_.push_back(motion);
                    checkForSolution = true;
                }
                if (checkForSolution)
                    for (Motion *g : goalMotions_)
                        if (opt_->isCostBetterThan(g->cost, bestCost_))
                        {
                            bestGoalMotion_ = g;
                            bestCost_ = g->cost;
                        }
                if (goalMotions_.empty() && distanceFromGoal < approximationDistance)
                {
                    approximation = motion;
                    approximationDistance = distanceFromGoal;
                }
                if (bestGoalMotion_ != nullptr && opt_->isSatisfied(bestCost_))
                    break;
            }

            si_->freeState(sample.state);
            si_->freeState(extended);

            Motion *solution = bestGoalMotion_ != nullptr ? bestGoalMotion_ : approximation;
            if (solution == nullptr)
            {
                log(::ompl::msg::LOG_INFO, getName() + ": " + std::to_string(iterations_) + " iterations, no path");
                return {false, false};
            }
            std::vector<const Motion *> chain;
            for (const Motion *m = solution; m != nullptr; m = m->parent)
                chain.push_back(m);
            auto path = std::make_shared<og::PathGeometric>(si_);
            for (auto it = chain.rbegin(); it != chain.rend(); ++it)
                path->append((*it)->state);
            ob::PlannerSolution psol(path);
            psol.setPlannerName(getName());
            if (bestGoalMotion_ == nullptr)
                psol.setApproximate(approximationDistance);
            psol.setOptimized(opt_, solution->cost, opt_->isSatisfied(bestCost_));
            pdef_->addSolutionPath(psol);
            log(::ompl::msg::LOG_INFO, getName() + ": " + std::to_string(iterations_) + " iterations, " +
                                           std::to_string(nn_->size()) + " states, " + std::to_string(pairsSolved_) +
                                           " pairs solved, " + std::to_string(pairsRuledOut_) +
                                           " ruled out, best cost " + std::to_string(bestCost_.value()));
            return {true, bestGoalMotion_ == nullptr};
        }

        void BoundedRRTstar::getPlannerData(ob::PlannerData &data) const
        {
            ob::Planner::getPlannerData(data);
            std::vector<Motion *> motions;
            if (nn_)
                nn_->list(motions);
            if (bestGoalMotion_ != nullptr)
                data.addGoalVertex(ob::PlannerDataVertex(bestGoalMotion_->state));
            for (const Motion *m : motions)
            {
                if (m->parent == nullptr)
                    data.addStartVertex(ob::PlannerDataVertex(m->state));
                else
                    data.addEdge(ob::PlannerDataVertex(m->parent->state), ob::PlannerDataVertex(m->state),
                                 ob::PlannerDataEdge(), m->incCost);
            }
        }
    }  // namespace ompl
}  // namespace csc3d
