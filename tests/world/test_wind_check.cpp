// The check of a path's ground image in wind (World::checkPath(const WindPath &)): calm air is the
// air path's check, dense sampling of the ground path agrees with it within its tolerance, a
// crosswind carries a straight path into a building and away from one, the bound on its work,
// and its cost in a city.
//
// The dense sampling (every 5 cm of air arc length, with its own point-in-cylinder test,
// WorldTestUtil.h) is the independent method. What it proves:
//  (A) a sample inside an obstacle (closed, not grown), below the floor or out of the bounds by
//      more than 1e-7 m is a ground point that collides, so the check must call the path invalid
//      no later than that sample;
//  (B) the check claims its reported ground point g(s) lies in what it hit grown by
//      2 kWindChordTolerance (and kTolerance): that point is tested on its own, so a report with
//      g(s) clear of everything by more than 2 kWindChordTolerance would be a false alarm beyond
//      the tolerance. Such cases are counted, with the grid samples as well, and must be none.
#include "TestSeed.h"
#include "WorldTestUtil.h"
#include "csc3d/core/Bounds.h"
#include "csc3d/core/RadiusModel.h"
#include "csc3d/core/Units.h"
#include "csc3d/core/Vehicle.h"
#include "csc3d/core/Wind.h"
#include "csc3d/world/World.h"

#include <gtest/gtest.h>
#include <chrono>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

using namespace csc3d;
using namespace csc3d_world_test;

namespace
{
    constexpr double kTol = World::kWindChordTolerance;
    /** Air arc length between two dense samples. */
    constexpr double kDenseStep = 0.05;

    const Vehicle &vehicle()
    {
        static const Vehicle v;
        return v;
    }

    const RadiusModel &model()
    {
        static const RadiusModel m = RadiusModel::planeDependent(vehicle());
        return m;
    }

    /** A pair from near \e centre: the goal 150 to 600 m away, pitches within 0.15 rad. */
    std::pair<Configuration, Configuration> randomPair(std::mt19937_64 &rng, const Eigen::Vector3d &centre,
                                                       double spread)
    {
        std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
        const Eigen::Vector3d p0 = centre + spread * Eigen::Vector3d(u(rng), u(rng), 0.1 * u(rng));
        const Eigen::Vector3d p1 = p0 + (150 + 450 * unit(rng)) * direction(pi * u(rng), 0.1 * u(rng));
        return {Configuration(p0, direction(pi * u(rng), 0.15 * u(rng))),
                Configuration(p1, direction(pi * u(rng), 0.15 * u(rng)))};
    }

    /** A wind of up to \e ratio of the airspeed, mostly horizontal (a vertical part of up to a
        fifth of it). */
    Eigen::Vector3d randomWind(std::mt19937_64 &rng, double ratio)
    {
        std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
        const double a = pi * u(rng);
        return ratio * unit(rng) * vehicle().airspeed() *
               Eigen::Vector3d(std::cos(a), std::sin(a), 0.2 * u(rng)).normalized();
    }

    void expectSame(const PathCheckResult &a, const PathCheckResult &b, const std::string &label)
    {
        EXPECT_EQ(a.valid, b.valid) << label;
        EXPECT_EQ(a.firstInvalidLength, b.firstInvalidLength) << label;
        EXPECT_EQ(a.piece, b.piece) << label;
        EXPECT_EQ(a.hit, b.hit) << label;
        EXPECT_EQ(a.obstacle, b.obstacle) << label;
    }

