// The closed-form arc geometry (csc3d/core/ArcGeometry.h) against dense sampling of random arcs and
// random CSC paths.
#include "TestSeed.h"
#include "csc3d/core/ArcGeometry.h"
#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/Units.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace csc3d;

namespace
{
    constexpr int kSamples = 20000;
    constexpr double kInf = std::numeric_limits<double>::infinity();

    Eigen::Vector3d randomUnit(std::mt19937 &rng)
    {
        std::normal_distribution<double> n;
        Eigen::Vector3d v;
        do
            v = Eigen::Vector3d(n(rng), n(rng), n(rng));
        while (v.norm() < 1e-3);
        return v.normalized();
    }

    CircularArc randomArc(std::mt19937 &rng)
    {
        std::uniform_real_distribution<double> u(0.0, 1.0);
        CircularArc a;
        a.centre = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 1000.0 - Eigen::Vector3d::Constant(500.0);
        a.radial = randomUnit(rng);
        Eigen::Vector3d t = randomUnit(rng);
        t -= t.dot(a.radial) * a.radial;
        a.startTangent = t.normalized();
        a.radius = 10.0 + 190.0 * u(rng);
        a.angle = (0.01 + 0.99 * u(rng)) * 2.0 * pi;
        return a;
    }

    double angleAt(const CircularArc &a, int i) { return a.angle * i / kSamples; }
}  // namespace

TEST(ArcGeometry, PointAndTangentAreTheArcsOwn)
{
    std::mt19937 rng(static_cast<std::mt19937::result_type>(csc3d_test::seedFor(1)));
    for (int n = 0; n < 50; ++n)
    {
        const CircularArc a = randomArc(rng);
        for (double f : {0.0, 0.3, 1.0})
        {
            const PathPoint p = a.at(f * a.length());
            EXPECT_LT((arcPoint(a, f * a.angle) - p.position).norm(), 1e-9);
            EXPECT_LT((arcTangent(a, f * a.angle) - p.tangent).norm(), 1e-12);
            EXPECT_NEAR((arcPoint(a, f * a.angle) - a.centre).norm(), a.radius, 1e-9);
        }
        // the tangent is the derivative of the point in arc length
        const double phi = 0.5 * a.angle, h = 1e-6;
        const Eigen::Vector3d d = (arcPoint(a, phi + h) - arcPoint(a, phi - h)) / (2.0 * h * a.radius);
        EXPECT_LT((d - arcTangent(a, phi)).norm(), 1e-6);
    }
}

TEST(ArcGeometry, BoundingBoxHoldsEverySampleAndIsTouched)
{
    std::mt19937 rng(static_cast<std::mt19937::result_type>(csc3d_test::seedFor(2)));
    for (int n = 0; n < 100; ++n)
    {
        const CircularArc a = randomArc(rng);
        Eigen::Vector3d lo, hi;
        arcBoundingBox(a, lo, hi);
        Eigen::Vector3d slo = Eigen::Vector3d::Constant(kInf), shi = Eigen::Vector3d::Constant(-kInf);
        for (int i = 0; i <= kSamples; ++i)
        {
            const Eigen::Vector3d p = arcPoint(a, angleAt(a, i));
            EXPECT_TRUE((p.array() >= lo.array() - 1e-9).all() && (p.array() <= hi.array() + 1e-9).all());
            slo = slo.cwiseMin(p);
            shi = shi.cwiseMax(p);
        }
        const double h = a.angle / kSamples;
        const double err = a.radius * h * h + 1e-9;  // a sample is within h/2 of each extreme
        EXPECT_LT((slo - lo).cwiseAbs().maxCoeff(), err);
        EXPECT_LT((shi - hi).cwiseAbs().maxCoeff(), err);
    }
}

