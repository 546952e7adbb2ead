// CSCStateSpace: OMPL's sanity checks, distance and interpolation against the core, pairs with
// no path, bounds, sampler, projection, serialization, cache.
#include "OmplTestUtil.h"

#include "csc3d/core/Units.h"
#include "csc3d/ompl/Compat.h"

#include <gtest/gtest.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include <array>
#include <iostream>
#include <sstream>
#include <thread>

using namespace csc3d_ompl_test;
using csc3d::ompl::CSCConnection;

namespace
{
    struct NoPathPair
    {
        std::shared_ptr<CSCStateSpace> space = variableSpace();
        ob::ScopedState<CSCStateSpace> a{space}, b{space};
        NoPathPair()
        {
            // b is 20 m ahead of a and 10 m above it, both level and heading east. Climbing 10 m
            // within 20 m needs vertical arcs of radius rv = 114.6 m: every ok CSC variant loops
            // through a steep plane, beyond the 60 degree bound on the flight-path angle.
            setState(a.get(), 1000.0, 1000.0, 1000.0, 0.0, 0.0);
            setState(b.get(), 1020.0, 1000.0, 1010.0, 0.0, 0.0);
            space->setup();
        }
    };
}  // namespace

TEST(CSCStateSpace, SanityChecksPassForVariableAndFixedRadius)
{
    for (const auto &space : {variableSpace(), fixedSpace()})
    {
        space->setup();
        EXPECT_NO_THROW(space->sanityChecks()) << space->radiusModel().name();
    }
}

TEST(CSCStateSpace, DeclaresItselfAsymmetricLikeDubins)
{
    auto space = variableSpace();
    EXPECT_FALSE(space->isMetricSpace());
    EXPECT_FALSE(space->hasSymmetricDistance());
    EXPECT_FALSE(space->hasSymmetricInterpolate());
    const unsigned int flags = csc3d::ompl::compat::asymmetricPathLengthSanityFlags();
    EXPECT_EQ(flags & ob::StateSpace::STATESPACE_DISTANCE_SYMMETRIC, 0u);
    EXPECT_EQ(flags & ob::StateSpace::STATESPACE_TRIANGLE_INEQUALITY, 0u);
    EXPECT_NE(flags & ob::StateSpace::STATESPACE_DISTANCE_DIFFERENT_STATES, 0u);
    EXPECT_NE(flags & ob::StateSpace::STATESPACE_SERIALIZATION, 0u);
    EXPECT_NE(flags & ob::StateSpace::STATESPACE_RESPECT_BOUNDS, 0u);

    // And the distance really is asymmetric.
    space->setup();
    ob::ScopedState<CSCStateSpace> a(space), b(space);
    setState(a.get(), 200.0, 200.0, 500.0, 0.0, 0.0);
    setState(b.get(), 1200.0, 300.0, 600.0, 90.0, 0.0);
    EXPECT_GT(std::fabs(space->distance(a.get(), b.get()) - space->distance(b.get(), a.get())), 1.0);
}

TEST(CSCStateSpace, DistanceToItselfIsZero)
{
    auto space = variableSpace();
    space->setup();
    SampledStates s(space, 200);
    for (auto *st : s.states)
        EXPECT_EQ(space->distance(st, st), 0.0);
    // A copy too, and a heading of -pi against +pi (the same direction).
    ob::ScopedState<CSCStateSpace> a(space), b(space);
    setState(a.get(), 10.0, 20.0, 30.0, -180.0, 5.0);
    setState(b.get(), 10.0, 20.0, 30.0, 180.0, 5.0);
    EXPECT_EQ(space->distance(a.get(), b.get()), 0.0);
    EXPECT_EQ(space->connect(a.get(), b.get()).kind, CSCConnection::Kind::Identical);
}

TEST(CSCStateSpace, InterpolationEndpointsAreExact)
{
    auto space = variableSpace();
    space->setup();
    SampledStates s(space, 100);
    ob::ScopedState<CSCStateSpace> out(space);
    for (std::size_t i = 0; i + 1 < s.states.size(); ++i)
    {
        const ob::State *a = s.states[i], *b = s.states[i + 1];
        space->interpolate(a, b, 0.0, out.get());
        EXPECT_TRUE(space->equalStates(out.get(), a));
        EXPECT_EQ(space->distance(a, out.get()), 0.0);
        space->interpolate(a, b, 1.0, out.get());
        EXPECT_TRUE(space->equalStates(out.get(), b));
        EXPECT_EQ(space->distance(out.get(), b), 0.0);
    }
}