    /** Whether \e p is within \e g of what \e r says was hit: in the obstacle grown by g, or
        less than g above the floor, or within g of leaving the bounds. */
    bool nearWhatWasHit(const World &w, const PathCheckResult &r, const Eigen::Vector3d &p, double g)
    {
        switch (r.hit)
        {
            case HitKind::Obstacle:
                return insideCylinder(w.obstacles()[static_cast<std::size_t>(r.obstacle)], p, g);
            case HitKind::Ground:
            case HitKind::MinAltitude:
                return p.z() < std::max(0.0, w.minAltitude()) + g;
            case HitKind::Bounds:
                for (int k = 0; k < 3; ++k)
                    if (p[k] < w.boundsMin()[k] + g || p[k] > w.boundsMax()[k] - g)
                        return true;
                return false;
            default:
                return false;
        }
    }

    /** The chords the check takes, counted afresh from the pieces: an arc of length l and
        curvature k takes ceil(l sqrt(k / (8 tol))), a straight piece one. */
    double chordsOf(const FlyablePath &p)
    {
        auto chords = [](double l, double k) {
            return l > 0.0 ? (k > 0.0 ? std::max(1.0, std::ceil(l * std::sqrt(k / (8 * kTol)))) : 1.0) : 0.0;
        };
        if (p.family == PathFamily::DubinsAirplane)
        {
            double n = 0.0;
            for (const DubinsAirplanePiece &q : p.dubinsAirplane.pieces)
                n += chords(q.length, q.curvature());
            return n;
        }
        return chords(p.csc.arc1.length(), 1.0 / p.csc.r1()) + chords(p.csc.straight, 0.0) +
               chords(p.csc.arc2.length(), 1.0 / p.csc.r2());
    }
}  // namespace

TEST(WindCheck, CalmWindIsTheAirPathCheck)
{
    std::mt19937_64 rng(csc3d_test::seedFor(71));
    std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
    World w;
    w.setMinAltitude(20);
    w.setBounds({-900, -900, 0}, {900, 900, 400});
    for (int i = 0; i < 80; ++i)
        w.addBuilding("b" + std::to_string(i), {600 * u(rng), 600 * u(rng)}, 15 + 35 * unit(rng),
                      20 + 200 * unit(rng), 5 * unit(rng));
    int valid = 0, invalid = 0;
    for (int k = 0; k < 200; ++k)
    {
        const auto pair = randomPair(rng, {0, 0, 130}, 400);
        const PathFamily family = k % 2 == 0 ? PathFamily::CSC : PathFamily::DubinsAirplane;
        const WindPath p = solveFlyableInWind(vehicle(), model(), pair.first, pair.second, family,
                                              Eigen::Vector3d::Zero());
        const PathCheckResult r = w.checkPath(p);
        expectSame(r, w.checkPath(p.air), "pair " + std::to_string(k));
        (r.valid ? valid : invalid) += 1;
    }
    std::printf("calm wind: %d valid, %d invalid, each the air path's check\n", valid, invalid);
    EXPECT_GT(valid, 20);
    EXPECT_GT(invalid, 20);
}

namespace
{
    /** A random world round the ground path of \e p: a floor and bounds at times, obstacles
        near random points of the path, and one case in three a cylinder whose side grazes the
        path at grazeAt, within three tolerances inside or out (-1 when none). */
    struct GrazeWorld
    {
        World world;
        double grazeAt{-1.0};
        bool grazeInside{false};
    };

