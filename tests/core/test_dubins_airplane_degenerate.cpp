// The Dubins-airplane paths (docs/dubins-airplane.md) at the edges of their domain: degenerate
// pairs (straight ahead, coincident, pitches at the bound, a smaller bound), bad input answered
// with a status, and extreme inputs that either close on the goal or say why not.
#include "DubinsAirplaneTestUtil.h"
#include "csc3d/core/DubinsAirplaneSolver.h"
#include "csc3d/core/Units.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <vector>

using namespace csc3d;
using namespace csc3d_test;

TEST(DubinsAirplane, DegenerateCases)
{
    const Vehicle v;
    // goal straight ahead, level: one straight piece
    {
        const Configuration a({0, 0, 50}, {1, 0, 0}), b({500, 0, 50}, {1, 0, 0});
        const DubinsAirplanePath p = solveDubinsAirplane(v, a, b);
        ASSERT_EQ(checkPathProperties(v, a, b, p, kGmax), 0);
        EXPECT_NEAR(p.length(), 500.0, 1e-9);
        ASSERT_EQ(p.pieces.size(), 1u);
        EXPECT_EQ(p.pieces[0].kind, DubinsPieceKind::Straight);
    }
    // goal straight ahead and higher, level ends: no turn; a pull-up (rv), a straight climb
    // and a push-over (rh), all on the straight
    {
        const Configuration a({0, 0, 50}, {1, 0, 0}), b({500, 0, 110}, {1, 0, 0});
        const DubinsAirplanePath p = solveDubinsAirplane(v, a, b);
        ASSERT_EQ(checkPathProperties(v, a, b, p, kGmax), 0);
        ASSERT_EQ(p.pieces.size(), 3u);
        EXPECT_EQ(p.pieces[0].kind, DubinsPieceKind::Transition);
        EXPECT_NEAR(p.pieces[0].radius, v.rv(), 1e-9);
        EXPECT_EQ(p.pieces[1].kind, DubinsPieceKind::Straight);
        EXPECT_EQ(p.pieces[2].kind, DubinsPieceKind::Transition);
        EXPECT_NEAR(p.pieces[2].radius, v.rh(), 1e-9);
        const double ref = referenceLength(v, a, b, kGmax);
        EXPECT_NEAR(p.length(), ref, 1e-6 * ref);
    }
    // a turn at each end and a climb: the turns stay level and the climb is on the straight
    {
        const Configuration a({0, 0, 50}, {0, 1, 0}), b({800, 0, 150}, {0, -1, 0});
        const DubinsAirplanePath p = solveDubinsAirplane(v, a, b);
        ASSERT_EQ(checkPathProperties(v, a, b, p, kGmax), 0);
        EXPECT_TRUE(p.climbOnStraight);
        ASSERT_GE(p.pieces.size(), 4u);
        EXPECT_EQ(p.pieces.front().kind, DubinsPieceKind::Helix);
        EXPECT_EQ(p.pieces.front().startPitch, 0.0);
        EXPECT_EQ(p.pieces.back().kind, DubinsPieceKind::Helix);
        EXPECT_EQ(p.pieces.back().startPitch, 0.0);
        const double ref = referenceLength(v, a, b, kGmax);
        EXPECT_NEAR(p.length(), ref, 1e-6 * ref);
    }
    // goal straight ahead along a climb: the straight climb itself
    {
        const Eigen::Vector3d d = dirOf(0.7, degToRad(30.0));
        const Configuration a({10, 20, 30}, d), b(Eigen::Vector3d(10, 20, 30) + 500.0 * d, d);
        const DubinsAirplanePath p = solveDubinsAirplane(v, a, b);
        ASSERT_EQ(checkPathProperties(v, a, b, p, kGmax), 0);
        EXPECT_NEAR(p.length(), 500.0, 1e-6);
        EXPECT_NEAR(p.gamma, degToRad(30.0), 1e-9);
    }
    // coincident configurations: the empty path
    {
        const Configuration a({5, 5, 5}, {0, 1, 0});
        const DubinsAirplanePath p = solveDubinsAirplane(v, a, a);
        ASSERT_TRUE(p.ok());
        EXPECT_NEAR(p.length(), 0.0, 1e-9);
        EXPECT_TRUE(p.sample(0.0).position.isApprox(a.position));
    }
    // coincident positions, other directions
    for (const Eigen::Vector3d &d2 : {Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(0, 1, 0), dirOf(2.0, 0.5)})
    {
        const Configuration a({5, 5, 5}, dirOf(0.3, -0.2)), b({5, 5, 5}, d2);
        const DubinsAirplanePath p = solveDubinsAirplane(v, a, b);
        ASSERT_EQ(checkPathProperties(v, a, b, p, kGmax), 0);
        EXPECT_GT(p.length(), 0.0);
        const double ref = referenceLength(v, a, b, kGmax);
        EXPECT_NEAR(p.length(), ref, 1e-6 * ref);
    }
    // pitch at the bound at both ends (climbing at the start, diving at the goal)
    {
        const Configuration a({0, 0, 0}, dirOf(0.0, kGmax)), b({900, 400, 100}, dirOf(1.0, -kGmax));
        const DubinsAirplanePath p = solveDubinsAirplane(v, a, b);
        ASSERT_EQ(checkPathProperties(v, a, b, p, kGmax), 0);
        ASSERT_FALSE(p.pieces.empty());
        EXPECT_EQ(p.pieces.front().kind, DubinsPieceKind::Transition);
        EXPECT_EQ(p.pieces.back().kind, DubinsPieceKind::Transition);
        const double ref = referenceLength(v, a, b, kGmax);
        EXPECT_NEAR(p.length(), ref, 1e-6 * ref);
    }
    // no climb, nonzero pitches: dz = 0 with both ends climbing
    {
        const Configuration a({0, 0, 0}, dirOf(0.0, 0.4)), b({700, 0, 0}, dirOf(0.0, 0.4));
        const DubinsAirplanePath p = solveDubinsAirplane(v, a, b);
        ASSERT_EQ(checkPathProperties(v, a, b, p, kGmax), 0);
        const double ref = referenceLength(v, a, b, kGmax);
        EXPECT_NEAR(p.length(), ref, 1e-6 * ref);
    }
    // a smaller bound is honoured everywhere
    {
        DubinsAirplaneOptions o;
        o.maxPitch = degToRad(15.0);
        const Configuration a({0, 0, 0}, {1, 0, 0}), b({300, 100, 400}, {0, -1, 0});
        const DubinsAirplanePath p = solveDubinsAirplane(v, a, b, o);
        ASSERT_EQ(checkPathProperties(v, a, b, p, o.maxPitch), 0);
        EXPECT_GE(p.helixTurns, 1);
        const double ref = referenceLength(v, a, b, o.maxPitch);
        EXPECT_NEAR(p.length(), ref, 1e-6 * ref);
    }
}

