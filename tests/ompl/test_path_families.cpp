// CSCStateSpace with each path family (PathFamily::CSC, DubinsAirplane, ShortestFlyable): the
// settings it refuses, OMPL's sanity checks, distance and interpolation against the core's
// solvers, exact bounds exits against a dense walk, the lower bound, and the rest of a path.
#include "OmplTestUtil.h"
#include "csc3d/core/DubinsAirplaneSolver.h"
#include "csc3d/core/Flyability.h"
#include "csc3d/core/PathFamily.h"
#include "csc3d/ompl/NearestNeighborsCSC.h"

#include <ompl/util/Exception.h>

#include <gtest/gtest.h>

#include <tuple>

using namespace csc3d_ompl_test;
using csc3d::PathFamily;
using csc3d::ompl::CSCConnection;

namespace
{
    const std::array<PathFamily, 2> kOtherFamilies{PathFamily::DubinsAirplane, PathFamily::ShortestFlyable};
}  // namespace

TEST(PathFamilies, SettingsThatCannotWorkAreRefused)
{
    auto fixed = fixedSpace();
    for (PathFamily f : kOtherFamilies)
        EXPECT_THROW(fixed->setPathFamily(f), ompl::Exception) << csc3d::pathFamilyName(f);
    EXPECT_NO_THROW(fixed->setPathFamily(PathFamily::CSC));

    auto space = variableSpace();
    space->setMaxPitch(csc3d::halfPi);
    EXPECT_THROW(space->setPathFamily(PathFamily::DubinsAirplane), ompl::Exception);
    EXPECT_EQ(space->getPathFamily(), PathFamily::CSC);  // unchanged by a refused call
    space->setMaxPitch(csc3d::degToRad(45.0));
    space->setPathFamily(PathFamily::DubinsAirplane);
    EXPECT_EQ(space->getPathFamily(), PathFamily::DubinsAirplane);
    EXPECT_THROW(space->setMaxPitch(csc3d::halfPi), ompl::Exception);
    EXPECT_THROW(space->setRadiusModel(csc3d::RadiusModel::fixed(100.0)), ompl::Exception);
    EXPECT_NO_THROW(space->setRadiusModel(csc3d::RadiusModel::planeDependent(csc3d::Vehicle(), 1.5)));
}

TEST(PathFamilies, SanityChecksPassForEveryFamily)
{
    for (PathFamily f : csc3d::allPathFamilies)
    {
        auto space = familySpace(f);
        EXPECT_NO_THROW(space->sanityChecks()) << csc3d::pathFamilyName(f);
    }
}

// The distance of each family is the length of the core's path of that family; shortest-flyable's
// is the smaller of the other two; changing the family changes the answers (the cache is
// invalidated).
TEST(PathFamilies, DistanceIsTheFamilysPathLength)
{
    auto csc = familySpace(PathFamily::CSC);
    auto airplane = familySpace(PathFamily::DubinsAirplane);
    auto shortest = familySpace(PathFamily::ShortestFlyable);
    const csc3d::Vehicle vehicle;
    csc3d::DubinsAirplaneOptions o;
    o.maxPitch = airplane->getMaxPitch();
    SampledStates s(csc, 160);
    int airplaneShorter = 0, cscShorter = 0;
    for (std::size_t i = 0; i + 1 < s.states.size(); i += 2)
    {
        const ob::State *a = s.states[i], *b = s.states[i + 1];
        const auto *sa = a->as<CSCStateSpace::StateType>(), *sb = b->as<CSCStateSpace::StateType>();
        const csc3d::DubinsAirplanePath ref =
            csc3d::solveDubinsAirplane(vehicle, sa->configuration(), sb->configuration(), o);
        const double dc = csc->distance(a, b), da = airplane->distance(a, b), ds = shortest->distance(a, b);
        if (ref.ok())
        {
            EXPECT_NEAR(da, ref.length(), 1e-9 * ref.length());
        }
        else
        {
            EXPECT_EQ(da, airplane->noPathDistance());
        }
        EXPECT_NEAR(ds, std::min(dc, da), 1e-9 * ds) << "pair " << i;
        const CSCConnection c = shortest->connect(a, b);
        ASSERT_EQ(c.kind, CSCConnection::Kind::Path);
        if (c.path.family == PathFamily::DubinsAirplane)
            ++airplaneShorter;
        else
            ++cscShorter;
    }
    // both families win some pairs of a random set
    EXPECT_GT(airplaneShorter, 5);
    EXPECT_GT(cscShorter, 5);

    // the same space, switched between families
    auto space = familySpace(PathFamily::CSC);
    const double before = space->distance(s.states[0], s.states[1]);
    space->setPathFamily(PathFamily::DubinsAirplane);
    EXPECT_EQ(space->distance(s.states[0], s.states[1]), airplane->distance(s.states[0], s.states[1]));
    space->setPathFamily(PathFamily::CSC);
    EXPECT_EQ(space->distance(s.states[0], s.states[1]), before);
}