    GrazeWorld worldAlong(std::mt19937_64 &rng, const WindPath &p, const Eigen::Vector3d &start)
    {
        std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
        const double L = p.airLength();
        auto ground = [&](double s) { return p.sample(s).position; };
            World w;
            if (unit(rng) < 0.3)
                w.setMinAltitude(40 + 40 * unit(rng));
            if (unit(rng) < 0.3)
            {
                const Eigen::Vector3d c = start;
                w.setBounds(c - Eigen::Vector3d(300 + 500 * unit(rng), 300 + 500 * unit(rng), 120),
                            c + Eigen::Vector3d(300 + 500 * unit(rng), 300 + 500 * unit(rng), 60 + 100 * unit(rng)));
            }
            const int n = 1 + static_cast<int>(6 * unit(rng));
            for (int i = 0; i < n; ++i)
            {
                // most near a random point of the ground path, so that many paths collide
                const Eigen::Vector3d q = ground(L * unit(rng));
                const double radius = 3 + 50 * unit(rng);
                const double off = unit(rng) < 0.4 ? radius + 20 * u(rng) : radius + 300 * unit(rng);
                const double a = pi * u(rng);
                const Eigen::Vector2d c = q.head<2>() + off * Eigen::Vector2d(std::cos(a), std::sin(a));
                const double height = std::max(1.0, q.z() + 40 * u(rng));
                if (unit(rng) < 0.5)
                    w.addBuilding("b" + std::to_string(i), c, radius * std::sqrt(2.0), height, 5 * unit(rng));
                else
                    w.addCylinder("c" + std::to_string(i), c, radius, height);
            }
            // one case in three: a cylinder whose side grazes the ground path at s, within three
            // tolerances inside or out, on the outer side of its turn
            double grazeAt = -1.0;
            bool grazeInside = false;
            if (unit(rng) < 0.35)
            {
                grazeAt = L * unit(rng);
                const Eigen::Vector3d g = ground(grazeAt), v = p.groundVelocity(grazeAt);
                const double e = 1e-2;
                const Eigen::Vector3d bend = ground(std::min(L, grazeAt + e)) - 2 * g + ground(std::max(0.0, grazeAt - e));
                Eigen::Vector2d normal(-v.y(), v.x());
                if (normal.norm() > 0.2 * v.norm())
                {
                    normal.normalize();
                    if (normal.dot(bend.head<2>()) > 0)
                        normal = -normal;
                    const double d = kTol * (6 * unit(rng) - 3), radius = 3 + 40 * unit(rng);
                    w.addCylinder("graze", g.head<2>() + (radius + d) * normal, radius, g.z() + 30);
                    grazeInside = d < 0;
                }
                else
                    grazeAt = -1.0;
            }
        return {std::move(w), grazeAt, grazeInside};
    }
}  // namespace

