// The Dubins-airplane paths (docs/dubins-airplane.md) on random and chosen pairs: closure,
// continuity, flyability and length (DubinsAirplaneTestUtil.h), agreement with an independent
// construction from the textbook formulas of the 2D Dubins path and a numerical integration of
// the transitions, the altitude cases, and the lengths beside those of CSC paths.
#include "DubinsAirplaneTestUtil.h"
#include "TestSeed.h"
#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/DubinsAirplaneSolver.h"
#include "csc3d/core/Flyability.h"
#include "csc3d/core/PathFamily.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

using namespace csc3d;
using namespace csc3d_test;

static_assert(std::is_copy_constructible<DubinsAirplanePath>::value, "a path is a value");

TEST(DubinsAirplane, TransitionRadiusIsTheVehicles)
{
    const Vehicle v;
    EXPECT_NEAR(transitionRadius(v, 0.0, 0.5), v.rv(), 1e-9);
    EXPECT_NEAR(transitionRadius(v, -0.3, 0.2), v.rv(), 1e-9);
    EXPECT_NEAR(transitionRadius(v, 0.0, -0.5), v.rh(), 1e-9);
    EXPECT_NEAR(transitionRadius(v, 0.4, -0.5), v.rh(), 1e-9);
    // a pull-up that does not pass level flight: the normal never points straight up
    const double r = transitionRadius(v, 0.3, 0.6);
    EXPECT_LT(r, v.rv());
    EXPECT_GT(r, v.rh());
    EXPECT_NEAR(r, v.turnRadiusFromSinPsi(std::cos(0.3)), 1e-9);
}

TEST(DubinsAirplane, RandomBoxPairsHaveEveryProperty)
{
    const Vehicle v;
    std::mt19937_64 rng(csc3d_test::seedFor(20140601));
    int cases[3] = {0, 0, 0}, fallbacks = 0;
    for (int i = 0; i < 150; ++i)
    {
        const auto [a, b] = boxPair(rng, i % 2 == 0, kGmax);
        const DubinsAirplanePath p = solveDubinsAirplane(v, a, b);
        ASSERT_EQ(checkPathProperties(v, a, b, p, kGmax), 0) << "pair " << i;
        ++cases[static_cast<int>(p.altitudeCase)];
        // the independent construction gives the same length
        fallbacks += compareWithReference(v, a, b, p, kGmax, i) ? 1 : 0;
    }
    EXPECT_GT(cases[0], 100);
    EXPECT_LE(fallbacks, 3);
}

TEST(DubinsAirplane, ClimbingOnTheStraightKeepsTheHorizontalDubinsPath)
{
    // A path that climbs on the straight flies its turns at the end pitches: seen from above it
    // is the 2D Dubins path of its word between the two positions (the textbook formulas), and
    // its transitions lie on the straight segment.
    const Vehicle v;
    std::mt19937_64 rng(csc3d_test::seedFor(20140604));
    int onStraight = 0;
    for (int i = 0; i < 300; ++i)
    {
        const auto [a, b] = boxPair(rng, i % 2 == 0, kGmax);
        const DubinsAirplanePath p = solveDubinsAirplane(v, a, b);
        ASSERT_TRUE(p.ok()) << "pair " << i;
        if (!p.climbOnStraight)
            continue;
        ++onStraight;
        EXPECT_EQ(p.altitudeCase, DubinsAltitudeCase::Low);
        EXPECT_NE(p.word, DubinsWord::RLR);
        EXPECT_NE(p.word, DubinsWord::LRL);
        double horizontal = 0.0;
        bool straightSeen = false;
        for (std::size_t k = 0; k < p.pieces.size(); ++k)
        {
            const DubinsAirplanePiece &q = p.pieces[k];
            switch (q.kind)
            {
                case DubinsPieceKind::Helix:
                    horizontal += q.radius * q.turn;
                    EXPECT_NEAR(q.startPitch, straightSeen ? b.pitch() : a.pitch(), 1e-12) << "pair " << i;
                    break;
                case DubinsPieceKind::Straight:
                    horizontal += q.length * std::cos(q.startPitch);
                    straightSeen = true;
                    break;
                case DubinsPieceKind::Transition:
                    horizontal += q.radius * std::abs(std::sin(q.endPitch) - std::sin(q.startPitch));
                    // on the straight: the heading is the straight's, not turning
                    EXPECT_TRUE(k > 0 || q.startPitch == a.pitch()) << "pair " << i;
                    break;
            }
        }
        const double d2 = walkerLength(a.position.head<2>(), a.heading(), b.position.head<2>(), b.heading(), v.rh(),
                                       static_cast<int>(p.word));
        EXPECT_NEAR(horizontal, d2, 1e-7 * std::max(1.0, d2)) << "pair " << i << " " << p.wordName();
    }
    // on pairs like these the climb is usually cheapest on the straight
    EXPECT_GT(onStraight, 100) << onStraight << " of 300";
    std::printf("[ measure ] %d of 300 paths climb on the straight\n", onStraight);
}

