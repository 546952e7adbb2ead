#include "csc3d/ompl/CSCStateSampler.h"

#include "csc3d/ompl/CSCStateSpace.h"
#include "csc3d/core/Units.h"

#include <algorithm>
#include <cmath>

namespace ob = ompl::base;

namespace csc3d
{
    namespace ompl
    {
        CSCStateSampler::CSCStateSampler(const CSCStateSpace *space) : ob::StateSampler(space), cscSpace_(space)
        {
        }

        void CSCStateSampler::sampleUniform(ob::State *state)
        {
            const ob::RealVectorBounds &b = cscSpace_->getBounds();
            auto *s = state->as<CSCStateSpace::StateType>();
            s->setXYZ(rng_.uniformReal(b.low[0], b.high[0]), rng_.uniformReal(b.low[1], b.high[1]),
                      rng_.uniformReal(b.low[2], b.high[2]));
            s->setHeading(rng_.uniformReal(-pi, pi));
            const double up = cscSpace_->getMaxClimb(), down = cscSpace_->getMaxDescent();
            const double g = std::asin(std::max(-1.0, std::min(1.0, rng_.uniformReal(-std::sin(down), std::sin(up)))));
            s->setPitch(std::max(-down, std::min(up, g)));
            cscSpace_->enforceBounds(state);
        }

        void CSCStateSampler::sampleUniformNear(ob::State *state, const ob::State *near, double distance)
        {
            const auto *n = near->as<CSCStateSpace::StateType>();
            const double x = n->getX(), y = n->getY(), z = n->getZ(), h = n->getHeading(), g = n->getPitch();
            const double d = std::max(0.0, distance);
            const double turn = std::min(pi, d / cscSpace_->radiusModel().minRadius());
            auto *s = state->as<CSCStateSpace::StateType>();
            s->setXYZ(rng_.uniformReal(x - d, x + d), rng_.uniformReal(y - d, y + d), rng_.uniformReal(z - d, z + d));
            s->setHeading(h + rng_.uniformReal(-turn, turn));
            s->setPitch(g + rng_.uniformReal(-turn, turn));
            cscSpace_->enforceBounds(state);
        }

        void CSCStateSampler::sampleGaussian(ob::State *state, const ob::State *mean, double stdDev)
        {
            const auto *m = mean->as<CSCStateSpace::StateType>();
            const double x = m->getX(), y = m->getY(), z = m->getZ(), h = m->getHeading(), g = m->getPitch();
            const double sd = std::max(0.0, stdDev);
            const double turn = std::min(pi, sd / cscSpace_->radiusModel().minRadius());
            auto *s = state->as<CSCStateSpace::StateType>();
            s->setXYZ(rng_.gaussian(x, sd), rng_.gaussian(y, sd), rng_.gaussian(z, sd));
            s->setHeading(rng_.gaussian(h, turn));
            s->setPitch(rng_.gaussian(g, turn));
            cscSpace_->enforceBounds(state);
        }
    }  // namespace ompl
}  // namespace csc3d
