#ifndef CSC3D_OMPL_CSC_PATH_LENGTH_OBJECTIVE_H
#define CSC3D_OMPL_CSC_PATH_LENGTH_OBJECTIVE_H

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>

namespace csc3d
{
    namespace ompl
    {
        /** \brief Path length (the sum of CSC lengths, CSCStateSpace::distance()) as an OMPL
            optimization objective, with heuristics that are admissible for CSC paths.

            A CSC path is never shorter than the straight line between its end points, so:
            - motionCostHeuristic(a, b) is the Euclidean distance between the positions (OMPL's
              default, distance(a, b), is not a lower bound here: CSC lengths do not obey the
              triangle inequality);
            - the cost-to-go heuristic is the Euclidean distance to the nearest goal state
              (GoalState and GoalStates; minus the goal threshold), 0 for other goals;
            - allocInformedStateSampler() returns OMPL's RejectionInfSampler driven by those
              heuristics. OMPL 1.5's PathLengthDirectInfSampler, which the default path-length
              objective uses, rejects this state space with an exception, so informed planners
              (BIT*, ABIT*, AIT*, InformedRRT*, RRT* with informed sampling) need this objective.

            Costs are still the exact, direction-dependent CSC lengths. */
        class CSCPathLengthObjective : public ::ompl::base::PathLengthOptimizationObjective
        {
        public:
            /** \brief The objective for \e si (whose space should be a CSCStateSpace). */
            explicit CSCPathLengthObjective(const ::ompl::base::SpaceInformationPtr &si);

            /** \brief Euclidean distance between the positions of \e s1 and \e s2. */
            ::ompl::base::Cost motionCostHeuristic(const ::ompl::base::State *s1,
                                                   const ::ompl::base::State *s2) const override;

            /** \brief A RejectionInfSampler (uniform samples kept when the heuristic cost through
                them beats the given cost). */
            ::ompl::base::InformedSamplerPtr allocInformedStateSampler(const ::ompl::base::ProblemDefinitionPtr &probDefn,
                                                                       unsigned int maxNumberCalls) const override;
        };
    }  // namespace ompl
}  // namespace csc3d

#endif
