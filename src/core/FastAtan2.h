// Internal to csc3d_core: atan2 from atan, for the plan views the Dubins-airplane solver takes by
// the thousand (docs/dubins-airplane.md section 3). tests/core/test_fast_atan2.cpp holds it to
// std::atan2.
#ifndef CSC3D_SRC_CORE_FAST_ATAN2_H
#define CSC3D_SRC_CORE_FAST_ATAN2_H

#include "csc3d/core/Units.h"

#include <cmath>
#include <limits>

namespace csc3d
{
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
