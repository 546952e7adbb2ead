// Helices (the climbing turns of a Dubins-airplane path): their geometry against a formula
// written out afresh here, and the exact check against dense sampling (the argument of
// test_random.cpp, (A) and (B)), on random worlds and on constructed grazing passes; then whole
// Dubins-airplane paths, whose pieces the check takes as helices, arcs and segments.
#include "TestSeed.h"
#include "Agreement.h"
#include "WorldTestUtil.h"
#include "csc3d/core/DubinsAirplaneSolver.h"
#include "csc3d/core/Helix.h"
#include "csc3d/core/Units.h"
#include "csc3d/world/PathCollisionChecker.h"
#include "csc3d/world/World.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace csc3d;
using namespace csc3d_world_test;

namespace
{
    /** The point at length s along the helix that starts at p heading at angle h (radians from
        +x), turning left (sign +1) or right (-1) with horizontal radius r at climb c: the
        horizontal distance is s / sqrt(1 + c^2), the heading turns by it over r, and the axis
        is r to the side of the turn. */
    Eigen::Vector3d helixAt(const Eigen::Vector3d &p, double h, double sign, double r, double c, double s)
    {
        const double horizontal = s / std::sqrt(1.0 + c * c);
        const double turned = horizontal / r;
        const Eigen::Vector2d axis = p.head<2>() + sign * r * Eigen::Vector2d(-std::sin(h), std::cos(h));
        const double a = h + sign * turned;
        const Eigen::Vector2d q = axis + sign * r * Eigen::Vector2d(std::sin(a), -std::cos(a));
        return Eigen::Vector3d(q.x(), q.y(), p.z() + c * horizontal);
    }

    struct RandomHelix
    {
        Eigen::Vector3d p;
        double heading, sign, radius, angle, climb;
        Helix helix;
    };

    RandomHelix randomHelix(std::mt19937_64 &rng, const Eigen::Vector3d &around)
    {
        std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
        RandomHelix h;
        h.p = around + Eigen::Vector3d(100 * u(rng), 100 * u(rng), 50 * u(rng));
        h.heading = pi * u(rng);
        h.sign = unit(rng) < 0.5 ? 1.0 : -1.0;
        h.radius = 20 + 100 * unit(rng);
        h.angle = 4 * pi * unit(rng);
        h.climb = unit(rng) < 0.2 ? 0.0 : 0.7 * u(rng);
        h.helix = makeHelix(h.p, Eigen::Vector3d(std::cos(h.heading), std::sin(h.heading), 0), h.sign > 0, h.radius,
                            h.angle, h.climb);
        return h;
    }
}  // namespace

TEST(Helix, PointsTangentsAndCurvatureMatchTheFormula)
{
    std::mt19937_64 rng(csc3d_test::seedFor(5150));
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int k = 0; k < 300; ++k)
    {
        const RandomHelix h = randomHelix(rng, {0, 0, 200});
        const Helix &x = h.helix;
        const double L = x.length();
        ASSERT_NEAR(L, h.radius * h.angle * std::sqrt(1 + h.climb * h.climb), 1e-9 * (1 + L));
        for (int i = 0; i <= 20; ++i)
        {
            const double s = L * i / 20.0;
            const PathPoint q = x.at(s);
            ASSERT_LT((q.position - helixAt(h.p, h.heading, h.sign, h.radius, h.climb, s)).norm(), 1e-9 * (1 + L)) << k;
            ASSERT_NEAR(q.tangent.norm(), 1.0, 1e-12);
            // the tangent is the derivative of the formula
            const double e = 1e-4;
            const Eigen::Vector3d fd = (helixAt(h.p, h.heading, h.sign, h.radius, h.climb, s + e) -
                                        helixAt(h.p, h.heading, h.sign, h.radius, h.climb, s - e)) /
                                       (2 * e);
            ASSERT_LT((q.tangent - fd).norm(), 1e-6) << k;
            // constant flight-path angle
            ASSERT_NEAR(std::asin(q.tangent.z()), std::atan(h.climb), 1e-9);
            // radius of curvature from three points, r (1 + c^2), and a horizontal normal
            const double d = 0.5;
            const Eigen::Vector3d a = helixAt(h.p, h.heading, h.sign, h.radius, h.climb, s - d);
            const Eigen::Vector3d b = helixAt(h.p, h.heading, h.sign, h.radius, h.climb, s);
            const Eigen::Vector3d c = helixAt(h.p, h.heading, h.sign, h.radius, h.climb, s + d);
            const Eigen::Vector3d second = (a - 2 * b + c) / (d * d);
            ASSERT_NEAR(1.0 / second.norm(), x.curvatureRadius(), 1e-4 * x.curvatureRadius()) << k;
            ASSERT_LT(std::abs(second.normalized().z()), 1e-5) << k;
        }
        ASSERT_EQ(x.turnSign(), h.sign);
        ASSERT_LT((x.at(0).position - h.p).norm(), 1e-9);
        ASSERT_LT((x.at(2 * L).position - x.at(L).position).norm(), 1e-12) << "at() clamps";
        ASSERT_NEAR(x.heightGain(), x.at(L).position.z() - h.p.z(), 1e-9 * (1 + L));
    }
}

