// The flyability check (include/csc3d/core/Flyability.h): flyable paths pass (CSC paths at the
// plane-dependent radius, circles and helices at the vehicle's radii), and deliberately bad ones
// fail with the right violation, place and values.
#include "RandomPairs.h"
#include "TestSeed.h"
#include "csc3d/core/ArcGeometry.h"
#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/Flyability.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

using namespace csc3d;

namespace
{
    /** A circle in the plane spanned by unit t0 (the start tangent) and unit n0 (toward the
        centre), of radius r, from the origin. */
    std::function<PathPoint(double)> circle(const Eigen::Vector3d &t0, const Eigen::Vector3d &n0, double r)
    {
        return [=](double s) {
            const double phi = s / r;
            return PathPoint{r * (std::sin(phi) * t0 + (1 - std::cos(phi)) * n0),
                             std::cos(phi) * t0 + std::sin(phi) * n0};
        };
    }

    /** A helix of horizontal radius R climbing at gamma (left turn, from the origin, heading x). */
    std::function<PathPoint(double)> helix(double R, double gamma)
    {
        return [=](double s) {
            const double phi = s * std::cos(gamma) / R;
            return PathPoint{{R * std::sin(phi), R * (1 - std::cos(phi)), s * std::sin(gamma)},
                             {std::cos(gamma) * std::cos(phi), std::cos(gamma) * std::sin(phi), std::sin(gamma)}};
        };
    }

    FlyabilityOptions noBound()
    {
        FlyabilityOptions o;
        o.maxPitch = halfPi;
        return o;
    }
}  // namespace

TEST(Flyability, CSCPathsPass)
{
    const Vehicle v;
    const CSCSolver s(RadiusModel::planeDependent(v));
    std::mt19937_64 rng(csc3d_test::seedFor(77001));
    int checked = 0;
    for (int i = 0; i < 60; ++i)
    {
        const auto [a, b] = csc3d_test::randomPair(rng, 200.0, 1500.0, defaultMaxPitch);
        const CSCPath p = s.solveShortest(a, b);
        if (!p.ok())
            continue;
        ++checked;
        const FlyabilityReport r = checkFlyability(v, p, noBound());
        EXPECT_TRUE(r.flyable()) << i << ": " << flyabilityViolationName(r.violation) << " at " << r.s << " "
                                 << r.measured << " vs " << r.allowed;
        // and within a bound when the path is
        FlyabilityOptions o;
        o.maxPitch = defaultMaxPitch;
        EXPECT_EQ(checkFlyability(v, p, o).flyable(), withinPitch(p, defaultMaxPitch)) << i;
    }
    EXPECT_GT(checked, 50);
}

TEST(Flyability, FixedRadiusRhFailsInSteepPlanes)
{
    // The conventional CSC path at R = rh in every plane is not flyable where a plane tilts:
    // the check must find some such pair, and accept the rv one on the same pair.
    const Vehicle v;
    const CSCSolver tight(RadiusModel::fixed(v.rh())), wide(RadiusModel::fixed(v.rv()));
    std::mt19937_64 rng(csc3d_test::seedFor(77002));
    int failed = 0;
    for (int i = 0; i < 40; ++i)
    {
        const auto [a, b] = csc3d_test::randomPair(rng, 600.0, 1500.0, defaultMaxPitch);
        const CSCPath p = tight.solveShortest(a, b), q = wide.solveShortest(a, b);
        if (p.ok())
        {
            const FlyabilityReport r = checkFlyability(v, p, noBound());
            if (!r.flyable())
            {
                ++failed;
                EXPECT_EQ(r.violation, FlyabilityViolation::Curvature);
                // rh itself: every junction of pieces is a sample, so no interval is partly
                // straight and the radius of an interval on the arc is exact
                EXPECT_NEAR(r.measured, v.rh(), 1e-6 * v.rh());
                EXPECT_LT(r.measured, r.allowed);
                EXPECT_GT(r.allowed, v.rh());
                EXPECT_LE(r.allowed, v.rv() + 1e-9);
            }
        }
        if (q.ok())
        {
            EXPECT_TRUE(checkFlyability(v, q, noBound()).flyable()) << i;
        }
    }
    EXPECT_GT(failed, 10);
}

