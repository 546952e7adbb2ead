// The two worked cases of docs/method.md appendix A, computed by an independent implementation
// of the method (damped fixed-point iteration). Every column is checked for all four variants.
#include "PathProperties.h"
#include "csc3d/core/CSCSolver.h"

#include <gtest/gtest.h>

using namespace csc3d;

namespace
{
    struct Row
    {
        double length, r1, r2, straight, fixedLength;
    };
    struct Case
    {
        const char *name;
        Configuration start, goal;
        Row rows[4];
    };

    std::vector<Case> cases()
    {
        return {
            {"A",
             Configuration({0, 0, 100}, {1, 0, 0}),
             Configuration({600, 300, 250}, {0, 1, 0}),
             {{700.1798, 68.387, 49.885, 609.564, 717.5618},
              {992.2717, 62.308, 49.910, 697.381, 1388.6764},
              {1127.3366, 68.398, 49.006, 671.758, 1434.6418},
              {1374.7440, 62.292, 48.984, 762.130, 2101.0580}}},
            {"B",
             Configuration({100, -200, 50}, {0.696364, 0.696364, 0.173648}),
             Configuration({-400, 500, 300}, {-0.907673, -0.330366, -0.258819}),
             {{942.9097, 54.540, 63.294, 779.994, 987.2082},
              {1293.3796, 53.185, 63.351, 898.938, 1632.1769},
              {1248.2553, 54.601, 62.200, 880.693, 1637.4402},
              {1574.3307, 53.137, 62.153, 1008.911, 2244.5215}}},
        };
    }
}  // namespace

TEST(ReferenceCases, DefaultVehicleRadii)
{
    const Vehicle v;
    EXPECT_NEAR(v.rh(), 34.558, 5e-4);
    EXPECT_NEAR(v.rv(), 114.564, 5e-4);
}

TEST(ReferenceCases, AllVariantsAllColumns)
{
    const Vehicle vehicle;
    const RadiusModel variable = RadiusModel::planeDependent(vehicle);
    const RadiusModel fixedRv = RadiusModel::fixed(vehicle.rv());
    const CSCSolver solver(variable), fixedSolver(fixedRv);
    for (const Case &c : cases())
    {
        const CSCSolution sol = solver.solve(c.start, c.goal);
        const CSCSolution fix = fixedSolver.solve(c.start, c.goal);
        for (int i = 0; i < 4; ++i)
        {
            SCOPED_TRACE(std::string("case ") + c.name + " " + variantName(static_cast<CSCVariant>(i)));
            const CSCPath &p = sol.variants[i];
            ASSERT_TRUE(p.ok()) << statusName(p.status);
            // lengths are printed to 4 decimals, radii and S to 3
            EXPECT_NEAR(p.length(), c.rows[i].length, 1e-3);
            EXPECT_NEAR(p.r1(), c.rows[i].r1, 1e-3);
            EXPECT_NEAR(p.r2(), c.rows[i].r2, 1e-3);
            EXPECT_NEAR(p.straight, c.rows[i].straight, 1e-3);
            ASSERT_TRUE(fix.variants[i].ok());
            EXPECT_NEAR(fix.variants[i].length(), c.rows[i].fixedLength, 1e-3);
            EXPECT_LE(p.residual, 1e-9);
            EXPECT_EQ(csc3d_test::checkPath(p, variable), "");
            EXPECT_EQ(csc3d_test::checkPath(fix.variants[i], fixedRv), "");
            // the variable-radius path is never longer than the fixed-rv one of the same variant
            EXPECT_LT(p.length(), fix.variants[i].length());
        }
        EXPECT_EQ(sol.shortestIndex, 0);
    }
}
