// The world model, point queries, the exact primitives and hand-built scenarios.
#include "TestSeed.h"
#include "WorldTestUtil.h"
#include "csc3d/core/Units.h"
#include "csc3d/world/PathCollisionChecker.h"
#include "csc3d/world/World.h"

#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>

#include <gtest/gtest.h>
#include <random>
#include <set>
#include <thread>

using namespace csc3d;
using namespace csc3d_world_test;

namespace
{
    constexpr double kInf = std::numeric_limits<double>::infinity();
}

TEST(World, BuildingIsEnclosedByItsCircumscribedCylinder)
{
    World w;
    w.addBuilding("b", {10, 20}, 30, 40, 5);
    const Obstacle &o = w.obstacles()[0];
    EXPECT_EQ(o.kind, Obstacle::Kind::Building);
    EXPECT_NEAR(o.radius, 30 / std::sqrt(2.0) + 5, 1e-12);
    EXPECT_EQ(o.height, 40);
    // the corners of the square base are inside, with the margin to spare
    EXPECT_FALSE(w.isStateValid({10 + 15, 20 + 15, 1}));
    EXPECT_FALSE(w.isStateValid({10 + 15 + 3, 20 + 15 + 3, 39}));
    EXPECT_TRUE(w.isStateValid({10 + 15 + 4, 20 + 15 + 4, 39}));
    EXPECT_TRUE(w.isStateValid({10, 20, 41}));
    EXPECT_EQ(w.collidingWith({10, 20, 5}).kind, HitKind::Obstacle);
    EXPECT_EQ(w.hitName(w.collidingWith({10, 20, 5})), "b");
    EXPECT_EQ(w.findObstacle("b"), &w.obstacles()[0]);
    EXPECT_EQ(w.findObstacle("nope"), nullptr);
}

