// The exact path check on paths from the core solver, sampled with the core's own
// CSCPath::sample(): checks that the checker's view of the arcs and the straight segment is the
// path the core means.
#include "TestSeed.h"
#include "Agreement.h"
#include "WorldTestUtil.h"
#include "csc3d/CSCSolver.h"
#include "csc3d/Units.h"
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
