// Degenerate geometry (docs/method.md section 6) and hostile input: no NaN ever, and every path
// reported ok is a valid path.
#include "PathProperties.h"
#include "RandomPairs.h"
#include "SolverFixture.h"
#include "TestSeed.h"
#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/Units.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

using namespace csc3d;
using csc3d_test::Fixture;

TEST_F(Fixture, GoalStraightAheadOnTheStartLine)
{
    for (const Eigen::Vector3d &d : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 2, 1.5).normalized(),
                                     Eigen::Vector3d(0, 0, 1)})
    {
        const Configuration a(Eigen::Vector3d(10, 20, 30), d), b(Eigen::Vector3d(10, 20, 30) + 1000 * d, d);
        const CSCSolution sol = solveChecked(a, b);
        ASSERT_TRUE(sol.variants[0].ok());
        EXPECT_NEAR(sol.variants[0].length(), 1000.0, 1e-9);
        EXPECT_NEAR(sol.variants[0].theta1, 0.0, 1e-9);
        EXPECT_EQ(sol.shortestIndex, 0);
        // a long arc of zero theta is a full loop
        for (int i = 1; i < 4; ++i)
            if (sol.variants[i].ok())
            {
                EXPECT_GT(sol.variants[i].length(), 1000.0 + 2 * csc3d::pi * vehicle.rh() - 1e-6);
            }
    }
}

TEST_F(Fixture, GoalAheadButTurnedAway)
{
    const Configuration a({0, 0, 0}, {1, 0, 0}), b({1000, 0, 0}, {0, 1, 0});
    const CSCSolution sol = solveChecked(a, b);
    EXPECT_TRUE(sol.ok());
    EXPECT_EQ(sol.shortestIndex, 0);
}

TEST_F(Fixture, HalfTurns)
{
    // goal behind, flying back: the first arc turns through nearly pi
    const Configuration a({0, 0, 100}, {1, 0, 0});
    for (const Configuration &b : {Configuration({-1000, 0, 100}, {-1, 0, 0}), Configuration({-1000, 0, 100}, {1, 0, 0}),
                                   Configuration({-1000, 0, 400}, {-1, 0, 0})})
    {
        const CSCSolution sol = solveChecked(a, b);
        ASSERT_TRUE(sol.ok());
        const CSCPath &p = sol.shortest();
        EXPECT_GT(p.theta1, 2.5);
        // the level half turn is flown in the horizontal plane, at rh
        if (b.position.z() == 100 && b.direction.x() < 0)
        {
            EXPECT_NEAR(p.r1(), vehicle.rh(), 1e-6);
        }
    }
    // exactly opposite directions on one line, side by side
    const CSCSolution side = solveChecked(Configuration({0, 0, 0}, {0, 1, 0}), Configuration({600, 0, 0}, {0, -1, 0}));
    EXPECT_TRUE(side.ok());
}

TEST_F(Fixture, VerticalPlanesUseRv)
{
    // climbing S-bend in the x-z plane: both arcs lie in vertical planes
    const Configuration a({0, 0, 0}, {1, 0, 0}), b({1000, 0, 600}, {1, 0, 0});
    const CSCSolution sol = solveChecked(a, b);
    ASSERT_TRUE(sol.variants[0].ok());
    EXPECT_NEAR(sol.variants[0].r1(), vehicle.rv(), 1e-6);
    EXPECT_NEAR(sol.variants[0].r2(), vehicle.rv(), 1e-6);
    EXPECT_NEAR(std::abs(sol.variants[0].arc1.normal().z()), 0.0, 1e-9);
}

TEST_F(Fixture, LevelProblemsStayInTheHorizontalPlane)
{
    std::mt19937_64 rng(csc3d_test::seedFor(21));
    for (int i = 0; i < 200; ++i)
    {
        auto pr = csc3d_test::randomPair(rng, 500, 2000, 0.0);
        pr.second.position.z() = pr.first.position.z();
        const CSCSolution sol = solveChecked(pr.first, pr.second);
        ASSERT_TRUE(sol.ok());
        for (const CSCPath &p : sol.variants)
            if (p.ok())
            {
                EXPECT_NEAR(p.r1(), vehicle.rh(), 1e-9);
                EXPECT_NEAR(p.r2(), vehicle.rh(), 1e-9);
                EXPECT_NEAR(std::abs(p.arc1.normal().normalized().z()), 1.0, 1e-12);
                EXPECT_NEAR(std::abs(p.arc2.normal().normalized().z()), 1.0, 1e-12);
            }
    }
}

