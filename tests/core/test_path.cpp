#include "PathProperties.h"
#include "csc3d/core/CSCSolver.h"

#include <gtest/gtest.h>
#include <type_traits>

using namespace csc3d;

static_assert(std::is_copy_constructible<CircularArc>::value, "an arc is a value");
static_assert(std::is_copy_constructible<CSCPath>::value, "a path is a value");

TEST(Path, PiecesSamplesAndEndpoints)
{
    const RadiusModel m = RadiusModel::planeDependent(Vehicle());
    const CSCSolver s(m);
    const Configuration a({0, 0, 100}, {1, 0, 0}), b({600, 300, 250}, {0, 1, 0});
    const CSCPath p = s.solve(a, b).shortest();
    ASSERT_TRUE(p.ok());
    const auto bnd = p.pieceBoundaries();
    EXPECT_EQ(bnd[0], 0.0);
    EXPECT_NEAR(bnd[1], p.r1() * p.theta1, 1e-9);
    EXPECT_NEAR(bnd[2] - bnd[1], p.straight, 1e-9);
    EXPECT_NEAR(bnd[3], p.length(), 1e-9);
    EXPECT_EQ(p.pieceAt(0.5 * bnd[1]), 0);
    EXPECT_EQ(p.pieceAt(0.5 * (bnd[1] + bnd[2])), 1);
    EXPECT_EQ(p.pieceAt(0.5 * (bnd[2] + bnd[3])), 2);
    // the straight piece runs along x
    const PathPoint mid = p.sample(0.5 * (bnd[1] + bnd[2]));
    EXPECT_NEAR((mid.tangent - p.direction).norm(), 0.0, 1e-12);
    // samples: evenly spaced in arc length, first at the start and last at the goal
    const auto pts = p.samples(101);
    ASSERT_EQ(pts.size(), 101u);
    EXPECT_NEAR((pts.front().position - a.position).norm(), 0.0, 1e-12);
    EXPECT_NEAR((pts.back().position - b.position).norm(), 0.0, 1e-6);
    for (std::size_t i = 1; i < pts.size(); ++i)
    {
        EXPECT_LE((pts[i].position - pts[i - 1].position).norm(), p.length() / 100 + 1e-9);
        EXPECT_NEAR(pts[i].tangent.norm(), 1.0, 1e-12);
    }
    // clamped outside [0, L]
    EXPECT_NEAR((p.sample(-5.0).position - a.position).norm(), 0.0, 1e-12);
    EXPECT_NEAR((p.sample(1e9).position - b.position).norm(), 0.0, 1e-6);
    EXPECT_TRUE(p.sample(std::numeric_limits<double>::quiet_NaN()).position.allFinite());
    // a copy samples identically: sampling is a function of the value alone
    const CSCPath copy = p;
    EXPECT_EQ(copy.sample(123.0).position, p.sample(123.0).position);
    EXPECT_EQ(p.samples(1).size(), 1u);
    EXPECT_TRUE(p.samples(0).empty());
}

TEST(Path, MagnifiedIsThePathScaledAboutAPoint)
{
    // every point of the magnified path at arc length k s is about + k (p(s) - about), with the
    // same tangent; its length is k L and its arcs k r(psi) in the same planes
    const Vehicle v;
    const CSCPath p = CSCSolver(RadiusModel::planeDependent(v))
                          .solveShortest(Configuration({10, -20, 100}, {1, 0, 0}), Configuration({300, 200, 150}, {0, 1, 0.2}));
    ASSERT_TRUE(p.ok());
    const Eigen::Vector3d about(10, -20, 100);
    for (double k : {1.0, 1.7, 2.3})
    {
        const CSCPath q = magnified(p, about, k);
        ASSERT_TRUE(q.ok());
        EXPECT_NEAR(q.length(), k * p.length(), 1e-9 * p.length());
        EXPECT_NEAR(q.r1(), k * p.r1(), 1e-12 * p.r1());
        EXPECT_EQ(q.arc1.normal(), p.arc1.normal());
        EXPECT_EQ(csc3d_test::checkPath(q, RadiusModel::planeDependent(v, k)), "") << k;
        for (double f : {0.0, 0.1, 0.5, 0.9, 1.0})
        {
            const PathPoint a = p.sample(f * p.length()), b = q.sample(f * q.length());
            EXPECT_LT((b.position - (about + k * (a.position - about))).norm(), 1e-9 * (1 + k * p.length())) << k << " " << f;
            EXPECT_LT((b.tangent - a.tangent).norm(), 1e-12) << k << " " << f;
        }
    }
}

