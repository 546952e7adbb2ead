// The path families: each family's path against the solvers it comes from, the shorter of the
// two, and every shortest-flyable path closing on the goal and passing the flyability check.
#include "TestSeed.h"
#include "csc3d/core/ArcGeometry.h"
#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/DubinsAirplaneSolver.h"
#include "csc3d/core/Flyability.h"
#include "csc3d/core/PathFamily.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

using namespace csc3d;

namespace
{
    Eigen::Vector3d dir(double heading, double pitch)
    {
        return {std::cos(pitch) * std::cos(heading), std::cos(pitch) * std::sin(heading), std::sin(pitch)};
    }

    /** The set of the issue: level pairs in a 2000 x 2000 x 600 m box, |dz| <= 300 m; with
        \e pitched, the end pitches uniform within 30 degrees instead. */
    std::pair<Configuration, Configuration> levelPair(std::mt19937_64 &rng, bool pitched = false)
    {
        std::uniform_real_distribution<double> x(0, 2000), z(0, 600), h(-pi, pi), g(-pi / 6, pi / 6);
        for (;;)
        {
            const Eigen::Vector3d a(x(rng), x(rng), z(rng)), b(x(rng), x(rng), z(rng));
            if (std::abs(a.z() - b.z()) <= 300)
                return {Configuration(a, dir(h(rng), pitched ? g(rng) : 0)),
                        Configuration(b, dir(h(rng), pitched ? g(rng) : 0))};
        }
    }

    /** The shortest ok CSC variant within the pitch bound, from solve()'s four. */
    double shortestCSCWithinPitch(const CSCSolver &solver, const Configuration &a, const Configuration &b)
    {
        double best = INFINITY;
        const CSCSolution all = solver.solve(a, b);
        for (const CSCPath &p : all.variants)
            if (p.ok() && withinPitch(p, defaultMaxPitch))
                best = std::min(best, p.length());
        return best;
    }
}  // namespace

TEST(PathFamily, NamesAreTheCommandLines)
{
    EXPECT_STREQ(pathFamilyName(PathFamily::CSC), "csc");
    EXPECT_STREQ(pathFamilyName(PathFamily::DubinsAirplane), "dubins-airplane");
    EXPECT_STREQ(pathFamilyName(PathFamily::ShortestFlyable), "shortest-flyable");
}

TEST(PathFamily, EachFamilyIsItsSolversAndTheShortestIsTheShorter)
{
    const Vehicle v;
    const RadiusModel model = RadiusModel::planeDependent(v);
    const CSCSolver solver(model);
    std::mt19937_64 rng(csc3d_test::seedFor(1515));
    int cscWins = 0, airplaneWins = 0, cscNone = 0;
    for (int k = 0; k < 300; ++k)
    {
        // level pairs, and pairs with pitched ends (where the CSC wins more often)
        const bool pitched = k % 2 == 1;
        const auto [a, b] = levelPair(rng, pitched);
        const FlyablePath c = solveFlyable(v, model, a, b, PathFamily::CSC);
        const FlyablePath d = solveFlyable(v, model, a, b, PathFamily::DubinsAirplane);
        const FlyablePath s = solveFlyable(v, model, a, b, PathFamily::ShortestFlyable);
        ASSERT_EQ(c.family, PathFamily::CSC);
        ASSERT_EQ(d.family, PathFamily::DubinsAirplane);
        // The CSC family: the shortest of solve()'s variants that keep the pitch bound.
        const double ref = shortestCSCWithinPitch(solver, a, b);
        ASSERT_EQ(c.ok(), std::isfinite(ref)) << k;
        if (c.ok())
            ASSERT_LE(c.length(), ref + 1e-6) << k;
        else
            ++cscNone;
        // The Dubins-airplane family: solveDubinsAirplane's path.
        const DubinsAirplanePath ref2 = solveDubinsAirplane(v, a, b);
        ASSERT_EQ(d.ok(), ref2.ok());
        ASSERT_TRUE(d.ok() || pitched) << k << ": the Dubins-airplane path exists for every level pair";
        if (d.ok())
        {
            ASSERT_NEAR(d.length(), ref2.length(), 1e-9);
        }
        // The shorter of the two.
        ASSERT_TRUE(s.ok()) << k;
        ASSERT_DOUBLE_EQ(s.length(), std::min(c.length(), d.length())) << k;
        (s.family == PathFamily::CSC ? cscWins : airplaneWins) += 1;
        // It closes on the goal, keeps the bound, and is flyable.
        const PathPoint end = s.sample(s.length());
        ASSERT_LT((end.position - b.position).norm(), 1e-6) << k;
        ASSERT_LT((end.tangent - b.direction).norm(), 1e-6) << k;
        const FlyabilityReport f = checkFlyability(v, s);
        ASSERT_TRUE(f.flyable()) << k << ": " << flyabilityViolationName(f.violation) << " at s = " << f.s
                                 << " (" << pathFamilyName(s.family) << ")";
        ASSERT_LE(f.maxAbsPitch, defaultMaxPitch + 1e-9);
    }
    // Both families win somewhere, and some pairs have no CSC path within the bound.
    EXPECT_GT(cscWins, 0);
    EXPECT_GT(airplaneWins, 30);
    std::printf("[ measure ] shortest-flyable: csc on %d, dubins-airplane on %d of 300 pairs\n", cscWins, airplaneWins);
    EXPECT_GT(cscNone, 0);
}