TEST(World, RejectsBadObstaclesAndBounds)
{
    World w;
    EXPECT_THROW(w.addBuilding("b", {0, 0}, -1, 10), std::invalid_argument);
    EXPECT_THROW(w.addBuilding("b", {0, 0}, 1, 0), std::invalid_argument);
    EXPECT_THROW(w.addBuilding("b", {0, 0}, 1, 10, -1), std::invalid_argument);
    EXPECT_THROW(w.addBuilding("", {0, 0}, 1, 10), std::invalid_argument);
    EXPECT_THROW(w.addCylinder("c", {0, 0}, 0, 10), std::invalid_argument);
    EXPECT_THROW(w.addCylinder("c", {NAN, 0}, 1, 10), std::invalid_argument);
    EXPECT_THROW(w.setBounds({0, 0, 0}, {1, 1, 0}), std::invalid_argument);
    EXPECT_THROW(w.setMinAltitude(-1), std::invalid_argument);
    try
    {
        w.addBuilding("tower", {0, 0}, 1, -3);
        FAIL();
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_NE(std::string(e.what()).find("tower"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("height"), std::string::npos);
    }
    EXPECT_EQ(w.size(), 0u);
}

TEST(World, GroundMinAltitudeAndBounds)
{
    World w;
    EXPECT_TRUE(w.isStateValid({0, 0, 0}));  // on the ground: closed set
    EXPECT_EQ(w.collidingWith({0, 0, -0.1}).kind, HitKind::Ground);
    w.setMinAltitude(20);
    EXPECT_EQ(w.collidingWith({0, 0, 19.9}).kind, HitKind::MinAltitude);
    EXPECT_TRUE(w.isStateValid({0, 0, 20}));
    w.setBounds({-100, -100, 0}, {100, 100, 500});
    EXPECT_TRUE(w.isStateValid({100, -100, 500}));
    EXPECT_EQ(w.collidingWith({100.1, 0, 50}).kind, HitKind::Bounds);
    EXPECT_EQ(w.collidingWith({0, 0, 500.1}).kind, HitKind::Bounds);
    EXPECT_NEAR(w.clearance({0, 0, 50}), 30, 1e-12);
    EXPECT_NEAR(w.clearance({95, 0, 50}), 5, 1e-12);
    EXPECT_LT(w.clearance({0, 0, 10}), 0);
    EXPECT_LT(w.clearance({120, 0, 50}), 0);
    EXPECT_FALSE(w.isStateValid({NAN, 0, 50}));
    w.clearBounds();
    EXPECT_TRUE(w.isStateValid({1e6, 0, 50}));
    // an empty unbounded world: clearance is the height above the floor
    EXPECT_NEAR(w.clearance({1e6, 0, 50}), 30, 1e-12);
}

TEST(World, ContactToleranceTouchingCountsAsCollision)
{
    World w;
    w.addCylinder("c", {0, 0}, 10, 50);
    EXPECT_FALSE(w.isStateValid({10, 0, 20}));                         // on the surface
    EXPECT_FALSE(w.isStateValid({10 + 0.5 * World::kTolerance, 0, 20}));  // within tolerance
    EXPECT_TRUE(w.isStateValid({10 + 1e-8, 0, 20}));
    EXPECT_FALSE(w.isStateValid({0, 0, 50}));  // on the roof
    EXPECT_TRUE(w.isStateValid({0, 0, 50 + 1e-8}));
}

TEST(World, ClearanceMatchesBruteForceAndFCL)
{
    std::mt19937_64 rng(csc3d_test::seedFor(7));
    std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.0, 1.0);
    World w;
    for (int i = 0; i < 300; ++i)
    {
        const Eigen::Vector2d c(1000 * u(rng), 1000 * u(rng));
        if (i % 2)
            w.addBuilding("b" + std::to_string(i), c, 5 + 40 * pos(rng), 10 + 300 * pos(rng));
        else
            w.addCylinder("c" + std::to_string(i), c, 2 + 30 * pos(rng), 10 + 300 * pos(rng));
    }
    fcl::detail::GJKSolver_libccd<double> solver;
    for (int k = 0; k < 2000; ++k)
    {
        const Eigen::Vector3d p(1100 * u(rng), 1100 * u(rng), 350 * pos(rng));
        double brute = kInf;
        int nearestBrute = -1;
        for (std::size_t i = 0; i < w.size(); ++i)
        {
            const double d = w.obstacles()[i].signedDistance(p);
            if (d < brute)
            {
                brute = d;
                nearestBrute = static_cast<int>(i);
            }
        }
        int nearest = -2;
        const double d = w.obstacleDistance(p, &nearest);
        if (brute >= 0)
        {
            ASSERT_NEAR(d, brute, 1e-9) << "point " << p.transpose();
            if (nearest != nearestBrute)
            {
                ASSERT_NEAR(w.obstacles()[nearest].signedDistance(p), brute, 1e-9);
            }
        }
        else
            ASSERT_LT(d, 0.0);  // inside: minus the depth in some obstacle containing p
        ASSERT_EQ(w.isStateValid(p), !(brute <= World::kTolerance));
        ASSERT_NEAR(w.clearance(p), std::min(brute >= 0 ? brute : d, p.z()), 1e-9);

        // FCL's own narrow phase agrees on the distance to the nearest obstacle
        if (brute > 1.0 && k % 4 == 0)
        {
            const Obstacle &o = w.obstacles()[nearestBrute];
            fcl::Cylinderd cyl(o.radius, o.height);
            fcl::Transform3d tc = fcl::Transform3d::Identity();
            tc.translation() = Eigen::Vector3d(o.centre.x(), o.centre.y(), o.height / 2);
            fcl::Sphered ball(0.5);
            fcl::Transform3d tb = fcl::Transform3d::Identity();
            tb.translation() = p;
            fcl::DistanceRequestd req;
            fcl::DistanceResultd res;
            fcl::distance(&ball, tb, &cyl, tc, req, res);
            EXPECT_NEAR(res.min_distance + 0.5, brute, 1e-3) << "point " << p.transpose();
        }
    }
}

