#ifndef CSC3D_OMPL_CSC_POSITION_PROJECTION_H
#define CSC3D_OMPL_CSC_POSITION_PROJECTION_H

/** \file
    \brief CSCPositionProjection, the default projection of a CSCStateSpace.
    Part of csc3d::ompl; included by csc3d/ompl/CSCStateSpace.h. */

#include <ompl/base/ProjectionEvaluator.h>

#include <Eigen/Core>

namespace csc3d
{
    namespace ompl
    {
        class CSCStateSpace;

        /** \brief The default projection of a CSCStateSpace: the position (x, y, z). Cells are a
            twentieth of the position box in each axis. */
        class CSCPositionProjection : public ::ompl::base::ProjectionEvaluator
        {
        public:
            /** \brief The projection for \e space. */
            explicit CSCPositionProjection(const CSCStateSpace *space);
            /** \brief 3. */
            unsigned int getDimension() const override { return 3; }
            /** \brief Copies x, y, z. */
            void project(const ::ompl::base::State *state, Eigen::Ref<Eigen::VectorXd> projection) const override;
            /** \brief A twentieth of the position box per axis; the projection bounds are the box. */
            void defaultCellSizes() override;

        private:
            const CSCStateSpace *space_;
        };
    }  // namespace ompl
}  // namespace csc3d

#endif