// FlyableOptions::solver reaches the CSC solve: the fast mode's CSC path is the fast solver's,
// bit for bit, and somewhere longer than the exact one; shortest-flyable in the fast mode is never
// shorter than in the exact mode nor longer than the Dubins-airplane path, and closes and flies.
TEST(PathFamily, TheSolverOptionsChooseTheFastMode)
{
    const Vehicle v;
    const RadiusModel model = RadiusModel::planeDependent(v);
    FlyableOptions fast;
    fast.solver.exactShortest = false;
    const CSCSolver fastSolver(model, fast.solver);
    const PitchLimits limits = v.pitchLimits(fast.maxPitch);
    std::mt19937_64 rng(csc3d_test::seedFor(1717));
    std::uniform_real_distribution<double> near(-300.0, 300.0), h(-pi, pi), g(-pi / 6, pi / 6);
    int longer = 0, solved = 0;
    for (int k = 0; k < 300; ++k)
    {
        // close pairs, where the fast mode misses shorter roots most often
        const Configuration a(Eigen::Vector3d(0, 0, 300), dir(h(rng), g(rng)));
        const Configuration b(Eigen::Vector3d(near(rng), near(rng), 300 + 0.5 * near(rng)), dir(h(rng), g(rng)));
        SCOPED_TRACE("pair " + std::to_string(k));
        const FlyablePath c = solveFlyable(v, model, a, b, PathFamily::CSC, fast);
        const CSCPath ref = fastSolver.solveShortest(a, b, [&](const CSCPath &p) { return withinPitch(p, limits); });
        ASSERT_EQ(c.ok(), ref.ok());
        const FlyablePath exact = solveFlyable(v, model, a, b, PathFamily::CSC);
        if (c.ok())
        {
            ASSERT_EQ(c.length(), ref.length());
            ASSERT_TRUE(exact.ok());
            ASSERT_LE(exact.length(), c.length() * (1.0 + 1e-12));
            longer += c.length() > exact.length() * (1.0 + 1e-9);
        }
        const FlyablePath s = solveFlyable(v, model, a, b, PathFamily::ShortestFlyable, fast);
        const FlyablePath se = solveFlyable(v, model, a, b, PathFamily::ShortestFlyable);
        const FlyablePath d = solveFlyable(v, model, a, b, PathFamily::DubinsAirplane, fast);
        ASSERT_EQ(s.ok(), se.ok());
        if (!s.ok())
            continue;
        ++solved;
        ASSERT_LE(se.length(), s.length() * (1.0 + 1e-12));
        if (d.ok())
        {
            ASSERT_LE(s.length(), d.length());
        }
        const PathPoint end = s.sample(s.length());
        ASSERT_LT((end.position - b.position).norm(), 1e-6);
        ASSERT_LT((end.tangent - b.direction).norm(), 1e-6);
        ASSERT_TRUE(checkFlyability(v, s).flyable()) << flyabilityViolationName(checkFlyability(v, s).violation);
    }
    EXPECT_GT(longer, 0);
    EXPECT_GT(solved, 250);
    std::printf("[ measure ] fast mode: the CSC path longer than the exact one on %d of 300 close pairs\n", longer);
}

