// The shared parts of the Dubins-airplane tests: an independent construction of the shortest
// length (the textbook formulas of the 2D Dubins path and a numerical integration of the
// transitions), the properties every solved path must have, and the random pairs of a box.
#ifndef CSC3D_TESTS_CORE_DUBINS_AIRPLANE_TEST_UTIL_H
#define CSC3D_TESTS_CORE_DUBINS_AIRPLANE_TEST_UTIL_H

#include "csc3d/core/Configuration.h"
#include "csc3d/core/DubinsAirplaneSolver.h"
#include "csc3d/core/Flyability.h"
#include "csc3d/core/Units.h"
#include "csc3d/core/Vehicle.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <utility>
#include <vector>

namespace csc3d_test
{
    /** The pitch bound of the tests, the solver's default. */
    constexpr double kGmax = csc3d::defaultMaxPitch;

    /** The unit direction of heading \e chi and flight-path angle \e gamma. */
    inline Eigen::Vector3d dirOf(double chi, double gamma)
    {
        return {std::cos(gamma) * std::cos(chi), std::cos(gamma) * std::sin(chi), std::sin(gamma)};
    }

    // ---- The independent construction -------------------------------------------------------

    inline double modTwoPi(double a)
    {
        const double t = 2.0 * csc3d::pi;
        return a - t * std::floor(a / t);
    }

    /** Length of the 2D Dubins path of word index w (0 LSL, 1 RSR, 2 LSR, 3 RSL, 4 RLR, 5 LRL)
        in the normalised form of Shkel and Lumelsky (2001) as written in the widely used
        dubins.c of A. Walker: alpha, beta the headings relative to the line of the two points,
        d their distance over R. Infinity when the word has no path. \e segments, when given,
        gets the three normalised segment lengths (t, p, q: turn angles and, for a CSC word, the
        straight's length over R). */
    inline double walkerLength(const Eigen::Vector2d &p0, double chi0, const Eigen::Vector2d &p1, double chi1,
                               double R, int w, std::array<double, 3> *segments = nullptr)
    {
        const Eigen::Vector2d D = p1 - p0;
        const double d = D.norm() / R;
        const double theta = d > 0.0 ? modTwoPi(std::atan2(D.y(), D.x())) : 0.0;
        const double alpha = modTwoPi(chi0 - theta), beta = modTwoPi(chi1 - theta);
        const double sa = std::sin(alpha), sb = std::sin(beta), ca = std::cos(alpha), cb = std::cos(beta);
        const double cab = std::cos(alpha - beta), dsq = d * d;
        const double inf = std::numeric_limits<double>::infinity();
        double t, p, q;
        switch (w)
        {
            case 0:
            {
                const double psq = 2 + dsq - 2 * cab + 2 * d * (sa - sb);
                if (psq < 0)
                    return inf;
                const double t1 = std::atan2(cb - ca, d + sa - sb);
                t = modTwoPi(t1 - alpha);
                p = std::sqrt(psq);
                q = modTwoPi(beta - t1);
                break;
            }
            case 1:
            {
                const double psq = 2 + dsq - 2 * cab + 2 * d * (sb - sa);
                if (psq < 0)
                    return inf;
                const double t1 = std::atan2(ca - cb, d - sa + sb);
                t = modTwoPi(alpha - t1);
                p = std::sqrt(psq);
                q = modTwoPi(t1 - beta);
                break;
            }
            case 2:
            {
                const double psq = -2 + dsq + 2 * cab + 2 * d * (sa + sb);
                if (psq < 0)
                    return inf;
                p = std::sqrt(psq);
                const double t0 = std::atan2(-ca - cb, d + sa + sb) - std::atan2(-2.0, p);
                t = modTwoPi(t0 - alpha);
                q = modTwoPi(t0 - beta);
                break;
            }
            case 3:
            {
                const double psq = -2 + dsq + 2 * cab - 2 * d * (sa + sb);
                if (psq < 0)
                    return inf;
                p = std::sqrt(psq);
                const double t0 = std::atan2(ca + cb, d - sa - sb) - std::atan2(2.0, p);
                t = modTwoPi(alpha - t0);
                q = modTwoPi(beta - t0);
                break;
            }
            case 4:
            {
                const double t0 = (6 - dsq + 2 * cab + 2 * d * (sa - sb)) / 8;
                if (std::abs(t0) > 1)
                    return inf;
                const double phi = std::atan2(ca - cb, d - sa + sb);
                p = modTwoPi(2 * csc3d::pi - std::acos(t0));
                t = modTwoPi(alpha - phi + p / 2);
                q = modTwoPi(alpha - beta - t + p);
                break;
            }
            default:
            {
                const double t0 = (6 - dsq + 2 * cab + 2 * d * (sb - sa)) / 8;
                if (std::abs(t0) > 1)
                    return inf;
                const double phi = std::atan2(ca - cb, d + sa - sb);
                p = modTwoPi(2 * csc3d::pi - std::acos(t0));
                t = modTwoPi(-alpha - phi + p / 2);
                q = modTwoPi(beta - alpha - t + p);
                break;
            }
        }
        // A turn within rounding of a whole turn is no turn.
        auto snap = [](double a) { return a > 2 * csc3d::pi - 1e-9 ? 0.0 : a; };
        if (segments)
            *segments = {snap(t), p, snap(q)};
        return R * (snap(t) + p + snap(q));
    }