TEST(WindCheck, AgreesWithDenseSampling)
{
    std::mt19937_64 rng(csc3d_test::seedFor(72));
    std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
    int cases = 0, unsolved = 0, valid = 0, invalid = 0, sampledInvalid = 0, grazes = 0, grazesInside = 0;
    int invalidClearOfTheWorld = 0, beyondTolerance = 0;
    double worstExcess = 0.0;
    while (cases < 250)
    {
        const auto pair = randomPair(rng, {0, 0, 120}, 100);
        const PathFamily family = unsolved % 2 == cases % 2 ? PathFamily::CSC : PathFamily::DubinsAirplane;
        const WindPath p =
            solveFlyableInWind(vehicle(), model(), pair.first, pair.second, family, randomWind(rng, 0.6));
        if (!p.ok())
        {
            ++unsolved;
            continue;
        }
        const std::string label = "case " + std::to_string(cases) + " (" + pathFamilyName(family) + ", wind " +
                                  std::to_string(p.wind.norm()) + " m/s)";
        ++cases;
        const double L = p.airLength();
        auto ground = [&](double s) { return p.sample(s).position; };
        const GrazeWorld gw = worldAlong(rng, p, pair.first.position);
        const World &w = gw.world;
        const double grazeAt = gw.grazeAt;
        const bool grazeInside = gw.grazeInside;
        if (gw.grazeAt >= 0.0)
        {
            ++grazes;
            grazesInside += grazeInside ? 1 : 0;
        }
        const PathCheckResult r = w.checkPath(p);
        (r.valid ? valid : invalid) += 1;
        // (A)
        const BruteResult b = bruteCheckAlong(w, L, ground, kDenseStep, 0.0, 1e-7);
        if (!b.valid)
        {
            ++sampledInvalid;
            ASSERT_FALSE(r.valid) << label << ": the ground point at s = " << b.first << " is in " << b.what
                                  << " but the path was called free";
            ASSERT_LE(r.firstInvalidLength, b.first + 1e-9) << label << ": " << b.what;
        }
        if (grazeInside)
        {
            ASSERT_FALSE(r.valid) << label << ": grazes the side from inside at s = " << grazeAt;
            ASSERT_LE(r.firstInvalidLength, grazeAt + 1e-9) << label;
        }
        if (r.valid)
            continue;
        // (B)
        const double s = r.firstInvalidLength;
        ASSERT_GE(s, 0.0) << label;
        ASSERT_LE(s, L) << label;
        const Eigen::Vector3d q = ground(s);
        const double g = 2 * kTol + 1e-6;
        ASSERT_TRUE(nearWhatWasHit(w, r, q, g))
            << label << ": reported " << w.hitName(r.hit, r.obstacle) << " at s = " << s
            << " but its ground point is clear by 2 tolerances";
        // the grid and the reported point clear by more than 2 tol: a false alarm beyond the tolerance
        if (bruteCheckAlong(w, L, ground, kDenseStep, g, -g).valid && bruteWhat(w, q, g, -g).empty())
            ++beyondTolerance;
        if (b.valid && bruteWhat(w, q, World::kTolerance, 1e-7).empty())
        {
            // the check was conservative here: how far outside the real obstacle is its point?
            ++invalidClearOfTheWorld;
            if (r.hit == HitKind::Obstacle)
            {
                const Obstacle &o = w.obstacles()[static_cast<std::size_t>(r.obstacle)];
                const double rho = std::hypot(q.x() - o.centre.x(), q.y() - o.centre.y());
                worstExcess = std::max(worstExcess, std::max({rho - o.radius, -q.z(), q.z() - o.height}));
            }
        }
    }
    std::printf("wind, dense sampling: %d paths (%d not solved), %d valid, %d invalid (%d caught by sampling too); "
                "%d grazes (%d inside); %d invalid with the reported point clear of the world, at most %.3g mm "
                "outside; %d beyond 2 tolerances\n",
                cases, unsolved, valid, invalid, sampledInvalid, grazes, grazesInside, invalidClearOfTheWorld,
                1e3 * worstExcess, beyondTolerance);
    EXPECT_EQ(beyondTolerance, 0);
    EXPECT_LE(worstExcess, 2 * kTol + 1e-6);
    EXPECT_GT(valid, cases / 5);
    EXPECT_GT(invalid, cases / 5);
}

TEST(WindCheck, CrosswindCarriesAStraightPathIntoABuildingAndAwayFromOne)
{
    // Straight ahead along x in a crosswind of 5 m/s from the south: the ground path is the x
    // axis, flown at sqrt(15^2 - 5^2) m/s, and the air path crabs into the wind, to (600, -5 T)
    // with T = 600 / sqrt(200) s.
    const Eigen::Vector3d wind(0, 5, 0);
    const Configuration start(Eigen::Vector3d(0, 0, 100), Eigen::Vector3d::UnitX());
    const Configuration goal(Eigen::Vector3d(600, 0, 100), Eigen::Vector3d::UnitX());
    const double groundSpeed = std::sqrt(200.0), T = 600 / groundSpeed;
    for (PathFamily family : {PathFamily::CSC, PathFamily::DubinsAirplane})
    {
        const std::string name = pathFamilyName(family);
        const WindPath p = solveFlyableInWind(vehicle(), model(), start, goal, family, wind);
        ASSERT_TRUE(p.ok()) << name;
        ASSERT_NEAR(p.time(), T, 1e-6) << name;
        ASSERT_NEAR(p.air.goal().position.y(), -5 * T, 1e-6) << name;
        // a building on the ground path, 19.1 m in radius with its margin: the air path passes
        // it 106 m upwind, the ground path enters it at x = 300 - 19.14
        {
            World w;
            w.addBuilding("on the track", {300, 0}, 20, 200, 5);
            const double radius = w.obstacles()[0].radius;
            EXPECT_TRUE(w.checkPath(p.air).valid) << name;
            const PathCheckResult r = w.checkPath(p);
            ASSERT_FALSE(r.valid) << name;
            EXPECT_EQ(r.hit, HitKind::Obstacle) << name;
            EXPECT_EQ(r.obstacle, 0) << name;
            // an air arc length: the ground point at s is s sqrt(200) / 15 along x
            EXPECT_NEAR(r.firstInvalidLength, (300 - radius) * 15 / groundSpeed, 1e-6) << name;
            EXPECT_NEAR(p.sample(r.firstInvalidLength).position.x(), 300 - radius, 1e-6) << name;
        }
        // a building where the air path is halfway: only the air path hits it
        {
            const Eigen::Vector3d mid = p.air.sample(0.5 * p.airLength()).position;
            World w;
            w.addBuilding("upwind", mid.head<2>(), 20, 200, 5);
            EXPECT_FALSE(w.checkPath(p.air).valid) << name;
            EXPECT_TRUE(w.checkPath(p).valid) << name;
        }
    }
}