TEST(DubinsAirplane, CloseSteepPairsHaveEveryProperty)
{
    // Horizontally close pairs with large height differences: the medium and high cases.
    const Vehicle v;
    std::mt19937_64 rng(csc3d_test::seedFor(20140602));
    std::uniform_real_distribution<double> xy(-150.0, 150.0), dz(-1500.0, 1500.0), h(-pi, pi), g(-kGmax, kGmax);
    int cases[3] = {0, 0, 0}, fallbacks = 0;
    for (int i = 0; i < 200; ++i)
    {
        const Configuration a({0, 0, 1500}, dirOf(h(rng), i % 3 == 0 ? 0.0 : g(rng)));
        const Configuration b({xy(rng), xy(rng), 1500 + dz(rng)}, dirOf(h(rng), i % 3 == 0 ? 0.0 : g(rng)));
        const DubinsAirplanePath p = solveDubinsAirplane(v, a, b);
        ASSERT_EQ(checkPathProperties(v, a, b, p, kGmax), 0) << "pair " << i;
        ++cases[static_cast<int>(p.altitudeCase)];
        fallbacks += compareWithReference(v, a, b, p, kGmax, i) ? 1 : 0;
    }
    EXPECT_GT(cases[0], 0);
    EXPECT_GT(cases[1], 0);
    EXPECT_GT(cases[2], 0);
    // the medium and high constructions reach the least length on almost every pair
    EXPECT_LE(fallbacks, 4);
    std::printf("[ measure ] cases low %d, medium %d, high %d; steep bound not reached on %d of 200\n", cases[0],
                cases[1], cases[2], fallbacks);
}

TEST(DubinsAirplane, LevelPairsAreTheTwoDimensionalDubinsPath)
{
    // Pitch 0 at both ends and dz = 0: no transition, gamma = 0, and the length is the 2D
    // Dubins length at rh (the textbook formulas).
    const Vehicle v;
    std::mt19937_64 rng(csc3d_test::seedFor(20140603));
    std::uniform_real_distribution<double> xy(0.0, 2000.0), h(-pi, pi), close(-200.0, 200.0);
    for (int i = 0; i < 200; ++i)
    {
        const Eigen::Vector3d p0(xy(rng), xy(rng), 200.0);
        const Eigen::Vector3d pf = i % 4 == 0 ? Eigen::Vector3d(p0 + Eigen::Vector3d(close(rng), close(rng), 0.0))
                                              : Eigen::Vector3d(xy(rng), xy(rng), 200.0);
        const Configuration a(p0, dirOf(h(rng), 0.0)), b(pf, dirOf(h(rng), 0.0));
        const DubinsAirplanePath p = solveDubinsAirplane(v, a, b);
        ASSERT_EQ(checkPathProperties(v, a, b, p, kGmax), 0) << "pair " << i;
        EXPECT_NEAR(p.gamma, 0.0, 1e-9);
        EXPECT_EQ(p.altitudeCase, DubinsAltitudeCase::Low);
        for (const auto &pc : p.pieces)
            EXPECT_NE(pc.kind, DubinsPieceKind::Transition);
        const double d2 = walkerShortest(p0.head<2>(), a.heading(), pf.head<2>(), b.heading(), v.rh());
        EXPECT_NEAR(p.length(), d2, 1e-7 * d2) << "pair " << i << " " << p.wordName();
    }
}