TEST(World, BroadPhaseCandidatesAreExactlyTheOverlappingBoxes)
{
    std::mt19937_64 rng(csc3d_test::seedFor(11));
    std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.0, 1.0);
    World w;
    for (int i = 0; i < 2000; ++i)
        w.addCylinder("c" + std::to_string(i), {3000 * u(rng), 3000 * u(rng)}, 1 + 40 * pos(rng), 5 + 300 * pos(rng));
    for (int k = 0; k < 300; ++k)
    {
        const Eigen::Vector3d a(3000 * u(rng), 3000 * u(rng), 300 * pos(rng));
        const Eigen::Vector3d size(400 * pos(rng), 400 * pos(rng), 100 * pos(rng));
        const Eigen::Vector3d lo = a, hi = a + size;
        std::vector<int> c = w.candidates(lo, hi);
        std::set<int> got(c.begin(), c.end());
        ASSERT_EQ(got.size(), c.size()) << "a candidate reported twice";
        std::set<int> want;
        for (std::size_t i = 0; i < w.size(); ++i)
        {
            const Obstacle &o = w.obstacles()[i];
            const bool overlap = o.centre.x() + o.radius >= lo.x() && o.centre.x() - o.radius <= hi.x() &&
                                 o.centre.y() + o.radius >= lo.y() && o.centre.y() - o.radius <= hi.y() &&
                                 o.height >= lo.z() && 0 <= hi.z();
            if (overlap)
                want.insert(static_cast<int>(i));
        }
        ASSERT_EQ(got, want);
    }
}

TEST(World, CopiesAreIndependent)
{
    World a;
    a.addCylinder("c", {0, 0}, 10, 50);
    World b = a;
    b.addCylinder("d", {100, 0}, 10, 50);
    EXPECT_EQ(a.size(), 1u);
    EXPECT_EQ(b.size(), 2u);
    EXPECT_TRUE(a.isStateValid({100, 0, 10}));
    EXPECT_FALSE(b.isStateValid({100, 0, 10}));
    World c;
    c = b;
    EXPECT_FALSE(c.isStateValid({0, 0, 10}));
    World d = std::move(c);
    EXPECT_FALSE(d.isStateValid({100, 0, 10}));
    // a moved-from world is empty and usable
    EXPECT_EQ(c.size(), 0u);
    EXPECT_TRUE(c.isStateValid({100, 0, 10}));
    c.addCylinder("e", {100, 0}, 10, 50);
    EXPECT_FALSE(c.isStateValid({100, 0, 10}));
    EXPECT_EQ(d.size(), 2u);
}

// A copy shares the obstacles (it costs nothing) until one of the two adds an obstacle; each
// then answers for its own obstacles, with a broad phase rebuilt for the one that changed.
TEST(World, CopiesShareTheirObstaclesUntilOneChanges)
{
    World a;
    for (int i = 0; i < 100; ++i)
        a.addCylinder("c" + std::to_string(i), {40.0 * i, 0}, 10, 50);
    EXPECT_FALSE(a.isStateValid({400, 0, 10}));  // builds the broad phase
    const World b = a;
    EXPECT_EQ(&a.obstacles(), &b.obstacles());
    a.addCylinder("late", {0, 500}, 10, 50);
    EXPECT_NE(&a.obstacles(), &b.obstacles());
    EXPECT_EQ(b.size(), 100u);
    EXPECT_EQ(a.size(), 101u);
    EXPECT_FALSE(a.isStateValid({0, 500, 10}));
    EXPECT_TRUE(b.isStateValid({0, 500, 10}));
    EXPECT_EQ(a.candidates({-1, 499, 0}, {1, 501, 1}), std::vector<int>{100});
    EXPECT_TRUE(b.candidates({-1, 499, 0}, {1, 501, 1}).empty());
    EXPECT_FALSE(b.isStateValid({3960, 0, 10}));
}

// ----- the exact primitives ------------------------------------------------------------------

