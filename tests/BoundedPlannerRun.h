// BoundedRRTstar as the OMPL plugin's tests and the soak run it: a planner set up in a CSC space,
// run for a number of iterations from a given OMPL seed, and its tree as data to compare.
#ifndef CSC3D_TESTS_BOUNDED_PLANNER_RUN_H
#define CSC3D_TESTS_BOUNDED_PLANNER_RUN_H

#include "csc3d/core/Configuration.h"
#include "csc3d/ompl/BoundedRRTstar.h"
#include "csc3d/ompl/CSCStateSpace.h"
#include "csc3d/ompl/Setup.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace csc3d_test
{
    /** An edge of a planner's tree: the two states' values (x, y, z, heading, pitch) and the
        length the planner recorded for it. */
    struct TreeEdge
    {
        std::vector<double> from, to;
        double length;
    };

    /** BoundedRRTstar on \e space from \e start to \e goal, set up with csc3d::ompl::configure()
        and an objective that no path satisfies (a run lasts its iterations). OMPL's generators are
        reseeded with \e seed before the planner is made: two runs made alike draw the same numbers. */
    struct BoundedPlannerRun
    {
        std::shared_ptr<csc3d::ompl::CSCStateSpace> space;
        ::ompl::geometric::SimpleSetup ss;
        std::shared_ptr<csc3d::ompl::BoundedRRTstar> planner;

        BoundedPlannerRun(std::shared_ptr<csc3d::ompl::CSCStateSpace> sp, ::ompl::base::StateValidityCheckerFn valid,
                          const csc3d::Configuration &start, const csc3d::Configuration &goal, std::uint32_t seed,
                          bool useBounds = true, double rewireFactor = 1.1)
          : space(std::move(sp)), ss(space)
        {
            // OMPL complains that generation has started, and reseeds all the same
            const ::ompl::msg::LogLevel level = ::ompl::msg::getLogLevel();
            ::ompl::msg::setLogLevel(::ompl::msg::LOG_NONE);
            ::ompl::RNG::setSeed(seed);
            ::ompl::msg::setLogLevel(level);
            ss.setStateValidityChecker(std::move(valid));
            planner = std::make_shared<csc3d::ompl::BoundedRRTstar>(ss.getSpaceInformation());
            planner->setUseBounds(useBounds);
            planner->setRewireFactor(rewireFactor);
            csc3d::ompl::configure(ss, planner);
            ::ompl::base::ScopedState<csc3d::ompl::CSCStateSpace> s(space), g(space);
            s->setConfiguration(start);
            g->setConfiguration(goal);
            ss.setStartAndGoalStates(s, g);
            ss.setup();
            ss.getProblemDefinition()->getOptimizationObjective()->setCostThreshold(::ompl::base::Cost(0.0));
        }

        /** Solves until the planner has run \e iterations iterations in all. */
        ::ompl::base::PlannerStatus runTo(unsigned iterations)
        {
            const auto *p = planner.get();
            return ss.solve(
                ::ompl::base::PlannerTerminationCondition([p, iterations] { return p->numIterations() >= iterations; }));
        }

        /** The number of states in the tree. */
        unsigned int treeSize() const
        {
            ::ompl::base::PlannerData data(ss.getSpaceInformation());
            planner->getPlannerData(data);
            return data.numVertices();
        }

        /** Every edge of the tree, in the order of the planner's data. */
        std::vector<TreeEdge> edges() const
        {
            ::ompl::base::PlannerData data(ss.getSpaceInformation());
            planner->getPlannerData(data);
            std::vector<TreeEdge> out;
            for (unsigned int v = 0; v < data.numVertices(); ++v)
            {
                std::vector<unsigned int> children;
                data.getEdges(v, children);
                for (unsigned int w : children)
                {
                    ::ompl::base::Cost weight;
                    data.getEdgeWeight(v, w, &weight);
                    TreeEdge e;
                    space->copyToReals(e.from, data.getVertex(v).getState());
                    space->copyToReals(e.to, data.getVertex(w).getState());
                    e.length = weight.value();
                    out.push_back(std::move(e));
                }
            }
            return out;
        }
    };

    /** Whether two trees have the same edges, states and lengths alike to the bit. */
    inline bool sameTree(const std::vector<TreeEdge> &a, const std::vector<TreeEdge> &b)
    {
        if (a.size() != b.size())
            return false;
        for (std::size_t i = 0; i < a.size(); ++i)
            if (a[i].from != b[i].from || a[i].to != b[i].to || a[i].length != b[i].length)
                return false;
        return true;
    }
}  // namespace csc3d_test

#endif
