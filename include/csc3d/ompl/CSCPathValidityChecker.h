#ifndef CSC3D_OMPL_CSC_PATH_VALIDITY_CHECKER_H
#define CSC3D_OMPL_CSC_PATH_VALIDITY_CHECKER_H

#include "csc3d/core/CSCPath.h"
#include "csc3d/core/DubinsAirplanePath.h"
#include "csc3d/core/PathCheck.h"
#include "csc3d/core/Wind.h"

#include <ompl/base/StateValidityChecker.h>

#include <optional>

namespace csc3d
{
    namespace ompl
    {
        /** \brief A state validity checker that can also check a whole CSC path exactly (every
            point, not samples), and a Dubins-airplane path where it overrides that overload. CSCMotionValidator uses checkPath() when the space information's
            validity checker is one of these, and falls back to sampling states otherwise. */
        class CSCPathValidityChecker : public ::ompl::base::StateValidityChecker
        {
        public:
            /** \brief Constructor. */
            explicit CSCPathValidityChecker(const ::ompl::base::SpaceInformationPtr &si)
              : ::ompl::base::StateValidityChecker(si)
            {
            }
            /** \brief Constructor. */
            explicit CSCPathValidityChecker(::ompl::base::SpaceInformation *si)
              : ::ompl::base::StateValidityChecker(si)
            {
            }

            /** \brief Checks every point of \e path (which must be ok()). */
            virtual PathCheckResult checkPath(const CSCPath &path) const = 0;
            /** \brief Checks every point of the Dubins-airplane path \e path (which must be
                ok()), when this checker can: empty by default, and CSCMotionValidator then
                checks states sampled along the path instead. PathCheckResult::piece is the
                index of the path's piece. */
            virtual std::optional<PathCheckResult> checkPath(const DubinsAirplanePath &path) const
            {
                (void)path;
                return std::nullopt;
            }
            /** \brief Checks every point of the ground path of \e path, a path flown in wind
                (CSCStateSpace::setWind()), when this checker can: empty by default, and
                CSCMotionValidator then checks states sampled along the ground path instead.
                PathCheckResult::firstInvalidLength is an air arc length. */
            virtual std::optional<PathCheckResult> checkPath(const WindPath &path) const
            {
                (void)path;
                return std::nullopt;
            }
        };
    }  // namespace ompl
}  // namespace csc3d

#endif
