#ifndef CSC3D_OMPL_CSC_STATE_SAMPLER_H
#define CSC3D_OMPL_CSC_STATE_SAMPLER_H

/** \file
    \brief CSCStateSampler, the default sampler of a CSCStateSpace.
    Part of csc3d::ompl; included by csc3d/ompl/CSCStateSpace.h. */

#include <ompl/base/StateSampler.h>

namespace csc3d
{
    namespace ompl
    {
        class CSCStateSpace;

        /** \brief The default sampler of a CSCStateSpace. Uniform: position uniform in the box,
            heading uniform, sin(gamma) uniform in [-sin maxPitch, sin maxPitch] (directions
            uniform by area). Near and Gaussian: the position within \e distance (per axis) or
            with standard deviation \e stdDev, the heading and pitch within distance / rmin
            radians (the most a path of that length can turn), clamped to the bounds. */
        class CSCStateSampler : public ::ompl::base::StateSampler
        {
        public:
            /** \brief A sampler for \e space. */
            explicit CSCStateSampler(const CSCStateSpace *space);
            /** \brief Uniform over the bounds. */
            void sampleUniform(::ompl::base::State *state) override;
            /** \brief Uniform near \e near (see the class comment). */
            void sampleUniformNear(::ompl::base::State *state, const ::ompl::base::State *near,
                                   double distance) override;
            /** \brief Gaussian around \e mean (see the class comment). */
            void sampleGaussian(::ompl::base::State *state, const ::ompl::base::State *mean, double stdDev) override;

        private:
            const CSCStateSpace *cscSpace_;
        };
    }  // namespace ompl
}  // namespace csc3d

#endif
