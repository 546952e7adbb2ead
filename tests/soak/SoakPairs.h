// The pairs of the soak: the kinds of configuration pair it draws in turn, the radius models,
// and PairSource, the seeded generator of both.
#ifndef CSC3D_TESTS_SOAK_SOAK_PAIRS_H
#define CSC3D_TESTS_SOAK_SOAK_PAIRS_H

#include "csc3d/core/Configuration.h"
#include "csc3d/core/RadiusModel.h"

#include <Eigen/Dense>
#include <cstdint>
#include <random>
#include <string>
#include <utility>

namespace csc3d_soak
{
    /** The kinds of pair the soak draws, in turn. */
    enum PairKind
    {
        WellSeparated,
        Close,
        VeryClose,
        CoincidentPositions,
        Identical,
        SameDirection,
        OppositeDirections,
        StraightAhead,
        StraightBehind,
        AxisAligned,
        AlongSeparation,
        HairApart,
        Level,
        Steep,
        FarFromOrigin,
        kPairKinds
    };

    /** What each kind of pair is, as the report names it. */
    extern const char *const kPairKindNames[kPairKinds];

    /** A radius model of the soak and its description. */
    struct ModelChoice
    {
        csc3d::RadiusModel model;
        std::string name;
    };

    /** The random models and pairs of the soak, all from one seeded generator. */
    class PairSource
    {
    public:
        explicit PairSource(std::uint64_t seed) : rng_(seed) {}

        double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
        int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
        Eigen::Vector3d direction(double maxPitch);
        Eigen::Vector3d unit();

        /** One of the models, with a vehicle drawn at random for some. */
        ModelChoice model();

        /** A pair of kind \e kind for a model whose largest radius is \e rmax. */
        std::pair<csc3d::Configuration, csc3d::Configuration> pair(PairKind kind, double rmax);

    private:
        using Pair = std::pair<csc3d::Configuration, csc3d::Configuration>;

        /** The goal on the start's line, ahead or behind; at the goal the same direction, the
            opposite one or any. */
        Pair onTheStartLine(PairKind kind, double rmax);
        /** Axis-aligned directions at the points of a 1, 10, 100 or 1000 m grid. */
        Pair axisAligned();
        /** Both directions along the separation, either way. */
        Pair alongSeparation(double rmax);
        /** Level directions at one height. */
        Pair level(double rmax);
        /** Both directions within 10 degrees of vertical. */
        Pair steep(double rmax);
        /** A pair moved 1e5 to 1e7 m from the origin. */
        Pair farFromOrigin(double rmax);

        std::mt19937_64 rng_;
    };
}  // namespace csc3d_soak

#endif
