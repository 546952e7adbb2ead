// Internal to csc3d_core: the Dubins-airplane solver's trigonometry where a call can be skipped
// or made cheaper: sines and cosines of a level (zero) angle without the call, and atan2 from atan
// (docs/dubins-airplane.md section 3). tests/core/test_trigonometry.cpp holds fastAtan2() to
// std::atan2.
#ifndef CSC3D_SRC_CORE_TRIGONOMETRY_H
#define CSC3D_SRC_CORE_TRIGONOMETRY_H

#include "csc3d/core/Units.h"

#include <cmath>
#include <limits>

namespace csc3d
{
    /** The sine and cosine of one angle. */
    struct SinCos
    {
        double sin, cos;
    };

    /** sin(a) and cos(a), without the calls for a = 0 (a level pitch, a heading of 0): the
        values they give. */
    inline SinCos sinCosOf(double a) { return a == 0.0 ? SinCos{0.0, 1.0} : SinCos{std::sin(a), std::cos(a)}; }

    /** cos(a), without the call for a = 0, where the sine is not wanted. */
    inline double levelCos(double a) { return a == 0.0 ? 1.0 : std::cos(a); }

    /** atan2(y, x) in [-pi, pi], within 2 ulp of std::atan2 (1 ulp on 2 10^7 random
        arguments): std::atan of the smaller of |x| and |y| over the larger, a ratio in [0, 1],
        brought to its octant. glibc's atan2 is correctly rounded and, on a level pair, took 21 %
        of the Dubins-airplane solver's time, this 17 % (docs/dubins-airplane.md section 3).
        Zeros, infinities and NaNs are std::atan2's. */
    inline double fastAtan2(double y, double x)
    {
        const double ax = std::abs(x), ay = std::abs(y), inf = std::numeric_limits<double>::infinity();
        if (!(ax > 0.0 || ay > 0.0) || !(ax < inf) || !(ay < inf))
            return std::atan2(y, x);
        double a = ay <= ax ? std::atan(ay / ax) : halfPi - std::atan(ax / ay);
        if (x < 0.0)
            a = pi - a;
        return std::copysign(a, y);
    }
}  // namespace csc3d

#endif
