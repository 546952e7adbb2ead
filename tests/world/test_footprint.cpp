// Footprints covered by circles (csc3d/world/Footprint.h): on convex, concave, thin and L-shaped
// footprints every point of the footprint (a grid inside, found by a ray-casting test written
// here, and the boundary every centimetre) lies in a covering circle; the circles of a long
// footprint keep within the tolerance of its width; straight flights clear of the cylinders are
// clear of the footprints' prisms by a dense walk; bad rings are named.
#include "csc3d/world/Footprint.h"
#include "csc3d/world/World.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace
{
    using csc3d::CoverCircle;
    using Ring = std::vector<Eigen::Vector2d>;

    Ring closed(Ring r)
    {
        r.push_back(r.front());
        return r;
    }

    /** Ray casting: whether \e p is inside the closed ring \e r. */
    bool inside(const Ring &r, const Eigen::Vector2d &p)
    {
        bool in = false;
        for (std::size_t i = 0; i + 1 < r.size(); ++i)
        {
            const Eigen::Vector2d &a = r[i], &b = r[i + 1];
            if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
                in = !in;
        }
        return in;
    }

    bool covered(const std::vector<CoverCircle> &cs, const Eigen::Vector2d &p)
    {
        for (const CoverCircle &c : cs)
            if ((p - c.centre).norm() <= c.radius)
                return true;
        return false;
    }

    struct Shape
    {
        const char *name;
        Ring ring;
    };

    std::vector<Shape> shapes()
    {
        std::vector<Shape> out;
        Ring hexagon;
        for (int k = 0; k < 6; ++k)
            hexagon.emplace_back(100.0 + 30.0 * std::cos(k * M_PI / 3.0), -40.0 + 30.0 * std::sin(k * M_PI / 3.0));
        out.push_back({"convex hexagon", closed(hexagon)});
        out.push_back({"concave U", closed({{0, 0}, {60, 0}, {60, 50}, {45, 50}, {45, 12}, {15, 12}, {15, 50}, {0, 50}})});
        out.push_back({"thin slab", closed({{0, 0}, {100, 0}, {100, 1}, {0, 1}})});
        out.push_back({"rotated thin slab", closed({{0, 0}, {70.7, 70.7}, {70.0, 71.4}, {-0.7, 0.7}})});
        out.push_back({"L", closed({{0, 0}, {80, 0}, {80, 15}, {15, 15}, {15, 60}, {0, 60}})});
        return out;
    }
}  // namespace

TEST(Footprint, CoversEveryPointOfTheFootprint)
{
    for (const Shape &s : shapes())
        for (double tol : {1.0, 5.0, std::numeric_limits<double>::infinity()})
        {
            SCOPED_TRACE(std::string(s.name) + ", tolerance " + std::to_string(tol));
            ASSERT_EQ(csc3d::checkRing(s.ring), csc3d::RingProblem::None);
            const std::vector<CoverCircle> cs = csc3d::coverFootprint(s.ring, tol);
            ASSERT_FALSE(cs.empty());
            Eigen::Vector2d lo = s.ring[0], hi = s.ring[0];
            for (const Eigen::Vector2d &p : s.ring)
            {
                lo = lo.cwiseMin(p);
                hi = hi.cwiseMax(p);
            }
            int insidePoints = 0;
            for (double x = lo.x(); x <= hi.x(); x += 0.25)
                for (double y = lo.y(); y <= hi.y(); y += 0.25)
                    if (inside(s.ring, {x, y}))
                    {
                        ++insidePoints;
                        ASSERT_TRUE(covered(cs, {x, y})) << "(" << x << ", " << y << ")";
                    }
            EXPECT_GT(insidePoints, 50);
            for (std::size_t i = 0; i + 1 < s.ring.size(); ++i)
            {
                const Eigen::Vector2d a = s.ring[i], b = s.ring[i + 1];
                const int n = static_cast<int>(std::ceil((b - a).norm() / 0.01));
                for (int k = 0; k <= n; ++k)
                    ASSERT_TRUE(covered(cs, a + (b - a) * (static_cast<double>(k) / n))) << "edge " << i;
            }
        }
}

