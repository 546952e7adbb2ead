// The agreement between the exact path check and dense sampling, as the comment of
// test_random.cpp argues it.
#ifndef CSC3D_TESTS_WORLD_AGREEMENT_H
#define CSC3D_TESTS_WORLD_AGREEMENT_H

#include "WorldTestUtil.h"

#include <gtest/gtest.h>

namespace csc3d_world_test
{
    /** Sample spacing of the brute force. */
    constexpr double kStep = 0.05;
    /** Half the spacing, rounded up: how far the nearest sample can be from any point. */
    constexpr double kMargin = 0.03;

    /** Counts of the outcomes. */
    struct Tally
    {
        int valid{0}, invalid{0}, bruteInvalid{0};
        int floor{0}, bounds{0}, obstacle{0};
    };

    /** Checks (A) and (B) of test_random.cpp for the exact check \e r of a path (or a piece) of
        length \e L, whose point at arc length s is at(s); fatal failures end the caller too
        (check HasFatalFailure()). */
    template <typename At>
    void agreeWithSampling(const csc3d::World &w, const csc3d::PathCheckResult &r, double L, const At &at, Tally &t,
                           const std::string &label)
    {
        const BruteResult b = bruteCheckAlong(w, L, at, kStep, 0.0, 1e-7);
        if (r.valid)
            ++t.valid;
        else
        {
            ++t.invalid;
            if (r.hit == csc3d::HitKind::Ground || r.hit == csc3d::HitKind::MinAltitude)
                ++t.floor;
            else if (r.hit == csc3d::HitKind::Bounds)
                ++t.bounds;
            else
                ++t.obstacle;
        }
        if (!b.valid)
        {
            ++t.bruteInvalid;
            // (A)
            ASSERT_FALSE(r.valid) << label << ": sample at s = " << b.first << " is inside " << b.what
                                  << " but the path was called free";
            ASSERT_LE(r.firstInvalidLength, b.first + 1e-6) << label << " (" << w.hitName(r.hit, r.obstacle) << " vs " << b.what << ")";
        }
        if (!r.valid)
        {
            // (B): the reported point itself is within a leaf of contact ...
            const double s = r.firstInvalidLength;
            ASSERT_GE(s, 0.0) << label;
            ASSERT_LE(s, L + 1e-9) << label;
            const Eigen::Vector3d q = at(s);
            ASSERT_FALSE(bruteWhat(w, q, 1e-3, -1e-3).empty())
                << label << ": reported " << w.hitName(r.hit, r.obstacle) << " at s = " << s << " but the point is clear by 1 mm";
            // ... and the nearest sample of the brute-force grid is within kMargin of invalid.
            const double n = std::ceil(L / kStep) + 1;
            const double si = std::min(L, std::round(s / (L / n)) * (L / n));
            ASSERT_FALSE(bruteWhat(w, at(si), kMargin, -kMargin).empty()) << label;
            // the reason names something the point really is near
            if (r.hit != csc3d::HitKind::Ground && r.hit != csc3d::HitKind::MinAltitude &&
                r.hit != csc3d::HitKind::Bounds)
            {
                ASSERT_EQ(r.hit, csc3d::HitKind::Obstacle) << label << ": " << w.hitName(r.hit, r.obstacle);
                ASSERT_TRUE(r.obstacle >= 0 && static_cast<std::size_t>(r.obstacle) < w.size()) << label;
                const csc3d::Obstacle &o = w.obstacles()[static_cast<std::size_t>(r.obstacle)];
                ASSERT_TRUE(insideCylinder(o, q, 1e-3)) << label << ": " << w.hitName(r.hit, r.obstacle);
            }
        }
    }
}  // namespace csc3d_world_test

#endif
