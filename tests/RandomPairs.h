// Random configuration pairs for the property tests (fixed seeds: the runs are repeatable).
#ifndef CSC3D_TESTS_RANDOM_PAIRS_H
#define CSC3D_TESTS_RANDOM_PAIRS_H

#include "csc3d/core/Configuration.h"
#include "csc3d/core/Units.h"

#include <random>
#include <utility>

namespace csc3d_test
{
    /** A direction with heading uniform in [-pi, pi) and flight-path angle uniform in
        [-maxPitch, maxPitch]. */
    inline Eigen::Vector3d randomDirection(std::mt19937_64 &rng, double maxPitch)
    {
        std::uniform_real_distribution<double> h(-csc3d::pi, csc3d::pi);
        std::uniform_real_distribution<double> g(-maxPitch, maxPitch);
        const double chi = h(rng), gamma = g(rng);
        return {std::cos(gamma) * std::cos(chi), std::cos(gamma) * std::sin(chi), std::sin(gamma)};
    }

    /** A pair whose separation lies in [minSep, maxSep], each direction within \e maxTurn
        (radians) of the separation's: a path of it runs nearly straight. */
    inline std::pair<csc3d::Configuration, csc3d::Configuration> nearlyStraightPair(std::mt19937_64 &rng,
                                                                                       double minSep, double maxSep,
                                                                                       double maxTurn)
    {
        std::uniform_real_distribution<double> u(-1000.0, 1000.0), sep(minSep, maxSep), sgn(-1.0, 1.0),
            turn(0.0, maxTurn), about(-csc3d::pi, csc3d::pi);
        const Eigen::Vector3d p0(u(rng), u(rng), u(rng));
        const Eigen::Vector3d d = Eigen::Vector3d(sgn(rng), sgn(rng), sgn(rng)).normalized();
        const Eigen::Vector3d e1 = d.unitOrthogonal(), e2 = d.cross(e1);
        auto near = [&]() {
            const double t = turn(rng), a = about(rng);
            return Eigen::Vector3d(std::cos(t) * d + std::sin(t) * (std::cos(a) * e1 + std::sin(a) * e2));
        };
        const Eigen::Vector3d v1 = near(), v2 = near();
        return {csc3d::Configuration(p0, v1), csc3d::Configuration(p0 + sep(rng) * d, v2)};
    }

    /** A pair whose separation lies in [minSep, maxSep]. */
    inline std::pair<csc3d::Configuration, csc3d::Configuration> randomPair(std::mt19937_64 &rng, double minSep,
                                                                              double maxSep, double maxPitch)
    {
        std::uniform_real_distribution<double> u(-1000.0, 1000.0), sep(minSep, maxSep);
        const Eigen::Vector3d p0(u(rng), u(rng), u(rng));
        Eigen::Vector3d d = randomDirection(rng, csc3d::halfPi);  // any direction of separation
        std::uniform_real_distribution<double> sgn(-1.0, 1.0);
        d.z() = sgn(rng);  // uniform on the sphere in z
        d.normalize();
        const Eigen::Vector3d pf = p0 + sep(rng) * d;
        return {csc3d::Configuration(p0, randomDirection(rng, maxPitch)),
                csc3d::Configuration(pf, randomDirection(rng, maxPitch))};
    }
}  // namespace csc3d_test

#endif