TEST(DubinsAirplane, PureClimbNeedsHelixTurns)
{
    const Vehicle v;
    for (double dz : {1500.0, -1500.0, 3000.0})
    {
        // the goal straight above (below) the start, same heading
        const Configuration a({0, 0, 1000}, {1, 0, 0}), b({0, 0, 1000 + dz}, {1, 0, 0});
        const DubinsAirplanePath p = solveDubinsAirplane(v, a, b);
        ASSERT_EQ(checkPathProperties(v, a, b, p, kGmax), 0) << dz;
        EXPECT_EQ(p.altitudeCase, DubinsAltitudeCase::High) << dz;
        EXPECT_GE(p.helixTurns, 1) << dz;
        EXPECT_EQ(p.helixTurnsAtStart, dz > 0) << dz;
        EXPECT_NEAR(std::abs(p.gamma), kGmax, 1e-12);
        EXPECT_GE(p.horizontalRadius, v.rh());
        // the helix turns flown: more than 2 pi of horizontal turn on one helix
        double maxTurn = 0.0;
        for (const auto &pc : p.pieces)
            if (pc.kind == DubinsPieceKind::Helix)
                maxTurn = std::max(maxTurn, pc.turn);
        EXPECT_GT(maxTurn, 2 * pi * p.helixTurns);
        // the shortest any path within the bound can be, given its transitions: the height
        // left after them climbed at gamma_max
        const double ref = referenceLength(v, a, b, kGmax);
        EXPECT_NEAR(p.length(), ref, 1e-6 * ref) << dz;
        // more height, more turns
        if (dz == 3000.0)
        {
            EXPECT_GE(p.helixTurns, 5);
        }
    }
}

TEST(DubinsAirplane, CasesFollowTheHeightToClimb)
{
    // The same horizontal pair with more and more height to climb: low, then medium, then
    // high, and the number of turns never decreases.
    const Vehicle v;
    const Configuration a({0, 0, 0}, {1, 0, 0});
    int last = 0, turns = 0;
    bool seen[3] = {false, false, false};
    for (double dz = 0.0; dz <= 1500.0; dz += 10.0)
    {
        const Configuration b({400, 0, dz}, {1, 0, 0});
        const DubinsAirplanePath p = solveDubinsAirplane(v, a, b);
        ASSERT_EQ(checkPathProperties(v, a, b, p, kGmax), 0) << dz;
        const int c = static_cast<int>(p.altitudeCase);
        seen[c] = true;
        EXPECT_GE(c, last) << dz;
        EXPECT_GE(p.helixTurns, turns) << dz;
        last = c;
        turns = p.helixTurns;
        if (p.altitudeCase == DubinsAltitudeCase::Medium)
        {
            EXPECT_TRUE(p.intermediateTurn || p.horizontalRadius > v.rh());
        }
        const double ref = referenceLength(v, a, b, kGmax);
        EXPECT_NEAR(p.length(), ref, 1e-6 * ref) << dz;
    }
    EXPECT_TRUE(seen[0] && seen[1] && seen[2]);
}