TEST(Primitives, SegmentAgainstCylinder)
{
    Obstacle o;
    o.centre = {0, 0};
    o.radius = 10;
    o.height = 50;
    // through the middle, horizontally
    EXPECT_NEAR(firstSegmentHit({-30, 0, 20}, {1, 0, 0}, 60, o, 0), 20, 1e-12);
    // passing 1 mm outside / inside
    EXPECT_EQ(firstSegmentHit({-30, 10.001, 20}, {1, 0, 0}, 60, o, 0), kInf);
    EXPECT_NEAR(firstSegmentHit({-30, 9.999, 20}, {1, 0, 0}, 60, o, 0), 30 - std::sqrt(100 - 9.999 * 9.999), 1e-9);
    // over the roof, and 1 mm into it
    EXPECT_EQ(firstSegmentHit({-30, 0, 50.001}, {1, 0, 0}, 60, o, 0), kInf);
    EXPECT_NEAR(firstSegmentHit({-30, 0, 49.999}, {1, 0, 0}, 60, o, 0), 20, 1e-12);
    // descending onto the roof
    const Eigen::Vector3d d = Eigen::Vector3d(1, 0, -1).normalized();
    EXPECT_NEAR(firstSegmentHit({-10, 0, 60}, d, 100, o, 0), 10 * std::sqrt(2.0), 1e-9);
    // stopping short, and limit
    EXPECT_EQ(firstSegmentHit({-30, 0, 20}, {1, 0, 0}, 19.99, o, 0), kInf);
    EXPECT_EQ(firstSegmentHit({-30, 0, 20}, {1, 0, 0}, 60, o, 0, 15), kInf);
    // vertical, inside and outside
    EXPECT_NEAR(firstSegmentHit({5, 0, 80}, {0, 0, -1}, 100, o, 0), 30, 1e-12);
    EXPECT_EQ(firstSegmentHit({10.5, 0, 80}, {0, 0, -1}, 100, o, 0), kInf);
    // a point
    EXPECT_EQ(firstSegmentHit({5, 0, 20}, {1, 0, 0}, 0, o, 0), 0);
    // grown
    EXPECT_NEAR(firstSegmentHit({-30, 10.5, 20}, {1, 0, 0}, 60, o, 1), 30 - std::sqrt(121 - 10.5 * 10.5), 1e-9);
}

TEST(Primitives, ArcAgainstCylinderAndPlanes)
{
    Obstacle o;
    o.centre = {0, 0};
    o.radius = 10;
    o.height = 50;
    // a horizontal circle of radius 30 about (0, 0): stays 20 m outside
    CircularArc a = makeArc({30, 0, 20}, {0, 1, 0}, {-1, 0, 0}, 30, 2 * csc3d::pi - 1e-9);
    EXPECT_EQ(firstArcHit(a, o, 0), kInf);
    // radius 30 about (35, 0): passes through x = 5 at angle pi
    a = makeArc({65, 0, 20}, {0, 1, 0}, {-1, 0, 0}, 30, 2 * csc3d::pi - 1e-9);
    const double s = firstArcHit(a, o, 0);
    // entry: |(35 + 30 cos phi, 30 sin phi)| = 10
    // 1225 + 2100 cos phi + 900 = 100  => cos phi = -2025 / 2100
    const double phiIn = std::acos(-2025.0 / 2100.0);
    EXPECT_NEAR(s, 30 * phiIn, 1e-3);
    EXPECT_LE(s, 30 * phiIn + 1e-9);
    // grazing at 1 mm outside and inside: circle about (40 + 1e-3, 0)
    a = makeArc({70.001, 0, 20}, {0, 1, 0}, {-1, 0, 0}, 30, 2 * csc3d::pi - 1e-9);
    EXPECT_EQ(firstArcHit(a, o, World::kTolerance), kInf);
    a = makeArc({69.999, 0, 20}, {0, 1, 0}, {-1, 0, 0}, 30, 2 * csc3d::pi - 1e-9);
    EXPECT_NEAR(firstArcHit(a, o, World::kTolerance), 30 * csc3d::pi, 0.5);
    // planes
    CircularArc v = makeArc({0, 0, 100}, {1, 0, 0}, {0, 0, -1}, 50, csc3d::pi);  // dives to z = 0
    EXPECT_NEAR(firstArcBelow(v, 2, 20), 50 * std::acos(-30.0 / 50.0) - 50 * 0.0, 1e-9);
    EXPECT_EQ(firstArcBelow(v, 2, -0.5), kInf);
    EXPECT_NEAR(firstArcAbove(v, 0, 49.0), 50 * std::asin(49.0 / 50.0), 1e-9);
    EXPECT_EQ(firstArcAbove(v, 0, 50.5), kInf);
    EXPECT_EQ(firstArcBelow(v, 2, 100.5), 0.0);
    // bounding box
    Eigen::Vector3d lo, hi;
    arcBoundingBox(v, lo, hi);
    EXPECT_NEAR((lo - Eigen::Vector3d(0, 0, 0)).norm(), 0, 1e-9);
    EXPECT_NEAR((hi - Eigen::Vector3d(50, 0, 100)).norm(), 0, 1e-9);
}