TEST(CSCStateSpace, InterpolationWorksWithOverlappingMemory)
{
    auto space = variableSpace();
    space->setup();
    ob::ScopedState<CSCStateSpace> a(space), b(space), expected(space), x(space);
    setState(a.get(), 100.0, 100.0, 400.0, 0.0, 0.0);
    setState(b.get(), 1500.0, 900.0, 700.0, 120.0, 10.0);
    space->interpolate(a.get(), b.get(), 0.4, expected.get());
    x = a;
    space->interpolate(x.get(), b.get(), 0.4, x.get());  // out == from
    EXPECT_TRUE(space->equalStates(x.get(), expected.get()));
    x = b;
    space->interpolate(a.get(), x.get(), 0.4, x.get());  // out == to
    EXPECT_TRUE(space->equalStates(x.get(), expected.get()));
}

TEST(CSCStateSpace, DistanceIsTheShortestFeasibleCoreLength)
{
    for (const auto &space : {variableSpace(), fixedSpace()})
    {
        space->setup();
        SampledStates s(space, 120);
        int compared = 0, missed = 0;
        for (std::size_t i = 0; i + 1 < s.states.size(); ++i)
        {
            const auto *a = s.states[i]->as<CSCStateSpace::StateType>();
            const auto *b = s.states[i + 1]->as<CSCStateSpace::StateType>();
            const ReferencePath ref = referencePath(*space, a->configuration(), b->configuration());
            if (ref.ambiguous)
                continue;
            ++compared;
            const double d = space->distance(a, b);
            // a root that one of the two searches misses (rare) makes them differ
            if (ref.found)
            {
                missed += !(std::fabs(d - ref.length) <= 1e-9 * std::max(1.0, d));
                EXPECT_LE(d, space->getMaximumExtent());
            }
            else
                missed += d != space->noPathDistance();
        }
        EXPECT_GT(compared, 100);
        EXPECT_LE(missed, compared / 50) << missed << " of " << compared << " pairs differ from the reference";
    }
}

TEST(CSCStateSpace, InterpolatedStateLiesOnThePathAtFractionOfLength)
{
    auto space = variableSpace();
    space->setup();
    SampledStates s(space, 80);
    ob::ScopedState<CSCStateSpace> out(space);
    int checked = 0;
    for (std::size_t i = 0; i + 1 < s.states.size(); ++i)
    {
        const auto *a = s.states[i]->as<CSCStateSpace::StateType>();
        const auto *b = s.states[i + 1]->as<CSCStateSpace::StateType>();
        const ReferencePath ref = referencePath(*space, a->configuration(), b->configuration());
        if (!ref.found || ref.ambiguous || ref.singleArc)
            continue;
        const double L = ref.path.length();
        for (double t : {0.01, 0.1, 0.25, 0.5, 0.73, 0.9, 0.999})
        {
            space->interpolate(a, b, t, out.get());
            const csc3d::PathPoint p = ref.path.sample(t * L);
            EXPECT_LT((out->getPosition() - p.position).norm(), 1e-6) << "t = " << t;
            EXPECT_LT((out->direction() - p.tangent).norm(), 1e-9) << "t = " << t;
            EXPECT_TRUE(space->satisfiesBounds(out.get()) || (out->getPosition() - p.position).norm() < 1e-6);
        }
        ++checked;
    }
    EXPECT_GT(checked, 30);
}