// shortest-flyable solves the CSC path only as far as it can beat or tie the Dubins-airplane
// path: a straight-ahead pair, where both are the same straight line, still takes the CSC path.
TEST(PathFamily, AStraightAheadTieStillTakesTheCSCPath)
{
    const Vehicle v;
    const RadiusModel model = RadiusModel::planeDependent(v);
    const Configuration a(Eigen::Vector3d(0, 0, 100), Eigen::Vector3d(1, 0, 0));
    const Configuration b(Eigen::Vector3d(500, 0, 100), Eigen::Vector3d(1, 0, 0));
    const FlyablePath d = solveFlyable(v, model, a, b, PathFamily::DubinsAirplane);
    const FlyablePath s = solveFlyable(v, model, a, b, PathFamily::ShortestFlyable);
    ASSERT_TRUE(d.ok());
    ASSERT_TRUE(s.ok());
    EXPECT_NEAR(s.length(), 500.0, 1e-9);
    if (d.length() >= s.length())
    {
        EXPECT_EQ(s.family, PathFamily::CSC);
    }
}

TEST(PathFamily, NoPathAtAllIsReported)
{
    const Vehicle v;
    const RadiusModel model = RadiusModel::planeDependent(v);
    // A goal straight above the start, pointing down: no CSC within 60 degrees, and the end
    // pitch (-90 degrees) is beyond the Dubins-airplane bound.
    const Configuration a(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0));
    const Configuration b(Eigen::Vector3d(0, 0, 50), Eigen::Vector3d(0, 0, -1));
    for (PathFamily f : allPathFamilies)
    {
        const FlyablePath p = solveFlyable(v, model, a, b, f);
        EXPECT_FALSE(p.ok()) << pathFamilyName(f);
        EXPECT_EQ(p.length(), INFINITY);
    }
}

// The one choice between the families: the Dubins-airplane path only when it is ok and strictly
// shorter (or the CSC path is not ok); the CSC path on a tie and when neither is ok.
TEST(PathFamily, ShorterFlyableTakesTheCSCPathOnATie)
{
    const Vehicle v;
    const Configuration a({0, 0, 100}, {1, 0, 0}), b({600, 300, 150}, {0, 1, 0});
    const FlyablePath csc = CSCSolver(RadiusModel::planeDependent(v)).solveShortest(a, b);
    const FlyablePath airplane = solveDubinsAirplane(v, a, b, defaultMaxPitch);
    ASSERT_TRUE(csc.ok());
    ASSERT_TRUE(airplane.ok());
    const FlyablePath none;
    EXPECT_EQ(&shorterFlyable(csc, none), &csc);
    EXPECT_EQ(&shorterFlyable(none, airplane), &airplane);
    EXPECT_EQ(&shorterFlyable(none, none), &none);
    EXPECT_EQ(&shorterFlyable(csc, airplane), csc.length() <= airplane.length() ? &csc : &airplane);
    const FlyablePath twin = csc;  // as long as the CSC path
    EXPECT_EQ(&shorterFlyable(csc, twin), &csc) << "a tie goes to the CSC path";
    // solveFlyable() makes the same choice
    const FlyablePath chosen = solveFlyable(v, RadiusModel::planeDependent(v), a, b, PathFamily::ShortestFlyable);
    EXPECT_EQ(chosen.family, shorterFlyable(csc, airplane).family);
    EXPECT_EQ(chosen.length(), shorterFlyable(csc, airplane).length());
}

