// Queries on a Dubins-airplane path (docs/dubins-airplane.md): sampling at arc lengths and
// spacings, the pieces at an arc length, copies, and the first exits of helices and whole paths
// from a box against a dense walk of their points.
#include "DubinsAirplaneTestUtil.h"
#include "TestSeed.h"
#include "csc3d/core/ArcGeometry.h"
#include "csc3d/core/Bounds.h"
#include "csc3d/core/CSCPath.h"
#include "csc3d/core/DubinsAirplaneSolver.h"
#include "csc3d/core/PathFamily.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>

using namespace csc3d;
using namespace csc3d_test;

TEST(DubinsAirplane, SamplingIsAFunctionOfTheValue)
{
    const Vehicle v;
    const Configuration a({0, 0, 100}, {1, 0, 0}), b({600, 300, 250}, {0, 1, 0});
    const DubinsAirplanePath p = solveDubinsAirplane(v, a, b);
    ASSERT_TRUE(p.ok());
    const double L = p.length();
    const auto bnd = p.pieceBoundaries();
    ASSERT_EQ(bnd.size(), p.pieces.size() + 1);
    EXPECT_NEAR(bnd.back(), L, 1e-12);
    for (std::size_t i = 0; i < p.pieces.size(); ++i)
        EXPECT_EQ(p.pieceAt(0.5 * (bnd[i] + bnd[i + 1])), static_cast<int>(i));
    const auto pts = p.samples(101);
    ASSERT_EQ(pts.size(), 101u);
    for (const auto &q : pts)
        EXPECT_NEAR(q.tangent.norm(), 1.0, 1e-12);
    const auto spaced = p.samplesAtSpacing(7.0);
    ASSERT_GE(spaced.size(), 2u);
    EXPECT_EQ(spaced.size(), csc3d::arcLengthsAtSpacing(L, 7.0, 1000).size());
    EXPECT_EQ(spaced.size(), static_cast<std::size_t>(std::ceil(L / 7.0)) + 1);
    EXPECT_TRUE(spaced.back().position.isApprox(p.sample(L).position));
    // a bad spacing, or one that gives more than PathBounds::maxSamples points, is refused
    // before anything is allocated
    EXPECT_THROW(p.samplesAtSpacing(0.0), std::invalid_argument);
    EXPECT_THROW(p.samplesAtSpacing(std::nan("")), std::invalid_argument);
    EXPECT_THROW(p.samplesAtSpacing(L / (static_cast<double>(csc3d::PathBounds::maxSamples) * 1.01)),
                 std::invalid_argument);
    EXPECT_THROW(p.samples(csc3d::PathBounds::maxSamples + 1), std::invalid_argument);
    // clamped outside [0, L], NaN gives the start
    EXPECT_EQ(p.sample(-5.0).position, a.position);
    EXPECT_TRUE(p.sample(1e9).position.isApprox(p.sample(L).position));
    EXPECT_EQ(p.sample(std::numeric_limits<double>::quiet_NaN()).position, a.position);
    EXPECT_EQ(p.pieceAt(std::numeric_limits<double>::quiet_NaN()), 0);
    EXPECT_EQ(p.pieceAt(-1.0), 0);
    EXPECT_EQ(p.pieceAt(1e9), static_cast<int>(p.pieces.size()) - 1);
    EXPECT_EQ(DubinsAirplanePath().pieceAt(1.0), -1);
    const DubinsAirplanePath copy = p;
    EXPECT_EQ(copy.sample(123.0).position, p.sample(123.0).position);
    EXPECT_EQ(copy.wordName(), p.wordName());

    // A last piece far shorter than the rounding of the length (a quarter turn at 1e-19 m after
    // 20 km of straight): sample(L) is still the end of the path, with its tangent.
    DubinsAirplanePath tiny;
    tiny.status = DubinsAirplaneStatus::Solved;
    DubinsAirplanePiece straight;
    straight.kind = DubinsPieceKind::Straight;
    straight.length = 2e4;
    DubinsAirplanePiece turn;
    turn.kind = DubinsPieceKind::Helix;
    turn.start = straight.end().position;
    turn.radius = 1e-19;
    turn.turn = pi / 2;
    turn.length = turn.radius * turn.turn;
    tiny.pieces = {straight, turn};
    tiny.start = Configuration(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX());
    ASSERT_EQ(tiny.length(), 2e4);  // the turn vanishes from the sum
    EXPECT_LT((tiny.sample(tiny.length()).tangent - Eigen::Vector3d::UnitY()).norm(), 1e-12);
    EXPECT_LT((tiny.sample(1e9).tangent - Eigen::Vector3d::UnitY()).norm(), 1e-12);
}

