// Paths in a steady wind (docs/wind.md): calm air is still air to the bit, closed forms on a line,
// the eight minimum-time level pairs of docs/wind.md, and for random pairs of every family the
// closure of the air path on the moving goal and of the ground image on the ground goal, each
// arc's radius, and the flight time against an independent integration of the ground motion.
#include "WindReferenceCases.h"
#include "PathProperties.h"
#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/Units.h"
#include "csc3d/core/Wind.h"
#include "csc3d/core/WindPieces.h"

#include <gtest/gtest.h>
#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>

namespace
{
    using csc3d::Configuration;
    using csc3d::PathFamily;
    using csc3d::WindPath;
    using Eigen::Vector3d;

    bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

    /** A random pair in a box of \e size metres, pitches within +-maxPitchDeg. */
    std::pair<Configuration, Configuration> randomPair(std::mt19937 &rng, double size, double maxPitchDeg)
    {
        std::uniform_real_distribution<double> u(-1.0, 1.0), yaw(-csc3d::pi, csc3d::pi);
        const double gmax = maxPitchDeg * csc3d::pi / 180.0;
        auto config = [&](const Vector3d &p) {
            return Configuration::fromHeadingPitch(p, yaw(rng), gmax * u(rng));
        };
        const Vector3d p0(size * u(rng), size * u(rng), 0.1 * size * u(rng));
        const Vector3d p1(size * u(rng), size * u(rng), 0.1 * size * u(rng));
        return {config(p0), config(p1)};
    }

    /** A wind of speed \e ratio va, horizontal at a random direction, with a vertical part of
        up to a tenth of it. */
    Vector3d randomWind(std::mt19937 &rng, double va, double ratio)
    {
        std::uniform_real_distribution<double> yaw(-csc3d::pi, csc3d::pi), u(-0.1, 0.1);
        const double a = yaw(rng);
        return ratio * va * Vector3d(std::cos(a), std::sin(a), u(rng)).normalized();
    }

    /** The ground position after time \e T of an aircraft flying the air path of \e w: the
        motion dp/dt = va t(va t) + W integrated by the classical Runge-Kutta method. */
    Vector3d integrateGround(const WindPath &w, double T, int steps)
    {
        auto velocity = [&](double t) { return Vector3d(w.airspeed * w.air.sample(w.airspeed * t).tangent + w.wind); };
        Vector3d p = w.air.start().position;
        const double h = T / steps;
        for (int i = 0; i < steps; ++i)
        {
            const double t = h * i;
            const Vector3d k1 = velocity(t), k2 = velocity(t + 0.5 * h), k4 = velocity(t + h);
            p += h / 6.0 * (k1 + 4.0 * k2 + k4);  // k2 = k3: the velocity does not depend on p
        }
        return p;
    }
}  // namespace

TEST(Wind, HeadingForCourseFliesTheCourse)
{
    std::mt19937 rng(7);
    const double va = 15.0;
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int i = 0; i < 200; ++i)
    {
        const Vector3d course = Vector3d(u(rng), u(rng), 0.3 * u(rng)).normalized();
        const Vector3d wind = randomWind(rng, va, 0.95 * std::abs(u(rng)));
        const Vector3d h = csc3d::airHeadingForCourse(course, wind, va);
        const Vector3d ground = va * h + wind;
        EXPECT_NEAR(h.norm(), 1.0, 1e-15);
        EXPECT_LT(ground.normalized().cross(course).norm(), 1e-14);
        EXPECT_GT(ground.dot(course), 0.0);
        EXPECT_LT((csc3d::courseForAirHeading(h, wind, va) - course).norm(), 1e-14);
    }
    // flying +x with the wind from the right (blowing toward +y), the nose points right of the
    // course: a clockwise, negative crab angle of asin(5 / 15)
    const Vector3d h = csc3d::airHeadingForCourse(Vector3d::UnitX(), Vector3d(0.0, 5.0, 0.0), va);
    EXPECT_NEAR(csc3d::crabAngle(h, Vector3d::UnitX()), -std::asin(5.0 / 15.0), 1e-15);
}