TEST(DubinsAirplane, BadInputGivesAStatus)
{
    const Vehicle v;
    const Configuration good({0, 0, 0}, {1, 0, 0}), far({500, 0, 0}, {1, 0, 0});
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    auto expectStatus = [&](const Configuration &a, const Configuration &b, DubinsAirplaneStatus s,
                            const DubinsAirplaneOptions &o = DubinsAirplaneOptions()) {
        const DubinsAirplanePath p = solveDubinsAirplane(v, a, b, o);
        EXPECT_EQ(p.status, s) << dubinsStatusName(p.status);
        EXPECT_FALSE(p.ok());
        EXPECT_TRUE(std::isinf(p.length()));
        EXPECT_TRUE(p.pieces.empty());
        EXPECT_TRUE(p.sample(3.0).position.allFinite() || !a.position.allFinite());
    };
    Configuration zero = good;
    zero.direction = Eigen::Vector3d::Zero();
    expectStatus(zero, far, DubinsAirplaneStatus::InvalidInput);
    expectStatus(far, zero, DubinsAirplaneStatus::InvalidInput);
    Configuration bad = good;
    bad.position.x() = nan;
    expectStatus(bad, far, DubinsAirplaneStatus::InvalidInput);
    bad = good;
    bad.direction.y() = inf;
    expectStatus(far, bad, DubinsAirplaneStatus::InvalidInput);
    // a finite coordinate beyond what the solver serves is refused with an error
    bad = good;
    bad.position.z() = 1e300;
    EXPECT_THROW(solveDubinsAirplane(v, bad, far), std::invalid_argument);
    // beyond the bound at an end
    expectStatus(Configuration({0, 0, 0}, dirOf(0.0, degToRad(61.0))), far,
                 DubinsAirplaneStatus::EndPitchBeyondBound);
    expectStatus(good, Configuration({500, 0, 0}, {0, 0, -1}), DubinsAirplaneStatus::EndPitchBeyondBound);
    // a bound that is no bound
    for (double g : {0.0, -0.1, halfPi, 2.0, nan})
    {
        DubinsAirplaneOptions o;
        o.maxPitch = g;
        expectStatus(good, far, DubinsAirplaneStatus::InvalidInput, o);
    }
    // a direction that is not of unit length is normalised, not refused
    Configuration longDir = far;
    longDir.direction = Eigen::Vector3d(3, 0, 0);
    const DubinsAirplanePath p = solveDubinsAirplane(v, good, longDir);
    ASSERT_TRUE(p.ok());
    EXPECT_NEAR(p.length(), 500.0, 1e-9);
}

