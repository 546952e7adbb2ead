#include "csc3d/ompl/Setup.h"

#include "csc3d/ompl/CSCPathLengthObjective.h"

#include <array>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace csc3d
{
    namespace ompl
    {
        MotionDirections requiredMotionDirections(const std::string &plannerName)
        {
            // Undirected roadmaps (an edge checked once, used both ways) and bidirectional planners
            // that check their goal tree's edges away from the goal but fly them toward it.
            static const std::array<const char *, 11> both{"PRM",     "PRMstar", "LazyPRM",  "LazyPRMstar",
                                                           "SPARS",   "SPARStwo", "BiEST",   "SBL",
                                                           "pSBL",    "BKPIECE1", "LBKPIECE1"};
            for (const char *name : both)
                if (plannerName == name)
                    return MotionDirections::Both;
            return MotionDirections::Forward;
        }

        std::shared_ptr<CSCMotionValidator> installMotionValidator(const ob::SpaceInformationPtr &si,
                                                                   MotionDirections directions)
        {
            auto mv = std::make_shared<CSCMotionValidator>(si, directions);
            si->setMotionValidator(mv);
            return mv;
        }

        std::shared_ptr<CSCMotionValidator> configure(og::SimpleSetup &ss, MotionDirections directions)
        {
            auto mv = installMotionValidator(ss.getSpaceInformation(), directions);
            ss.setOptimizationObjective(std::make_shared<CSCPathLengthObjective>(ss.getSpaceInformation()));
            return mv;
        }

        std::shared_ptr<CSCMotionValidator> configure(og::SimpleSetup &ss, const ob::PlannerPtr &planner)
        {
            ss.setPlanner(planner);
            return configure(ss, requiredMotionDirections(planner->getName()));
        }
    }  // namespace ompl
}  // namespace csc3d