TEST(Flyability, PiecesAtTheirOwnSamplesAgreeWithTheUniformSampling)
{
    // A CSC path is checked along its arcs and at its straight's two ends; the same path as a
    // sampling function is checked every 0.5 m from start to goal, straight and junctions
    // included. The two must agree on every pair: same verdict, and the same closest approach
    // to the load factor, for flyable paths and for paths at rh in every plane, which fail in
    // steep planes. The closest approach agrees to 1e-2 only: the allowed radius follows the
    // normal's elevation, which turns with the tangent along a tilted arc, and the two
    // samplings place their intervals up to 0.5 m apart (0.5 % is seen).
    const Vehicle v;
    const CSCSolver variable(RadiusModel::planeDependent(v)), tight(RadiusModel::fixed(v.rh()));
    std::mt19937_64 rng(csc3d_test::seedFor(77005));
    int compared = 0, failing = 0;
    for (int i = 0; i < 60; ++i)
    {
        const auto [a, b] = csc3d_test::randomPair(rng, 200.0, 1500.0, defaultMaxPitch);
        for (const CSCSolver *solver : {&variable, &tight})
        {
            const CSCPath p = solver->solveShortest(a, b);
            if (!p.ok())
                continue;
            ++compared;
            const FlyabilityReport byPieces = checkFlyability(v, p, noBound());
            const FlyabilityReport uniform =
                checkFlyability(v, std::function<PathPoint(double)>([&p](double s) { return p.sample(s); }), p.length(),
                                noBound());
            ASSERT_EQ(uniform.violation == FlyabilityViolation::BadInput, false) << i;
            EXPECT_EQ(byPieces.flyable(), uniform.flyable()) << i << ": " << flyabilityViolationName(byPieces.violation)
                                                             << " vs " << flyabilityViolationName(uniform.violation);
            if (!uniform.flyable())
            {
                ++failing;
                EXPECT_EQ(byPieces.violation, uniform.violation) << i;
            }
            else
                EXPECT_NEAR(byPieces.minRadiusRatio, uniform.minRadiusRatio, 1e-2 * uniform.minRadiusRatio) << i;
        }
    }
    EXPECT_GT(compared, 100);
    EXPECT_GT(failing, 5);
}

TEST(Flyability, VehicleLimitsAreTheBoundary)
{
    const Vehicle v;
    const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(), z = Eigen::Vector3d::UnitZ();
    const FlyabilityOptions o = noBound();
    // a level circle at rh passes, a tighter one fails
    EXPECT_TRUE(checkFlyability(v, circle(x, y, v.rh()), 200.0, o).flyable());
    EXPECT_EQ(checkFlyability(v, circle(x, y, 0.99 * v.rh()), 200.0, o).violation, FlyabilityViolation::Curvature);
    // a pull-up from level at rv passes; the same at rh fails at once, with the values
    EXPECT_TRUE(checkFlyability(v, circle(x, z, v.rv()), 0.9 * v.rv(), o).flyable());
    const FlyabilityReport r = checkFlyability(v, circle(x, z, v.rh()), 30.0, o);
    EXPECT_EQ(r.violation, FlyabilityViolation::Curvature);
    EXPECT_NEAR(r.s, 0.5 * o.spacing, 1e-9);
    EXPECT_NEAR(r.measured, v.rh(), 1e-6);
    EXPECT_NEAR(r.allowed, v.rv(), 1e-4 * v.rv());
    // a push-over from level at rh passes (the normal points down); a tighter one changes the
    // flight-path angle faster than any turn the vehicle can fly
    EXPECT_TRUE(checkFlyability(v, circle(x, -z, v.rh()), 40.0, o).flyable());
    EXPECT_EQ(checkFlyability(v, circle(x, -z, 0.98 * v.rh()), 40.0, o).violation, FlyabilityViolation::PitchJump);
    // a tilted circle (normal 45 degrees from the vertical) at its plane's r(psi) passes: the
    // top of the circle, where the normal is steepest, is the limit
    const Eigen::Vector3d n45 = Eigen::Vector3d(0, 1, 1).normalized();
    const double r45 = v.turnRadiusForNormal(Eigen::Vector3d(0, -1, 1));
    const FlyabilityReport t = checkFlyability(v, circle(x, n45, r45), 2 * pi * r45, o);
    EXPECT_TRUE(t.flyable());
    EXPECT_NEAR(t.minRadiusRatio, 1.0, 1e-3);
    EXPECT_FALSE(checkFlyability(v, circle(x, n45, 0.99 * r45), 2 * pi * r45, o).flyable());
    // a helix at rh is flyable at any climb angle (radius of curvature rh / cos^2 gamma)
    for (double g : {0.0, 0.3, 0.8, 1.2})
    {
        const FlyabilityReport h = checkFlyability(v, helix(v.rh(), g), 400.0, o);
        EXPECT_TRUE(h.flyable()) << g;
        EXPECT_NEAR(h.minRadiusRatio, 1.0 / (std::cos(g) * std::cos(g)), 1e-3) << g;
    }
    EXPECT_EQ(checkFlyability(v, helix(0.9 * v.rh(), 0.2), 200.0, o).violation, FlyabilityViolation::Curvature);
}

