#include "csc3d/ompl/CSCPositionProjection.h"

#include "csc3d/ompl/CSCStateSpace.h"
#include "csc3d/core/Units.h"

#include <algorithm>
#include <cmath>

namespace ob = ompl::base;

namespace csc3d
{
    namespace ompl
    {
        CSCPositionProjection::CSCPositionProjection(const CSCStateSpace *space)
          : ob::ProjectionEvaluator(space), space_(space)
        {
        }

        void CSCPositionProjection::project(const ob::State *state, Eigen::Ref<Eigen::VectorXd> projection) const
        {
            const auto *s = state->as<CSCStateSpace::StateType>();
            projection[0] = s->getX();
            projection[1] = s->getY();
            projection[2] = s->getZ();
        }

        void CSCPositionProjection::defaultCellSizes()
        {
            const ob::RealVectorBounds &b = space_->getBounds();
            bounds_ = b;
            cellSizes_.resize(3);
            for (std::size_t i = 0; i < 3; ++i)
            {
                const double d = b.high[i] - b.low[i];
                cellSizes_[i] = d > 0.0 ? d / 20.0 : 1.0;
            }
        }
    }  // namespace ompl
}  // namespace csc3d