TEST(Helix, BadArgumentsAreRefused)
{
    const Eigen::Vector3d p(0, 0, 100), east(1, 0, 0);
    EXPECT_THROW(makeHelix(p, east, true, 0.0, 1.0, 0.1), std::invalid_argument);
    EXPECT_THROW(makeHelix(p, east, true, 30.0, -1.0, 0.1), std::invalid_argument);
    EXPECT_THROW(makeHelix(p, Eigen::Vector3d(1, 0, 0.5), true, 30.0, 1.0, 0.1), std::invalid_argument);
    EXPECT_THROW(makeHelix(p, Eigen::Vector3d::Zero(), true, 30.0, 1.0, 0.1), std::invalid_argument);
    EXPECT_THROW(makeHelix(p, east, true, 30.0, 1.0, std::nan("")), std::invalid_argument);
    EXPECT_THROW(makeHelix(p, east, true, INFINITY, 1.0, 0.1), std::invalid_argument);
    Helix h = makeHelix(p, east, true, 30.0, 1.0, 0.1);
    h.climb = std::nan("");
    const PathCheckResult r = World().checkHelix(h);
    EXPECT_FALSE(r.valid);
    EXPECT_EQ(r.hit, HitKind::NonFinitePath);
}

TEST(Helix, ExactCheckAgreesWithDenseSampling)
{
    std::mt19937_64 rng(csc3d_test::seedFor(7070));
    std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
    Tally tally;
    const int cases = 400;
    for (int k = 0; k < cases; ++k)
    {
        const RandomHelix h = randomHelix(rng, {0, 0, 200});
        const double L = h.helix.length();
        World w;
        if (unit(rng) < 0.3)
            w.setMinAltitude(150 * unit(rng));
        if (unit(rng) < 0.3)
            w.setBounds(h.p - Eigen::Vector3d(100 + 200 * unit(rng), 100 + 200 * unit(rng), 300),
                        h.p + Eigen::Vector3d(100 + 200 * unit(rng), 100 + 200 * unit(rng), 100 + 300 * unit(rng)));
        const int n = 1 + static_cast<int>(5 * unit(rng));
        for (int i = 0; i < n; ++i)
        {
            const Eigen::Vector3d q = h.helix.at(L * unit(rng)).position;
            const double radius = 3 + 40 * unit(rng);
            const double off = unit(rng) < 0.5 ? radius + 15 * u(rng) : radius + 200 * unit(rng);
            const double ang = pi * u(rng);
            w.addCylinder("c" + std::to_string(i), q.head<2>() + off * Eigen::Vector2d(std::cos(ang), std::sin(ang)),
                          radius, std::max(1.0, q.z() + 60 * u(rng)));
        }
        const auto at = [&](double s) { return helixAt(h.p, h.heading, h.sign, h.radius, h.climb, s); };
        agreeWithSampling(w, w.checkHelix(h.helix), L, at, tally, "helix case " + std::to_string(k));
        if (HasFatalFailure())
            return;
    }
    std::printf("random helices: %d, %d valid, %d invalid (floor %d, bounds %d, obstacles %d; %d caught by "
                "sampling too)\n",
                cases, tally.valid, tally.invalid, tally.floor, tally.bounds, tally.obstacle, tally.bruteInvalid);
    EXPECT_GT(tally.valid, cases / 10);
    EXPECT_GT(tally.obstacle, cases / 10);
    EXPECT_GT(tally.floor + tally.bounds, cases / 20);
}

TEST(Helix, GrazingPassesAreDecidedToTheMicrometre)
{
    // A post whose side is delta (1 um to 1 mm) outside or inside the helix's horizontal circle
    // at its nearest point, from the ground to just above the helix there: inside must hit, at
    // the length of that point or before; outside must miss, whatever the height, as every turn
    // has the same horizontal circle, which keeps delta from the disc.
    std::mt19937_64 rng(csc3d_test::seedFor(4242));
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int hits = 0, misses = 0;
    for (int k = 0; k < 600; ++k)
    {
        const RandomHelix h = randomHelix(rng, {0, 0, 300});
        const Helix &x = h.helix;
        if (x.angle < 0.2)
            continue;
        const double phi = x.angle * (0.05 + 0.9 * unit(rng));  // where the pass is nearest
        const Eigen::Vector3d q = x.point(phi);
        if (q.z() < 1.0)
            continue;
        const Eigen::Vector2d out = (q - x.centre).head<2>().normalized();  // away from the axis
        const double delta = 1e-6 * std::pow(1000.0, unit(rng));
        const bool inside = unit(rng) < 0.5;
        const double R = 2 + 30 * unit(rng);
        const Eigen::Vector2d c = q.head<2>() + (R + (inside ? -delta : delta)) * out;
        // tall enough to cover the helix's height there; below any earlier turn is not needed
        Obstacle o;
        o.name = "post";
        o.centre = c;
        o.radius = R;
        o.height = q.z() + 1.0;
        const double s = firstHelixHit(x, o, 0.0);
        if (inside)
        {
            ASSERT_LE(s, phi / x.angle * x.length() + 1e-9) << k;
            ASSERT_TRUE(insideCylinder(o, x.at(s).position, 1e-9)) << k;
            ++hits;
        }
        else
        {
            // Every turn has the same horizontal circle, which keeps delta from the disc.
            ASSERT_EQ(s, INFINITY) << k << ": a pass " << delta << " m outside the post was called a hit";
            ++misses;
        }
    }
    EXPECT_GT(hits, 100);
    EXPECT_GT(misses, 50);
}