// ----- scenarios -----------------------------------------------------------------------------

namespace
{
    /** A straight-only path (both arcs of zero angle) from a to b. */
    CSCPath straightPath(const Eigen::Vector3d &a, const Eigen::Vector3d &b)
    {
        const Eigen::Vector3d x = (b - a).normalized();
        return makePath(a, x, unitOrthogonal(x, 0.3), 50, 0, (b - a).norm(), 0.1, 50, 0);
    }
}

TEST(Scenario, ThreadingBetweenTwoBuildings)
{
    World w;
    w.addBuilding("west", {0, -40}, 40, 200, 2);   // radius 30.28
    w.addBuilding("east", {0, 40}, 40, 200, 2);
    const double r = 40 / std::sqrt(2.0) + 2;
    // the gap between the cylinders is |y| < 40 - r = 9.72
    EXPECT_TRUE(w.checkPath(straightPath({-300, 0, 100}, {300, 0, 100})).valid);
    EXPECT_TRUE(w.checkPath(straightPath({-300, 9.7, 100}, {300, 9.7, 100})).valid);
    const PathCheckResult hit = w.checkPath(straightPath({-300, 9.8, 100}, {300, 9.8, 100}));
    EXPECT_FALSE(hit.valid);
    EXPECT_EQ(w.hitName(hit.hit, hit.obstacle), "east");
    EXPECT_EQ(hit.piece, 1);
    EXPECT_NEAR(hit.firstInvalidLength, 300 - std::sqrt(r * r - (40 - 9.8) * (40 - 9.8)), 1e-6);
    // curved paths through the gap agree with dense sampling
    for (double heading : {-0.04, -0.02, 0.0, 0.02, 0.04})
    {
        const CSCPath c = makePath({-300, 0, 100}, direction(heading, 0),
                                     Eigen::Vector3d(-std::sin(heading), std::cos(heading), 0), 400, 0.03, 300, csc3d::halfPi, 400, 0.03);
        const auto rc = w.checkPath(c);
        const auto bc = bruteCheck(w, c, 0.05, 0, 1e-7);
        EXPECT_EQ(rc.valid, bc.valid) << "heading " << heading;
        if (!bc.valid)
        {
            EXPECT_LE(rc.firstInvalidLength, bc.first + 1e-6);
        }
    }
}

TEST(Scenario, OverALowBuilding)
{
    World w;
    w.addBuilding("low", {0, 0}, 50, 80);
    // level flight at 100 m over it: free; at 79 m: hits the roof edge region
    EXPECT_TRUE(w.checkPath(straightPath({-300, 0, 100}, {300, 0, 100})).valid);
    EXPECT_TRUE(w.checkPath(straightPath({-300, 0, 80.001}, {300, 0, 80.001})).valid);
    const auto r = w.checkPath(straightPath({-300, 0, 79.999}, {300, 0, 79.999}));
    EXPECT_FALSE(r.valid);
    EXPECT_EQ(w.hitName(r.hit, r.obstacle), "low");
    EXPECT_NEAR(r.firstInvalidLength, 300 - 25 * std::sqrt(2.0), 1e-6);
    // a pull-up in a vertical plane over the roof: the arc's lowest point is its start
    const CSCPath up = makePath({-200, 0, 85}, {1, 0, 0}, {0, 0, 1}, 150, 0.6, 100, 0, 150, 0.6);
    EXPECT_TRUE(w.checkPath(up).valid);
    // a bunt (arc curving down) over the roof: the lowest point is in the middle
    const CSCPath down = makePath({-100, 0, 150}, direction(0, 0.5), Eigen::Vector3d(std::sin(0.5), 0, -std::cos(0.5)), 120, 1.0, 0, 0, 60, 0);
    const auto rd = w.checkPath(down);
    const auto bd = bruteCheck(w, down, 0.05, 0, 1e-7);
    EXPECT_EQ(rd.valid, bd.valid);
}

