// The Dubins-airplane paths (docs/dubins-airplane.md): closure, continuity, flyability, length,
// the degenerate cases, bad input, and agreement with an independent construction written here
// from the textbook formulas of the 2D Dubins path and a numerical integration of the
// transitions.
#include "TestSeed.h"
#include "csc3d/core/ArcGeometry.h"
#include "csc3d/core/Bounds.h"
#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/DubinsAirplaneSolver.h"
#include "csc3d/core/Flyability.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

using namespace csc3d;

static_assert(std::is_copy_constructible<DubinsAirplanePath>::value, "a path is a value");

namespace
{
    const double kGmax = defaultMaxPitch;

    Eigen::Vector3d dirOf(double chi, double gamma)
    {
        return {std::cos(gamma) * std::cos(chi), std::cos(gamma) * std::sin(chi), std::sin(gamma)};
    }

    // ---- The independent construction -------------------------------------------------------

    double modTwoPi(double a)
    {
        const double t = 2.0 * pi;
        return a - t * std::floor(a / t);
    }

    /** Length of the 2D Dubins path of word index w (0 LSL, 1 RSR, 2 LSR, 3 RSL, 4 RLR, 5 LRL)
        in the normalised form of Shkel and Lumelsky (2001) as written in the widely used
        dubins.c of A. Walker: alpha, beta the headings relative to the line of the two points,
        d their distance over R. Infinity when the word has no path. \e segments, when given,
        gets the three normalised segment lengths (t, p, q: turn angles and, for a CSC word, the
        straight's length over R). */
    double walkerLength(const Eigen::Vector2d &p0, double chi0, const Eigen::Vector2d &p1, double chi1, double R,
                        int w, std::array<double, 3> *segments = nullptr)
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
                p = modTwoPi(2 * pi - std::acos(t0));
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
                p = modTwoPi(2 * pi - std::acos(t0));
                t = modTwoPi(-alpha - phi + p / 2);
                q = modTwoPi(beta - alpha - t + p);
                break;
            }
        }
        // A turn within rounding of a whole turn is no turn.
        auto snap = [](double a) { return a > 2 * pi - 1e-9 ? 0.0 : a; };
        if (segments)
            *segments = {snap(t), p, snap(q)};
        return R * (snap(t) + p + snap(q));
    }

    double walkerShortest(const Eigen::Vector2d &p0, double chi0, const Eigen::Vector2d &p1, double chi1, double R)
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

    RefTransition refTransition(const Vehicle &v, double a, double b)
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
    std::vector<double> scanRoots(const F &f, double gmax)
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

    Reference reference(const Vehicle &v, const Configuration &a, const Configuration &b, double gmax)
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

    double referenceLength(const Vehicle &v, const Configuration &a, const Configuration &b, double gmax)
    {
        return reference(v, a, b, gmax).best();
    }

    /** Compares a solved path with the independent construction: never shorter than its best,
        never longer than its low-case best, and equal to its steep bound whenever the path is a
        medium or high case flown at gamma_max. Returns true when the path is longer than the
        reference's best (the steep bound not reached: a fallback). */
    bool compareWithReference(const Vehicle &v, const Configuration &a, const Configuration &b,
                              const DubinsAirplanePath &p, double gmax, int i)
    {
        const Reference ref = reference(v, a, b, gmax);
        const double L = p.length(), tol = 1e-6 * std::max(1.0, ref.best());
        EXPECT_GE(L, ref.best() - tol) << "pair " << i << " " << p.wordName();
        EXPECT_LE(L, ref.low + tol) << "pair " << i << " " << p.wordName();
        if (p.altitudeCase != DubinsAltitudeCase::Low && std::abs(std::abs(p.gamma) - gmax) < 1e-12)
        {
            EXPECT_NEAR(L, ref.steep, tol) << "pair " << i << " " << p.wordName();
        }
        return L > ref.best() + tol;
    }

    // ---- Properties of one path ---------------------------------------------------------------

    /** Every property a solved path must have; returns the number of failures. */
    int checkPathProperties(const Vehicle &v, const Configuration &a, const Configuration &b,
                            const DubinsAirplanePath &p, double gmax)
    {
        const int before = ::testing::UnitTest::GetInstance()->current_test_info()->result()->total_part_count();
        EXPECT_TRUE(p.ok()) << dubinsStatusName(p.status);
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
            const PathPoint e = p.pieces[i].end(), s = p.pieces[i + 1].at(0.0);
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
        FlyabilityOptions fo;
        fo.maxPitch = gmax;
        fo.spacing = 0.5;
        const FlyabilityReport fr = checkFlyability(v, p, fo);
        EXPECT_TRUE(fr.flyable()) << flyabilityViolationName(fr.violation) << " at s = " << fr.s << ": "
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
    std::pair<Configuration, Configuration> boxPair(std::mt19937_64 &rng, bool level, double gmax)
    {
        std::uniform_real_distribution<double> xy(0.0, 2000.0), z(0.0, 600.0), h(-pi, pi), g(-gmax, gmax);
        const double z0 = z(rng);
        std::uniform_real_distribution<double> zf(std::max(0.0, z0 - 300.0), std::min(600.0, z0 + 300.0));
        const Eigen::Vector3d p0(xy(rng), xy(rng), z0), pf(xy(rng), xy(rng), zf(rng));
        const double g1 = level ? 0.0 : g(rng), g2 = level ? 0.0 : g(rng);
        return {Configuration(p0, dirOf(h(rng), g1)), Configuration(pf, dirOf(h(rng), g2))};
    }
}  // namespace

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