TEST_F(Fixture, VerticalDirections)
{
    const Configuration up({0, 0, 0}, {0, 0, 1}), down({800, 0, 0}, {0, 0, -1});
    solveChecked(up, down);
    solveChecked(down, up);
    const CSCSolution sol = solveChecked(up, Configuration({0, 0, 1000}, {0, 0, 1}));
    ASSERT_TRUE(sol.variants[0].ok());
    EXPECT_NEAR(sol.variants[0].length(), 1000.0, 1e-9);
    EXPECT_TRUE(solveChecked(up, Configuration({700, 300, 500}, {1, 0, 0})).ok());
}

TEST_F(Fixture, StartEqualToGoal)
{
    const Configuration a({5, 6, 7}, {1, 1, 0});
    const CSCSolution sol = solveChecked(a, a);
    ASSERT_TRUE(sol.ok());
    EXPECT_EQ(sol.shortestIndex, 0);
    EXPECT_EQ(sol.shortest().length(), 0.0);
    for (int i = 1; i < 4; ++i)
        EXPECT_EQ(sol.variants[i].status, CSCStatus::Degenerate);
    // same place, other direction: whatever is found is valid, nothing is NaN
    solveChecked(a, Configuration({5, 6, 7}, {-1, 0, 0}));
    solveChecked(a, Configuration({5, 6, 7}, {-1, -1, 0}));
}

TEST_F(Fixture, CloseAndSnappedPairsNeverGiveNaNOrBadPaths)
{
    std::mt19937_64 rng(csc3d_test::seedFor(22));
    const Eigen::Vector3d axes[] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    std::uniform_int_distribution<int> pick(0, 5), mode(0, 5);
    int ok = 0;
    for (int i = 0; i < 3000; ++i)
    {
        auto pr = csc3d_test::randomPair(rng, 0.0, 6 * vehicle.rv(), 1.5);
        switch (mode(rng))
        {
            case 0:  // axis-aligned directions
                pr.first.direction = axes[pick(rng)];
                pr.second.direction = axes[pick(rng)];
                break;
            case 1:  // the same direction
                pr.second.direction = pr.first.direction;
                break;
            case 2:  // opposite directions
                pr.second.direction = -pr.first.direction;
                break;
            case 3:  // goal on the start's line
                pr.second.position = pr.first.position + 300.0 * pr.first.direction;
                break;
            case 4:  // coincident positions
                pr.second.position = pr.first.position;
                break;
            default:
                break;
        }
        ok += solveChecked(pr.first, pr.second).ok();
    }
    EXPECT_GT(ok, 1500);
}

TEST(Solver, FixedAndGivenModelsShareTheGeometry)
{
    // given radii equal to a fixed radius reproduce the fixed-radius paths exactly
    const CSCSolver f(RadiusModel::fixed(80.0)), g(RadiusModel::given(80.0, 80.0));
    const Configuration a({0, 0, 0}, {1, 0, 0.2}), b({700, -400, 150}, {0, -1, 0});
    const CSCSolution sf = f.solve(a, b), sg = g.solve(a, b);
    for (int i = 0; i < 4; ++i)
    {
        ASSERT_TRUE(sf.variants[i].ok());
        EXPECT_NEAR(sf.variants[i].length(), sg.variants[i].length(), 1e-9);
    }
    // different given radii end up on the arcs they were given to
    const CSCSolution s2 = CSCSolver(RadiusModel::given(30.0, 120.0)).solve(a, b);
    ASSERT_TRUE(s2.variants[0].ok());
    EXPECT_EQ(s2.variants[0].r1(), 30.0);
    EXPECT_EQ(s2.variants[0].r2(), 120.0);
}

TEST(Solver, ReportsWhyAVariantHasNoPath)
{
    // goal a few metres ahead but pointing back: no short-short path closes
    const CSCSolver s(RadiusModel::planeDependent(Vehicle()));
    const CSCSolution sol = s.solve(Configuration({0, 0, 0}, {1, 0, 0}), Configuration({5, 0, 0}, {-1, 0, 0}));
    for (const CSCPath &p : sol.variants)
    {
        EXPECT_TRUE(csc3d_test::noNaN(p));
        if (!p.ok())
        {
            EXPECT_NE(std::string(statusName(p.status)), "ok");
            EXPECT_FALSE(std::isfinite(p.length()));
        }
    }
}