TEST(DubinsAirplanePaths, PiecesAreTheCurvesTheCheckTests)
{
    // Each helix and transition, as the world checks it (Helix, CircularArc), is the piece the
    // path samples.
    std::mt19937_64 rng(csc3d_test::seedFor(808));
    std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
    int helices = 0, transitions = 0;
    for (int k = 0; k < 200; ++k)
    {
        const Configuration a(Eigen::Vector3d(0, 0, 300), direction(pi * u(rng), 0.4 * u(rng)));
        const Configuration b(Eigen::Vector3d(800 * u(rng), 800 * u(rng), 300 + 300 * u(rng)),
                              direction(pi * u(rng), 0.4 * u(rng)));
        const DubinsAirplanePath p = solveDubinsAirplane(Vehicle(), a, b);
        if (!p.ok())
            continue;
        for (const DubinsAirplanePiece &q : p.pieces)
            for (int i = 0; i <= 10; ++i)
            {
                const double s = q.length * i / 10.0;
                if (q.kind == DubinsPieceKind::Helix)
                {
                    const Helix h = q.helix();
                    ASSERT_NEAR(h.length(), q.length, 1e-9 * (1 + q.length));
                    ASSERT_LT((h.at(s).position - q.at(s).position).norm(), 1e-8) << k;
                    ASSERT_LT((h.at(s).tangent - q.at(s).tangent).norm(), 1e-9) << k;
                    helices += i == 0;
                }
                else if (q.kind == DubinsPieceKind::Transition)
                {
                    const CircularArc c = q.transitionArc();
                    ASSERT_NEAR(c.length(), q.length, 1e-9 * (1 + q.length));
                    ASSERT_LT((c.at(s).position - q.at(s).position).norm(), 1e-8) << k;
                    ASSERT_LT((c.at(s).tangent - q.at(s).tangent).norm(), 1e-9) << k;
                    ASSERT_LT(std::abs(c.normal().z()), 1e-12) << "a transition's plane is vertical";
                    transitions += i == 0;
                }
            }
    }
    EXPECT_GT(helices, 200);
    EXPECT_GT(transitions, 200);
}

TEST(DubinsAirplanePaths, ExactCheckAgreesWithDenseSampling)
{
    std::mt19937_64 rng(csc3d_test::seedFor(909));
    std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
    Tally tally;
    int cases = 0;
    for (int k = 0; k < 200; ++k)
    {
        const Eigen::Vector3d p0(500 * u(rng), 500 * u(rng), 200 + 100 * u(rng));
        const Eigen::Vector3d pf = p0 + (300 + 600 * unit(rng)) * direction(pi * u(rng), 0.3 * u(rng));
        const Configuration a(p0, direction(pi * u(rng), 0.3 * u(rng)));
        const Configuration b(pf, direction(pi * u(rng), 0.3 * u(rng)));
        const DubinsAirplanePath p = solveDubinsAirplane(Vehicle(), a, b);
        if (!p.ok())
            continue;
        const double L = p.length();
        World w;
        w.setMinAltitude(20 + 150 * unit(rng));
        addBuildingsNear(w, rng, L, [&](double s) { return p.sample(s).position; }, 4);
        ++cases;
        agreeWithSampling(w, w.checkPath(p), L, [&](double s) { return p.sample(s).position; }, tally,
                          "Dubins-airplane case " + std::to_string(k));
        if (HasFatalFailure())
            return;
    }
    std::printf("Dubins-airplane paths: %d cases, %d valid, %d invalid (floor %d, obstacles %d)\n", cases,
                tally.valid, tally.invalid, tally.floor, tally.obstacle);
    EXPECT_GT(cases, 150);
    EXPECT_GT(tally.valid, 20);
    EXPECT_GT(tally.obstacle, 20);
    EXPECT_GT(tally.floor, 5);
}

TEST(DubinsAirplanePaths, AnUnsolvedPathIsInvalid)
{
    const PathCheckResult r = World().checkPath(DubinsAirplanePath());
    EXPECT_FALSE(r.valid);
    EXPECT_EQ(r.hit, HitKind::UnsolvedPath);
}
