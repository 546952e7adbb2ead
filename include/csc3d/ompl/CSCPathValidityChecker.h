#ifndef CSC3D_OMPL_CSC_PATH_VALIDITY_CHECKER_H
#define CSC3D_OMPL_CSC_PATH_VALIDITY_CHECKER_H

#include "csc3d/CSCPath.h"
#include "csc3d/PathCheck.h"

#include <ompl/base/StateValidityChecker.h>

namespace csc3d
{
    namespace ompl
    {
        /** \brief A state validity checker that can also check a whole CSC path exactly (every
            point, not samples). CSCMotionValidator uses checkPath() when the space information's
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
        };
    }  // namespace ompl
}  // namespace csc3d

#endif
