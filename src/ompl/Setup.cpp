#include "csc3d/ompl/Setup.h"

#include "csc3d/ompl/CSCPathLengthObjective.h"
#include "csc3d/ompl/NearestNeighborsCSC.h"

#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>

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

        namespace
        {
            template <class P>
            bool useExact(const ob::PlannerPtr &planner)
            {
                auto *p = dynamic_cast<P *>(planner.get());
                if (p == nullptr)
                    return false;
                p->template setNearestNeighbors<NearestNeighborsCSC>();
                return true;
            }
        }  // namespace

        bool installNearestNeighbors(const ob::PlannerPtr &planner)
        {
            if (!planner || !std::dynamic_pointer_cast<CSCStateSpace>(planner->getSpaceInformation()->getStateSpace()))
                return false;
            // RRTstar covers InformedRRTstar and SORRTstar, which derive from it
            return useExact<og::RRTstar>(planner) || useExact<og::RRT>(planner) || useExact<og::RRTConnect>(planner) ||
                   useExact<og::LazyRRT>(planner) || useExact<og::TRRT>(planner) || useExact<og::BiTRRT>(planner);
        }

        std::shared_ptr<CSCMotionValidator> configure(og::SimpleSetup &ss, const ob::PlannerPtr &planner)
        {
            ss.setPlanner(planner);
            auto mv = configure(ss, requiredMotionDirections(planner->getName()));
            installNearestNeighbors(planner);
            return mv;
        }
    }  // namespace ompl
}  // namespace csc3d
