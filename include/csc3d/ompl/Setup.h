#ifndef CSC3D_OMPL_SETUP_H
#define CSC3D_OMPL_SETUP_H

#include "csc3d/ompl/CSCMotionValidator.h"

#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/SimpleSetup.h>

#include <memory>
#include <string>

namespace csc3d
{
    namespace ompl
    {
        /** \brief The motion directions \e plannerName (Planner::getName()) needs in a
            CSCStateSpace. Both for the planners that build an undirected roadmap and use an edge
            in either direction after checking it once (PRM, PRMstar, LazyPRM, LazyPRMstar, SPARS,
            SPARStwo) and for the bidirectional planners that check the edges of their goal tree
            away from the goal although the path flies them toward it (BiEST, SBL, pSBL, BKPIECE1,
            LBKPIECE1, BFMT); Forward for all others. docs/ompl.md lists which planners are valid
            in this asymmetric space and which are not at all (SPARStwo is not, whatever the
            directions: invalidPlannerReason()). */
        MotionDirections requiredMotionDirections(const std::string &plannerName);

        /** \brief Installs a CSCMotionValidator on \e si (whose space must be a CSCStateSpace).
            OMPL would otherwise use its DiscreteMotionValidator, which interpolates along the
            CSC path but accepts motions between pairs that have no path. */
        std::shared_ptr<CSCMotionValidator> installMotionValidator(const ::ompl::base::SpaceInformationPtr &si,
                                                                   MotionDirections directions = MotionDirections::Forward);

        /** \brief Sets \e ss up for a CSCStateSpace: a CSCMotionValidator checking \e directions
            and a CSCPathLengthObjective as the optimization objective. Call it after creating the
            SimpleSetup and before solve(); the state validity checker may be set before or after. */
        std::shared_ptr<CSCMotionValidator> configure(::ompl::geometric::SimpleSetup &ss,
                                                      MotionDirections directions = MotionDirections::Forward);

        /** \brief Why \e planner is not valid in a CSCStateSpace (docs/ompl.md, "Which planners
            are valid"), or nullptr when it is: RRT#, RRTXstatic and PDST return paths with edges
            never checked in the direction flown; SPARStwo adds roadmap edges that are never
            checked (pieces of checked motions, from PathSimplifier::shortcutPath); RRT* with
            setDelayCC(false) reuses a reverse motion's validity; LBTRRT and LazyLBTRRT abort on an
            assertion of their lower-bound graph, which assumes a symmetric metric. Where the OMPL
            in use has them: EIT* and EIRM* (OMPL 1.7) and BLIT* (2.0) check an edge by states
            interpolated along it, never by the motion validator, and take it as valid both ways;
            AORRTC (2.0) dies after its neighbour search, which assumes a symmetric distance,
            finds no neighbour; ATRRT (2.0) returns its path from the goal to the start; TRRT*
            (2.0) with setDelayCC(false) is refused as RRT* is. */
        const char *invalidPlannerReason(const ::ompl::base::Planner &planner);

        /** \brief Gives \e planner the exact NearestNeighborsCSC in place of OMPL's approximate
            default for a non-metric space, where the planner takes one and its elements carry
            their state: RRT, RRT* (and InformedRRT*, SORRT*), RRTConnect, LazyRRT, TRRT, BiTRRT.
            The planner is set up again (OMPL's setNearestNeighbors() does so), which sets up its
            SpaceInformation if it was not: set the state validity checker before. Returns false,
            and changes nothing, for other planners or spaces (BoundedRRTstar among them: it
            always uses NearestNeighborsCSC). */
        bool installNearestNeighbors(const ::ompl::base::PlannerPtr &planner);

        /** \brief The settings applyMeasuredSettings() gives a planner in place of OMPL's
            defaults, with which the planner finds no path here (docs/ompl.md, "What
            configure() sets", has the measurements). */
        struct MeasuredSettings
        {
            /** \brief FMT* and BFMT*: samples (OMPL's 1000 take 20 to 30 s for one expansion
                schedule, and the time limit is looked at only between expansions). */
            static constexpr unsigned int marchingTreeSamples = 100;
            /** \brief FMT* and BFMT*: a connection radius (setNearestK(false)) with this
                multiplier (OMPL's 1.1 and 1.0 join too few pairs for a CSC path). */
            static constexpr double marchingTreeRadiusMultiplier = 12.0;
            /** \brief SST: the range as a fraction of the space's maximum extent (which grows
                with the bounds and the largest radius), in place of OMPL's 5 m. */
            static constexpr double sstRangeFraction = 0.1;
            /** \brief SST: the goal bias, in place of OMPL's 0.05. */
            static constexpr double sstGoalBias = 0.2;
        };

        /** \brief Gives \e planner the settings the project measured for a CSCStateSpace
            (MeasuredSettings) where they are still OMPL's defaults, compared with a planner of
            the same type made anew, and leaves every setting the user changed alone: FMT* and
            BFMT* get marchingTreeSamples samples and a connection radius with
            marchingTreeRadiusMultiplier in place of the k nearest; SST a range of
            sstRangeFraction times the space's maximum extent and a goal bias of sstGoalBias.
            Returns how many settings it changed (0 for other planners and spaces). */
        int applyMeasuredSettings(const ::ompl::base::PlannerPtr &planner);

        /** \brief Sets \e planner on \e ss, configures \e ss with the motion directions that
            planner needs (requiredMotionDirections(planner->getName())), gives it the measured
            settings where its own are still OMPL's defaults (applyMeasuredSettings()) and
            installs the exact nearest neighbours where the planner takes them
            (installNearestNeighbors()).
            \throws std::invalid_argument, before changing \e ss, for a planner that is not valid
            in this space (invalidPlannerReason()), naming the planner and the reason. */
        std::shared_ptr<CSCMotionValidator> configure(::ompl::geometric::SimpleSetup &ss,
                                                      const ::ompl::base::PlannerPtr &planner);
    }  // namespace ompl
}  // namespace csc3d

#endif
