// The searches of the CSC solver: solveShortest against the four variants, with a filter and a
// bound, and its longer roots; ScaledPairSolver against solvers of the scaled radii; the lower
// bounds and the cones the screens search (docs/method.md sections 5 and 11), checked at the
// roots of the solver and of an independent many-start search.
#include "PathProperties.h"
#include "RandomPairs.h"
#include "ReferenceSolver.h"
#include "SolverFixture.h"
#include "TestSeed.h"
#include "csc3d/core/ArcGeometry.h"
#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/Units.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

using namespace csc3d;
using csc3d_test::Fixture;

TEST(Solver, SolveShortestAgreesWithTheFourVariants)
{
    const Vehicle v;
    std::mt19937_64 rng(csc3d_test::seedFor(31));
    for (const RadiusModel &m : {RadiusModel::planeDependent(v), RadiusModel::fixed(v.rv())})
    {
        const CSCSolver s(m);
        int pruned = 0;
        for (int i = 0; i < 2000; ++i)
        {
            const auto pr = csc3d_test::randomPair(rng, i % 2 ? 0.0 : 4 * v.rv(), 2000, 1.0);
            const CSCSolution all = s.solve(pr.first, pr.second);
            const CSCPath one = s.solveShortest(pr.first, pr.second);
            ASSERT_EQ(all.ok(), one.ok());
            if (!all.ok())
                continue;
            EXPECT_EQ(one.variant, all.shortest().variant);
            EXPECT_NEAR(one.length(), all.shortest().length(), 1e-9);
            // the bound it prunes with holds for every variant
            const double d = (pr.second.position - pr.first.position).norm();
            for (const CSCPath &p : all.variants)
                if (p.ok())
                {
                    const int longArcs = (firstArcSense(p.variant) == ArcSense::Long) +
                                         (secondArcSense(p.variant) == ArcSense::Long);
                    EXPECT_GE(p.length(), d + longArcs * (csc3d::pi - 2.0) * m.minRadius() - 1e-9);
                    pruned += longArcs > 0 && d + longArcs * (csc3d::pi - 2.0) * m.minRadius() >= all.shortest().length();
                }
        }
        EXPECT_GT(pruned, 0);
    }
}