// A long thin footprint is not one huge disc: its circles keep within the tolerance of its width
// (half of 1 m plus the tolerance), where one circle would be 50 m wide in radius.
TEST(Footprint, ALongFootprintIsCutIntoCirclesWithinTheTolerance)
{
    for (const Shape &s : shapes())
    {
        if (std::string(s.name).find("thin") == std::string::npos)
            continue;
        for (double tol : {0.5, 2.0, 5.0})
        {
            const std::vector<CoverCircle> cs = csc3d::coverFootprint(s.ring, tol);
            EXPECT_GT(cs.size(), 3u) << s.name;
            for (const CoverCircle &c : cs)
                EXPECT_LE(c.radius, 0.5 * 1.0 + tol + 1e-6) << s.name << " tolerance " << tol;
        }
        EXPECT_NEAR(csc3d::coverFootprint(s.ring, std::numeric_limits<double>::infinity()).front().radius, 50.0, 0.1);
    }
}

// The cylinders of the covers in a world: straight flights the world's exact check finds clear
// pass no point (every 5 cm) inside a footprint's prism, and some pass close by.
TEST(Footprint, AFlightClearOfTheCylindersIsClearOfTheFootprints)
{
    csc3d::World world;
    std::vector<std::pair<Ring, double>> prisms;
    int index = 0;
    for (const Shape &s : shapes())
    {
        const double height = 40.0 + 10.0 * index;
        for (const CoverCircle &c : csc3d::coverFootprint(s.ring, 3.0))
            world.addCylinder(std::string(s.name) + std::to_string(index++), c.centre, c.radius, height);
        prisms.emplace_back(s.ring, height);
    }
    std::mt19937_64 rng(77);
    std::uniform_real_distribution<double> xy(-20.0, 150.0), z(0.0, 100.0);
    int clear = 0;
    for (int i = 0; i < 3000; ++i)
    {
        const Eigen::Vector3d a(xy(rng), xy(rng), z(rng)), b(xy(rng), xy(rng), z(rng));
        if (!world.checkSegment(a, b).valid)
            continue;
        ++clear;
        const int n = static_cast<int>(std::ceil((b - a).norm() / 0.05));
        for (int k = 0; k <= n; ++k)
        {
            const Eigen::Vector3d p = a + (b - a) * (static_cast<double>(k) / n);
            for (const auto &[ring, height] : prisms)
                ASSERT_FALSE(p.z() <= height && inside(ring, p.head<2>())) << "flight " << i;
        }
    }
    EXPECT_GT(clear, 300);
}

TEST(Footprint, BadRingsAreNamed)
{
    using csc3d::RingProblem;
    EXPECT_EQ(csc3d::checkRing({{0, 0}, {1, 0}, {0, 0}}), RingProblem::TooFewPoints);
    EXPECT_EQ(csc3d::checkRing({{0, 0}, {1, 0}, {1, 1}, {0, 1}}), RingProblem::NotClosed);
    EXPECT_EQ(csc3d::checkRing(closed({{0, 0}, {1, 1}, {1, 0}, {0, 1}})), RingProblem::SelfIntersecting);
    EXPECT_EQ(csc3d::checkRing(closed({{0, 0}, {1, 0}, {2, 0}})), RingProblem::SelfIntersecting);
    EXPECT_EQ(csc3d::checkRing(closed({{0, 0}, {1, 0}, {1, std::nan("")}})), RingProblem::NotFinite);
    Ring big;
    for (std::size_t k = 0; k <= csc3d::FootprintLimits::maxRingPoints; ++k)
        big.emplace_back(std::cos(k * 1e-3), std::sin(k * 1e-3));
    EXPECT_EQ(csc3d::checkRing(closed(big)), RingProblem::TooManyPoints);
    EXPECT_STREQ(csc3d::ringProblemName(RingProblem::SelfIntersecting), "self-intersecting");
}
