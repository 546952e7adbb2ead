#ifndef CSC3D_OMPL_CSC_MOTION_VALIDATOR_H
#define CSC3D_OMPL_CSC_MOTION_VALIDATOR_H

#include "csc3d/core/CSCPath.h"
#include "csc3d/core/PathFamily.h"
#include "csc3d/ompl/CSCStateSpace.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>

#include <mutex>
#include <utility>

namespace csc3d
{
    namespace ompl
    {
        /** \brief Which directions of a motion CSCMotionValidator checks. */
        enum class MotionDirections
        {
            /** \brief Only from the first state to the second: right for tree planners, which
                check every edge in the direction they fly it. */
            Forward,
            /** \brief Both ways: checkMotion(a, b) is true only when the motion a -> b and the
                motion b -> a are both valid. Needed by planners that build an undirected roadmap
                (PRM, PRM*, LazyPRM, LazyPRM*, SPARS, SPARStwo), which check an edge once and then
                use it in either direction, and by bidirectional planners that check goal-tree
                edges away from the goal (BiEST, SBL, BKPIECE1, LBKPIECE1, BFMT). See
                requiredMotionDirections(). */
            Both
        };

        /** \brief Checks a motion along the actual path of a CSCStateSpace (of its path family), not
            along the chord.

            checkMotion(s1, s2) is true when the space connects s1 to s2 (CSCStateSpace::connect:
            false for a pair with no path), every point of the path lies within the position
            bounds (checked exactly), and the path is valid for the space information's state
            validity checker:
            - when that checker is a CSCPathValidityChecker, by its checkPath() on the whole
              path (exact; for a Dubins-airplane path, when the checker overrides that overload);
            - otherwise by checking states sampled along the path at arc-length spacing at most
              getLongestValidSegmentLength() of the space (the longest valid segment fraction
              times the maximum extent), divided by the valid segment count factor, and s2.
            In wind (CSCStateSpace::setWind()) each of these is of the ground path: the bounds
            and a checker's checkPath(const WindPath &) by chords (conservative by
            2 kWindChordTolerance), the samples at the ground points of equal times.
            As with OMPL's own validators, s1 is assumed valid.

            checkMotion(s1, s2, lastValid) also reports, for an invalid motion, a state reached
            safely and its fraction of the path length. Planners then treat s1 -> lastValid as a
            valid motion, so the reported state is one whose own CSC path from s1 is the checked
            prefix of this path (verified by solving it); when no such state is found, the
            fraction is 0 and the state is s1. With MotionDirections::Both the partial motion
            must also be valid backwards (lastValid -> s1), and an invalid reverse direction of the
            whole motion gives fraction 0.

            Thread-safe (it keeps no state between calls other than OMPL's counters). */
        class CSCMotionValidator : public ::ompl::base::MotionValidator
        {
        public:
            /** \brief A validator for \e si, whose state space must be a CSCStateSpace.
                \throws ompl::Exception otherwise. */
            explicit CSCMotionValidator(::ompl::base::SpaceInformation *si,
                                        MotionDirections directions = MotionDirections::Forward);
            /** \brief A validator for \e si, whose state space must be a CSCStateSpace.
                \throws ompl::Exception otherwise. */
            explicit CSCMotionValidator(const ::ompl::base::SpaceInformationPtr &si,
                                        MotionDirections directions = MotionDirections::Forward);

            /** \brief Destructor. */
            ~CSCMotionValidator() override = default;

            /** \brief Which directions are checked. */
            MotionDirections directions() const { return directions_; }
            /** \brief Sets which directions are checked. */
            void setDirections(MotionDirections d) { directions_ = d; }

            /** \brief True when the motion from \e s1 to \e s2 is valid (see the class comment). */
            bool checkMotion(const ::ompl::base::State *s1, const ::ompl::base::State *s2) const override;

            /** \brief As checkMotion(s1, s2); when the motion is invalid and lastValid.first is
                not null, writes a safely reached state there and its fraction of the path into
                lastValid.second (see the class comment). */
            bool checkMotion(const ::ompl::base::State *s1, const ::ompl::base::State *s2,
                             std::pair<::ompl::base::State *, double> &lastValid) const override;

            /** \brief Arc length of the first invalid point of the path of the motion s1 -> s2 by
                the rules of checkMotion() (0 when there is no path, infinity when valid).
                Exposed for tests and diagnostics. */
            double firstInvalidLength(const ::ompl::base::State *s1, const ::ompl::base::State *s2) const;

        private:
            /** \brief Checks one direction; fills *firstBad (arc length) when invalid and asked. */
            bool checkDirected(const ::ompl::base::State *s1, const ::ompl::base::State *s2, bool wantFirstBad,
                               double *firstBad, CSCConnection *connection) const;
            void findLastValid(const ::ompl::base::State *s1, const CSCConnection &connection, double firstBad,
                               std::pair<::ompl::base::State *, double> &lastValid) const;
            /** \brief Counts one motion in OMPL's valid_ / invalid_, which are plain integers:
                under a lock, since planners in threads may share one validator. */
            void count(bool valid) const;

            const CSCStateSpace *space_;
            MotionDirections directions_;
            mutable std::mutex countMutex_;
        };
    }  // namespace ompl
}  // namespace csc3d

#endif
