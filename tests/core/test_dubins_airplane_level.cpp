// The low case of pairs with level ends, solved on the pieces where its height balance is
// monotone (docs/dubins-airplane.md section 3, "Level ends"), against the scan that solves every
// other pair: the same path or a shorter one the scan's spacing missed, never a longer one; and
// every path with the properties of a solved path.
#include "DubinsAirplaneTestUtil.h"
#include "TestSeed.h"
#include "csc3d/core/DubinsAirplaneSolver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <utility>

using namespace csc3d;
using namespace csc3d_test;

namespace
{
    /** Pair \e i of a set of level pairs a few turns to a few kilometres apart, some at one height,
        some climbing steeply enough for the medium and high cases. */
    std::pair<Configuration, Configuration> levelPair(std::mt19937_64 &rng, int i)
    {
        const double span = i % 4 == 0 ? 60.0 : i % 4 == 1 ? 300.0 : 2000.0;
        const double climb = i % 3 == 0 ? 0.0 : i % 3 == 1 ? 0.3 * span : 1.5 * span;
        std::uniform_real_distribution<double> xy(0.0, span), h(-pi, pi), z(-climb, climb);
        const Eigen::Vector3d p0(xy(rng), xy(rng), 0.0), pf(xy(rng), xy(rng), i % 7 == 0 ? 0.0 : z(rng));
        return {Configuration(p0, dirOf(h(rng), 0.0)), Configuration(pf, dirOf(h(rng), 0.0))};
    }

    /** The level solver against the scan (DubinsAirplaneOptions::scanLevelEnds) on \e n pairs
        that \e draw (rng, i) makes: every pair the same answer (a path or none), no path
        longer, every tenth path with the properties of a solved path. Counts the pairs on
        which it is the same or shorter, and its paths of which \e counted holds. */
    struct AgainstTheScan
    {
        int same{0}, shorter{0}, counted{0};
    };

    template <class Draw, class Counted>
    void compareWithTheScan(std::uint64_t seed, int n, const Draw &draw, const Counted &counted, AgainstTheScan &out)
    {
        const Vehicle v;
        std::mt19937_64 rng(csc3d_test::seedFor(seed));
        DubinsAirplaneOptions scan;
        scan.scanLevelEnds = true;
        for (int i = 0; i < n; ++i)
        {
            const auto [a, b] = draw(rng, i);
            const DubinsAirplanePath p = solveDubinsAirplane(v, a, b), q = solveDubinsAirplane(v, a, b, scan);
            ASSERT_EQ(p.ok(), q.ok()) << "pair " << i;
            if (!p.ok())
                continue;
            const double tol = 1e-9 * std::max(1.0, q.length());
            ASSERT_LE(p.length(), q.length() + tol) << "pair " << i << ": " << p.wordName() << " against the scan's "
                                                    << q.wordName();
            (p.length() < q.length() - tol ? out.shorter : out.same) += 1;
            out.counted += counted(p) ? 1 : 0;
            if (i % 10 == 0)
            {
                ASSERT_EQ(checkPathProperties(v, a, b, p, kGmax), 0) << "pair " << i;
            }
        }
    }
}  // namespace

TEST(DubinsAirplaneLevel, PiecesGiveTheScansPathOrAShorterOne)
{
    const int n = 3000;
    AgainstTheScan c;
    compareWithTheScan(20261225, n, levelPair, [](const DubinsAirplanePath &) { return false; }, c);
    // the scan misses a root now and then; the pieces find them
    EXPECT_GE(c.same, n * 97 / 100);
    EXPECT_LE(c.shorter, n * 3 / 100);
}

TEST(DubinsAirplaneLevel, BoundsRuleOutNoShorterPathOfTheScan)
{
    // Every word, piece, three-turn bracket and steep case the bounds of section 3 skip: none of
    // them held a path shorter than the one kept, and none the only path. On level pairs of the
    // benchmark's box (boxPair()), where the climb on the straight nearly always wins and the
    // bounds rule most whole paths and three-turn words out.
    const int n = 3000;
    AgainstTheScan c;
    compareWithTheScan(
        20261227, n, [](std::mt19937_64 &rng, int) { return boxPair(rng, true, kGmax); },
        [](const DubinsAirplanePath &p) { return !p.climbOnStraight; }, c);
    EXPECT_LE(c.shorter, n / 100);
    // the set holds whole paths that win, so the bounds were put to the test where they fail
    EXPECT_GE(c.counted, n / 200);
}

TEST(DubinsAirplaneLevel, PiecesAgreeWithTheIndependentConstruction)
{
    const Vehicle v;
    std::mt19937_64 rng(csc3d_test::seedFor(20261226));
    int fallbacks = 0;
    for (int i = 0; i < 150; ++i)
    {
        const auto [a, b] = boxPair(rng, true, kGmax);
        const DubinsAirplanePath p = solveDubinsAirplane(v, a, b);
        ASSERT_EQ(checkPathProperties(v, a, b, p, kGmax), 0) << "pair " << i;
        fallbacks += compareWithReference(v, a, b, p, kGmax, i) ? 1 : 0;
    }
    EXPECT_LE(fallbacks, 3);
}

TEST(DubinsAirplaneLevel, ThreeTurnBoundRulesOutNoShorterPathOfTheScan)
{
    // Goals within a few turns of the start, heading within 1.5 rad of the same way: where a
    // three-turn word often wins, and where its plan view's bound (at least a whole turn less the
    // angle between the headings) rules out many of its scans.
    const double R = Vehicle().rh();
    std::uniform_real_distribution<double> xy(-3.0 * R, 3.0 * R), h(-pi, pi), dh(-1.5, 1.5), z(-2.0 * R, 2.0 * R);
    auto draw = [&](std::mt19937_64 &rng, int) {
        const double chi = h(rng);
        const Eigen::Vector3d pf(xy(rng), xy(rng), z(rng));
        return std::make_pair(Configuration(Eigen::Vector3d::Zero(), dirOf(chi, 0.0)),
                              Configuration(pf, dirOf(chi + dh(rng), 0.0)));
    };
    const int n = 2000;
    AgainstTheScan c;
    compareWithTheScan(
        20261228, n, draw, [](const DubinsAirplanePath &p) { return p.word == DubinsWord::RLR || p.word == DubinsWord::LRL; },
        c);
    // the three-turn words win often enough that a bound too strong would show
    EXPECT_GE(c.counted, n / 40);
}