// interpolate() walks the family's path: the state at t is the path's point at t L, its
// endpoints are exact, and every connection's path is flyable (the library's check).
TEST(PathFamilies, InterpolationFollowsTheFlyablePath)
{
    const csc3d::Vehicle vehicle;
    for (PathFamily f : kOtherFamilies)
    {
        auto space = familySpace(f);
        SampledStates s(space, 80);
        ob::ScopedState<CSCStateSpace> out(space);
        int checked = 0;
        for (std::size_t i = 0; i + 1 < s.states.size(); ++i)
        {
            const ob::State *a = s.states[i], *b = s.states[i + 1];
            const CSCConnection c = space->connect(a, b);
            ASSERT_EQ(c.kind, CSCConnection::Kind::Path) << csc3d::pathFamilyName(f);
            const double L = c.path.length();
            for (double t : {0.0, 0.01, 0.3, 0.5, 0.77, 0.999, 1.0})
            {
                space->interpolate(a, b, t, out.get());
                const csc3d::PathPoint p = c.path.sample(t * L);
                EXPECT_LT((out->getPosition() - p.position).norm(), 1e-6) << "t = " << t;
                EXPECT_LT((out->direction() - p.tangent).norm(), 1e-9) << "t = " << t;
            }
            space->interpolate(a, b, 1.0, out.get());
            EXPECT_TRUE(space->equalStates(out.get(), b));
            csc3d::FlyabilityOptions check;
            check.maxPitch = space->getMaxPitch();
            const csc3d::FlyabilityReport fly = csc3d::checkFlyability(vehicle, c.path, check);
            EXPECT_TRUE(fly.flyable()) << csc3d::pathFamilyName(f) << " pair " << i;
            ++checked;
        }
        EXPECT_EQ(checked, 79);
    }
}

// firstBoundsExit() of a Dubins-airplane path (transitions, helices, straights) against a dense
// walk, in a box small enough that many paths leave it.
TEST(PathFamilies, BoundsExitOfDubinsAirplanePathsIsExact)
{
    auto space = variableSpace();
    space->setBounds(Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(600.0, 600.0, 600.0));
    space->setPathFamily(PathFamily::DubinsAirplane);
    space->setup();
    SampledStates s(space, 160);
    int exits = 0, inside = 0, helices = 0;
    for (std::size_t i = 0; i + 1 < s.states.size(); ++i)
    {
        const CSCConnection c = space->connect(s.states[i], s.states[i + 1]);
        if (c.kind != CSCConnection::Kind::Path)
            continue;
        ASSERT_EQ(c.path.family, PathFamily::DubinsAirplane);
        for (const auto &piece : c.path.dubinsAirplane.pieces)
            helices += piece.kind == csc3d::DubinsPieceKind::Helix ? 1 : 0;
        const double L = c.path.length();
        const int n = 20000;
        double sampledExit = std::numeric_limits<double>::infinity();
        for (int k = 0; k <= n; ++k)
        {
            const Eigen::Vector3d q = c.path.sample(L * k / n).position;
            if ((q.array() < -1e-6).any() || (q.array() > 600.0 + 1e-6).any())
            {
                sampledExit = L * k / n;
                break;
            }
        }
        const double exact = space->firstBoundsExit(c.path);
        if (std::isfinite(sampledExit))
        {
            ++exits;
            ASSERT_TRUE(std::isfinite(exact)) << "pair " << i;
            EXPECT_LE(exact, sampledExit + 1e-9);
            EXPECT_GT(exact, sampledExit - 2.0 * L / n);
        }
        else
        {
            ++inside;
            if (std::isfinite(exact))  // an excursion shorter than the dense step
            {
                EXPECT_LT((c.path.sample(exact).position.array() - 300.0).abs().maxCoeff(), 300.0 + 1e-3);
            }
        }
    }
    EXPECT_GT(exits, 10);
    EXPECT_GT(inside, 2);
    EXPECT_GT(helices, 20);
}

