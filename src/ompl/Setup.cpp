#include "csc3d/ompl/Setup.h"

#include "csc3d/ompl/CSCPathLengthObjective.h"
#include "csc3d/ompl/Compat.h"
#include "csc3d/ompl/NearestNeighborsCSC.h"

#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/SPARStwo.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyLBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sst/SST.h>
#if CSC3D_OMPL_HAS_EITSTAR
#include <ompl/geometric/planners/informedtrees/EITstar.h>
#endif
#if CSC3D_OMPL_HAS_2_0_PLANNERS
#include <ompl/geometric/planners/lazyinformedtrees/BLITstar.h>
#include <ompl/geometric/planners/rrt/AORRTC.h>
#include <ompl/geometric/planners/rrt/ATRRT.h>
#include <ompl/geometric/planners/rrt/TRRTstar.h>
#endif

#include <array>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace csc3d
{
    namespace ompl
    {
        MotionDirections requiredMotionDirections(const std::string &plannerName)
        {
            // Undirected roadmaps (an edge checked once, used both ways) and bidirectional planners
            // that check their goal tree's edges away from the goal but fly them toward it (BFMT
            // checks a goal-tree edge from the parent, nearer the goal, to the child).
            static const std::array<const char *, 12> both{"PRM",   "PRMstar",  "LazyPRM",  "LazyPRMstar",
                                                           "SPARS", "SPARStwo", "BiEST",    "SBL",
                                                           "pSBL",  "BKPIECE1", "LBKPIECE1", "BFMT"};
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
                // OMPL 1.5's TRRT::setNearestNeighbors() asks its structure's size before it
                // looks whether there is one, which only setup() makes
                if (std::is_same<P, og::TRRT>::value && !p->isSetup())
                    p->setup();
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

        namespace
        {
            /** FMT*'s or BFMT*'s settings where they are OMPL's (those of \e fresh). */
            template <class P>
            int marchingTreeSettings(P &p, const P &fresh)
            {
                int changed = 0;
                if (p.getNumSamples() == fresh.getNumSamples())
                {
                    p.setNumSamples(MeasuredSettings::marchingTreeSamples);
                    ++changed;
                }
                if (p.getNearestK() == fresh.getNearestK() && p.getNearestK())
                {
                    p.setNearestK(false);
                    ++changed;
                }
                if (p.getRadiusMultiplier() == fresh.getRadiusMultiplier())
                {
                    p.setRadiusMultiplier(MeasuredSettings::marchingTreeRadiusMultiplier);
                    ++changed;
                }
                return changed;
            }

            template <class P>
            int marchingTreeSettings(const ob::PlannerPtr &planner)
            {
                auto *p = dynamic_cast<P *>(planner.get());
                return p == nullptr ? 0 : marchingTreeSettings(*p, P(planner->getSpaceInformation()));
            }

            int sstSettings(const ob::PlannerPtr &planner)
            {
                auto *p = dynamic_cast<og::SST *>(planner.get());
                if (p == nullptr)
                    return 0;
                const og::SST fresh(planner->getSpaceInformation());
                int changed = 0;
                if (p->getRange() == fresh.getRange())
                {
                    p->setRange(MeasuredSettings::sstRangeFraction *
                                planner->getSpaceInformation()->getStateSpace()->getMaximumExtent());
                    ++changed;
                }
                if (p->getGoalBias() == fresh.getGoalBias())
                {
                    p->setGoalBias(MeasuredSettings::sstGoalBias);
                    ++changed;
                }
                return changed;
            }
        }  // namespace

        int applyMeasuredSettings(const ob::PlannerPtr &planner)
        {
            if (!planner || !std::dynamic_pointer_cast<CSCStateSpace>(planner->getSpaceInformation()->getStateSpace()))
                return 0;
            // BFMT does not derive from FMT
            return marchingTreeSettings<og::FMT>(planner) + marchingTreeSettings<og::BFMT>(planner) +
                   sstSettings(planner);
        }

        namespace
        {
            constexpr const char *kEagerRewiring =
                "with setDelayCC(false) it reuses a neighbour -> new motion's validity for the new -> neighbour "
                "rewiring; keep the default, delayed collision checking";
            constexpr const char *kStatesAlongEdges =
                "it checks an edge by states interpolated along it, never asking the motion validator (which checks "
                "the whole path exactly, its box and whether there is a path at all), and takes an edge checked one "
                "way as valid both ways";
        }  // namespace

        const char *invalidPlannerReason(const ob::Planner &planner)
        {
            const ob::Planner *p = &planner;
            // RRT# derives from RRTXstatic
            if (dynamic_cast<const og::RRTXstatic *>(p) != nullptr)
                return "its rewiring reuses a motion's validity for the reverse motion, so returned paths hold "
                       "edges never checked in the direction flown";
            if (dynamic_cast<const og::PDST *>(p) != nullptr)
                return "its path edges are pieces of subdivided motions that are not themselves checked";
            if (dynamic_cast<const og::SPARStwo *>(p) != nullptr)
                return "it shortens the paths it adds for roadmap quality with PathSimplifier::shortcutPath, whose "
                       "pieces of checked motions become roadmap edges that are never checked, in either direction";
            if (dynamic_cast<const og::LBTRRT *>(p) != nullptr || dynamic_cast<const og::LazyLBTRRT *>(p) != nullptr)
                return "its lower-bound graph assumes a symmetric metric and aborts on an assertion";
            if (const auto *star = dynamic_cast<const og::RRTstar *>(p))
                if (!star->getDelayCC())
                    return kEagerRewiring;
            // The planners of newer OMPL releases (docs/ompl.md; CSC3D_OMPL_HAS_* in Compat.h).
#if CSC3D_OMPL_HAS_EITSTAR
            // EIRM* derives from EIT*
            if (dynamic_cast<const og::EITstar *>(p) != nullptr)
                return kStatesAlongEdges;
#endif
#if CSC3D_OMPL_HAS_2_0_PLANNERS
            if (dynamic_cast<const og::BLITstar *>(p) != nullptr)
                return kStatesAlongEdges;
            if (dynamic_cast<const og::AORRTC *>(p) != nullptr)
                return "from its second search on, its AOXRRTConnect looks for neighbours within a radius measured "
                       "the other way round from the tree's distances, finds none and goes on with a null motion "
                       "(the process dies); it would also simplify its paths with PathSimplifier::simplify(), whose "
                       "shortcuts keep unchecked pieces of edges";
            if (dynamic_cast<const og::ATRRT *>(p) != nullptr)
                return "its solution path runs from the goal to the start (it appends its start-to-goal states last "
                       "to first), so every edge would be flown backwards";
            if (const auto *star = dynamic_cast<const og::TRRTstar *>(p))
                if (!star->getDelayCC())
                    return kEagerRewiring;
#endif
            return nullptr;
        }

        std::shared_ptr<CSCMotionValidator> configure(og::SimpleSetup &ss, const ob::PlannerPtr &planner)
        {
            if (!planner)
                throw std::invalid_argument("csc3d::ompl::configure: the planner is null");
            if (const char *why = invalidPlannerReason(*planner))
                throw std::invalid_argument("csc3d::ompl::configure: planner " + planner->getName() +
                                            " is not valid in a CSC state space: " + why);
            ss.setPlanner(planner);
            auto mv = configure(ss, requiredMotionDirections(planner->getName()));
            applyMeasuredSettings(planner);
            installNearestNeighbors(planner);
            return mv;
        }
    }  // namespace ompl
}  // namespace csc3d
