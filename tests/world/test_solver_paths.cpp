// The exact path check on paths from the core solver, sampled with the core's own
// CSCPath::sample(): checks that the checker's view of the arcs and the straight segment is the
// path the core means, and that the check against one obstacle alone agrees with the whole one.
#include "TestSeed.h"
#include "Agreement.h"
#include "WorldTestUtil.h"
#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/DubinsAirplaneSolver.h"
#include "csc3d/core/PathFamily.h"
#include "csc3d/core/Units.h"
#include "csc3d/world/PathCollisionChecker.h"
#include "csc3d/world/World.h"

#include <gtest/gtest.h>
#include <random>

using namespace csc3d;
using namespace csc3d_world_test;

TEST(SolverPaths, GeometryMatchesTheCore)
{
    const CSCSolver solver(RadiusModel::planeDependent(Vehicle()));
    std::mt19937_64 rng(csc3d_test::seedFor(17));
    std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
    int checked = 0;
    for (int k = 0; k < 200; ++k)
    {
        const Eigen::Vector3d p0(500 * u(rng), 500 * u(rng), 300 + 100 * u(rng));
        const Eigen::Vector3d pf = p0 + (500 + 1000 * unit(rng)) * direction(csc3d::pi * u(rng), 0.3 * u(rng));
        const Configuration a(p0, direction(csc3d::pi * u(rng), 0.4 * u(rng)));
        const Configuration b(pf, direction(csc3d::pi * u(rng), 0.4 * u(rng)));
        for (const CSCPath &p : solver.solve(a, b).variants)
        {
            if (!p.ok())
                continue;
            ++checked;
            for (double f : {0.0, 0.3, 0.7, 1.0})
            {
                EXPECT_LT((arcPoint(p.arc1, f * p.arc1.angle) - p.arc1.at(f * p.arc1.length()).position).norm(), 1e-9);
                EXPECT_LT((arcPoint(p.arc2, f * p.arc2.angle) - p.arc2.at(f * p.arc2.length()).position).norm(), 1e-9);
            }
            // the straight segment the checker uses: from the end of arc 1 along x for S
            const Eigen::Vector3d s0 = arcPoint(p.arc1, p.arc1.angle);
            EXPECT_LT((s0 - p.tangentPoint1()).norm(), 1e-9);
            EXPECT_LT((s0 + p.straight * p.direction - p.tangentPoint2()).norm(), 1e-6);
            EXPECT_NEAR(p.arc1.length() + p.straight + p.arc2.length(), p.length(), 1e-9);
        }
    }
    EXPECT_GT(checked, 400);
}

TEST(SolverPaths, ExactCheckAgreesWithTheCoresSampling)
{
    const CSCSolver solver(RadiusModel::planeDependent(Vehicle()));
    std::mt19937_64 rng(csc3d_test::seedFor(23));
    std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
    Tally tally;
    int cases = 0;
    for (int k = 0; k < 300; ++k)
    {
        const Eigen::Vector3d p0(500 * u(rng), 500 * u(rng), 200 + 100 * u(rng));
        const Eigen::Vector3d pf = p0 + (500 + 600 * unit(rng)) * direction(csc3d::pi * u(rng), 0.2 * u(rng));
        const Configuration a(p0, direction(csc3d::pi * u(rng), 0.3 * u(rng)));
        const Configuration b(pf, direction(csc3d::pi * u(rng), 0.3 * u(rng)));
        const CSCSolution sol = solver.solve(a, b);
        if (!sol.ok())
            continue;
        const CSCPath &p = sol.shortest();
        const double L = p.length();
        World w;
        w.setMinAltitude(20);
        addBuildingsNear(w, rng, L, [&](double s) { return p.sample(s).position; }, 4);
        ++cases;
        agreeWithSampling(w, w.checkPath(p), L, [&](double s) { return p.sample(s).position; }, tally,
                          "solver case " + std::to_string(k));
        if (HasFatalFailure())
            return;
    }
    std::printf("solver paths: %d cases, %d valid, %d invalid\n", cases, tally.valid, tally.invalid);
    EXPECT_GT(cases, 250);
    EXPECT_GT(tally.valid, 20);
    EXPECT_GT(tally.invalid, 20);
}

TEST(SolverPaths, OneObstacleAloneAgreesWithTheWholeCheck)
{
    // checkPathAgainst(path, i) tests obstacle i alone, without the broad phase. For every
    // obstacle of a world around a path (CSC and Dubins-airplane paths): it hits exactly the
    // obstacles along the path that the whole check would find first if the others were
    // gone, so (a) the obstacle checkPath() reports is hit alone at the same arc length and
    // (b) any obstacle hit alone is hit no earlier than checkPath()'s first invalid length.
    const Vehicle vehicle;
    const CSCSolver solver(RadiusModel::planeDependent(vehicle));
    std::mt19937_64 rng(csc3d_test::seedFor(29));
    std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
    int invalid = 0, valid = 0, aloneHits = 0;
    for (int k = 0; k < 200; ++k)
    {
        const Eigen::Vector3d p0(500 * u(rng), 500 * u(rng), 200 + 100 * u(rng));
        const Eigen::Vector3d pf = p0 + (400 + 600 * unit(rng)) * direction(csc3d::pi * u(rng), 0.2 * u(rng));
        const Configuration a(p0, direction(csc3d::pi * u(rng), 0.3 * u(rng)));
        const Configuration b(pf, direction(csc3d::pi * u(rng), 0.3 * u(rng)));
        const FlyablePath path = k % 2 == 0 ? FlyablePath(solver.solveShortest(a, b))
                                            : FlyablePath(solveDubinsAirplane(vehicle, a, b));
        if (!path.ok())
            continue;
        World w;
        addBuildingsNear(w, rng, path.length(), [&](double s) { return path.sample(s).position; }, 6);
        const PathCheckResult whole = w.checkPath(path);
        (whole.valid ? valid : invalid)++;
        for (int i = 0; i < static_cast<int>(w.obstacles().size()); ++i)
        {
            const PathCheckResult alone = w.checkPathAgainst(path, i);
            if (alone.valid)
            {
                EXPECT_FALSE(!whole.valid && whole.hit == HitKind::Obstacle && whole.obstacle == i)
                    << k << ": the first hit, obstacle " << i << ", is not found alone";
                continue;
            }
            ++aloneHits;
            EXPECT_EQ(alone.hit, HitKind::Obstacle);
            EXPECT_EQ(alone.obstacle, i);
            ASSERT_FALSE(whole.valid) << k << ": obstacle " << i << " is hit alone, the world is clear";
            EXPECT_GE(alone.firstInvalidLength, whole.firstInvalidLength - 1e-9) << k;
            if (whole.hit == HitKind::Obstacle && whole.obstacle == i)
            {
                EXPECT_NEAR(alone.firstInvalidLength, whole.firstInvalidLength, 1e-9) << k;
                EXPECT_EQ(alone.piece, whole.piece) << k;
            }
        }
        EXPECT_TRUE(w.checkPathAgainst(path, -1).valid);
        EXPECT_TRUE(w.checkPathAgainst(path, static_cast<int>(w.obstacles().size())).valid);
    }
    EXPECT_GT(invalid, 30);
    EXPECT_GT(valid, 20);
    EXPECT_GT(aloneHits, 40);
}