TEST(Scenario, DippingBelowTheGround)
{
    World w;
    // a vertical half loop downwards from 40 m with radius 30: bottom at z = -20
    const CSCPath dive = makePath({0, 0, 40}, {1, 0, 0}, {0, 0, -1}, 30, csc3d::pi, 100, 0, 30, 0);
    auto r = w.checkPath(dive);
    EXPECT_FALSE(r.valid);
    EXPECT_EQ(r.hit, HitKind::Ground);
    EXPECT_EQ(r.piece, 0);
    // z = 10 + 30 cos(phi) = 0 -> phi = acos(-1/3)
    EXPECT_NEAR(r.firstInvalidLength, 30 * std::acos(-1.0 / 3.0), 1e-6);
    w.setMinAltitude(20);
    r = w.checkPath(dive);
    EXPECT_EQ(r.hit, HitKind::MinAltitude);
    EXPECT_NEAR(r.firstInvalidLength, 30 * std::acos(1.0 / 3.0), 1e-6);
    // the straight part descending through the floor
    const CSCPath glide = makePath({0, 0, 100}, direction(0, -0.2), Eigen::Vector3d(std::sin(0.2), 0, std::cos(0.2)), 30, 0, 1000, 0, 30, 0);
    r = w.checkPath(glide);
    EXPECT_EQ(r.piece, 1);
    EXPECT_EQ(r.hit, HitKind::MinAltitude);
    EXPECT_NEAR(r.firstInvalidLength, 80 / std::sin(0.2), 1e-6);
    // a path that stays above: valid, including a start exactly on the floor
    const CSCPath level = makePath({0, 0, 20}, {1, 0, 0}, {0, 0, 1}, 30, 0.5, 100, csc3d::pi, 30, 0.2);
    EXPECT_TRUE(w.checkPath(level).valid) << hitKindName(w.checkPath(level).hit);
}

TEST(Scenario, LeavingTheBounds)
{
    World w;
    w.setBounds({-100, -100, 0}, {100, 100, 200});
    const CSCPath p = makePath({0, 0, 100}, {1, 0, 0}, {0, 1, 0}, 40, csc3d::halfPi, 500, 0, 40, 0);
    const auto r = w.checkPath(p);
    EXPECT_FALSE(r.valid);
    EXPECT_EQ(r.hit, HitKind::Bounds);
    EXPECT_EQ(r.piece, 1);
    // the arc ends at (40, 40) heading +y: leaves at y = 100
    EXPECT_NEAR(r.firstInvalidLength, 40 * csc3d::halfPi + 60, 1e-6);
}

TEST(Scenario, ReportsTheFirstObstacleAlongThePath)
{
    World w;
    w.addCylinder("far", {400, 0}, 10, 100);
    w.addCylinder("near", {200, 0}, 10, 100);
    const auto r = w.checkPath(straightPath({0, 0, 50}, {600, 0, 50}));
    EXPECT_EQ(w.hitName(r.hit, r.obstacle), "near");
    EXPECT_NEAR(r.firstInvalidLength, 190, 1e-9);
    // an unsolved path is never valid
    CSCPath bad;
    EXPECT_FALSE(w.checkPath(bad).valid);
    EXPECT_EQ(w.checkPath(bad).hit, HitKind::UnsolvedPath);
}