TEST(DubinsAirplane, ExtremeInputsCloseOrSayWhy)
{
    // Far apart, a tiny bound, a bound close to vertical, a tiny separation: each either closes
    // on the goal with no NaN, or reports a status; none hangs.
    const Vehicle v;
    struct Case
    {
        Configuration a, b;
        double gmax;
    };
    const std::vector<Case> cases{
        {Configuration({0, 0, 0}, {1, 0, 0}), Configuration({4e5, -2.5e5, 5e4}, {0, 1, 0}), kGmax},
        {Configuration({0, 0, 0}, {1, 0, 0}), Configuration({300, 200, 50}, {0, -1, 0}), degToRad(0.5)},
        {Configuration({0, 0, 0}, {1, 0, 0}), Configuration({30, 20, 900}, {0, -1, 0}), degToRad(89.0)},
        {Configuration({0, 0, 0}, {1, 0, 0}), Configuration({1e-9, 1e-9, 1e-9}, {1, 1e-9, 0}), kGmax},
        {Configuration({0, 0, 0}, {1, 0, 0}), Configuration({0, 0, 1e-6}, {-1, 0, 0}), kGmax},
        {Configuration({0, 0, 0}, {1, 0, 0}), Configuration({0, 0, 4e5}, {1, 0, 0}), degToRad(1e-4)},
    };
    for (std::size_t i = 0; i < cases.size(); ++i)
    {
        DubinsAirplaneOptions o;
        o.maxPitch = cases[i].gmax;
        const DubinsAirplanePath p = solveDubinsAirplane(v, cases[i].a, cases[i].b, o);
        std::printf("[ measure ] extreme case %zu: %s, %s, length %.6g m, %d helix turns\n", i,
                    dubinsStatusName(p.status), p.wordName().c_str(), p.length(), p.helixTurns);
        if (!p.ok())
        {
            EXPECT_EQ(p.status, DubinsAirplaneStatus::NoPathWithinPitch) << i;
            continue;
        }
        const double L = p.length();
        EXPECT_TRUE(std::isfinite(L)) << i;
        EXPECT_GE(L, (cases[i].b.position - cases[i].a.position).norm() - 1e-9) << i;
        EXPECT_LE((p.sample(L).position - cases[i].b.position).norm(), 1e-6 * std::max(1.0, L)) << i;
        EXPECT_LE((p.sample(L).tangent - cases[i].b.direction).norm(), 1e-8) << i;
        for (const auto &q : p.samples(1000))
        {
            EXPECT_TRUE(q.position.allFinite() && q.tangent.allFinite()) << i;
            EXPECT_LE(std::abs(std::asin(q.tangent.z())), cases[i].gmax + 1e-9) << i;
        }
    }
    // the tiny bound with a large climb needs too many turns: refused, not attempted
    DubinsAirplaneOptions o;
    o.maxPitch = degToRad(1e-4);
    EXPECT_EQ(solveDubinsAirplane(v, cases[5].a, cases[5].b, o).status, DubinsAirplaneStatus::NoPathWithinPitch);
}