TEST(WindCheck, TrochoidTurnGrazedWithinTheTolerance)
{
    // The ground image of a helix turn in wind is a trochoid: a cylinder placed beside its point
    // of the turn, outside by 2.5 tolerances, is missed; inside by a hundredth of one it is hit.
    const Eigen::Vector3d wind(6, 2, 0);
    const Configuration start(Eigen::Vector3d(0, 0, 100), Eigen::Vector3d::UnitX());
    const Configuration goal(Eigen::Vector3d(-150, 120, 100), -Eigen::Vector3d::UnitX());
    for (PathFamily family : {PathFamily::CSC, PathFamily::DubinsAirplane})
    {
        const std::string name = pathFamilyName(family);
        const WindPath p = solveFlyableInWind(vehicle(), model(), start, goal, family, wind);
        ASSERT_TRUE(p.ok()) << name;
        // halfway along the first turn (a helix, level, for the Dubins-airplane path)
        const bool csc = p.air.family == PathFamily::CSC;
        ASSERT_TRUE(csc || p.air.dubinsAirplane.pieces[0].kind == DubinsPieceKind::Helix) << name;
        const double s = 0.5 * (csc ? p.air.csc.arc1.length() : p.air.dubinsAirplane.pieces[0].length);
        ASSERT_GT(s, 10.0) << name;
        const Eigen::Vector3d g = p.sample(s).position, v = p.groundVelocity(s);
        const Eigen::Vector3d bend = p.sample(s + 0.01).position - 2 * g + p.sample(s - 0.01).position;
        Eigen::Vector2d out = Eigen::Vector2d(-v.y(), v.x()).normalized();
        if (out.dot(bend.head<2>()) > 0)
            out = -out;
        for (double d : {2.5 * kTol, -0.01 * kTol})
        {
            World w;
            w.addCylinder("beside", g.head<2>() + (10 + d) * out, 10, 200);
            const PathCheckResult r = w.checkPath(p);
            EXPECT_EQ(r.valid, d > 0) << name << ", " << d << " m outside";
            if (!r.valid)
            {
                EXPECT_NEAR(r.firstInvalidLength, s, 0.1) << name;
            }
        }
    }
}

