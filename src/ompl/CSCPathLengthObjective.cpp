#include "csc3d/ompl/CSCPathLengthObjective.h"

#include "csc3d/ompl/CSCStateSpace.h"

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/samplers/informed/RejectionInfSampler.h>

#include <algorithm>
#include <limits>

namespace ob = ompl::base;

namespace csc3d
{
    namespace ompl
    {
        namespace
        {
            double straightLine(const ob::State *a, const ob::State *b)
            {
                const auto *sa = a->as<CSCStateSpace::StateType>();
                const auto *sb = b->as<CSCStateSpace::StateType>();
                return (sa->getPosition() - sb->getPosition()).norm();
            }

            ob::Cost straightLineCostToGo(const ob::State *state, const ob::Goal *goal)
            {
                double d = 0.0;
                double threshold = 0.0;
                if (goal->hasType(ob::GOAL_STATE))
                {
                    const auto *g = goal->as<ob::GoalState>();
                    d = straightLine(state, g->getState());
                    threshold = g->getThreshold();
                }
                else if (goal->hasType(ob::GOAL_STATES))
                {
                    const auto *g = goal->as<ob::GoalStates>();
                    d = std::numeric_limits<double>::infinity();
                    for (std::size_t i = 0; i < g->getStateCount(); ++i)
                        d = std::min(d, straightLine(state, g->getState(static_cast<unsigned int>(i))));
                    if (g->getStateCount() == 0)
                        d = 0.0;
                    threshold = g->getThreshold();
                }
                return ob::Cost(std::max(0.0, d - threshold));
            }
        }  // namespace

        CSCPathLengthObjective::CSCPathLengthObjective(const ob::SpaceInformationPtr &si)
          : ob::PathLengthOptimizationObjective(si)
        {
            description_ = "CSC path length";
            setCostToGoHeuristic(&straightLineCostToGo);
        }

        ob::Cost CSCPathLengthObjective::motionCostHeuristic(const ob::State *s1, const ob::State *s2) const
        {
            return ob::Cost(straightLine(s1, s2));
        }

        ob::InformedSamplerPtr CSCPathLengthObjective::allocInformedStateSampler(const ob::ProblemDefinitionPtr &probDefn,
                                                                                 unsigned int maxNumberCalls) const
        {
            return std::make_shared<ob::RejectionInfSampler>(probDefn, maxNumberCalls);
        }
    }  // namespace ompl
}  // namespace csc3d