TEST(Flyability, PitchJumpBoundGapAndBadInput)
{
    const Vehicle v;
    const Eigen::Vector3d level(1, 0, 0), up = Eigen::Vector3d(1, 0, std::tan(0.35)).normalized();
    // a kink in pitch at s = 100: level, then climbing at 20 degrees
    auto kink = [&](double s) {
        if (s < 100.0)
            return PathPoint{s * level, level};
        return PathPoint{100.0 * level + (s - 100.0) * up, up};
    };
    const FlyabilityReport r = checkFlyability(v, kink, 200.0);
    EXPECT_EQ(r.violation, FlyabilityViolation::PitchJump);
    EXPECT_GT(r.s, 99.0);
    EXPECT_LT(r.s, 100.5);
    EXPECT_NEAR(r.measured, 0.35, 1e-9);
    // a kink in heading only is a curvature violation
    const Eigen::Vector3d turned(std::cos(0.2), std::sin(0.2), 0);
    auto corner = [&](double s) {
        if (s < 50.0)
            return PathPoint{s * level, level};
        return PathPoint{50.0 * level + (s - 50.0) * turned, turned};
    };
    EXPECT_EQ(checkFlyability(v, corner, 100.0).violation, FlyabilityViolation::Curvature);
    // steeper than the bound, from the start
    const Eigen::Vector3d steep = Eigen::Vector3d(1, 0, std::tan(degToRad(70.0))).normalized();
    auto climb = [&](double s) { return PathPoint{s * steep, steep}; };
    const FlyabilityReport b = checkFlyability(v, climb, 50.0);
    EXPECT_EQ(b.violation, FlyabilityViolation::PitchBound);
    EXPECT_EQ(b.index, 0u);
    EXPECT_NEAR(b.measured, degToRad(70.0), 1e-9);
    EXPECT_NEAR(b.allowed, defaultMaxPitch, 1e-15);
    EXPECT_TRUE(checkFlyability(v, climb, 50.0, noBound()).flyable());
    // a gap in position
    auto gap = [&](double s) { return PathPoint{(s < 30.0 ? s : s + 5.0) * level, level}; };
    EXPECT_EQ(checkFlyability(v, gap, 60.0).violation, FlyabilityViolation::PositionGap);
    // non-finite and bad input
    auto bad = [&](double s) {
        return PathPoint{s < 10.0 ? Eigen::Vector3d(s * level)
                                  : Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()),
                         level};
    };
    EXPECT_EQ(checkFlyability(v, bad, 20.0).violation, FlyabilityViolation::NonFinite);
    EXPECT_EQ(checkFlyability(v, climb, -1.0).violation, FlyabilityViolation::BadInput);
    EXPECT_EQ(checkFlyability(v, std::vector<double>{0.0, 0.0}, {PathPoint{level, level}, PathPoint{level, level}})
                  .violation,
              FlyabilityViolation::BadInput);
    EXPECT_EQ(checkFlyability(v, CSCPath()).violation, FlyabilityViolation::BadInput);
    // uniform samples of a level circle at rh, with their spacing
    std::vector<PathPoint> pts;
    const auto c = circle(level, Eigen::Vector3d::UnitY(), v.rh());
    for (int i = 0; i <= 100; ++i)
        pts.push_back(c(1.0 * i));
    EXPECT_TRUE(checkFlyabilityUniform(v, pts, 1.0).flyable());
    // claiming a narrower spacing than the samples have is a gap
    EXPECT_EQ(checkFlyabilityUniform(v, pts, 0.9).violation, FlyabilityViolation::PositionGap);
}

// checkChainFlyability(): a chain split at a point of a path passes, and a chain whose pieces do
// not meet fails at the join, with the kind of the break (a gap, a pitch jump, a kink) and its
// arc length from the chain's start.
TEST(Flyability, ChainsAreCheckedAtTheirJoins)
{
    const Vehicle v;
    const CSCSolver solver(RadiusModel::planeDependent(v));
    const Configuration a({0, 0, 100}, {1, 0, 0}), m({700, 200, 180}, {0.6, 0.8, 0.05}), b({900, 900, 250}, {0, 1, 0});
    const CSCPath first = solver.solveShortest(a, m), second = solver.solveShortest(m, b);
    ASSERT_TRUE(first.ok() && second.ok());
    const std::vector<FlyablePath> chain{first, second};
    const FlyabilityReport ok = checkChainFlyability(v, chain);
    EXPECT_TRUE(ok.flyable());
    EXPECT_GE(ok.minRadiusRatio, 1.0 - 1e-3);

    // the second piece from a point 1 m away: a gap at the join
    const CSCPath moved = solver.solveShortest(Configuration(m.position + Eigen::Vector3d(0, 1, 0), m.direction), b);
    ASSERT_TRUE(moved.ok());
    const FlyabilityReport gap = checkChainFlyability(v, {first, moved});
    EXPECT_EQ(gap.violation, FlyabilityViolation::PositionGap);
    EXPECT_NEAR(gap.s, first.length(), 1e-9);
    EXPECT_NEAR(gap.measured, 1.0, 1e-6);

    // the second piece leaving with another pitch: a pitch jump; with another heading: a kink
    const CSCPath steeper = solver.solveShortest(Configuration(m.position, {0.6, 0.8, 0.3}), b);
    const CSCPath turned = solver.solveShortest(Configuration(m.position, {0.8, 0.6, 0.05}), b);
    ASSERT_TRUE(steeper.ok() && turned.ok());
    EXPECT_EQ(checkChainFlyability(v, {first, steeper}).violation, FlyabilityViolation::PitchJump);
    EXPECT_EQ(checkChainFlyability(v, {first, turned}).violation, FlyabilityViolation::Curvature);
    EXPECT_EQ(checkChainFlyability(v, {}).violation, FlyabilityViolation::BadInput);
    EXPECT_EQ(checkChainFlyability(v, {first, CSCPath()}).violation, FlyabilityViolation::BadInput);
}