TEST(Scenario, SegmentAndArcEntryPoints)
{
    World w;
    w.addCylinder("c", {50, 0}, 10, 100);
    auto r = w.checkSegment({0, 0, 50}, {100, 0, 50});
    EXPECT_NEAR(r.firstInvalidLength, 40, 1e-8);
    EXPECT_TRUE(w.checkSegment({0, 20, 50}, {100, 20, 50}).valid);
    const CircularArc a = makeArc({0, 0, 50}, {1, 0, 0}, {0, 1, 0}, 50, csc3d::pi);
    r = w.checkArc(a);  // passes through (50, 50): free of the cylinder at (50, 0)
    EXPECT_TRUE(r.valid);
}

TEST(Scenario, ManyObstaclesThroughTheBroadPhase)
{
    // The broad phase must never lose a candidate: compare with a loop over all obstacles.
    std::mt19937_64 rng(csc3d_test::seedFor(5));
    std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.0, 1.0);
    World w;
    for (int i = 0; i < 2000; ++i)
    {
        const Eigen::Vector2d c(2500 * u(rng), 2500 * u(rng));
        if (i % 3)
            w.addBuilding("b" + std::to_string(i), c, 5 + 40 * pos(rng), 10 + 400 * pos(rng), 3);
        else
            w.addCylinder("m" + std::to_string(i), c, 1 + 10 * pos(rng), 10 + 400 * pos(rng));
    }
    int invalid = 0;
    for (int k = 0; k < 400; ++k)
    {
        const CSCPath p = randomPath(rng, {0, 0, 300}, 2000, 30, 120, 1500, 0.4);
        const PathCheckResult r = w.checkPath(p);
        // brute force over every obstacle with the same primitives
        double best = kInf;
        std::string what;
        const double a1 = p.arc1.length();
        for (const Obstacle &o : w.obstacles())
        {
            double s = firstArcHit(p.arc1, o, World::kTolerance);
            if (s == kInf)
            {
                const double t = firstSegmentHit(arcPoint(p.arc1, p.arc1.angle), p.direction, p.straight, o,
                                                 World::kTolerance);
                s = t == kInf ? kInf : a1 + t;
            }
            if (s == kInf)
            {
                const double t = firstArcHit(p.arc2, o, World::kTolerance);
                s = t == kInf ? kInf : a1 + p.straight + t;
            }
            if (s < best)
            {
                best = s;
                what = o.name;
            }
        }
        if (r.valid)
            ASSERT_EQ(best, kInf) << "path " << k << " misses obstacle " << what;
        else if (r.hit != HitKind::Ground)
        {
            ++invalid;
            ASSERT_NEAR(r.firstInvalidLength, best, 1e-9) << "path " << k;
            if (w.hitName(r.hit, r.obstacle) != what)
            {
                ASSERT_NEAR(best, r.firstInvalidLength, 1e-9);
            }
        }
        else
            ASSERT_LE(r.firstInvalidLength, best);
    }
    EXPECT_GT(invalid, 50);
}

TEST(World, ConcurrentQueriesOnAFreshWorld)
{
    // The broad phase is built on the first query after obstacles are added; several threads
    // asking at once must all see the same, complete world.
    std::mt19937_64 rng(csc3d_test::seedFor(8));
    std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.0, 1.0);
    std::vector<CSCPath> paths;
    for (int k = 0; k < 200; ++k)
        paths.push_back(randomPath(rng, {0, 0, 300}, 800, 30, 120, 800, 0.3));
    World w;
    for (int i = 0; i < 500; ++i)
        w.addBuilding("b" + std::to_string(i), {1000 * u(rng), 1000 * u(rng)}, 10 + 40 * pos(rng), 20 + 300 * pos(rng));
    const World reference = w;  // its own broad phase
    std::vector<PathCheckResult> expected;
    for (const CSCPath &p : paths)
        expected.push_back(reference.checkPath(p));
    std::vector<int> mismatches(4, 0);
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
        threads.emplace_back([&, t]() {
            for (std::size_t i = 0; i < paths.size(); ++i)
            {
                const std::size_t j = (i + 50 * t) % paths.size();
                const PathCheckResult r = w.checkPath(paths[j]);
                if (r.valid != expected[j].valid || r.hit != expected[j].hit || r.obstacle != expected[j].obstacle)
                    ++mismatches[t];
            }
        });
    for (auto &t : threads)
        t.join();
    for (int m : mismatches)
        EXPECT_EQ(m, 0);
}