// firstBoxExit() of a helix (several turns, climbing and descending) and of whole paths against
// a dense walk of their points.
TEST(DubinsAirplane, BoxExitsOfHelicesAndPathsAreExact)
{
    std::mt19937_64 rng(csc3d_test::seedFor(20141216));
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const Eigen::Vector3d lo(-100.0, -80.0, -50.0), hi(120.0, 90.0, 60.0);
    auto denseExit = [&](const std::function<PathPoint(double)> &at, double L) {
        const int n = 40000;
        for (int k = 0; k <= n; ++k)
        {
            const Eigen::Vector3d q = at(L * k / n).position;
            if ((q.array() < lo.array() - 1e-9).any() || (q.array() > hi.array() + 1e-9).any())
                return L * k / n;
        }
        return std::numeric_limits<double>::infinity();
    };
    int exits = 0, inside = 0;
    for (int i = 0; i < 300; ++i)
    {
        const Eigen::Vector3d start(-50.0 + 100.0 * u(rng), -40.0 + 80.0 * u(rng), -20.0 + 40.0 * u(rng));
        const double chi = 2.0 * pi * u(rng);
        const Helix h = makeHelix(start, Eigen::Vector3d(std::cos(chi), std::sin(chi), 0.0), u(rng) < 0.5,
                                  10.0 + 60.0 * u(rng), 8.0 * pi * u(rng), -0.6 + 1.2 * u(rng));
        const double L = h.length();
        const double dense = denseExit([&](double s) { return h.at(s); }, L);
        const double exact = firstBoxExit(h, lo, hi);
        if (std::isfinite(dense))
        {
            ++exits;
            ASSERT_TRUE(std::isfinite(exact)) << "helix " << i;
            EXPECT_LE(exact, dense + 1e-9);
            EXPECT_GT(exact, dense - 2.0 * L / 40000) << "helix " << i;
        }
        else
        {
            ++inside;
            EXPECT_FALSE(exact < L - 2.0 * L / 40000) << "helix " << i;
        }
    }
    EXPECT_GT(exits, 30);
    EXPECT_GT(inside, 10);

    // whole paths: a box a path starting inside it mostly leaves
    const Vehicle v;
    int pathExits = 0;
    for (int i = 0; i < 60; ++i)
    {
        const auto [a, b] = boxPair(rng, i % 2 == 0, kGmax);
        const DubinsAirplanePath p = solveDubinsAirplane(v, a, b);
        ASSERT_TRUE(p.ok());
        const Eigen::Vector3d plo = a.position.array() - 150.0, phi = a.position.array() + 150.0;
        const int n = 40000;
        const double L = p.length();
        double dense = std::numeric_limits<double>::infinity();
        for (int k = 0; k <= n && !std::isfinite(dense); ++k)
        {
            const Eigen::Vector3d q = p.sample(L * k / n).position;
            if ((q.array() < plo.array()).any() || (q.array() > phi.array()).any())
                dense = L * k / n;
        }
        const double exact = firstBoxExit(p, plo, phi);
        if (std::isfinite(dense))
        {
            ++pathExits;
            ASSERT_TRUE(std::isfinite(exact));
            EXPECT_LE(exact, dense + 1e-9);
            EXPECT_GT(exact, dense - 2.0 * L / n);
        }
    }
    EXPECT_GT(pathExits, 20);
}