TEST(Path, TangentPointsAndCentres)
{
    const Vehicle v;
    const CSCSolver s(RadiusModel::planeDependent(v));
    const Configuration a({100, -200, 50}, {0.696364, 0.696364, 0.173648});
    const Configuration b({-400, 500, 300}, {-0.907673, -0.330366, -0.258819});
    for (const CSCPath &p : s.solve(a, b).variants)
    {
        ASSERT_TRUE(p.ok());
        // each centre is r from its arc's end points, toward the turn
        EXPECT_NEAR((a.position - p.arc1.centre).norm(), p.r1(), 1e-9);
        EXPECT_NEAR((p.tangentPoint1() - p.arc1.centre).norm(), p.r1(), 1e-9);
        EXPECT_NEAR((b.position - p.arc2.centre).norm(), p.r2(), 1e-6);
        EXPECT_NEAR((p.tangentPoint2() - p.arc2.centre).norm(), p.r2(), 1e-9);
        // docs/method.md section 3: P1 = p0 + s1 r1 tan(theta1/2) (v1 + x)
        const double s1 = static_cast<double>(firstArcSense(p.variant));
        const Eigen::Vector3d P1 = a.position + s1 * p.r1() * std::tan(p.theta1 / 2) * (a.direction + p.direction);
        EXPECT_NEAR((P1 - p.tangentPoint1()).norm(), 0.0, 1e-9);
        const double s2 = static_cast<double>(secondArcSense(p.variant));
        const Eigen::Vector3d P2 = b.position - s2 * p.r2() * std::tan(p.theta2 / 2) * (p.direction + b.direction);
        EXPECT_NEAR((P2 - p.tangentPoint2()).norm(), 0.0, 1e-9);
    }
}

// arcLengthsAtSpacing(): the one place a path is sampled at a spacing. Its edge cases: a length
// of 0, a length that is a multiple of the spacing up to rounding (no interval shorter than the
// tolerance), the bound on the points, bad input.
TEST(ArcLengthsAtSpacing, EdgeCasesAreOne)
{
    using csc3d::arcLengthsAtSpacing;
    EXPECT_EQ(arcLengthsAtSpacing(0.0, 1.0, 10), std::vector<double>({0.0}));
    EXPECT_EQ(arcLengthsAtSpacing(3.0, 1.0, 10), std::vector<double>({0.0, 1.0, 2.0, 3.0}));
    EXPECT_EQ(arcLengthsAtSpacing(2.5, 1.0, 10), std::vector<double>({0.0, 1.0, 2.0, 2.5}));
    for (double eps : {1e-13, -1e-13, 1e-11, -1e-11})
    {
        const std::vector<double> s = arcLengthsAtSpacing(30.0 + eps, 10.0, 10);
        ASSERT_EQ(s.size(), 4u) << eps;
        EXPECT_EQ(s.back(), 30.0 + eps);
        for (std::size_t i = 1; i < s.size(); ++i)
            EXPECT_GT(s[i] - s[i - 1], 1e-9) << eps;
    }
    const std::vector<double> tiny = arcLengthsAtSpacing(1e-12, 1.0, 10);
    EXPECT_EQ(tiny, std::vector<double>({0.0, 1e-12}));
    EXPECT_EQ(arcLengthsAtSpacing(100.0, 1.0, 102).size(), 101u);
    EXPECT_TRUE(arcLengthsAtSpacing(100.0, 1.0, 100).empty());
    EXPECT_TRUE(arcLengthsAtSpacing(1.0, 0.0, 10).empty());
    EXPECT_TRUE(arcLengthsAtSpacing(1.0, -1.0, 10).empty());
    EXPECT_TRUE(arcLengthsAtSpacing(std::nan(""), 1.0, 10).empty());
    EXPECT_TRUE(arcLengthsAtSpacing(1.0, std::numeric_limits<double>::infinity(), 10).empty());
    EXPECT_TRUE(arcLengthsAtSpacing(-1.0, 1.0, 10).empty());
}