TEST(WindCheck, BoundsItsWorkAndRefusesBrokenPaths)
{
    WindPath p;
    p.wind = Eigen::Vector3d(3, 0, 0);
    p.airspeed = 15;
    World w;
    EXPECT_EQ(w.checkPath(p).hit, HitKind::UnsolvedPath);  // not solved
    // an arc of radius 1e12 m and 1 rad: sqrt(1e12 / 8e-3) chords, above the bound
    p.air = makePath({0, 0, 100}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 1e12, 1.0, 10.0, 0.0, 50.0,
                     1.0);
    p.status = WindStatus::Solved;
    try
    {
        w.checkPath(p);
        ADD_FAILURE() << "no bound on the chords";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_NE(std::string(e.what()).find("PathBounds::maxCheckedSamples"), std::string::npos) << e.what();
    }
    p.air = makePath({0, 0, 100}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 50.0, 1.0, 10.0, 0.0, 50.0,
                     1.0);
    EXPECT_TRUE(w.checkPath(p).valid);
    WindPath bad = p;
    bad.wind.x() = std::nan("");
    EXPECT_EQ(w.checkPath(bad).hit, HitKind::NonFinitePath);
    bad = p;
    bad.airspeed = 0.0;
    EXPECT_EQ(w.checkPath(bad).hit, HitKind::NonFinitePath);
    bad = p;
    bad.air.csc.arc2.radius = std::numeric_limits<double>::infinity();
    EXPECT_EQ(w.checkPath(bad).hit, HitKind::NonFinitePath);
}

TEST(WindCheck, CostInACity)
{
    // 500 buildings in 2 km square; pairs in a wind of up to 0.4 of the airspeed. Prints the
    // time per path against the air path's exact check and the chords per metre.
    std::mt19937_64 rng(csc3d_test::seedFor(73));
    std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
    World w;
    w.setMinAltitude(20);
    w.setBounds({-2000, -2000, 0}, {2000, 2000, 1500});
    for (int i = 0; i < 500; ++i)
        w.addBuilding("b" + std::to_string(i), {1000 * u(rng), 1000 * u(rng)}, 15 + 35 * unit(rng),
                      20 + 230 * unit(rng), 5);
    std::vector<WindPath> paths;
    double chords = 0.0, length = 0.0, arcChords = 0.0, arcLength = 0.0;
    while (paths.size() < 100)
    {
        const auto pair = randomPair(rng, {0, 0, 200}, 800);
        const PathFamily family = paths.size() % 2 == 0 ? PathFamily::CSC : PathFamily::DubinsAirplane;
        WindPath p = solveFlyableInWind(vehicle(), model(), pair.first, pair.second, family, randomWind(rng, 0.4));
        if (!p.ok())
            continue;
        chords += chordsOf(p.air);
        length += p.airLength();
        if (family == PathFamily::CSC)
        {
            arcChords += chordsOf(p.air) - (p.air.csc.straight > 0 ? 1 : 0);
            arcLength += p.air.csc.arc1.length() + p.air.csc.arc2.length();
        }
        paths.push_back(std::move(p));
    }
    auto time = [&](auto check) {
        int valid = 0;
        const auto t0 = std::chrono::steady_clock::now();
        for (int round = 0; round < 3; ++round)
            for (const WindPath &p : paths)
                valid += check(p) ? 1 : 0;
        const double us = 1e6 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() /
                          (3.0 * static_cast<double>(paths.size()));
        return std::make_pair(us, valid / 3);
    };
    const auto wind = time([&](const WindPath &p) { return w.checkPath(p).valid; });
    const auto air = time([&](const WindPath &p) { return w.checkPath(p.air).valid; });
    std::printf("500 buildings: %.1f us per path in wind (%d valid), %.1f us per air path (%d valid); %.2f chords a "
                "metre of path, %.2f a metre of CSC arc (mean path %.0f m)\n",
                wind.first, wind.second, air.first, air.second, chords / length, arcChords / arcLength,
                length / static_cast<double>(paths.size()));
    RecordProperty("us_per_path_in_wind", std::to_string(wind.first));
    // at most 1 / sqrt(8 tol r) a metre of arc, r >= rh, and the rounding up of each arc
    EXPECT_LE(arcChords / arcLength, 1.0 / std::sqrt(8 * kTol * model().minRadius()) + 0.1);
#ifdef NDEBUG
    EXPECT_LT(wind.first, 2000.0);
#endif
}
