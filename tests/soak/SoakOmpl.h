// The OMPL part of the soak (built with the OMPL plugin only): each pair through CSCStateSpace's
// distances, connection and interpolation, and now and then NearestNeighborsCSC and
// BoundedRRTstar on the states of the soak.
#ifndef CSC3D_TESTS_SOAK_SOAK_OMPL_H
#define CSC3D_TESTS_SOAK_SOAK_OMPL_H

#include "SoakPairs.h"
#include "SoakReport.h"

#include "csc3d/core/Configuration.h"
#include "csc3d/ompl/CSCStateSpace.h"

#include <ompl/base/State.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace csc3d_soak
{
    /** The soak of the paper's space (pitch-limited paths, |pitch| <= 60 degrees) and of the
        conventional fixed-radius one without the pitch limit, the pairs taking turns. */
    class OmplSoak
    {
    public:
        /** The spaces, in the solver's fast mode when \e fast (SolverOptions::exactShortest). */
        explicit OmplSoak(bool fast = false);
        ~OmplSoak();
        OmplSoak(const OmplSoak &) = delete;
        OmplSoak &operator=(const OmplSoak &) = delete;

        /** Pair \e index of kind \e kind through its space: the bounded distance, the
            connection against the solver's variants, and the interpolated states. */
        void run(std::uint64_t index, PairKind kind, const csc3d::Configuration &a, const csc3d::Configuration &b,
                 Report &report);

        /** Keeps the pair's states of the pitch-limited space (the last kPool), and every 1000
            pairs checks the exact nearest neighbours against a brute force over them. */
        void remember(std::uint64_t index, const csc3d::Configuration &a, const csc3d::Configuration &b,
                      Report &report);

    private:
        static constexpr std::size_t kPool = 256;
        static constexpr std::uint64_t kPlannerEvery = 20000;

        /** Every kPlannerEvery pairs from the 2,000th: BoundedRRTstar between two random states of a 2 km box
            builds, with its lower bounds, the tree it builds solving every pair in full, and every
            edge of it is a valid motion (a fresh space and validator) of the length recorded. */
        void checkPlanner(std::uint64_t index, Report &report);

        /** NearestNeighborsCSC over the first 250 states of the pool (nearest, the 5 nearest,
            those within a radius) against a brute force, for the other 6 as queries. */
        void checkNearestNeighbors(std::uint64_t index, Report &report);

        std::array<std::shared_ptr<csc3d::ompl::CSCStateSpace>, 2> spaces_;
        std::vector<::ompl::base::State *> pool_;
        std::size_t next_{0};
    };
}  // namespace csc3d_soak

#endif