TEST(DubinsAirplane, MedianLengthsAgainstCSC)
{
    // Not a pass/fail comparison of the methods (the shortest CSC path may steepen beyond the
    // bound; its pitch-limited shortest is measured beside it): a measurement printed for the
    // documentation, with the one property that must hold, that all are at least the distance.
    const Vehicle v;
    const CSCSolver csc(RadiusModel::planeDependent(v)), fixedRv(RadiusModel::fixed(v.rv()));
    std::mt19937_64 rng(csc3d_test::seedFor(20140604));
    auto median = [](std::vector<double> x) {
        if (x.empty())
            return std::numeric_limits<double>::quiet_NaN();
        std::nth_element(x.begin(), x.begin() + x.size() / 2, x.end());
        return x[x.size() / 2];
    };
    for (int level = 1; level >= 0; --level)
    {
        std::vector<double> da, cs, rv, ratio, ratioRv, micros, daB, csB, ratioB;
        int cscWithin = 0, daShorter = 0, n = 0, daShorterB = 0;
        for (int i = 0; i < 500; ++i)
        {
            const auto [a, b] = boxPair(rng, level == 1, kGmax);
            const auto t0 = std::chrono::steady_clock::now();
            const DubinsAirplanePath p = solveDubinsAirplane(v, a, b);
            micros.push_back(
                std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
            const CSCPath c = csc.solveShortest(a, b), f = fixedRv.solveShortest(a, b);
            ASSERT_TRUE(p.ok());
            const double dist = (b.position - a.position).norm();
            EXPECT_GE(p.length(), dist - 1e-9);
            if (!c.ok() || !f.ok())
                continue;
            ++n;
            EXPECT_GE(c.length(), dist - 1e-9);
            da.push_back(p.length());
            cs.push_back(c.length());
            rv.push_back(f.length());
            ratio.push_back(p.length() / c.length());
            ratioRv.push_back(p.length() / f.length());
            cscWithin += withinPitch(c, kGmax) ? 1 : 0;
            daShorter += p.length() < c.length() ? 1 : 0;
            const CSCPath cb =
                csc.solveShortest(a, b, [](const CSCPath &q) { return withinPitch(q, kGmax); });
            if (cb.ok())
            {
                EXPECT_GE(cb.length(), dist - 1e-9);
                daB.push_back(p.length());
                csB.push_back(cb.length());
                ratioB.push_back(p.length() / cb.length());
                daShorterB += p.length() < cb.length() ? 1 : 0;
            }
        }
        std::printf("[ measure ] %s pitches, %d pairs: median length Dubins airplane %.1f m, CSC %.1f m, CSC fixed "
                    "rv %.1f m; median ratio to CSC %.4f, to fixed rv %.4f; Dubins airplane shorter than CSC on %d; "
                    "CSC within the pitch bound on %d; median solve %.0f us\n",
                    level ? "level" : "random", n, median(da), median(cs), median(rv), median(ratio),
                    median(ratioRv), daShorter, cscWithin, median(micros));
        std::printf("[ measure ] %s pitches, %zu pairs with a CSC path within the pitch bound: median length "
                    "Dubins airplane %.1f m, pitch-limited CSC %.1f m, median ratio %.4f; Dubins airplane shorter on "
                    "%d\n",
                    level ? "level" : "random", csB.size(), median(daB), median(csB), median(ratioB), daShorterB);
    }
}

// The path from a point of a path to its goal is the rest of the path, and the path from its
// start to a point the part before it, on every piece. On a turn that pair has an isolated root
// at the path's own flight-path angle, the pitch of that end, which the solver tries as a root.
TEST(DubinsAirplane, TheRestOfAPathIsItsTail)
{
    const Vehicle v;
    std::mt19937_64 rng(csc3d_test::seedFor(20141215));
    int count = 0, worseTail = 0, worsePrefix = 0;
    for (int i = 0; i < 120; ++i)
    {
        const auto [a, b] = boxPair(rng, i % 2 == 0, kGmax);
        const DubinsAirplanePath p = solveDubinsAirplane(v, a, b);
        ASSERT_TRUE(p.ok()) << "pair " << i;
        const double L = p.length();
        for (double t : {0.03, 0.25, 0.5, 0.75, 0.97})
        {
            const PathPoint m = p.sample(t * L);
            const Configuration c(m.position, m.tangent);
            const DubinsAirplanePath tail = solveDubinsAirplane(v, c, b), prefix = solveDubinsAirplane(v, a, c);
            ++count;
            worseTail += tail.ok() && tail.length() <= (1.0 - t) * L + 1e-6 * L ? 0 : 1;
            worsePrefix += prefix.ok() && prefix.length() <= t * L + 1e-6 * L ? 0 : 1;
        }
    }
    EXPECT_LE(worseTail, count / 200) << worseTail << " of " << count;
    EXPECT_LE(worsePrefix, count / 200) << worsePrefix << " of " << count;
}