// ScaledPairSolver: one pair at many turn-radius scales, its screen kept from scale to scale,
// gives the path a solver of the scaled radii gives, and that path is a valid path of those radii
// (closure at the real goal, tangent continuity, each arc's radius its plane's k r(psi)). Close
// pairs, where the screen is kept, and far ones; scales asked out of order; both models.
TEST(Solver, ScaledPairSolverMatchesASolverOfTheScaledRadii)
{
    const Vehicle v;
    std::mt19937_64 rng(csc3d_test::seedFor(37));
    std::uniform_real_distribution<double> scale(1.0, 3.0);
    int compared = 0;
    for (int m = 0; m < 2; ++m)
    {
        const RadiusModel base = m == 0 ? RadiusModel::planeDependent(v) : RadiusModel::fixed(v.rv());
        for (int i = 0; i < 150; ++i)
        {
            const auto pr = csc3d_test::randomPair(rng, i % 2 ? 0.1 * v.rv() : 3 * v.rv(), i % 2 ? 4 * v.rv() : 2000, 1.0);
            ScaledPairSolver scaled(CSCSolver(base), pr.first, pr.second);
            for (int j = 0; j < 4; ++j)
            {
                const double k = j == 0 ? 1.0 : scale(rng);
                const RadiusModel model = base.scaled(k);
                EXPECT_EQ(model.maxRadius(), m == 0 ? RadiusModel::planeDependent(v, k).maxRadius() : k * v.rv());
                const CSCPath direct = CSCSolver(model).solveShortest(pr.first, pr.second);
                const CSCPath p = scaled.solveShortest(k);
                ASSERT_EQ(p.ok(), direct.ok()) << i << " k " << k;
                if (!p.ok())
                    continue;
                ++compared;
                EXPECT_EQ(p.variant, direct.variant) << i << " k " << k;
                EXPECT_NEAR(p.length(), direct.length(), 1e-9 * direct.length()) << i << " k " << k;
                EXPECT_EQ(csc3d_test::checkPath(p, model), "") << i << " k " << k;
                EXPECT_LT((p.goal.position - pr.second.position).norm(), 1e-12 * (1 + pr.second.position.norm()));
            }
        }
    }
    EXPECT_GT(compared, 1000);
    // RadiusModel::scaled(): every radius k times, in every plane
    const RadiusModel given = RadiusModel::given(10.0, 20.0).scaled(2.0);
    EXPECT_EQ(given.radius(0, Eigen::Vector3d::UnitZ()), 20.0);
    EXPECT_EQ(given.radius(1, Eigen::Vector3d::UnitX()), 40.0);
    const RadiusModel planes = RadiusModel::planeDependent(v, 1.5).scaled(2.0);
    EXPECT_EQ(planes.scale(), 3.0);
    EXPECT_NEAR(planes.radius(0, Eigen::Vector3d(0.6, 0.0, 0.8)), 3.0 * v.turnRadiusForNormal({0.6, 0.0, 0.8}), 1e-12);
    EXPECT_THROW(RadiusModel::planeDependent(v).scaled(0.5), std::invalid_argument);
    EXPECT_THROW(RadiusModel::fixed(1.0).scaled(std::numeric_limits<double>::infinity()), std::invalid_argument);
    ScaledPairSolver s(CSCSolver(RadiusModel::planeDependent(v)), Configuration(), Configuration());
    EXPECT_THROW(s.solveShortest(0.0), std::invalid_argument);
    EXPECT_THROW(s.solveShortest(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

// lengthLowerBound is a lower bound of every variant's length, for every kind of radius model,
// close and far pairs; and it is not vacuous: on far pairs it is within a few radii of the
// shortest length.
TEST_F(Fixture, LengthLowerBoundHoldsForEveryVariant)
{
    const Vehicle &v = vehicle;
    std::mt19937_64 rng(csc3d_test::seedFor(43));
    for (const RadiusModel &m : {RadiusModel::planeDependent(v), RadiusModel::planeDependent(v, 1.7),
                                 RadiusModel::fixed(v.rv()), RadiusModel::given(v.rh(), v.rv())})
    {
        const CSCSolver s(m);
        double slackFar = 0.0;
        int far = 0;
        for (int i = 0; i < 1500; ++i)
        {
            const auto pr = csc3d_test::randomPair(rng, i % 3 == 0 ? 0.0 : (i % 3 == 1 ? 0.5 * v.rv() : 5 * v.rv()),
                                                   i % 3 == 2 ? 2500.0 : 5 * v.rv(), 1.2);
            const CSCSolution all = s.solve(pr.first, pr.second);
            const double pairBound = s.lengthLowerBound(pr.first, pr.second);
            for (const CSCPath &p : all.variants)
                if (p.ok())
                {
                    const double b = s.lengthLowerBound(pr.first, pr.second, p.variant);
                    ASSERT_LE(b, p.length()) << "pair " << i << " " << variantName(p.variant);
                    ASSERT_LE(pairBound, b);
                }
            if (i % 3 == 2 && all.ok())
            {
                slackFar += all.shortest().length() - pairBound;
                ++far;
            }
        }
        EXPECT_LT(slackFar / far, 3.0 * m.maxRadius()) << m.name();
    }
}

// The identity the lower bounds of docs/method.md section 11 rest on: a root's length is
// x . D + r1 h(s1, theta1) + r2 h(s2, theta2), h = theta - sin theta (short arc) or
// 2 pi - theta + sin theta (long arc), from the path's own direction, radii and angles; close
// pairs included, whose lattice cells that bound prunes.
TEST_F(Fixture, RootLengthFromItsDirection)
{
    std::mt19937_64 rng(csc3d_test::seedFor(44));
    int roots = 0;
    for (int i = 0; i < 600; ++i)
    {
        const bool close = i % 2 == 0;
        const auto pr = csc3d_test::randomPair(rng, close ? 0.1 * vehicle.rv() : 5.0 * vehicle.rv(),
                                               close ? 4.0 * vehicle.rv() : 2500.0, 1.0);
        const Eigen::Vector3d D = pr.second.position - pr.first.position;
        for (const CSCPath &p : solver.solve(pr.first, pr.second).variants)
        {
            if (!p.ok())
                continue;
            auto h = [](ArcSense s, double theta) {
                return s == ArcSense::Short ? theta - std::sin(theta) : 2.0 * pi - theta + std::sin(theta);
            };
            const double fromDirection = p.direction.dot(D) + p.arc1.radius * h(firstArcSense(p.variant), p.theta1) +
                                         p.arc2.radius * h(secondArcSense(p.variant), p.theta2);
            ASSERT_NEAR(fromDirection, p.length(), 1e-7 * std::max(1.0, p.length()))
                << "pair " << i << " " << variantName(p.variant);
            ++roots;
        }
    }
    EXPECT_GT(roots, 1500);
}

// What the bound from the arcs' reach (docs/method.md section 11) rests on, at every short-short
// root the solver finds, from the path's own direction, radii and angles: its straight runs
// forward of D (phi < pi / 2), the part of D across x is at most r1 (1 - cos theta1) + r2 (1 -
// cos theta2), and the length is at least d cos phi + 2 rmax F(d sin phi / (2 rmax)), F(u) =
// theta - sin theta at cos theta = 1 - u. Nearly straight close pairs included, where the bound
// is within a few metres of the length.
TEST_F(Fixture, ReachBoundHoldsAtEveryShortShortRoot)
{
    std::mt19937_64 rng(csc3d_test::seedFor(48));
    for (const RadiusModel &m : {RadiusModel::planeDependent(vehicle), RadiusModel::fixed(vehicle.rv())})
    {
        const CSCSolver s(m);
        const double rmax = m.maxRadius();
        int roots = 0, tight = 0;
        for (int i = 0; i < 900; ++i)
        {
            const auto pr = i % 3 == 0   ? csc3d_test::randomPair(rng, 0.1 * vehicle.rv(), 4.0 * vehicle.rv(), 1.0)
                            : i % 3 == 1 ? csc3d_test::nearlyStraightPair(rng, 2.0 * vehicle.rv(), 5.0 * vehicle.rv(), 0.35)
                                         : csc3d_test::randomPair(rng, 4.0 * vehicle.rv(), 2500.0, 1.0);
            const CSCPath p = s.solve(pr.first, pr.second, CSCVariant::ShortShort);
            if (!p.ok())
                continue;
            const Eigen::Vector3d D = pr.second.position - pr.first.position;
            const double d = D.norm();
            const double along = p.direction.dot(D);
            const double across = (D - along * p.direction).norm();
            ASSERT_GT(along, 0.0) << "pair " << i;
            const double reach = p.arc1.radius * (1.0 - std::cos(p.theta1)) + p.arc2.radius * (1.0 - std::cos(p.theta2));
            ASSERT_LE(across, reach + 1e-7 * std::max(1.0, d)) << "pair " << i;
            const double u = across / (2.0 * rmax);
            ASSERT_LE(u, 2.0 + 1e-9) << "pair " << i;
            const double theta = std::acos(1.0 - std::min(2.0, u));
            const double bound = along + 2.0 * rmax * (theta - std::sin(theta));
            ASSERT_LE(bound, p.length() + 1e-7 * std::max(1.0, p.length())) << "pair " << i << " " << m.name();
            ++roots;
            tight += p.length() - bound < 0.05 * (p.length() - d) + 1e-6;
        }
        EXPECT_GT(roots, 500) << m.name();
        // the bound is close at nearly straight roots (a fixed radius rmax in every plane)
        EXPECT_GT(tight, 0) << m.name();
    }
}

// The filtered, bounded solveShortest returns the shortest accepted root below the bound, and
// says why there is none. Two oracles: the four variants' shortest roots (solve()): it is never
// longer than the shortest of them that the filter accepts; and, on every fifth pair, every root
// of every variant that an independent many-start search finds: when the filter refuses a
// variant's shortest root, a longer root it accepts is found too (up to a rare miss).
TEST_F(Fixture, SolveShortestWithFilterAndBoundMatchesBruteForce)
{
    const Vehicle &v = vehicle;
    std::mt19937_64 rng(csc3d_test::seedFor(47));
    const RadiusModel model = RadiusModel::planeDependent(v);
    const CSCSolver s(model);
    int refused = 0, beyond = 0, asked = 0, longerRootTaken = 0, referenced = 0, missed = 0;
    for (int i = 0; i < 1500; ++i)
    {
        const auto pr = csc3d_test::randomPair(rng, i % 2 ? 0.3 * v.rv() : 4 * v.rv(), 2000, 1.0);
        const CSCSolution all = s.solve(pr.first, pr.second);
        // a filter that refuses paths whose straight segment climbs (about half of them)
        const auto passes = [](const Eigen::Vector3d &x) { return x.z() <= 0.0; };
        const auto accept = [&asked, &passes](const CSCPath &p) {
            ++asked;
            return passes(p.direction);
        };
        const double bound = i % 4 == 0 ? std::numeric_limits<double>::infinity()
                                        : (pr.second.position - pr.first.position).norm() + (i % 7) * 60.0;
        const CSCPath got = s.solveShortest(pr.first, pr.second, accept, bound);
        const CSCPath *want = nullptr;
        bool anyOkBelow = false;
        for (const CSCPath &p : all.variants)
            if (p.ok() && p.length() < bound)
            {
                anyOkBelow = true;
                if (passes(p.direction) && (!want || p.length() < want->length()))
                    want = &p;
            }
        EXPECT_EQ(got.start.position, pr.first.position);
        if (got.ok())
        {
            EXPECT_TRUE(passes(got.direction)) << "pair " << i;
            EXPECT_LT(got.length(), bound) << "pair " << i;
            EXPECT_EQ(csc3d_test::checkPath(got, model), "") << "pair " << i;
            if (want)
            {
                EXPECT_LE(got.length(), want->length() + 1e-6) << "pair " << i;
            }
            if (!want || got.length() < want->length() - 1e-6)
                ++longerRootTaken;  // a root that is not its variant's shortest
        }
        else
        {
            ASSERT_EQ(want, nullptr) << "pair " << i << ": " << statusName(got.status);
            if (anyOkBelow)
            {
                EXPECT_EQ(got.status, CSCStatus::Refused) << "pair " << i;
                ++refused;
            }
            else if (std::isfinite(bound) && all.ok())
            {
                EXPECT_EQ(got.status, CSCStatus::BeyondBound) << "pair " << i;
                ++beyond;
            }
        }
        if (i % 5 != 0)
            continue;
        double refBest = std::numeric_limits<double>::infinity();
        for (CSCVariant var : allVariants)
            for (const auto &r : csc3d_test::referenceRootsWithDirections(model, pr.first, pr.second, var, 48))
                if (passes(r.x) && r.length < bound)
                    refBest = std::min(refBest, r.length);
        if (!std::isfinite(refBest))
            continue;
        ++referenced;
        if (!got.ok() || got.length() > refBest + 1e-6)
            ++missed;
    }
    EXPECT_GT(refused, 10);
    EXPECT_GT(beyond, 10);
    EXPECT_GT(asked, 0);
    EXPECT_GT(referenced, 50);
    EXPECT_LE(missed, referenced / 50) << missed << " of " << referenced;
    std::cout << "refused " << refused << ", beyond the bound " << beyond << ", a longer root taken "
              << longerRootTaken << ", the reference's best missed on " << missed << " of " << referenced << "\n";
}

// Identical configurations: the empty path is the only answer, and the filter is asked of it too.
TEST_F(Fixture, SolveShortestAsksTheFilterOfTheEmptyPath)
{
    const CSCSolver s(RadiusModel::planeDependent(vehicle));
    const Configuration c(Eigen::Vector3d(10, 20, 30), Eigen::Vector3d(0.6, 0.0, 0.8));
    int asked = 0;
    const CSCPath refused = s.solveShortest(c, c, [&asked](const CSCPath &) {
        ++asked;
        return false;
    });
    EXPECT_GT(asked, 0);
    EXPECT_FALSE(refused.ok());
    EXPECT_EQ(refused.status, CSCStatus::Refused);
    const CSCPath accepted = s.solveShortest(c, c, [](const CSCPath &) { return true; });
    ASSERT_TRUE(accepted.ok());
    EXPECT_EQ(accepted.length(), 0.0);
}

// When the filter refuses a variant's shortest root, the solver looks for its longer roots. The
// rest of a path from a point on its first arc is a root from that point (of the path's variant,
// but short-first where less than a half turn of a long first arc is left); a filter that refuses
// every path of that variant shorter than it leaves the rest as the shortest accepted root.
TEST_F(Fixture, SolveShortestFindsALongerRootWhenTheShortestIsRefused)
{
    std::mt19937_64 rng(csc3d_test::seedFor(53));
    const RadiusModel model = RadiusModel::planeDependent(vehicle);
    const CSCSolver s(model);
    int checked = 0, missed = 0, longer = 0, shortestMissed = 0;
    for (int i = 0; i < 2000; ++i)
    {
        const auto pr = csc3d_test::randomPair(rng, i % 2 ? 0.3 * vehicle.rv() : 4 * vehicle.rv(), 1500, 1.0);
        const CSCPath p = s.solveShortest(pr.first, pr.second);
        if (!p.ok() || p.arc1.length() < 1.0)
            continue;
        const double a = (0.2 + 0.6 * (i % 5) / 4.0) * p.arc1.length();  // a point on the first arc
        const PathPoint m = p.sample(a);
        const Configuration from(m.position, m.tangent);
        const double rest = p.length() - a;
        const double turnLeft = (p.arc1.length() - a) / p.arc1.radius;
        if (std::abs(turnLeft - pi) < 0.05)
            continue;  // a half turn is left: short or long is rounding
        const CSCVariant variant =
            makeVariant(turnLeft < pi ? ArcSense::Short : ArcSense::Long, secondArcSense(p.variant));
        const CSCPath shortest = s.solve(from, pr.second, variant);
        if (!shortest.ok() || shortest.length() > rest + 1e-6)
            ++shortestMissed;  // the rest is a shorter root than the solver's: a missed root
        const auto atLeastTheRest = [&](const CSCPath &q) {
            return q.variant == variant && q.length() >= rest - 1e-6;
        };
        const CSCPath got = s.solveShortest(from, pr.second, atLeastTheRest);
        ++checked;
        if (shortest.length() < rest - 1e-6)
            ++longer;  // the rest is not the variant's shortest root: the case in point
        if (!got.ok() || std::abs(got.length() - rest) > 1e-6)
        {
            ++missed;
            continue;
        }
        EXPECT_EQ(got.variant, variant);
        EXPECT_EQ(csc3d_test::checkPath(got, model), "") << "pair " << i;
    }
    EXPECT_GT(checked, 1500);
    EXPECT_GT(longer, 0) << "no pair where the rest is a longer root";
    EXPECT_LE(missed, checked / 100) << missed << " of " << checked;
    EXPECT_LE(shortestMissed, checked / 100) << shortestMissed << " of " << checked;
    std::cout << checked << " pairs, " << longer << " where the rest is a longer root, " << missed
              << " where it was not found, " << shortestMissed << " where solve() missed a shorter root\n";
}

// The cells of the screening lattice cover the sphere: every direction lies within
// screeningCellRadius of one of the 64 lattice directions (docs/method.md section 5), measured
// again here on 200,000 directions, and the margin stays about a quarter.
TEST(Solver, ScreeningCellsCoverTheSphere)
{
    auto fibonacci = [](int i, int n) {
        const double z = 1.0 - (2.0 * i + 1.0) / n;
        const double r = std::sqrt(1.0 - z * z), phi = i * pi * (3.0 - std::sqrt(5.0));
        return Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), z);
    };
    std::vector<Eigen::Vector3d> lattice;
    for (int i = 0; i < 64; ++i)
        lattice.push_back(fibonacci(i, 64));
    constexpr int fine = 200000;
    double worst = 0.0;  // the largest angle to the nearest lattice direction
    for (int i = 0; i < fine; ++i)
    {
        const Eigen::Vector3d p = fibonacci(i, fine);
        double nearest = -1.0;
        for (const Eigen::Vector3d &d : lattice)
            nearest = std::max(nearest, p.dot(d));
        worst = std::max(worst, std::acos(std::min(1.0, nearest)));
    }
    EXPECT_GT(worst, 0.33);
    EXPECT_GE(CSCSolver::screeningCellRadius, 1.2 * worst) << "covering radius " << worst;
    EXPECT_LE(CSCSolver::screeningCellRadius, 1.3 * worst) << "covering radius " << worst;
}

// A well-separated variant whose usual starts find no root is screened over the cone of its
// roots after the other variants (solveShortest's second pass). The root that screen finds is the
// answer when it is the shortest, with and without a bound: these pairs (found by the soak: the
// goal along the first tangent, facing back) have their shortest root, short-long, only there.
TEST(Solver, SolveShortestTakesTheRootOfTheSecondPass)
{
    const CSCSolver solver(RadiusModel::planeDependent(Vehicle()));
    const std::array<std::array<Eigen::Vector3d, 2>, 2> pairs{{
        {Eigen::Vector3d(-61.836479152501397, 122.17186300876733, 382.86727117881674),
         Eigen::Vector3d(520.37862391338217, 20.043468928011549, 1055.0635674610451)},
        {Eigen::Vector3d(563.8404694088033, 950.52462728762612, -295.94583547222135),
         Eigen::Vector3d(780.50375107980449, 1454.253407479021, -503.42622811210185)},
    }};
    for (const auto &pq : pairs)
    {
        const Eigen::Vector3d v = (pq[1] - pq[0]).normalized();
        const Configuration a(pq[0], v), b(pq[1], -v);
        const CSCSolution all = solver.solve(a, b);
        ASSERT_TRUE(all.ok());
        const CSCPath &shortest = all.shortest();
        const CSCPath s = solver.solveShortest(a, b);
        ASSERT_TRUE(s.ok());
        EXPECT_EQ(s.variant, shortest.variant);
        EXPECT_NEAR(s.length(), shortest.length(), 1e-9 * shortest.length());
        const CSCPath bounded = solver.solveShortest(a, b, CSCSolver::PathFilter(), 1.01 * shortest.length());
        ASSERT_TRUE(bounded.ok());
        EXPECT_NEAR(bounded.length(), shortest.length(), 1e-9 * shortest.length());
        EXPECT_EQ(csc3d_test::checkPath(s, solver.radiusModel()), "");
    }
}

// A bound just above the unbounded solve's length keeps its path, in either mode, where the
// straight runs along the tangents (the goal straight ahead or behind, the same direction): there
// an arc's plane, and so the radius of a whole loop, is rounding, and Newton's length of a root
// can differ from its path's by a loop's worth (docs/method.md section 12). Both solves ask the
// pitch test, as the OMPL space does.
TEST(Solver, BoundJustAboveTheLengthKeepsThePathAlongTheTangents)
{
    const Vehicle v;
    const PitchLimits limits = v.pitchLimits(degToRad(60.0));
    const CSCSolver::PathFilter withinLimits = [&limits](const CSCPath &p) { return withinPitch(p, limits); };
    for (const bool exact : {true, false})
    {
        SolverOptions o;
        o.exactShortest = exact;
        const CSCSolver solver(RadiusModel::planeDependent(v), o);
        std::mt19937_64 rng(csc3d_test::seedFor(91));
        std::uniform_real_distribution<double> u(-1.0, 1.0), apart(1.0, 1500.0);
        int solved = 0;
        for (int i = 0; i < 800; ++i)
        {
            const Eigen::Vector3d t = Eigen::Vector3d(u(rng), u(rng), 0.6 * u(rng)).normalized();
            const Eigen::Vector3d p0(500.0 * u(rng), 500.0 * u(rng), 500.0 + 100.0 * u(rng));
            const Configuration a(p0, t), b(p0 + (i % 2 ? -1.0 : 1.0) * apart(rng) * t, t);
            const CSCPath free = solver.solveShortest(a, b, withinLimits);
            if (!free.ok())
                continue;
            ++solved;
            const CSCPath bounded = solver.solveShortest(a, b, withinLimits, free.length() * (1.0 + 1e-9) + 1e-9);
            ASSERT_TRUE(bounded.ok()) << "pair " << i << (exact ? ", exact" : ", fast") << ": "
                                      << statusName(bounded.status);
            EXPECT_NEAR(bounded.length(), free.length(), 1e-9 * free.length()) << "pair " << i;
        }
        EXPECT_GT(solved, 600);
    }
}

// What lets the solver skip the screens for further roots (docs/method.md section 5): a pair
// more than 4 rmax apart whose half turns x = -v_i both lie outside the cone of its roots (grown
// by a lattice cell) has one root a variant, so a pair 4 to 5 rmax apart is then solved as a
// well-separated one, and a pitch-limited search does not screen for a longer root. Checked with
// the independent many-start search, whose every root must be the solver's.
TEST_F(Fixture, WellSeparatedVariantWithNoHalfTurnInTheConeHasOneRoot)
{
    std::mt19937_64 rng(csc3d_test::seedFor(71));
    int pairs = 0, variants = 0;
    for (int i = 0; i < 8000 && pairs < 160; ++i)
    {
        // pairs 4 to 5 rmax apart, and 5 to 17
        const bool near = i % 2 == 0;
        const auto pr = csc3d_test::randomPair(rng, (near ? 4.0 : 5.0) * vehicle.rv(),
                                               (near ? 5.0 : 17.0) * vehicle.rv(), degToRad(60));
        const Eigen::Vector3d D = pr.second.position - pr.first.position;
        const double d = D.norm();
        const double cosCone = std::cos(std::asin(std::min(1.0, 4.0 * model.maxRadius() / d)) + CSCSolver::screeningCellRadius);
        if ((-pr.first.direction).dot(D) >= cosCone * d || (-pr.second.direction).dot(D) >= cosCone * d)
            continue;
        ++pairs;
        const CSCSolution sol = solver.solve(pr.first, pr.second);
        for (CSCVariant var : allVariants)
        {
            const CSCPath &p = sol.variants[static_cast<int>(var)];
            const auto roots = csc3d_test::referenceRootsWithDirections(model, pr.first, pr.second, var, 48);
            if (roots.empty())
                continue;
            ++variants;
            ASSERT_TRUE(p.ok()) << "pair " << i << " variant " << variantName(var);
            for (const auto &r : roots)
            {
                EXPECT_LT((r.x - p.direction).norm(), 1e-6) << "pair " << i << " variant " << variantName(var)
                                                            << ": a second root of length " << r.length
                                                            << " beside " << p.length();
                EXPECT_NEAR(r.length, p.length(), 1e-6 * d) << "pair " << i;
            }
        }
    }
    EXPECT_EQ(pairs, 160);
    EXPECT_GT(variants, 550);
}

// The cone the screens search and the pair's bounds take beyond 4 rmax (docs/method.md section
// 11): a root's straight direction lies within beta0 = asin(4 rmax / d) of unit(D), so arc i
// turns its tangent through theta_i <= alpha_i + beta0 and its chord is at most
// 2 rmax sin(theta_i / 2); the root then lies within asin(that reach / d) of unit(D). Checked at
// every root the independent many-start search finds, premise and conclusion, for pairs 4 to
// 17 rmax apart with and without a half turn near D, for two radius models.
TEST_F(Fixture, EveryFarRootLiesWithinTheChordsReach)
{
    std::mt19937_64 rng(csc3d_test::seedFor(73));
    for (const RadiusModel &m : {model, RadiusModel::fixed(vehicle.rv())})
    {
        const CSCSolver paths(m);
        const double rmax = m.maxRadius();
        int roots = 0, tighter = 0;
        for (int i = 0; i < 120; ++i)
        {
            const auto pr = csc3d_test::randomPair(rng, 4.0 * rmax, (i % 2 == 0 ? 6.0 : 17.0) * rmax, degToRad(60));
            const Eigen::Vector3d D = pr.second.position - pr.first.position;
            const double d = D.norm();
            const Eigen::Vector3d u = D / d;
            const double beta0 = std::asin(4.0 * rmax / d);
            const double alpha1 = std::acos(std::max(-1.0, std::min(1.0, pr.first.direction.dot(u))));
            const double alpha2 = std::acos(std::max(-1.0, std::min(1.0, pr.second.direction.dot(u))));
            const double reach = 2.0 * rmax *
                                 (std::sin(0.5 * std::min(pi, alpha1 + beta0)) + std::sin(0.5 * std::min(pi, alpha2 + beta0)));
            const double beta = std::asin(std::min(1.0, reach / d));
            tighter += beta < beta0 - 1e-3;
            for (CSCVariant var : allVariants)
                for (const auto &r : csc3d_test::referenceRootsWithDirections(m, pr.first, pr.second, var, 48))
                {
                    ++roots;
                    const double phi = std::acos(std::max(-1.0, std::min(1.0, r.x.dot(u))));
                    ASSERT_LE(phi, beta0 + 1e-9) << "pair " << i << " variant " << variantName(var);
                    // each chord within its reach: the root's arcs, from the path at that direction
                    const CSCPath p = paths.pathForDirection(pr.first, pr.second, var, r.x);
                    for (int k = 0; k < 2; ++k)
                    {
                        const CircularArc &arc = k == 0 ? p.arc1 : p.arc2;
                        const double alpha = k == 0 ? alpha1 : alpha2;
                        const double chord = (arcPoint(arc, arc.angle) - arcPoint(arc, 0.0)).norm();
                        EXPECT_LE(chord, 2.0 * rmax * std::sin(0.5 * std::min(pi, alpha + beta0)) + 1e-9 * d)
                            << "pair " << i << " variant " << variantName(var) << " arc " << k + 1;
                    }
                    EXPECT_LE(phi, beta + 1e-9) << "pair " << i << " variant " << variantName(var) << ": " << phi
                                                << " rad from D, reach " << beta;
                }
        }
        EXPECT_GT(roots, 400);
        EXPECT_GT(tighter, 30) << "the chords' reach narrows the cone for some pairs";
    }
}