// distanceLowerBound() never exceeds distance() for any family, so NearestNeighborsCSC's pruning
// stays exact; distanceWithin() agrees with distance() below its bound.
TEST(PathFamilies, LowerBoundAndBoundedDistanceHold)
{
    for (PathFamily f : csc3d::allPathFamilies)
    {
        auto space = familySpace(f);
        SampledStates s(space, 200);
        for (std::size_t i = 0; i + 1 < s.states.size(); ++i)
        {
            const ob::State *a = s.states[i], *b = s.states[i + 1];
            const double d = space->distance(a, b);
            EXPECT_LE(space->distanceLowerBound(a, b), d * (1.0 + 1e-12)) << csc3d::pathFamilyName(f);
            EXPECT_LE(d, space->noPathDistance());
        }
        // bounded solves on a fresh space (an empty cache for these pairs)
        auto fresh = familySpace(f);
        for (std::size_t i = 0; i + 1 < s.states.size(); ++i)
        {
            const ob::State *a = s.states[i], *b = s.states[i + 1];
            const double d = space->distance(a, b);
            for (double bound : {0.5 * d, 0.999 * d, 1.001 * d, 2.0 * d})
            {
                const double w = fresh->distanceWithin(a, b, bound);
                if (d < bound)
                {
                    EXPECT_NEAR(w, d, 1e-9 * d) << csc3d::pathFamilyName(f) << " pair " << i << " bound " << bound;
                }
                else
                {
                    EXPECT_GE(w, bound * (1.0 - 1e-12)) << csc3d::pathFamilyName(f) << " pair " << i;
                }
            }
        }
    }
}

// The rest of a path from one of its points is what the space joins that point to the goal
// with (at most as long), and the part before it what the space joins the start to it with, for
// the Dubins-airplane paths as for the CSC's: RRTConnect's connect loop relies on it to make
// progress. (Before the solver tried the end pitches as roots, about 9 % of the tails from a
// point of the last turn came out a whole turn longer.)
TEST(PathFamilies, TheRestOfADubinsAirplanePathIsItsTail)
{
    for (PathFamily f : kOtherFamilies)
    {
        auto space = familySpace(f);
        SampledStates s(space, 300);
        ob::ScopedState<CSCStateSpace> m(space);
        int count = 0, worseTail = 0, worsePrefix = 0;
        for (std::size_t i = 0; i + 1 < s.states.size(); i += 2)
        {
            const ob::State *a = s.states[i], *b = s.states[i + 1];
            const double L = space->distance(a, b);
            for (double t : {0.05, 0.2, 0.4, 0.6, 0.8, 0.95})
            {
                space->interpolate(a, b, t, m.get());
                ++count;
                if (!(space->distance(m.get(), b) <= (1.0 - t) * L + 1e-6 * L))
                    ++worseTail;
                if (!(space->distance(a, m.get()) <= t * L + 1e-6 * L))
                    ++worsePrefix;
            }
        }
        EXPECT_LE(worseTail, count / 100 + 1) << csc3d::pathFamilyName(f) << ": " << worseTail << " of " << count;
        EXPECT_LE(worsePrefix, count / 100 + 1) << csc3d::pathFamilyName(f) << ": " << worsePrefix << " of " << count;
    }
}