TEST(Wind, AWindAtOrAboveTheAirspeedIsRefused)
{
    const csc3d::Vehicle v;
    const csc3d::RadiusModel m = csc3d::RadiusModel::planeDependent(v);
    const Configuration a(Vector3d::Zero(), Vector3d::UnitX()), b(Vector3d(500.0, 0.0, 0.0), Vector3d::UnitY());
    for (const Vector3d &w : {Vector3d(15.0, 0.0, 0.0), Vector3d(0.0, 12.0, 9.0), Vector3d(std::nan(""), 0.0, 0.0)})
    {
        EXPECT_THROW(csc3d::solveFlyableInWind(v, m, a, b, PathFamily::CSC, w), std::invalid_argument);
        EXPECT_THROW(csc3d::airHeadingForCourse(Vector3d::UnitX(), w, v.airspeed()), std::invalid_argument);
    }
    try
    {
        csc3d::checkWind(Vector3d(0.0, 12.0, 9.0), 15.0, "mission.yaml");
        FAIL() << "a wind of the airspeed was accepted";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_EQ(std::string(e.what()), "mission.yaml: the wind of 15 m/s is not below the airspeed of 15 m/s");
    }
    EXPECT_THROW(csc3d::solveFlyableInWind(v, m, a, Configuration(Vector3d(1e300, 0.0, 0.0), Vector3d::UnitX()),
                                           PathFamily::CSC, Vector3d(3.0, 0.0, 0.0)),
                 std::invalid_argument);
}

// With no wind (exactly zero), the air path is the still-air path of the family, to the bit.
TEST(Wind, CalmAirIsStillAirToTheBit)
{
    const csc3d::Vehicle v;
    const csc3d::RadiusModel m = csc3d::RadiusModel::planeDependent(v);
    std::mt19937 rng(11);
    for (int i = 0; i < 60; ++i)
    {
        const auto [a, b] = randomPair(rng, 400.0, 20.0);
        for (PathFamily f : csc3d::allPathFamilies)
        {
            const csc3d::FlyablePath still = csc3d::solveFlyable(v, m, a, b, f);
            const WindPath calm = csc3d::solveFlyableInWind(v, m, a, b, f, Vector3d::Zero());
            ASSERT_EQ(calm.ok(), still.ok());
            EXPECT_EQ(calm.iterations, 0);
            if (!still.ok())
                continue;
            EXPECT_TRUE(sameBits(calm.airLength(), still.length()));
            EXPECT_TRUE(sameBits(calm.time(), still.length() / v.airspeed()));
            EXPECT_TRUE(sameBits(calm.groundLength(), still.length()));
            for (double s : {0.0, 0.37 * still.length(), still.length()})
            {
                const csc3d::PathPoint p = calm.sample(s), q = still.sample(s);
                for (int k = 0; k < 3; ++k)
                    EXPECT_TRUE(sameBits(p.position[k], q.position[k]));
            }
        }
    }
}

// On a line, the flight time has a closed form: |D| / (va + W) with the wind along it, and
// |D| / sqrt(va^2 - |W|^2) across it (the aircraft crabs into the wind).
TEST(Wind, StraightAheadHasTheClosedFormTime)
{
    const csc3d::Vehicle v;
    const csc3d::RadiusModel m = csc3d::RadiusModel::planeDependent(v);
    const Configuration a(Vector3d::Zero(), Vector3d::UnitX()), b(Vector3d(1000.0, 0.0, 0.0), Vector3d::UnitX());
    struct Case
    {
        Vector3d wind;
        double time;
    };
    for (const Case &c : {Case{Vector3d(5.0, 0.0, 0.0), 50.0}, Case{Vector3d(-5.0, 0.0, 0.0), 100.0},
                          Case{Vector3d(0.0, 9.0, 0.0), 1000.0 / 12.0}})
        for (PathFamily f : csc3d::allPathFamilies)
        {
            const WindPath w = csc3d::solveFlyableInWind(v, m, a, b, f, c.wind);
            ASSERT_TRUE(w.ok()) << csc3d::windStatusName(w.status);
            EXPECT_NEAR(w.time(), c.time, 1e-9 * c.time);
            EXPECT_NEAR(w.groundLength(), 1000.0, 1e-6);
            EXPECT_LT((w.groundGoal().position - b.position).norm(), 1e-6);
        }
}