// Identical configurations whose directions differ by rounding, under a load factor a hair above
// 1 (r(psi) spans many orders of magnitude): the empty path's arcs have the radii of the planes
// they are stored in (tests/fuzz/regressions/solver/empty_path_radius_of_its_plane).
TEST_F(Fixture, EmptyPathArcsHaveTheRadiiOfTheirPlanes)
{
    const Vehicle steep(73.352378118562598, 1.0000000000000011, 10.097235065232317);
    const RadiusModel model = RadiusModel::planeDependent(steep, 1.8873884184023804);
    const CSCSolver s(model);
    Configuration a, b;
    // found by the fuzzer at coordinates beyond PathBounds::maxCoordinate, which the solver now
    // refuses; the same pair within range
    a.position = b.position = Eigen::Vector3d(-248320000000000, -730200000000.00012, -82430000000000);
    a.direction = Eigen::Vector3d(0.99999999999999989, 1.3786728253694748e-18, -2.6179285736304018e-17);
    b.direction = Eigen::Vector3d(1.0000000000000007, -4.8632283306202668e-16, -2.8797214309934425e-16);
    EXPECT_THROW(s.solve(a, b, CSCVariant::ShortShort), std::invalid_argument);
    a.position = b.position = a.position * 1e-7;
    const CSCPath p = s.solve(a, b, CSCVariant::ShortShort);
    ASSERT_TRUE(p.ok());
    EXPECT_EQ(p.length(), 0.0);
    for (int k = 0; k < 2; ++k)
    {
        const CircularArc &arc = k == 0 ? p.arc1 : p.arc2;
        const double wanted = model.radius(k, arc.normal());
        EXPECT_NEAR(arc.radius, wanted, 1e-9 * wanted) << "arc " << k + 1;
        // to the rounding of the larger of the coordinates and the radius (about 1e18 m here)
        EXPECT_LT((arc.at(0.0).position - a.position).norm(), 1e-12 * std::max(a.position.norm(), arc.radius))
            << "arc " << k + 1 << " starts at the start";
    }
}

// Goal straight ahead or straight behind along a random direction: x is then within rounding of
// +-v, where the arc's plane is rounding noise. Every ok variant must still be a consistent
// circle of its plane's radius (full loops and half turns included).
TEST_F(Fixture, RoundingNoiseAtStraightAheadAndHalfTurns)
{
    std::mt19937_64 rng(csc3d_test::seedFor(41));
    for (int i = 0; i < 300; ++i)
    {
        const Eigen::Vector3d v = csc3d_test::randomDirection(rng, 1.2);
        const Eigen::Vector3d p0(100.0 * i, -37.0, 250.0);
        solveChecked(Configuration(p0, v), Configuration(p0 + 900.0 * v, v));
        solveChecked(Configuration(p0, v), Configuration(p0 - 900.0 * v, -v));
        solveChecked(Configuration(p0, v), Configuration(p0 - 900.0 * v, v));
    }
}

// Coincident positions, different directions: the path is a pair of loops whose size is set by
// the radii, not by the separation (0), and so is the rounding of its closure. Every such pair
// has a CSC path (docs/method.md section 7), and a solve bounded just above the shortest finds
// it. (With a tolerance relative to the separation alone, 1e-13 m, converged roots were refused
// as unclosed, and some such pairs had no path: 11 of 6667 in the soak, pair 17 here.)
TEST(SolverCoincident, EveryPairWithCoincidentPositionsHasAPath)
{
    std::mt19937_64 rng(csc3d_test::seedFor(72));
    std::uniform_real_distribution<double> speed(10.0, 40.0), load(1.05, 2.0), u(-1000.0, 1000.0);
    int pairs = 0;
    for (int i = 0; i < 1500; ++i)
    {
        const Vehicle v(speed(rng), load(rng));
        const CSCSolver s(RadiusModel::planeDependent(v));
        const Eigen::Vector3d p(u(rng), u(rng), u(rng));
        const Configuration a(p, csc3d_test::randomDirection(rng, halfPi));
        const Configuration b(p, csc3d_test::randomDirection(rng, halfPi));
        if (a.direction.dot(b.direction) > 1.0 - 1e-9)
            continue;
        ++pairs;
        const CSCSolution sol = s.solve(a, b);
        ASSERT_TRUE(sol.ok()) << "pair " << i;
        const double best = sol.shortest().length();
        const CSCPath bounded = s.solveShortest(a, b, CSCSolver::PathFilter(), 1.01 * best);
        ASSERT_TRUE(bounded.ok()) << "pair " << i << ": " << statusName(bounded.status);
        EXPECT_LE(bounded.length(), best * (1.0 + 1e-9)) << "pair " << i;
        EXPECT_EQ(csc3d_test::checkPath(sol.shortest(), s.radiusModel()), "") << "pair " << i;
    }
    EXPECT_GT(pairs, 1400);
}