// Bad states in every family: a non-finite value or a pitch beyond the bound has no path (the
// finite no-path distance, interpolation to the target), never a NaN or a throw.
TEST(PathFamilies, BadStatesHaveNoPathAndNoNaN)
{
    for (PathFamily f : csc3d::allPathFamilies)
    {
        auto space = familySpace(f);
        ob::ScopedState<CSCStateSpace> a(space), b(space), out(space);
        setState(a.get(), 100.0, 100.0, 100.0, 0.0, 0.0);
        for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()})
        {
            setState(b.get(), bad, 100.0, 100.0, 0.0, 0.0);
            EXPECT_EQ(space->distance(a.get(), b.get()), space->noPathDistance()) << csc3d::pathFamilyName(f);
            EXPECT_EQ(space->distance(b.get(), a.get()), space->noPathDistance()) << csc3d::pathFamilyName(f);
            EXPECT_EQ(space->distanceLowerBound(a.get(), b.get()), 0.0);
        }
        // 80 degrees of pitch, beyond the 60 degree bound of the Dubins-airplane paths
        setState(b.get(), 900.0, 500.0, 300.0, 30.0, 80.0);
        const double d = space->distance(a.get(), b.get());
        EXPECT_TRUE(std::isfinite(d)) << csc3d::pathFamilyName(f);
        if (f == PathFamily::DubinsAirplane)
        {
            EXPECT_EQ(d, space->noPathDistance());
        }
        space->interpolate(a.get(), b.get(), 0.5, out.get());
        EXPECT_TRUE(out->getPosition().allFinite() && std::isfinite(out->getHeading()) && std::isfinite(out->getPitch()))
            << csc3d::pathFamilyName(f);
        if (d == space->noPathDistance())
        {
            EXPECT_TRUE(space->equalStates(out.get(), b.get()));
        }
    }
}

// A vehicle that climbs at most 15 degrees and descends at most 40: the space's states are
// sampled within [-40, 15] degrees of pitch, and every path of every family between them keeps
// both bounds at every point (the CSC arcs' exact range, the Dubins-airplane pieces' pitches).
TEST(PathFamilies, TheVehiclesClimbAndDescentLimitsBoundStatesAndPaths)
{
    const csc3d::PitchLimits limits{csc3d::degToRad(15.0), csc3d::degToRad(40.0)};
    const csc3d::Vehicle v = csc3d::Vehicle().withPitchLimits(limits);
    for (PathFamily f : csc3d::allPathFamilies)
    {
        SCOPED_TRACE(csc3d::pathFamilyName(f));
        auto space = makeSpace(csc3d::RadiusModel::planeDependent(v));
        space->setPathFamily(f);
        space->setup();
        EXPECT_DOUBLE_EQ(space->getMaxClimb(), limits.climb);
        EXPECT_DOUBLE_EQ(space->getMaxDescent(), limits.descent);
        SampledStates s(space, 80);
        int paths = 0;
        for (std::size_t i = 0; i < s.states.size(); ++i)
        {
            const double g = s.states[i]->as<CSCStateSpace::StateType>()->getPitch();
            ASSERT_GE(g, -limits.descent);
            ASSERT_LE(g, limits.climb);
            ASSERT_TRUE(space->satisfiesBounds(s.states[i]));
            if (i + 1 == s.states.size())
                break;
            const CSCConnection c = space->connect(s.states[i], s.states[i + 1]);
            if (c.kind != CSCConnection::Kind::Path)
                continue;
            ++paths;
            double lo = 0.0, hi = 0.0;
            if (c.path.family == PathFamily::DubinsAirplane)
                std::tie(lo, hi) = csc3d::pitchRange(c.path.dubinsAirplane);
            else
            {
                const auto [a, b] = csc3d::sinPitchRange(c.path.csc);
                lo = std::asin(a);
                hi = std::asin(b);
            }
            EXPECT_LE(hi, limits.climb + 1e-9) << "pair " << i;
            EXPECT_GE(lo, -limits.descent - 1e-9) << "pair " << i;
        }
        EXPECT_GT(paths, 10);
    }
}
