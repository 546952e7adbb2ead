// The exact path check against an independent brute force, on random worlds and paths and on
// constructed grazing cases.
//
// The brute force samples the path every 0.05 m (or closer) and tests each sample against every
// obstacle with its own point-in-cylinder test (WorldTestUtil.h), so it shares no code with the
// checker. What it can and cannot prove:
//
//  (A) If a sample lies inside a cylinder (closed, not grown), that point of the path collides,
//      so the exact checker must call the path invalid, at a length no later than the sample's.
//      This is the direction that matters: a colliding path must never be called free.
//  (B) If the exact checker calls the path invalid at length s, it claims that the path point at
//      s lies within World::kTolerance + kArcLeafSagitta of an obstacle (plus at most one leaf,
//      0.3 mm of arc for these radii, before the contact). The margin argument for the samples:
//      the sample nearest to s is at most 0.025 m of arc length away from it, and arc length is
//      never shorter than the chord, so that sample is within 0.025 m (+ the leaf and the
//      tolerance) of the obstacle: the brute force with every cylinder grown by 0.03 m (and the
//      floor and bounds relaxed by 0.03 m) must find it invalid. A claim of collision that no
//      sample comes within 0.03 m of would be a false alarm.
//  The floor and the bounds: the brute force uses a slack of 1e-7 m, above the checker's 1e-9 m,
//  so that a sample counted invalid is certainly invalid for the checker.
#include "TestSeed.h"
#include "Agreement.h"
#include "WorldTestUtil.h"
#include "csc3d/core/Units.h"
#include "csc3d/world/World.h"

#include <gtest/gtest.h>
#include <random>

using namespace csc3d;
using namespace csc3d_world_test;

namespace
{
    /** (A) and (B) for a hand-made path. */
    void agree(const World &w, const CSCPath &p, Tally &t, const std::string &label)
    {
        agreeWithSampling(w, w.checkPath(p), pathLength(p), [&](double s) { return pathAt(p, s); }, t, label);
    }
}  // namespace

TEST(RandomWorlds, ExactCheckAgreesWithDenseSampling)
{
    std::mt19937_64 rng(csc3d_test::seedFor(20240611));
    std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
    Tally tally;
    const int cases = 1500;
    for (int k = 0; k < cases; ++k)
    {
        const CSCPath p = randomPath(rng, {0, 0, 150}, 200, 20, 120, 400, 0.6);
        World w;
        if (unit(rng) < 0.3)
            w.setMinAltitude(40 * unit(rng));
        if (unit(rng) < 0.3)
        {
            const Eigen::Vector3d c = p.start.position;
            w.setBounds(c - Eigen::Vector3d(300 + 300 * unit(rng), 300 + 300 * unit(rng), 150),
                        c + Eigen::Vector3d(300 + 300 * unit(rng), 300 + 300 * unit(rng), 150 + 100 * unit(rng)));
        }
        const int n = 1 + static_cast<int>(6 * unit(rng));
        const double L = pathLength(p);
        for (int i = 0; i < n; ++i)
        {
            // most obstacles near a random point of the path, so that many paths collide
            const Eigen::Vector3d q = pathAt(p, L * unit(rng));
            const double radius = 3 + 50 * unit(rng);
            const double off = unit(rng) < 0.4 ? radius + 20 * u(rng) : radius + 300 * unit(rng);
            const double ang = csc3d::pi * u(rng);
            const Eigen::Vector2d c = q.head<2>() + off * Eigen::Vector2d(std::cos(ang), std::sin(ang));
            const double height = std::max(1.0, q.z() + 40 * u(rng));
            if (unit(rng) < 0.5)
                w.addBuilding("b" + std::to_string(i), c, radius * std::sqrt(2.0), height, 0.0);
            else
                w.addCylinder("c" + std::to_string(i), c, radius, height);
        }
        agree(w, p, tally, "case " + std::to_string(k));
        if (HasFatalFailure())
            return;
    }
    RecordProperty("valid", tally.valid);
    RecordProperty("invalid", tally.invalid);
    std::printf("random worlds: %d paths, %d valid, %d invalid (floor %d, bounds %d, obstacles %d; %d caught by "
                "sampling too)\n",
                cases, tally.valid, tally.invalid, tally.floor, tally.bounds, tally.obstacle, tally.bruteInvalid);
    EXPECT_GT(tally.valid, cases / 5);
    EXPECT_GT(tally.invalid, cases / 5);
}

