// The baseline every benchmark binary measures in its own run: OMPL's 2D DubinsStateSpace
// (turning radius rh) on the (x, y, heading) share of the same random poses as the CSC rows.
#ifndef CSC3D_BENCH_DUBINS_H
#define CSC3D_BENCH_DUBINS_H

#include "BenchCommon.h"

#include <ompl/base/spaces/DubinsStateSpace.h>

#include <memory>
#include <vector>

namespace csc3d_bench
{
    /** The poses of bench_solver's well-separated pairs (beyond 4 rv) as Dubins states. */
    class DubinsPairs
    {
    public:
        DubinsPairs() : space_(std::make_shared<ompl::base::DubinsStateSpace>(vehicle().rh()))
        {
            for (const Pose &q : poses(7, 0.0, 4.0 * vehicle().rv(), 2000.0))
            {
                ompl::base::State *st = space_->allocState();
                auto *se2 = st->as<ompl::base::SE2StateSpace::StateType>();
                se2->setXY(q.x, q.y);
                se2->setYaw(q.heading);
                states_.push_back(st);
            }
        }
        ~DubinsPairs()
        {
            for (ompl::base::State *st : states_)
                space_->freeState(st);
        }
        DubinsPairs(const DubinsPairs &) = delete;
        DubinsPairs &operator=(const DubinsPairs &) = delete;

        const ompl::base::DubinsStateSpace &space() const { return *space_; }
        const ompl::base::State *from(std::size_t i) const { return states_[2 * i]; }
        const ompl::base::State *to(std::size_t i) const { return states_[2 * i + 1]; }

    private:
        std::shared_ptr<ompl::base::DubinsStateSpace> space_;
        std::vector<ompl::base::State *> states_;
    };

    /** OMPL's DubinsStateSpace::distance: the baseline of the targets. */
    inline void BM_OMPL_Dubins_Distance(benchmark::State &state)
    {
        const DubinsPairs pairs;
        std::size_t i = 0;
        for (auto _ : state)
        {
            benchmark::DoNotOptimize(pairs.space().distance(pairs.from(i), pairs.to(i)));
            i = (i + 1) % kPairs;
        }
    }

    /** OMPL's DubinsStateSpace::interpolate at t = 0.37 (it solves the pair again each call). */
    inline void BM_OMPL_Dubins_Interpolate(benchmark::State &state)
    {
        const DubinsPairs pairs;
        ompl::base::State *out = pairs.space().allocState();
        std::size_t i = 0;
        for (auto _ : state)
        {
            pairs.space().interpolate(pairs.from(i), pairs.to(i), 0.37, out);
            benchmark::DoNotOptimize(out->as<ompl::base::SE2StateSpace::StateType>()->getX());
            i = (i + 1) % kPairs;
        }
        pairs.space().freeState(out);
    }
}  // namespace csc3d_bench

#endif
