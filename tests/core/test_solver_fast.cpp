// The solver's fast mode (SolverOptions::exactShortest false): each variant's root from the usual
// start; the half-turn seeds, and beyond 4 rv the cone of the roots, only where no variant has a
// root at all; nothing else screened. Its paths have every property of a solved path
// (tests/PathProperties.h), exist wherever the exact mode's do beyond 4 rv (docs/method.md
// section 7) and on most close pairs, are shorter than the exact mode's almost never (its cutoff
// can give up a run that the fast mode's lets finish), and longer on few far pairs; the measured
// excess is in docs/method.md section 12.
#include "PathProperties.h"
#include "RandomPairs.h"
#include "TestSeed.h"
#include "csc3d/core/ArcGeometry.h"
#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/Vehicle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

using namespace csc3d;

namespace
{
    /** What the fast mode gives on a set of pairs against the exact mode: the share of pairs on
        which its shortest path is longer, and the share on which it has none where the exact
        mode has one. */
    struct FastShares
    {
        double longer, lost, shorter;
    };

    /** Pairs \e minSep to \e maxSep apart through both modes, each fast path checked. */
    FastShares fastShares(double minSep, double maxSep, int n, std::uint64_t seed)
    {
        const RadiusModel model = RadiusModel::planeDependent(Vehicle());
        SolverOptions fastOptions;
        fastOptions.exactShortest = false;
        const CSCSolver exact(model), fast(model, fastOptions);
        std::mt19937_64 rng(csc3d_test::seedFor(seed));
        int longer = 0, lost = 0, shorter = 0;
        for (int i = 0; i < n; ++i)
        {
            const auto [a, b] = csc3d_test::randomPair(rng, minSep, maxSep, csc3d::degToRad(60.0));
            const CSCPath e = exact.solveShortest(a, b), f = fast.solveShortest(a, b);
            EXPECT_TRUE(e.ok() || !f.ok()) << "pair " << i << ": a fast path where the exact mode has none";
            lost += e.ok() && !f.ok() ? 1 : 0;
            if (!e.ok() || !f.ok())
                continue;
            const std::string why = csc3d_test::checkPath(f, model);
            EXPECT_TRUE(why.empty()) << "pair " << i << ": " << why;
            const double tol = 1e-9 * e.length();
            shorter += f.length() < e.length() - tol ? 1 : 0;
            // every variant of the fast mode's solve is a root with the same properties
            const CSCSolution all = fast.solve(a, b);
            for (const CSCPath &p : all.variants)
            {
                if (p.ok())
                {
                    EXPECT_TRUE(csc3d_test::checkPath(p, model).empty()) << "pair " << i;
                }
            }
            EXPECT_TRUE(all.ok());
            EXPECT_LE(f.length(), all.shortest().length() + tol) << "pair " << i;
            longer += f.length() > e.length() + tol ? 1 : 0;
        }
        return {static_cast<double>(longer) / n, static_cast<double>(lost) / n, static_cast<double>(shorter) / n};
    }
}  // namespace

TEST(SolverFastMode, FarPairsKeepTheirPathAndAlmostAlwaysTheShortest)
{
    const FastShares s = fastShares(4.0 * Vehicle().rv(), 2000.0, 600, 77);
    EXPECT_EQ(s.lost, 0.0);
    EXPECT_LE(s.longer, 0.05);
    EXPECT_LE(s.shorter, 0.01);
}

TEST(SolverFastMode, ClosePairsMostlyKeepTheirPath)
{
    const FastShares s = fastShares(0.1 * Vehicle().rv(), 4.0 * Vehicle().rv(), 300, 78);
    EXPECT_LE(s.lost, 0.15);
    EXPECT_LE(s.longer, 0.5);
    EXPECT_LE(s.shorter, 0.01);
}

// A bounded solve of the fast mode searches no further than the unbounded one: asked for a path
// shorter than the unbounded one's it finds none, with or without a filter, and given a bound
// just beyond it, that path (the second pass is taken only where no variant has a root at all,
// beyond the cutoff too: docs/method.md section 12).
TEST(SolverFastMode, ABoundedSolveFindsNothingTheUnboundedOneMisses)
{
    const RadiusModel model = RadiusModel::planeDependent(Vehicle());
    SolverOptions options;
    options.exactShortest = false;
    const CSCSolver fast(model, options);
    const CSCSolver::PathFilter all;
    const CSCSolver::PathFilter pitch = [](const CSCPath &p) { return withinPitch(p, csc3d::degToRad(30.0)); };
    std::mt19937_64 rng(csc3d_test::seedFor(79));
    int checked = 0;
    for (int i = 0; i < 2000; ++i)
    {
        const auto [a, b] = csc3d_test::randomPair(rng, 0.1 * Vehicle().rv(), 2000.0, csc3d::degToRad(60.0));
        for (const CSCSolver::PathFilter *filter : {&all, &pitch})
        {
            const CSCPath u = fast.solveShortest(a, b, *filter);
            if (!u.ok())
                continue;
            ++checked;
            const CSCPath below = fast.solveShortest(a, b, *filter, u.length());
            EXPECT_FALSE(below.ok()) << "pair " << i << ": " << below.length() << " below the unbounded " << u.length();
            const CSCPath above =
                fast.solveShortest(a, b, *filter, std::nextafter(u.length(), std::numeric_limits<double>::infinity()));
            ASSERT_TRUE(above.ok()) << "pair " << i;
            EXPECT_EQ(above.length(), u.length()) << "pair " << i;
        }
    }
    EXPECT_GT(checked, 1500);
}
