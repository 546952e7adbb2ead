// fastAtan2 (src/core/Trigonometry.h) against std::atan2: within 2 ulp on random arguments over
// every octant and a wide range of magnitudes, and std::atan2's own result at zeros, infinities
// and NaNs.
#include "../../src/core/Trigonometry.h"
#include "TestSeed.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

namespace
{
    /** The distance in ulp between two finite doubles of one sign (or zero). */
    std::int64_t ulpsApart(double a, double b)
    {
        auto ordered = [](double x) {
            std::int64_t i;
            std::memcpy(&i, &x, sizeof i);
            return i < 0 ? std::numeric_limits<std::int64_t>::min() - i : i;
        };
        const std::int64_t d = ordered(a) - ordered(b);
        return d < 0 ? -d : d;
    }

    bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
}  // namespace

TEST(FastAtan2, WithinTwoUlpOfStdAtan2)
{
    std::mt19937_64 rng(csc3d_test::seedFor(20261225));
    std::uniform_real_distribution<double> unit(-1.0, 1.0), exponent(-300.0, 300.0);
    std::int64_t worst = 0;
    for (int i = 0; i < 200000; ++i)
    {
        // most pairs of similar size, some many orders apart (ratios far from 1 and their inverses)
        const double y = unit(rng) * (i % 3 == 0 ? std::pow(10.0, exponent(rng)) : 1.0);
        const double x = unit(rng) * (i % 5 == 0 ? std::pow(10.0, exponent(rng)) : 1.0);
        const double fast = csc3d::fastAtan2(y, x), ref = std::atan2(y, x);
        ASSERT_TRUE(std::isfinite(fast)) << "y " << y << " x " << x;
        ASSERT_EQ(std::signbit(fast), std::signbit(ref)) << "y " << y << " x " << x;
        const std::int64_t d = ulpsApart(fast, ref);
        worst = std::max(worst, d);
        ASSERT_LE(d, 2) << "y " << y << " x " << x << ": " << fast << " against " << ref;
    }
    std::printf("[ measure ] fastAtan2: largest distance to std::atan2 %lld ulp\n", static_cast<long long>(worst));
}

TEST(FastAtan2, OctantBoundariesAndSpecialValuesAreStdAtan2s)
{
    const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
    const double values[] = {0.0, -0.0, 1.0, -1.0, 1e-310, -1e-310, 1e300, -1e300, inf, -inf};
    for (double y : values)
        for (double x : values)
        {
            const double fast = csc3d::fastAtan2(y, x), ref = std::atan2(y, x);
            if (std::isinf(y) || std::isinf(x) || (y == 0.0 && x == 0.0))
                EXPECT_TRUE(sameBits(fast, ref)) << "y " << y << " x " << x << ": " << fast << " against " << ref;
            else
                EXPECT_LE(ulpsApart(fast, ref), 2) << "y " << y << " x " << x << ": " << fast << " against " << ref;
        }
    EXPECT_TRUE(std::isnan(csc3d::fastAtan2(nan, 1.0)));
    EXPECT_TRUE(std::isnan(csc3d::fastAtan2(1.0, nan)));
}