TEST(ArcGeometry, FirstCrossingIsTheFirstSampledCrossing)
{
    std::mt19937 rng(static_cast<std::mt19937::result_type>(csc3d_test::seedFor(3)));
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int n = 0; n < 200; ++n)
    {
        const CircularArc a = randomArc(rng);
        const int axis = n % 3;
        std::vector<double> c(kSamples + 1);
        for (int i = 0; i <= kSamples; ++i)
            c[static_cast<std::size_t>(i)] = arcPoint(a, angleAt(a, i))[axis];
        const double cmin = *std::min_element(c.begin(), c.end()), cmax = *std::max_element(c.begin(), c.end());
        const double lo = cmin + (cmax - cmin) * 0.5 * u(rng), hi = cmax - (cmax - cmin) * 0.5 * u(rng);
        auto firstSample = [&](auto outside) {
            for (int i = 0; i <= kSamples; ++i)
                if (outside(c[static_cast<std::size_t>(i)]))
                    return i;
            return -1;
        };
        const double h = a.angle / kSamples;
        auto expectAt = [&](double phi, int i) {
            if (i < 0)
            {
                // no sample crosses: the arc crosses at most between two samples
                if (phi != kInf)
                {
                    EXPECT_TRUE(phi >= 0.0 && phi <= a.angle);
                }
                return;
            }
            ASSERT_NE(phi, kInf);
            EXPECT_LE(phi, i * h + 1e-9);
            EXPECT_GE(phi, (i - 1) * h - 1e-9);
        };
        const int below = firstSample([&](double v) { return v < lo; });
        const double phiBelow = firstAngleBelow(a, axis, lo);
        expectAt(phiBelow, below);
        EXPECT_NEAR(firstArcBelow(a, axis, lo), phiBelow == kInf ? kInf : phiBelow * a.radius, 1e-9);
        const int above = firstSample([&](double v) { return v > hi; });
        expectAt(firstAngleAbove(a, axis, hi), above);
        const int outside = firstSample([&](double v) { return v < lo || v > hi; });
        expectAt(firstAngleOutside(a, axis, lo, hi), outside);
        // a level beyond the whole arc is never crossed; one beyond its start at once
        // (beyond by more than the sampling error r h^2 / 8)
        const double err = a.radius * h * h + 1e-9;
        EXPECT_EQ(firstAngleBelow(a, axis, cmin - err), kInf);
        EXPECT_EQ(firstAngleAbove(a, axis, cmax + err), kInf);
        EXPECT_EQ(firstAngleOutside(a, axis, c[0] + 1e-6, cmax + 1.0), 0.0);
    }
}

TEST(ArcGeometry, MaxAbsTangentZIsTheLargestSample)
{
    std::mt19937 rng(static_cast<std::mt19937::result_type>(csc3d_test::seedFor(4)));
    for (int n = 0; n < 200; ++n)
    {
        const CircularArc a = randomArc(rng);
        const double m = maxAbsTangentZ(a);
        double sampled = 0.0;
        for (int i = 0; i <= kSamples; ++i)
        {
            const double tz = std::fabs(arcTangent(a, angleAt(a, i)).z());
            EXPECT_GE(m, tz - 1e-12);
            sampled = std::max(sampled, tz);
        }
        const double h = a.angle / kSamples;
        EXPECT_LE(m, sampled + h * h + 1e-12);
    }
}

TEST(ArcGeometry, PathPitchAndBoxExitMatchSampling)
{
    const CSCSolver solver(RadiusModel::planeDependent(Vehicle()));
    std::mt19937 rng(static_cast<std::mt19937::result_type>(csc3d_test::seedFor(5)));
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int checked = 0;
    for (int n = 0; n < 100; ++n)
    {
        const Eigen::Vector3d pa(400 * u(rng), 400 * u(rng), 200 + 100 * u(rng));
        const Eigen::Vector3d pb(400 * u(rng), 400 * u(rng), 200 + 100 * u(rng));
        const CSCPath p = solver.solveShortest(Configuration(pa, randomUnit(rng)), Configuration(pb, randomUnit(rng)));
        if (!p.ok())
            continue;
        ++checked;
        const auto pts = p.samples(kSamples + 1);
        double sampled = 0.0;
        for (const PathPoint &q : pts)
            sampled = std::max(sampled, std::fabs(q.tangent.z()));
        const double m = maxAbsSinPitch(p);
        EXPECT_GE(m, sampled - 1e-12);
        const double h = p.length() / kSamples / std::min(p.r1(), p.r2());
        EXPECT_LE(m, sampled + h * h + 1e-9);
        EXPECT_NEAR(std::sin(maxAbsPitch(p)), m, 1e-12);
        EXPECT_TRUE(withinPitch(p, std::asin(m)));
        if (m < 1.0 - 1e-6)
        {
            EXPECT_FALSE(withinPitch(p, std::asin(m) - 1e-6));
        }
        EXPECT_TRUE(withinPitch(p, halfPi));
        // a box around the middle of the path: the path leaves it where a sample first does
        Eigen::Vector3d lo = Eigen::Vector3d::Constant(kInf), hi = Eigen::Vector3d::Constant(-kInf);
        for (const PathPoint &q : pts)
        {
            lo = lo.cwiseMin(q.position);
            hi = hi.cwiseMax(q.position);
        }
        EXPECT_EQ(firstBoxExit(p, (lo.array() - 1e-3).matrix(), (hi.array() + 1e-3).matrix()), kInf);
        const Eigen::Vector3d mid = 0.5 * (lo + hi), half = 0.3 * (hi - lo);
        const Eigen::Vector3d blo = mid - half, bhi = mid + half;
        int first = -1;
        for (int i = 0; i <= kSamples && first < 0; ++i)
        {
            const Eigen::Vector3d &x = pts[static_cast<std::size_t>(i)].position;
            if ((x.array() < blo.array()).any() || (x.array() > bhi.array()).any())
                first = i;
        }
        const double step = p.length() / kSamples;
        const double s = firstBoxExit(p, blo, bhi);
        ASSERT_GE(first, 0);
        EXPECT_LE(s, first * step + 1e-9);
        EXPECT_GE(s, (first - 1) * step - 1e-9);
    }
    EXPECT_GT(checked, 50);
}