// The path from a point of a path to the goal is (at most) the rest of the path, and the path
// from the start to a point is (at most) the part before it, on every piece: on the last arc the
// rest is a single arc, which the space joins although the core's CSC solver does not (S = 0).
// RRTConnect's connect loop relies on this to make progress.
TEST(CSCStateSpace, TailsAndPrefixesAreConsistent)
{
    auto space = variableSpace();
    space->setup();
    SampledStates s(space, 600);
    ob::ScopedState<CSCStateSpace> m(space);
    std::array<int, 3> count{}, worseTail{}, worsePrefix{};
    for (std::size_t i = 0; i + 1 < s.states.size(); i += 2)
    {
        const ob::State *a = s.states[i], *b = s.states[i + 1];
        const CSCConnection c = space->connect(a, b);
        if (c.kind != CSCConnection::Kind::Path)
            continue;
        const double L = c.path.length();
        for (double f : {0.05, 0.2, 0.4, 0.6, 0.8, 0.95})
        {
            space->interpolate(a, b, f, m.get());
            const auto piece = static_cast<std::size_t>(c.path.csc.pieceAt(f * L));
            ++count[piece];
            if (!(space->distance(m.get(), b) <= (1.0 - f) * L + 1e-6))
                ++worseTail[piece];
            if (!(space->distance(a, m.get()) <= f * L + 1e-6))
                ++worsePrefix[piece];
        }
    }
    for (std::size_t k = 0; k < 3; ++k)
    {
        ASSERT_GT(count[k], 50) << "piece " << k;
        // The rest of a path is a root of the path's own variant, and it must be found even
        // where the variant's shortest root breaks the pitch bound (the solver then looks for
        // longer roots). The solver may still miss a shorter root now and then (10 of about
        // 270,000 checks over CSC3D_TEST_SEED = 1..150); the single arcs themselves never fail.
        EXPECT_LE(worseTail[k], count[k] / 100 + 1) << "piece " << k << ": " << worseTail[k] << " of " << count[k];
        EXPECT_LE(worsePrefix[k], count[k] / 100 + 1) << "piece " << k << ": " << worsePrefix[k] << " of " << count[k];
    }
}

TEST(CSCStateSpace, PairWithNoPathBehavesAsDocumented)
{
    NoPathPair np;
    auto &space = np.space;
    // The core agrees that no variant qualifies.
    const csc3d::CSCSolution sol = space->solver().solve(np.a->configuration(), np.b->configuration());
    for (const csc3d::CSCPath &p : sol.variants)
        ASSERT_FALSE(space->accepts(p)) << "the core now finds a path for this pair: pick another one";
    EXPECT_TRUE(sol.ok()) << "some variant is ok; it is the pitch bound that rules them out";

    EXPECT_EQ(space->connect(np.a.get(), np.b.get()).kind, CSCConnection::Kind::NoPath);
    const double d = space->distance(np.a.get(), np.b.get());
    EXPECT_TRUE(std::isfinite(d));
    EXPECT_EQ(d, space->noPathDistance());
    EXPECT_GT(d, space->getMaximumExtent());

    // interpolate: the start at t = 0, the goal for every t > 0 (so a planner's extension is the
    // whole motion, which the validator rejects).
    ob::ScopedState<CSCStateSpace> out(space);
    space->interpolate(np.a.get(), np.b.get(), 0.0, out.get());
    EXPECT_TRUE(space->equalStates(out.get(), np.a.get()));
    for (double t : {1e-6, 0.25, 0.5, 0.75, 1.0})
    {
        space->interpolate(np.a.get(), np.b.get(), t, out.get());
        EXPECT_TRUE(space->equalStates(out.get(), np.b.get())) << t;
    }
    EXPECT_EQ(space->validSegmentCount(np.a.get(), np.b.get()), space->getValidSegmentCountFactor());

    // The motion validator rejects the motion.
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State *) { return true; });
    auto mv = std::make_shared<csc3d::ompl::CSCMotionValidator>(si);
    si->setMotionValidator(mv);
    si->setup();
    EXPECT_FALSE(si->checkMotion(np.a.get(), np.b.get()));
    std::pair<ob::State *, double> last(out.get(), 1.0);
    EXPECT_FALSE(si->checkMotion(np.a.get(), np.b.get(), last));
    EXPECT_EQ(last.second, 0.0);
    EXPECT_TRUE(space->equalStates(out.get(), np.a.get()));

    // Without the pitch limit along paths, the pair has a path (a steep loop).
    space->setPitchLimitedPaths(false);
    EXPECT_EQ(space->connect(np.a.get(), np.b.get()).kind, CSCConnection::Kind::Path);
    EXPECT_LT(space->distance(np.a.get(), np.b.get()), space->getMaximumExtent());
}