TEST(RandomWorlds, GrazingWithinOneCentimetre)
{
    // A cylinder is placed so that its surface (side or roof) is at a signed distance delta of
    // 1 to 10 mm (or 10 nm to 1 um) from a chosen point of the path.
    //  - delta < 0 (side) or roof above the point: the point is inside, the path must be invalid.
    //  - side, delta > 0, the cylinder on the outer side of the piece: the piece's ground
    //    projection (a segment, or part of an ellipse that lies on the centre side of its tangent
    //    line) stays at least delta from the disc, so that piece alone must be valid.
    std::mt19937_64 rng(csc3d_test::seedFor(99));
    std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
    Tally tally;
    int mustHit = 0, mustMiss = 0, cases = 0;
    while (cases < 1200)
    {
        const CSCPath p = randomPath(rng, {0, 0, 1000}, 200, 20, 120, 400, 0.6);
        const double a1 = p.arc1.radius * p.arc1.angle, L = pathLength(p);
        const double s = L * unit(rng);
        const int piece = s <= a1 ? 0 : (s <= a1 + p.straight ? 1 : 2);
        const Eigen::Vector3d q = pathAt(p, s);
        Eigen::Vector3d t;
        Eigen::Vector3d centreOfTurn = q;
        if (piece == 0)
        {
            t = arcTangentAt(p.arc1, s / p.arc1.radius);
            centreOfTurn = p.arc1.centre;
        }
        else if (piece == 1)
            t = p.direction;
        else
        {
            t = arcTangentAt(p.arc2, (s - a1 - p.straight) / p.arc2.radius);
            centreOfTurn = p.arc2.centre;
        }
        // mostly 1 to 10 mm; one case in four far closer, 10 nm to 1 um (still well above the
        // contact tolerance of 1 nm)
        const double mm = unit(rng) < 0.25 ? 1e-8 * std::pow(100.0, unit(rng)) : 1e-3 * (1 + 9 * unit(rng));
        const bool roof = unit(rng) < 0.35;
        const bool inside = unit(rng) < 0.5;
        const double delta = inside ? -mm : mm;
        const double radius = 3 + 57 * unit(rng);
        World w;
        if (roof)
        {
            const double ang = csc3d::pi * u(rng);
            const Eigen::Vector2d c = q.head<2>() + 0.5 * radius * unit(rng) * Eigen::Vector2d(std::cos(ang), std::sin(ang));
            w.addCylinder("roof", c, radius, q.z() - delta);  // delta < 0: roof above the point
        }
        else
        {
            Eigen::Vector2d th = t.head<2>();
            if (th.norm() < 0.2)
                continue;
            th.normalize();
            Eigen::Vector2d n(-th.y(), th.x());
            if (piece == 1 ? unit(rng) < 0.5 : n.dot((centreOfTurn - q).head<2>()) > 0)
                n = -n;
            w.addCylinder("side", q.head<2>() + (radius + delta) * n, radius, q.z() + 30);
        }
        ++cases;
        const std::string label = std::string(roof ? "roof" : "side") + " graze, delta " + std::to_string(1e3 * delta) + " mm" +
                                  ", piece " + std::to_string(piece) + ", case " + std::to_string(cases);
        if (inside)
        {
            ++mustHit;
            const PathCheckResult r = w.checkPath(p);
            ASSERT_FALSE(r.valid) << label;
            ASSERT_LE(r.firstInvalidLength, s + 1e-9) << label;
        }
        else if (!roof)
        {
            ++mustMiss;
            PathCheckResult r;
            if (piece == 0)
                r = w.checkArc(p.arc1);
            else if (piece == 2)
                r = w.checkArc(p.arc2);
            else
                r = w.checkSegment(pathAt(p, a1), pathAt(p, a1) + p.straight * p.direction);
            ASSERT_TRUE(r.valid) << label << ": reported a hit at " << r.firstInvalidLength;
        }
        agree(w, p, tally, label);
        if (HasFatalFailure())
            return;
    }
    std::printf("grazing: %d cases, %d must hit, %d pieces must miss; %d valid, %d invalid\n", cases, mustHit,
                mustMiss, tally.valid, tally.invalid);
}

TEST(RandomWorlds, DegenerateArcs)
{
    // zero-angle arcs, zero-length straights, full circles
    std::mt19937_64 rng(csc3d_test::seedFor(3));
    std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
    Tally tally;
    for (int k = 0; k < 300; ++k)
    {
        const Eigen::Vector3d v = direction(3.14 * u(rng), 0.5 * u(rng));
        const double th1 = k % 3 == 0 ? 0.0 : 2 * csc3d::pi * unit(rng) * 0.9999;
        const double th2 = k % 4 == 0 ? 0.0 : 2 * csc3d::pi * unit(rng) * 0.9999;
        const CSCPath p = makePath({0, 0, 200}, v, unitOrthogonal(v, 3 * u(rng)), 30 + 80 * unit(rng), th1,
                                   k % 5 == 0 ? 0.0 : 300 * unit(rng), 3 * u(rng), 30 + 80 * unit(rng), th2);
        World w;
        for (int i = 0; i < 4; ++i)
        {
            const Eigen::Vector3d q = pathAt(p, pathLength(p) * unit(rng));
            w.addCylinder("c" + std::to_string(i), q.head<2>() + Eigen::Vector2d(30 * u(rng), 30 * u(rng)),
                          2 + 20 * unit(rng), std::max(1.0, q.z() + 20 * u(rng)));
        }
        agree(w, p, tally, "degenerate case " + std::to_string(k));
        if (HasFatalFailure())
            return;
    }
}