    inline double walkerShortest(const Eigen::Vector2d &p0, double chi0, const Eigen::Vector2d &p1, double chi1,
                                 double R)
    {
        double best = std::numeric_limits<double>::infinity();
        for (int w = 0; w < 6; ++w)
            best = std::min(best, walkerLength(p0, chi0, p1, chi1, R, w));
        return best;
    }

    /** The vertical arc between flight-path angles a and b, by Simpson's rule on
        d(horizontal)/dg = r cos g, d(height)/dg = r sin g over the angles passed. */
    struct RefTransition
    {
        double horizontal, height, length;
    };

    inline RefTransition refTransition(const csc3d::Vehicle &v, double a, double b)
    {
        const double lo = std::min(a, b), hi = std::max(a, b);
        double r;
        if (b > a)
        {
            const double nz = (lo <= 0.0 && hi >= 0.0) ? 1.0 : std::max(std::cos(lo), std::cos(hi));
            r = v.turnRadiusFromSinPsi(nz);
        }
        else
            r = v.rh();
        const int n = 64;
        const double h = (hi - lo) / n;
        double sc = 0.0, ss = 0.0;
        for (int i = 0; i <= n; ++i)
        {
            const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
            sc += w * std::cos(lo + i * h);
            ss += w * std::sin(lo + i * h);
        }
        return {r * sc * h / 3.0, r * ss * h / 3.0, r * (hi - lo)};
    }

    /** The roots of F on [-gmax, gmax]: a scan of 1000 intervals, each sign change bisected, and
        kept where |F| < 1e-5 (a sign change across a jump is no root). */
    template <class F>
    inline std::vector<double> scanRoots(const F &f, double gmax)
    {
        std::vector<double> out;
        const int n = 1000;
        double x0 = -gmax, f0 = f(x0);
        for (int i = 1; i <= n; ++i)
        {
            const double x1 = -gmax + 2 * gmax * i / n, f1 = f(x1);
            if (std::isfinite(f0) && std::isfinite(f1) && (f0 <= 0) != (f1 <= 0))
            {
                double lo = x0, hi = x1, flo = f0;
                for (int it = 0; it < 100; ++it)
                {
                    const double m = 0.5 * (lo + hi), fm = f(m);
                    if ((fm <= 0) == (flo <= 0))
                    {
                        lo = m;
                        flo = fm;
                    }
                    else
                        hi = m;
                }
                if (std::abs(f(lo)) < 1e-5)
                    out.push_back(lo);
            }
            x0 = x1;
            f0 = f1;
        }
        return out;
    }

    /** The shortest length the construction can give, computed independently: per word, the
        roots gamma of the height balance on a fine scan refined by bisection, with the whole
        path at gamma or (a CSC word) only its straight segment; and where the
        climb is too steep, the length of a path at gamma_max whose Dubins part climbs the rest
        exactly (|dz| / sin gamma_max). */
    struct Reference
    {
        /** The shortest path at a gamma within the bound (the low case), infinity if none. */
        double low{std::numeric_limits<double>::infinity()};
        /** The length at gamma_max climbing exactly the rest, where the Dubins path is too short
            (infinity otherwise): the least any path with these transitions can have; the
            construction reaches it when its medium or high case closes. */
        double steep{std::numeric_limits<double>::infinity()};
        double best() const { return std::min(low, steep); }
    };