TEST(CSCStateSpace, NonFiniteStatesHaveNoPathAndNoNaN)
{
    auto space = variableSpace();
    space->setup();
    ob::ScopedState<CSCStateSpace> a(space), b(space);
    setState(a.get(), 100.0, 100.0, 100.0, 0.0, 0.0);
    setState(b.get(), std::numeric_limits<double>::quiet_NaN(), 100.0, 100.0, 0.0, 0.0);
    EXPECT_EQ(space->distance(a.get(), b.get()), space->noPathDistance());
    EXPECT_EQ(space->distance(b.get(), a.get()), space->noPathDistance());
}

TEST(CSCStateSpace, FixedAndVariableSpacesAreTheSameClass)
{
    auto v = variableSpace();
    auto f = fixedSpace();
    EXPECT_EQ(v->radiusModel().kind(), csc3d::RadiusModel::Kind::PlaneDependent);
    EXPECT_EQ(f->radiusModel().kind(), csc3d::RadiusModel::Kind::Fixed);
    EXPECT_DOUBLE_EQ(f->radiusModel().maxRadius(), csc3d::Vehicle().rv());
    v->setup();
    f->setup();
    ob::ScopedState<CSCStateSpace> a(v), b(v), fa(f), fb(f);
    setState(a.get(), 100.0, 100.0, 500.0, 0.0, 0.0);
    setState(b.get(), 1600.0, 1200.0, 800.0, 90.0, 0.0);
    fa = a.reals();
    fb = b.reals();
    const double lv = v->distance(a.get(), b.get()), lf = f->distance(fa.get(), fb.get());
    EXPECT_LT(lv, v->getMaximumExtent());
    EXPECT_LT(lf, f->getMaximumExtent());
    EXPECT_NE(lv, lf);
}

TEST(CSCStateSpace, StateAccessors)
{
    auto space = variableSpace();
    ob::ScopedState<CSCStateSpace> s(space);
    s->setXYZ(1.0, 2.0, 3.0);
    s->setHeading(0.5);
    s->setPitch(-0.25);
    EXPECT_EQ(s->getX(), 1.0);
    EXPECT_EQ(s->getY(), 2.0);
    EXPECT_EQ(s->getZ(), 3.0);
    EXPECT_EQ(s->getHeading(), 0.5);
    EXPECT_EQ(s->getPitch(), -0.25);
    const Eigen::Vector3d v = s->direction();
    EXPECT_NEAR(v.norm(), 1.0, 1e-15);
    EXPECT_NEAR(v.z(), std::sin(-0.25), 1e-15);
    EXPECT_NEAR(std::atan2(v.y(), v.x()), 0.5, 1e-15);
    const csc3d::Configuration c = s->configuration();
    EXPECT_EQ(c.position, Eigen::Vector3d(1.0, 2.0, 3.0));
    EXPECT_NEAR((c.direction - v).norm(), 0.0, 1e-15);
    ob::ScopedState<CSCStateSpace> t(space);
    t->setConfiguration(c);
    EXPECT_NEAR(t->getHeading(), 0.5, 1e-15);
    EXPECT_NEAR(t->getPitch(), -0.25, 1e-15);
}

TEST(CSCStateSpace, BoundsAreEnforcedAndRequired)
{
    auto space = variableSpace();
    EXPECT_NEAR(space->getMaxPitch(), csc3d::degToRad(60.0), 1e-15);
    ob::ScopedState<CSCStateSpace> s(space);
    setState(s.get(), -5.0, 2100.0, 50.0, 200.0, 70.0);
    EXPECT_FALSE(space->satisfiesBounds(s.get()));
    space->enforceBounds(s.get());
    EXPECT_TRUE(space->satisfiesBounds(s.get()));
    EXPECT_EQ(s->getX(), 0.0);
    EXPECT_EQ(s->getY(), 2000.0);
    EXPECT_NEAR(s->getPitch(), space->getMaxPitch(), 1e-15);
    EXPECT_NEAR(s->getHeading(), csc3d::degToRad(200.0 - 360.0), 1e-12);

    space->setMaxPitch(0.3);
    setState(s.get(), 5.0, 5.0, 5.0, 0.0, 20.0);
    EXPECT_FALSE(space->satisfiesBounds(s.get()));
    EXPECT_THROW(space->setMaxPitch(0.0), ::ompl::Exception);
    EXPECT_THROW(space->setMaxPitch(2.0), ::ompl::Exception);

    auto unbounded = std::make_shared<CSCStateSpace>(csc3d::RadiusModel::fixed(100.0));
    EXPECT_THROW(unbounded->setup(), ::ompl::Exception);
    ob::RealVectorBounds inf(3);
    inf.setLow(-std::numeric_limits<double>::infinity());
    inf.setHigh(1.0);
    EXPECT_THROW(unbounded->setBounds(inf), ::ompl::Exception);
}