TEST(DubinsAirplane, DegenerateCases)
{
    const Vehicle v;
    // goal straight ahead, level: one straight piece
    {
        const Configuration a({0, 0, 50}, {1, 0, 0}), b({500, 0, 50}, {1, 0, 0});
        const DubinsAirplanePath p = solveDubinsAirplane(v, a, b);
        ASSERT_EQ(checkPathProperties(v, a, b, p, kGmax), 0);
        EXPECT_NEAR(p.length(), 500.0, 1e-9);
        ASSERT_EQ(p.pieces.size(), 1u);
        EXPECT_EQ(p.pieces[0].kind, DubinsPieceKind::Straight);
    }
    // goal straight ahead and higher, level ends: no turn; a pull-up (rv), a straight climb
    // and a push-over (rh), all on the straight
    {
        const Configuration a({0, 0, 50}, {1, 0, 0}), b({500, 0, 110}, {1, 0, 0});
        const DubinsAirplanePath p = solveDubinsAirplane(v, a, b);
        ASSERT_EQ(checkPathProperties(v, a, b, p, kGmax), 0);
        ASSERT_EQ(p.pieces.size(), 3u);
        EXPECT_EQ(p.pieces[0].kind, DubinsPieceKind::Transition);
        EXPECT_NEAR(p.pieces[0].radius, v.rv(), 1e-9);
        EXPECT_EQ(p.pieces[1].kind, DubinsPieceKind::Straight);
        EXPECT_EQ(p.pieces[2].kind, DubinsPieceKind::Transition);
        EXPECT_NEAR(p.pieces[2].radius, v.rh(), 1e-9);
        const double ref = referenceLength(v, a, b, kGmax);
        EXPECT_NEAR(p.length(), ref, 1e-6 * ref);
    }
    // a turn at each end and a climb: the turns stay level and the climb is on the straight
    {
        const Configuration a({0, 0, 50}, {0, 1, 0}), b({800, 0, 150}, {0, -1, 0});
        const DubinsAirplanePath p = solveDubinsAirplane(v, a, b);
        ASSERT_EQ(checkPathProperties(v, a, b, p, kGmax), 0);
        EXPECT_TRUE(p.climbOnStraight);
        ASSERT_GE(p.pieces.size(), 4u);
        EXPECT_EQ(p.pieces.front().kind, DubinsPieceKind::Helix);
        EXPECT_EQ(p.pieces.front().startPitch, 0.0);
        EXPECT_EQ(p.pieces.back().kind, DubinsPieceKind::Helix);
        EXPECT_EQ(p.pieces.back().startPitch, 0.0);
        const double ref = referenceLength(v, a, b, kGmax);
        EXPECT_NEAR(p.length(), ref, 1e-6 * ref);
    }
    // goal straight ahead along a climb: the straight climb itself
    {
        const Eigen::Vector3d d = dirOf(0.7, degToRad(30.0));
        const Configuration a({10, 20, 30}, d), b(Eigen::Vector3d(10, 20, 30) + 500.0 * d, d);
        const DubinsAirplanePath p = solveDubinsAirplane(v, a, b);
        ASSERT_EQ(checkPathProperties(v, a, b, p, kGmax), 0);
        EXPECT_NEAR(p.length(), 500.0, 1e-6);
        EXPECT_NEAR(p.gamma, degToRad(30.0), 1e-9);
    }
    // coincident configurations: the empty path
    {
        const Configuration a({5, 5, 5}, {0, 1, 0});
        const DubinsAirplanePath p = solveDubinsAirplane(v, a, a);
        ASSERT_TRUE(p.ok());
        EXPECT_NEAR(p.length(), 0.0, 1e-9);
        EXPECT_TRUE(p.sample(0.0).position.isApprox(a.position));
    }
    // coincident positions, other directions
    for (const Eigen::Vector3d &d2 : {Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(0, 1, 0), dirOf(2.0, 0.5)})
    {
        const Configuration a({5, 5, 5}, dirOf(0.3, -0.2)), b({5, 5, 5}, d2);
        const DubinsAirplanePath p = solveDubinsAirplane(v, a, b);
        ASSERT_EQ(checkPathProperties(v, a, b, p, kGmax), 0);
        EXPECT_GT(p.length(), 0.0);
        const double ref = referenceLength(v, a, b, kGmax);
        EXPECT_NEAR(p.length(), ref, 1e-6 * ref);
    }
    // pitch at the bound at both ends (climbing at the start, diving at the goal)
    {
        const Configuration a({0, 0, 0}, dirOf(0.0, kGmax)), b({900, 400, 100}, dirOf(1.0, -kGmax));
        const DubinsAirplanePath p = solveDubinsAirplane(v, a, b);
        ASSERT_EQ(checkPathProperties(v, a, b, p, kGmax), 0);
        ASSERT_FALSE(p.pieces.empty());
        EXPECT_EQ(p.pieces.front().kind, DubinsPieceKind::Transition);
        EXPECT_EQ(p.pieces.back().kind, DubinsPieceKind::Transition);
        const double ref = referenceLength(v, a, b, kGmax);
        EXPECT_NEAR(p.length(), ref, 1e-6 * ref);
    }
    // no climb, nonzero pitches: dz = 0 with both ends climbing
    {
        const Configuration a({0, 0, 0}, dirOf(0.0, 0.4)), b({700, 0, 0}, dirOf(0.0, 0.4));
        const DubinsAirplanePath p = solveDubinsAirplane(v, a, b);
        ASSERT_EQ(checkPathProperties(v, a, b, p, kGmax), 0);
        const double ref = referenceLength(v, a, b, kGmax);
        EXPECT_NEAR(p.length(), ref, 1e-6 * ref);
    }
    // a smaller bound is honoured everywhere
    {
        DubinsAirplaneOptions o;
        o.maxPitch = degToRad(15.0);
        const Configuration a({0, 0, 0}, {1, 0, 0}), b({300, 100, 400}, {0, -1, 0});
        const DubinsAirplanePath p = solveDubinsAirplane(v, a, b, o);
        ASSERT_EQ(checkPathProperties(v, a, b, p, o.maxPitch), 0);
        EXPECT_GE(p.helixTurns, 1);
        const double ref = referenceLength(v, a, b, o.maxPitch);
        EXPECT_NEAR(p.length(), ref, 1e-6 * ref);
    }
}