TEST(World, ObstaclesNamedLikeTheLimitsAreObstacles)
{
    // Names are data: buildings called like the world's limits are reported as buildings, by
    // their index, and the limits keep their own kinds.
    World w;
    w.setMinAltitude(5);
    w.setBounds({-1000, -1000, 0}, {1000, 1000, 500});
    const std::vector<std::string> names = {"ground", "bounds", "min_altitude", "unsolved path"};
    for (std::size_t i = 0; i < names.size(); ++i)
        EXPECT_EQ(w.addBuilding(names[i], {200.0 * static_cast<double>(i), 300}, 20, 100), i);
    for (std::size_t i = 0; i < names.size(); ++i)
    {
        const Eigen::Vector3d inside(200.0 * static_cast<double>(i), 300, 50);
        const Hit h = w.collidingWith(inside);
        EXPECT_EQ(h.kind, HitKind::Obstacle) << names[i];
        EXPECT_EQ(h.obstacle, static_cast<int>(i)) << names[i];
        EXPECT_EQ(w.hitName(h), names[i]);
        const PathCheckResult r = w.checkPath(straightPath({200.0 * static_cast<double>(i), 0, 50},
                                                           {200.0 * static_cast<double>(i), 600, 50}));
        EXPECT_FALSE(r.valid) << names[i];
        EXPECT_EQ(r.hit, HitKind::Obstacle) << names[i];
        EXPECT_EQ(r.obstacle, static_cast<int>(i)) << names[i];
        EXPECT_NEAR(r.firstInvalidLength, 300 - 20 / std::sqrt(2.0), 1e-6) << names[i];
    }
    // the limits themselves
    EXPECT_EQ(w.collidingWith({0, 0, 1}).kind, HitKind::MinAltitude);
    EXPECT_EQ(w.collidingWith({0, 0, 1}).obstacle, -1);
    EXPECT_EQ(w.collidingWith({0, 2000, 50}).kind, HitKind::Bounds);
    EXPECT_EQ(w.hitName(w.collidingWith({0, 2000, 50})), "bounds");
    EXPECT_FALSE(w.collidingWith({0, 0, 50}));
}

TEST(World, ObstacleNamesAreAnyText)
{
    World w;
    const std::string longName(5000, 'x');
    const std::string unicode = "Turm \xC3\xBC" "ber dem Flu\xC3\x9F \xE5\xA1\x94";
    w.addCylinder(longName, {0, 0}, 10, 100);
    w.addBuilding(unicode, {100, 0}, 10, 100);
    EXPECT_EQ(w.hitName(w.collidingWith({0, 0, 50})), longName);
    EXPECT_EQ(w.hitName(w.collidingWith({100, 0, 50})), unicode);
    EXPECT_EQ(w.findObstacle(unicode), &w.obstacles()[1]);
    const PathCheckResult r = w.checkPath(straightPath({-100, 0, 50}, {300, 0, 50}));
    EXPECT_EQ(r.obstacle, 0);
    EXPECT_EQ(w.hitName(r.hit, r.obstacle), longName);
    // an empty name is refused, as before
    EXPECT_THROW(w.addBuilding("", {500, 0}, 10, 100), std::invalid_argument);
    EXPECT_THROW(w.addCylinder("", {500, 0}, 10, 100), std::invalid_argument);
    EXPECT_EQ(w.size(), 2u);
    // names of the kinds with no obstacle
    EXPECT_STREQ(hitKindName(HitKind::UnsolvedPath), "unsolved path");
    EXPECT_STREQ(hitKindName(HitKind::NonFinitePath), "non-finite path");
    EXPECT_EQ(w.hitName(HitKind::Obstacle, 7), "obstacle");  // no such index
}