TEST(CSCStateSpace, SamplerRespectsBounds)
{
    auto space = variableSpace();
    space->setBounds(Eigen::Vector3d(-100.0, 50.0, 10.0), Eigen::Vector3d(300.0, 60.0, 900.0));
    space->setMaxPitch(0.4);
    space->setup();
    auto sampler = space->allocStateSampler();
    ob::ScopedState<CSCStateSpace> s(space), near(space);
    setState(near.get(), 290.0, 55.0, 20.0, 170.0, 20.0);
    double maxPitch = 0.0;
    for (int i = 0; i < 2000; ++i)
    {
        sampler->sampleUniform(s.get());
        ASSERT_TRUE(space->satisfiesBounds(s.get()));
        maxPitch = std::max(maxPitch, std::fabs(s->getPitch()));
        sampler->sampleUniformNear(s.get(), near.get(), 500.0);
        ASSERT_TRUE(space->satisfiesBounds(s.get()));
        sampler->sampleGaussian(s.get(), near.get(), 300.0);
        ASSERT_TRUE(space->satisfiesBounds(s.get()));
    }
    EXPECT_GT(maxPitch, 0.35);  // the whole band is sampled
}

TEST(CSCStateSpace, DefaultProjectionIsThePosition)
{
    auto space = variableSpace();
    space->setup();
    ASSERT_TRUE(space->hasDefaultProjection());
    auto proj = space->getDefaultProjection();
    ASSERT_EQ(proj->getDimension(), 3u);
    ob::ScopedState<CSCStateSpace> s(space);
    setState(s.get(), 12.0, 34.0, 56.0, 10.0, 5.0);
    Eigen::VectorXd p(3);
    proj->project(s.get(), p);
    EXPECT_EQ(p, Eigen::Vector3d(12.0, 34.0, 56.0));
    ASSERT_EQ(proj->getCellSizes().size(), 3u);
    EXPECT_DOUBLE_EQ(proj->getCellSizes()[0], 100.0);
}

TEST(CSCStateSpace, SerializationRoundTripsAndPrintStateShowsAll)
{
    auto space = variableSpace();
    space->setup();
    ob::ScopedState<CSCStateSpace> a(space), b(space);
    setState(a.get(), 1.5, 2.5, 3.5, 45.0, -12.0);
    std::vector<char> buf(space->getSerializationLength());
    EXPECT_EQ(buf.size(), 5 * sizeof(double));
    space->serialize(buf.data(), a.get());
    space->deserialize(b.get(), buf.data());
    EXPECT_TRUE(space->equalStates(a.get(), b.get()));
    std::ostringstream os;
    space->printState(a.get(), os);
    EXPECT_NE(os.str().find("heading 45"), std::string::npos) << os.str();
    EXPECT_NE(os.str().find("pitch -12"), std::string::npos) << os.str();
    std::ostringstream settings;
    space->printSettings(settings);
    EXPECT_NE(settings.str().find("60 deg"), std::string::npos) << settings.str();
}

// The OMPL headers compiled in are those of the release CMake found (its ompl_VERSION, passed by
// tests/ompl/CMakeLists.txt): a build against an OMPL in a prefix of its own has not mixed in
// another release's headers (e.g. Debian's, /usr/include/ompl-1.5). The version macro of
// Compat.h agrees with the version string.
TEST(Compat, CompiledAgainstTheOMPLThatCMakeFound)
{
    std::cout << "OMPL headers: " << csc3d::ompl::compat::omplVersionString() << ", found by CMake: "
              << CSC3D_EXPECTED_OMPL_VERSION << std::endl;
    EXPECT_STREQ(csc3d::ompl::compat::omplVersionString(), CSC3D_EXPECTED_OMPL_VERSION);
    EXPECT_TRUE(CSC3D_OMPL_AT_LEAST(OMPL_MAJOR_VERSION, OMPL_MINOR_VERSION, OMPL_PATCH_VERSION));
    EXPECT_FALSE(CSC3D_OMPL_AT_LEAST(OMPL_MAJOR_VERSION, OMPL_MINOR_VERSION, OMPL_PATCH_VERSION + 1));
    EXPECT_FALSE(CSC3D_OMPL_AT_LEAST(OMPL_MAJOR_VERSION, OMPL_MINOR_VERSION + 1, 0));
    EXPECT_TRUE(CSC3D_OMPL_AT_LEAST(1, 5, 0));
}