// docs/wind.md's eight level pairs, minimum-time in wind from an independent implementation of
// Techy and Woolsey (2009): air headings, radius rh, the word and its three air-relative pieces.
// The CSC family and the Dubins-airplane family (whose level paths are the Dubins words at rh)
// find each flight time to 0.1 %, with the word given.
TEST(Wind, ReferenceLevelPairs)
{
    const csc3d::Vehicle v;
    ASSERT_NEAR(v.rh(), 34.558, 5e-4);
    const csc3d::RadiusModel m = csc3d::RadiusModel::planeDependent(v);
    csc3d::WindOptions o;
    o.directions = csc3d::DirectionKind::AirHeading;
    const double deg = csc3d::pi / 180.0;
    for (const csc3d_test::WindReferenceCase &c : csc3d_test::windReferenceCases())
    {
        const Configuration a = Configuration::fromHeadingPitch(Vector3d::Zero(), c.h0 * deg, 0.0);
        const Configuration b = Configuration::fromHeadingPitch(Vector3d(c.gx, c.gy, 0.0), c.h1 * deg, 0.0);
        const Vector3d wind(c.wx, c.wy, 0.0);
        for (PathFamily f : {PathFamily::CSC, PathFamily::DubinsAirplane})
        {
            SCOPED_TRACE(std::string(c.word) + " " + csc3d::pathFamilyName(f));
            const WindPath w = csc3d::solveFlyableInWind(v, m, a, b, f, wind, o);
            ASSERT_TRUE(w.ok()) << csc3d::windStatusName(w.status);
            EXPECT_NEAR(w.time(), c.time, 1e-3 * c.time);
            EXPECT_NEAR(w.airLength(), c.airLength, 1e-3 * c.airLength);
            EXPECT_LT((w.groundGoal().position - b.position).norm(), 1e-6);
            if (f == PathFamily::CSC)
            {
                const csc3d::CSCPath &p = w.air.csc;
                EXPECT_NEAR(p.arc1.length(), c.p1, 1e-3 * c.airLength);
                EXPECT_NEAR(p.straight, c.p2, 1e-3 * c.airLength);
                EXPECT_NEAR(p.arc2.length(), c.p3, 1e-3 * c.airLength);
                // each turn's sense, from the turning of the tangent in its middle (seen from above)
                auto sense = [&](double s) {
                    const Vector3d t0 = p.sample(s - 0.01).tangent, t1 = p.sample(s + 0.01).tangent;
                    return t0.cross(t1).z() > 0.0 ? 'L' : 'R';
                };
                EXPECT_EQ(sense(0.5 * p.arc1.length()), c.word[0]);
                EXPECT_EQ(sense(p.length() - 0.5 * p.arc2.length()), c.word[2]);
            }
        }
    }
}