TEST(DubinsAirplane, BadInputGivesAStatus)
{
    const Vehicle v;
    const Configuration good({0, 0, 0}, {1, 0, 0}), far({500, 0, 0}, {1, 0, 0});
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    auto expectStatus = [&](const Configuration &a, const Configuration &b, DubinsAirplaneStatus s,
                            const DubinsAirplaneOptions &o = DubinsAirplaneOptions()) {
        const DubinsAirplanePath p = solveDubinsAirplane(v, a, b, o);
        EXPECT_EQ(p.status, s) << dubinsStatusName(p.status);
        EXPECT_FALSE(p.ok());
        EXPECT_TRUE(std::isinf(p.length()));
        EXPECT_TRUE(p.pieces.empty());
        EXPECT_TRUE(p.sample(3.0).position.allFinite() || !a.position.allFinite());
    };
    Configuration zero = good;
    zero.direction = Eigen::Vector3d::Zero();
    expectStatus(zero, far, DubinsAirplaneStatus::InvalidInput);
    expectStatus(far, zero, DubinsAirplaneStatus::InvalidInput);
    Configuration bad = good;
    bad.position.x() = nan;
    expectStatus(bad, far, DubinsAirplaneStatus::InvalidInput);
    bad = good;
    bad.direction.y() = inf;
    expectStatus(far, bad, DubinsAirplaneStatus::InvalidInput);
    // a finite coordinate beyond what the solver serves is refused with an error
    bad = good;
    bad.position.z() = 1e300;
    EXPECT_THROW(solveDubinsAirplane(v, bad, far), std::invalid_argument);
    // beyond the bound at an end
    expectStatus(Configuration({0, 0, 0}, dirOf(0.0, degToRad(61.0))), far,
                 DubinsAirplaneStatus::EndPitchBeyondBound);
    expectStatus(good, Configuration({500, 0, 0}, {0, 0, -1}), DubinsAirplaneStatus::EndPitchBeyondBound);
    // a bound that is no bound
    for (double g : {0.0, -0.1, halfPi, 2.0, nan})
    {
        DubinsAirplaneOptions o;
        o.maxPitch = g;
        expectStatus(good, far, DubinsAirplaneStatus::InvalidInput, o);
    }
    // a direction that is not of unit length is normalised, not refused
    Configuration longDir = far;
    longDir.direction = Eigen::Vector3d(3, 0, 0);
    const DubinsAirplanePath p = solveDubinsAirplane(v, good, longDir);
    ASSERT_TRUE(p.ok());
    EXPECT_NEAR(p.length(), 500.0, 1e-9);
}