// A vehicle that climbs at most 12 degrees and descends at most 35: no path of any family climbs
// or descends steeper, by the flyability check's samples (every 0.5 m) of the path itself; some
// paths descend steeper than 12 degrees (the descent limit is used), and a descending pair is
// never longer than with 12 degrees both ways. The vehicle without limits gives the default's
// paths to the bit.
TEST(PathFamily, ClimbAndDescentLimitsApartAreKept)
{
    const Vehicle plain;
    const PitchLimits limits{12.0 * pi / 180.0, 35.0 * pi / 180.0};
    const Vehicle v = plain.withPitchLimits(limits);
    const Vehicle both12 = plain.withPitchLimits({limits.climb, limits.climb});
    const RadiusModel model = RadiusModel::planeDependent(v);
    std::mt19937_64 rng(csc3d_test::seedFor(1616));
    std::uniform_real_distribution<double> g(-limits.climb, limits.climb);
    int steepDescents = 0, solved = 0;
    for (int k = 0; k < 120; ++k)
    {
        auto [a, b] = levelPair(rng);
        if (k % 2 == 1)  // end pitches within both limits
        {
            a = Configuration(a.position, dir(std::atan2(a.direction.y(), a.direction.x()), g(rng)));
            b = Configuration(b.position, dir(std::atan2(b.direction.y(), b.direction.x()), g(rng)));
        }
        for (PathFamily f : allPathFamilies)
        {
            SCOPED_TRACE("pair " + std::to_string(k) + " " + pathFamilyName(f));
            FlyableOptions o;
            o.maxPitch = f == PathFamily::CSC ? halfPi : defaultMaxPitch;
            const FlyablePath p = solveFlyable(v, model, a, b, f, o);
            if (!p.ok())
                continue;
            ++solved;
            FlyabilityOptions check;
            check.maxPitch = halfPi;  // the vehicle's limits alone
            const FlyabilityReport r = checkFlyability(plain, p, check);
            EXPECT_LE(r.maxClimb, limits.climb + 1e-9);
            EXPECT_LE(r.maxDescent, limits.descent + 1e-9);
            EXPECT_TRUE(checkFlyability(v, p, check).flyable()) << flyabilityViolationName(checkFlyability(v, p, check).violation);
            steepDescents += r.maxDescent > limits.climb + 1e-3;
            if (b.position.z() < a.position.z() && f != PathFamily::CSC)
            {
                const FlyablePath q = solveFlyable(both12, RadiusModel::planeDependent(both12), a, b, f, o);
                if (q.ok())
                {
                    EXPECT_LE(p.length(), q.length() * (1.0 + 1e-9));
                }
            }
        }
        // no limits: the default's paths, bit for bit
        const Vehicle none = plain.withPitchLimits({halfPi, halfPi});
        for (PathFamily f : allPathFamilies)
        {
            const FlyablePath x = solveFlyable(plain, RadiusModel::planeDependent(plain), a, b, f);
            const FlyablePath y = solveFlyable(none, RadiusModel::planeDependent(none), a, b, f);
            ASSERT_EQ(x.ok(), y.ok());
            if (x.ok())
            {
                ASSERT_EQ(x.length(), y.length());
            }
        }
    }
    EXPECT_GT(solved, 150);
    EXPECT_GT(steepDescents, 10);
    EXPECT_THROW(plain.withPitchLimits({0.0, 0.5}), std::invalid_argument);
    EXPECT_THROW(plain.withPitchLimits({0.5, 2.0}), std::invalid_argument);
}