TEST(ArcGeometry, SingleArcPathIsTheTailOfASecondArc)
{
    const RadiusModel model = RadiusModel::planeDependent(Vehicle());
    const CSCSolver solver(model);
    std::mt19937 rng(static_cast<std::mt19937::result_type>(csc3d_test::seedFor(6)));
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int checked = 0;
    for (int n = 0; n < 100; ++n)
    {
        const Configuration a(Eigen::Vector3d(400 * u(rng), 400 * u(rng), 100 * u(rng)), randomUnit(rng));
        const Configuration b(Eigen::Vector3d(400 * u(rng), 400 * u(rng), 100 * u(rng)), randomUnit(rng));
        const CSCPath p = solver.solveShortest(a, b);
        if (!p.ok() || !(p.arc2.angle > 0.1) || p.arc2.angle > pi)
            continue;
        // from the middle of the second arc to the goal: one arc
        const double s = p.pieceBoundaries()[2] + 0.5 * p.arc2.length();
        const PathPoint m = p.sample(s);
        CSCPath arc;
        ASSERT_TRUE(singleArcPath(model, Configuration(m.position, m.tangent), b, arc)) << n;
        ++checked;
        EXPECT_TRUE(arc.ok());
        EXPECT_EQ(arc.straight, 0.0);
        EXPECT_NEAR(arc.length(), p.length() - s, 1e-6);
        EXPECT_LT((arc.sample(arc.length()).position - b.position).norm(), 1e-6);
        EXPECT_NEAR(arc.r2(), p.r2(), 1e-6 * p.r2());
        // a goal off the arc is no single arc
        const Configuration off(b.position + Eigen::Vector3d(0, 0, 1), b.direction);
        EXPECT_FALSE(singleArcPath(model, Configuration(m.position, m.tangent), off, arc));
    }
    EXPECT_GT(checked, 20);
}

TEST(ArcGeometry, SegmentExitIsTheFirstSampledExit)
{
    std::mt19937 rng(static_cast<std::mt19937::result_type>(csc3d_test::seedFor(7)));
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const Eigen::Vector3d lo(-100, -50, 0), hi(100, 50, 80);
    for (int n = 0; n < 200; ++n)
    {
        const Eigen::Vector3d p(90 * u(rng), 40 * u(rng), 40 + 35 * u(rng));
        const Eigen::Vector3d x = randomUnit(rng);
        const double S = 300.0 * (0.5 + 0.5 * u(rng));
        int first = -1;
        for (int i = 0; i <= kSamples && first < 0; ++i)
        {
            const Eigen::Vector3d q = p + (S * i / kSamples) * x;
            if ((q.array() < lo.array()).any() || (q.array() > hi.array()).any())
                first = i;
        }
        const double t = firstSegmentExit(p, x, S, lo, hi);
        if (first < 0)
        {
            EXPECT_TRUE(t == kInf || t >= S * (kSamples - 1) / kSamples);
            continue;
        }
        EXPECT_LE(t, S * first / kSamples + 1e-9);
        EXPECT_GE(t, S * (first - 1) / kSamples - 1e-9);
        EXPECT_EQ(firstSegmentExit(p + 2 * (hi - lo), x, S, lo, hi), 0.0);
    }
}