// For random pairs and winds up to 0.6 va of every family: the air path closes on the goal
// moved by -W T, the ground image on the ground goal with the goal's course, each arc keeps its
// plane's radius, and an independent integration of the ground motion over the flight time
// ends at the goal.
TEST(Wind, RandomPairsCloseOnTheGroundGoal)
{
    const csc3d::Vehicle v;
    const csc3d::RadiusModel m = csc3d::RadiusModel::planeDependent(v);
    std::mt19937 rng(2009);
    int solved = 0, tried = 0;
    for (int i = 0; i < 40; ++i)
    {
        const auto [a, b] = randomPair(rng, 500.0, 15.0);
        const Vector3d wind = randomWind(rng, v.airspeed(), 0.2 + 0.4 * (i % 3) / 2.0);
        for (PathFamily f : csc3d::allPathFamilies)
        {
            SCOPED_TRACE("pair " + std::to_string(i) + " " + csc3d::pathFamilyName(f));
            ++tried;
            const WindPath w = csc3d::solveFlyableInWind(v, m, a, b, f, wind);
            if (!w.ok())
                continue;
            ++solved;
            const double T = w.time(), scale = std::max(1.0, (b.position - a.position).norm());
            EXPECT_LT((w.air.goal().position - (b.position - wind * T)).norm(), 1e-6 * scale);
            const Configuration g = w.groundGoal(), s = w.groundStart();
            EXPECT_LT((g.position - b.position).norm(), 1e-6 * scale);
            EXPECT_LT((g.direction - b.direction).norm(), 1e-9);
            EXPECT_LT((s.position - a.position).norm(), 1e-12 * scale);
            EXPECT_LT((s.direction - a.direction).norm(), 1e-9);
            EXPECT_LT((integrateGround(w, T, 4000) - b.position).norm(), 1e-3);
            if (w.air.family == PathFamily::CSC)
            {
                EXPECT_EQ(csc3d_test::checkPath(w.air.csc, m, 1e-6 * scale), "");
            }
            // the ground length against a dense polyline of the ground track
            double polyline = 0.0;
            const int n = 20000;
            for (int k = 0; k < n; ++k)
                polyline += (w.sample(w.airLength() * (k + 1) / n).position - w.sample(w.airLength() * k / n).position).norm();
            EXPECT_NEAR(w.groundLength(), polyline, 1e-7 * polyline);
        }
    }
    EXPECT_GE(solved, tried * 9 / 10);
}

// firstBoxExit() of a path in wind against a walk of its ground path every 5 cm of air arc
// length, for random pairs of both families and boxes that cut them: never later than the walk's
// first exit (a path reported inside is inside), and where earlier by more than a step, at a
// ground point within 2 kWindChordTolerance of a face; in calm air, the air path's exact exit.
TEST(Wind, GroundBoxExitIsConservativeByTheChordTolerance)
{
    const csc3d::Vehicle v;
    const csc3d::RadiusModel m = csc3d::RadiusModel::planeDependent(v);
    std::mt19937 rng(3537);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int exits = 0, inside = 0;
    for (int i = 0; i < 60; ++i)
    {
        const auto [a, b] = randomPair(rng, 300.0, 15.0);
        const PathFamily f = i % 2 == 0 ? PathFamily::CSC : PathFamily::DubinsAirplane;
        const WindPath w = csc3d::solveFlyableInWind(v, m, a, b, f, randomWind(rng, v.airspeed(), 0.5), {});
        if (!w.ok())
            continue;
        const Vector3d lo(-290.0 + 60.0 * u(rng), -290.0 + 60.0 * u(rng), -80.0),
            hi(290.0 + 60.0 * u(rng), 290.0 + 60.0 * u(rng), 80.0);
        const double exit = csc3d::firstBoxExit(w, lo, hi);
        const double L = w.airLength(), step = 0.05;
        double walk = std::numeric_limits<double>::infinity();
        for (double s = 0.0; s <= L && !std::isfinite(walk); s += step)
        {
            const Vector3d p = w.sample(s).position;
            if ((p.array() < lo.array()).any() || (p.array() > hi.array()).any())
                walk = s;
        }
        SCOPED_TRACE("pair " + std::to_string(i));
        EXPECT_LE(exit, walk + 1e-9);
        if (std::isfinite(exit))
        {
            ++exits;
            if (exit < walk - step)
            {
                const Vector3d p = w.sample(exit).position;
                EXPECT_LT(std::min((p - lo).minCoeff(), (hi - p).minCoeff()), 2.0 * csc3d::kWindChordTolerance + 1e-9);
            }
        }
        else
            ++inside;
        WindPath calm = w;
        calm.wind.setZero();
        EXPECT_EQ(csc3d::firstBoxExit(calm, lo, hi), csc3d::firstBoxExit(w.air, lo, hi));
    }
    EXPECT_GT(exits, 10);
    EXPECT_GT(inside, 5);
}