    inline Reference reference(const csc3d::Vehicle &v, const csc3d::Configuration &a, const csc3d::Configuration &b,
                               double gmax)
    {
        Reference ref;
        const double chi1 = a.heading(), g1 = a.pitch(), chi2 = b.heading(), g2 = b.pitch();
        const double rh = v.rh();
        struct Mid
        {
            Eigen::Vector3d P, Q;
            double transitions;
        };
        auto mid = [&](double g) {
            const RefTransition t1 = refTransition(v, g1, g), t2 = refTransition(v, g, g2);
            Mid m;
            m.P = a.position + t1.horizontal * Eigen::Vector3d(std::cos(chi1), std::sin(chi1), 0) +
                  t1.height * Eigen::Vector3d::UnitZ();
            m.Q = b.position - t2.horizontal * Eigen::Vector3d(std::cos(chi2), std::sin(chi2), 0) -
                  t2.height * Eigen::Vector3d::UnitZ();
            m.transitions = t1.length + t2.length;
            return m;
        };
        for (int w = 0; w < 6; ++w)
        {
            auto F = [&](double g) {
                const Mid m = mid(g);
                const double Lh = walkerLength(m.P.head<2>(), chi1, m.Q.head<2>(), chi2, rh, w);
                return (m.Q.z() - m.P.z()) - Lh * std::tan(g);
            };
            for (double g : scanRoots(F, gmax))
            {
                const Mid m = mid(g);
                const double Lh = walkerLength(m.P.head<2>(), chi1, m.Q.head<2>(), chi2, rh, w);
                ref.low = std::min(ref.low, m.transitions + Lh / std::cos(g));
            }
        }
        // Climbing on the straight: the turns of the 2D Dubins path between the two positions
        // flown at the end pitches, and the straight of a CSC word pulling up (pushing over) to
        // g, straight at g, and over to the goal pitch.
        for (int w = 0; w < 4; ++w)
        {
            std::array<double, 3> seg{};
            if (!std::isfinite(walkerLength(a.position.head<2>(), chi1, b.position.head<2>(), chi2, rh, w, &seg)))
                continue;
            const double Ls = rh * seg[1];
            const double H = (b.position.z() - a.position.z()) - rh * (seg[0] * std::tan(g1) + seg[2] * std::tan(g2));
            const double turns = rh * seg[0] / std::cos(g1) + rh * seg[2] / std::cos(g2);
            auto F = [&](double g, double *length) {
                const RefTransition t1 = refTransition(v, g1, g), t2 = refTransition(v, g, g2);
                const double rest = Ls - t1.horizontal - t2.horizontal;
                if (rest < 0.0)
                    return std::numeric_limits<double>::quiet_NaN();
                if (length)
                    *length = turns + t1.length + t2.length + rest / std::cos(g);
                return t1.height + t2.height + rest * std::tan(g) - H;
            };
            for (double g : scanRoots([&](double x) { return F(x, nullptr); }, gmax))
            {
                double length = 0.0;
                F(g, &length);
                ref.low = std::min(ref.low, length);
            }
        }
        for (int side = -1; side <= 1; side += 2)
        {
            const Mid m = mid(side * gmax);
            const double dz = m.Q.z() - m.P.z();
            if (side * dz <= 0)
                continue;
            const double Ln = std::abs(dz) / std::tan(gmax);
            if (walkerShortest(m.P.head<2>(), chi1, m.Q.head<2>(), chi2, rh) < Ln)
                ref.steep = std::min(ref.steep, m.transitions + std::abs(dz) / std::sin(gmax));
        }
        return ref;
    }

    inline double referenceLength(const csc3d::Vehicle &v, const csc3d::Configuration &a,
                                  const csc3d::Configuration &b, double gmax)
    {
        return reference(v, a, b, gmax).best();
    }

    /** Compares a solved path with the independent construction: never shorter than its best,
        never longer than its low-case best, and equal to its steep bound whenever the path is a
        medium or high case flown at gamma_max. Returns true when the path is longer than the
        reference's best (the steep bound not reached: a fallback). */
    inline bool compareWithReference(const csc3d::Vehicle &v, const csc3d::Configuration &a,
                                     const csc3d::Configuration &b, const csc3d::DubinsAirplanePath &p, double gmax,
                                     int i)
    {
        const Reference ref = reference(v, a, b, gmax);
        const double L = p.length(), tol = 1e-6 * std::max(1.0, ref.best());
        EXPECT_GE(L, ref.best() - tol) << "pair " << i << " " << p.wordName();
        EXPECT_LE(L, ref.low + tol) << "pair " << i << " " << p.wordName();
        if (p.altitudeCase != csc3d::DubinsAltitudeCase::Low && std::abs(std::abs(p.gamma) - gmax) < 1e-12)
        {
            EXPECT_NEAR(L, ref.steep, tol) << "pair " << i << " " << p.wordName();
        }
        return L > ref.best() + tol;
    }

    // ---- Properties of one path ---------------------------------------------------------------