TEST(CSCStateSpace, MaxAbsSinPitchAndBoundsExitAreExact)
{
    auto space = variableSpace();
    space->setBounds(Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(600.0, 600.0, 600.0));
    space->setPitchLimitedPaths(false);
    space->setup();
    SampledStates s(space, 150);
    int exits = 0, inside = 0;
    for (std::size_t i = 0; i + 1 < s.states.size(); ++i)
    {
        const CSCConnection c = space->connect(s.states[i], s.states[i + 1]);
        if (c.kind != CSCConnection::Kind::Path)
            continue;
        const csc3d::CSCPath &p = c.path.csc;
        EXPECT_NEAR(CSCStateSpace::maxAbsSinPitch(p), sampledMaxAbsSinPitch(p), 1e-5);
        // Bounds: the exact first exit against a dense walk.
        const double L = p.length();
        const int n = 20000;
        double sampledExit = std::numeric_limits<double>::infinity();
        for (int k = 0; k <= n; ++k)
        {
            const Eigen::Vector3d q = p.sample(L * k / n).position;
            if ((q.array() < -1e-6).any() || (q.array() > 600.0 + 1e-6).any())
            {
                sampledExit = L * k / n;
                break;
            }
        }
        const double exact = space->firstBoundsExit(p);
        if (std::isfinite(sampledExit))
        {
            ++exits;
            ASSERT_TRUE(std::isfinite(exact));
            EXPECT_LE(exact, sampledExit + 1e-9);
            EXPECT_GT(exact, sampledExit - 2.0 * L / n);
        }
        else
        {
            ++inside;
            if (std::isfinite(exact))  // an excursion shorter than the dense step
            {
                EXPECT_LT((p.sample(exact).position.array() - 300.0).abs().maxCoeff(), 300.0 + 1e-3);
            }
        }
    }
    EXPECT_GT(exits, 10);
    EXPECT_GT(inside, 2);
}

TEST(CSCStateSpace, PitchLimitedPathsStayWithinTheBound)
{
    auto space = variableSpace();
    space->setup();
    SampledStates s(space, 200);
    const double limit = std::sin(space->getMaxPitch());
    int paths = 0;
    for (std::size_t i = 0; i + 1 < s.states.size(); ++i)
    {
        const CSCConnection c = space->connect(s.states[i], s.states[i + 1]);
        if (c.kind != CSCConnection::Kind::Path)
            continue;
        ++paths;
        EXPECT_LE(sampledMaxAbsSinPitch(c.path.csc), limit + 1e-9);
    }
    EXPECT_GT(paths, 100);
}

TEST(CSCStateSpace, CacheGivesTheSameAnswersAcrossThreads)
{
    auto space = variableSpace();
    space->setup();
    SampledStates s(space, 60);
    std::vector<double> expected;
    for (std::size_t i = 0; i + 1 < s.states.size(); ++i)
        expected.push_back(space->distance(s.states[i], s.states[i + 1]));
    std::vector<std::thread> threads;
    std::vector<int> mismatches(4, 0);
    for (int t = 0; t < 4; ++t)
        threads.emplace_back([&, t] {
            ob::State *out = space->allocState();
            for (int rep = 0; rep < 3; ++rep)
                for (std::size_t i = 0; i + 1 < s.states.size(); ++i)
                {
                    const double d = space->distance(s.states[i], s.states[i + 1]);
                    space->interpolate(s.states[i], s.states[i + 1], 0.5, out);
                    if (d != expected[i])
                        ++mismatches[static_cast<std::size_t>(t)];
                }
            space->freeState(out);
        });
    for (auto &th : threads)
        th.join();
    for (int m : mismatches)
        EXPECT_EQ(m, 0);

    // Changing a setting invalidates the cache.
    const double before = space->distance(s.states[0], s.states[1]);
    space->setRadiusModel(csc3d::RadiusModel::fixed(300.0));
    const double after = space->distance(s.states[0], s.states[1]);
    EXPECT_NE(before, after);
}