TEST(DubinsAirplane, ExtremeInputsCloseOrSayWhy)
{
    // Far apart, a tiny bound, a bound close to vertical, a tiny separation: each either closes
    // on the goal with no NaN, or reports a status; none hangs.
    const Vehicle v;
    struct Case
    {
        Configuration a, b;
        double gmax;
    };
    const std::vector<Case> cases{
        {Configuration({0, 0, 0}, {1, 0, 0}), Configuration({4e5, -2.5e5, 5e4}, {0, 1, 0}), kGmax},
        {Configuration({0, 0, 0}, {1, 0, 0}), Configuration({300, 200, 50}, {0, -1, 0}), degToRad(0.5)},
        {Configuration({0, 0, 0}, {1, 0, 0}), Configuration({30, 20, 900}, {0, -1, 0}), degToRad(89.0)},
        {Configuration({0, 0, 0}, {1, 0, 0}), Configuration({1e-9, 1e-9, 1e-9}, {1, 1e-9, 0}), kGmax},
        {Configuration({0, 0, 0}, {1, 0, 0}), Configuration({0, 0, 1e-6}, {-1, 0, 0}), kGmax},
        {Configuration({0, 0, 0}, {1, 0, 0}), Configuration({0, 0, 4e5}, {1, 0, 0}), degToRad(1e-4)},
    };
    for (std::size_t i = 0; i < cases.size(); ++i)
    {
        DubinsAirplaneOptions o;
        o.maxPitch = cases[i].gmax;
        const DubinsAirplanePath p = solveDubinsAirplane(v, cases[i].a, cases[i].b, o);
        std::printf("[ measure ] extreme case %zu: %s, %s, length %.6g m, %d helix turns\n", i,
                    dubinsStatusName(p.status), p.wordName().c_str(), p.length(), p.helixTurns);
        if (!p.ok())
        {
            EXPECT_EQ(p.status, DubinsAirplaneStatus::NoPathWithinPitch) << i;
            continue;
        }
        const double L = p.length();
        EXPECT_TRUE(std::isfinite(L)) << i;
        EXPECT_GE(L, (cases[i].b.position - cases[i].a.position).norm() - 1e-9) << i;
        EXPECT_LE((p.sample(L).position - cases[i].b.position).norm(), 1e-6 * std::max(1.0, L)) << i;
        EXPECT_LE((p.sample(L).tangent - cases[i].b.direction).norm(), 1e-8) << i;
        for (const auto &q : p.samples(1000))
        {
            EXPECT_TRUE(q.position.allFinite() && q.tangent.allFinite()) << i;
            EXPECT_LE(std::abs(std::asin(q.tangent.z())), cases[i].gmax + 1e-9) << i;
        }
    }
    // the tiny bound with a large climb needs too many turns: refused, not attempted
    DubinsAirplaneOptions o;
    o.maxPitch = degToRad(1e-4);
    EXPECT_EQ(solveDubinsAirplane(v, cases[5].a, cases[5].b, o).status, DubinsAirplaneStatus::NoPathWithinPitch);
}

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