    /** Every property a solved path must have; returns the number of failures. */
    inline int checkPathProperties(const csc3d::Vehicle &v, const csc3d::Configuration &a,
                                   const csc3d::Configuration &b, const csc3d::DubinsAirplanePath &p, double gmax)
    {
        const int before = ::testing::UnitTest::GetInstance()->current_test_info()->result()->total_part_count();
        EXPECT_TRUE(p.ok()) << csc3d::dubinsStatusName(p.status);
        if (!p.ok())
            return 1;
        const double L = p.length();
        const double scale = std::max(1.0, L);
        // closure: the sampled ends are the configurations
        EXPECT_LE((p.sample(0.0).position - a.position).norm(), 1e-9 * scale);
        EXPECT_LE((p.sample(0.0).tangent - a.direction.normalized()).norm(), 1e-9);
        EXPECT_LE((p.sample(L).position - b.position).norm(), 1e-6 * scale);
        EXPECT_LE((p.sample(L).tangent - b.direction.normalized()).norm(), 1e-8);
        // pieces join in position, direction and flight-path angle
        for (std::size_t i = 0; i + 1 < p.pieces.size(); ++i)
        {
            const csc3d::PathPoint e = p.pieces[i].end(), s = p.pieces[i + 1].at(0.0);
            EXPECT_LE((e.position - s.position).norm(), 1e-9 * scale) << "piece " << i;
            EXPECT_LE((e.tangent - s.tangent).norm(), 1e-9) << "piece " << i;
            EXPECT_NEAR(p.pieces[i].endPitch, p.pieces[i + 1].startPitch, 1e-12) << "piece " << i;
        }
        // every piece within the pitch bound, and the gamma within it
        EXPECT_LE(std::abs(p.gamma), gmax + 1e-12);
        for (const auto &pc : p.pieces)
        {
            EXPECT_LE(std::abs(pc.startPitch), gmax + 1e-12);
            EXPECT_LE(std::abs(pc.endPitch), gmax + 1e-12);
            EXPECT_GT(pc.length, 0.0);
        }
        // flyable: radius against r(psi), pitch continuity, pitch bound, at 0.5 m
        csc3d::FlyabilityOptions fo;
        fo.maxPitch = gmax;
        fo.spacing = 0.5;
        const csc3d::FlyabilityReport fr = csc3d::checkFlyability(v, p, fo);
        EXPECT_TRUE(fr.flyable()) << csc3d::flyabilityViolationName(fr.violation) << " at s = " << fr.s << ": "
                                  << fr.measured << " vs " << fr.allowed;
        // length: the sum of chords of a fine sampling
        const std::size_t n = static_cast<std::size_t>(std::min(200000.0, std::ceil(L / 0.05))) + 2;
        const auto pts = p.samples(n);
        double chords = 0.0, worstStep = 0.0;
        const double h = L / static_cast<double>(pts.size() - 1);
        for (std::size_t i = 1; i < pts.size(); ++i)
        {
            chords += (pts[i].position - pts[i - 1].position).norm();
            // the position is the integral of the unit tangent: each step agrees with the
            // trapezoidal rule to its error, h^3 |t''| / 12 <= h^3 / (12 rh^2) within a piece and
            // at most h^2 (jump of curvature) / 8 <= h^2 / (4 rh) across a junction
            const Eigen::Vector3d step = pts[i].position - pts[i - 1].position;
            worstStep = std::max(worstStep, (step - 0.5 * h * (pts[i].tangent + pts[i - 1].tangent)).norm());
        }
        EXPECT_NEAR(chords, L, 1e-6 * scale);
        EXPECT_LE(worstStep, h * h / (4.0 * v.rh()) + h * h * h / (12.0 * v.rh() * v.rh()) + 1e-9 * scale);
        const int after = ::testing::UnitTest::GetInstance()->current_test_info()->result()->total_part_count();
        return after - before;
    }

    /** A pair in the 2000 x 2000 x 600 m box with |dz| <= 300 m, random headings, pitches level
        or random within the bound. */
    inline std::pair<csc3d::Configuration, csc3d::Configuration> boxPair(std::mt19937_64 &rng, bool level, double gmax)
    {
        std::uniform_real_distribution<double> xy(0.0, 2000.0), z(0.0, 600.0), h(-csc3d::pi, csc3d::pi), g(-gmax, gmax);
        const double z0 = z(rng);
        std::uniform_real_distribution<double> zf(std::max(0.0, z0 - 300.0), std::min(600.0, z0 + 300.0));
        const Eigen::Vector3d p0(xy(rng), xy(rng), z0), pf(xy(rng), xy(rng), zf(rng));
        const double g1 = level ? 0.0 : g(rng), g2 = level ? 0.0 : g(rng);
        return {csc3d::Configuration(p0, dirOf(h(rng), g1)), csc3d::Configuration(pf, dirOf(h(rng), g2))};
    }
}  // namespace csc3d_test

#endif
