// The mission planner: each fallback on a mission built to need it, every result checked by an
// independent brute force (a point every 5 cm, analytic point-in-cylinder), continuity at every
// waypoint, pairs closer than 4 rv, unsolvable segments, the fixed-radius mode and bad options.
#include "MissionTestUtil.h"

#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/Units.h"
#include "csc3d/mission/MissionPlanner.h"
#include "csc3d/report/MissionOutput.h"
#include "csc3d/mission/Mission.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <stdexcept>

using namespace csc3d;
using namespace csc3d_mission_test;

namespace
{
    /** Options for tests: planner runs kept short. */
    MissionPlannerOptions testOptions()
    {
        MissionPlannerOptions o;
        o.plannerTimeLimit = 1.5;
        o.plannerSolutions = 2;
        return o;
    }

    bool contains(const std::string &s, const std::string &part) { return s.find(part) != std::string::npos; }

    /** The four variants of a pair at scale \e k, by the core solver. */
    CSCSolution variantsAt(const MissionPlanner &p, const Configuration &a, const Configuration &b, double k)
    {
        return CSCSolver(p.radiusModel(k)).solve(a, b);
    }
}  // namespace

// (a) Free space: every segment is the shortest variant, continuous, and above the ground.
TEST(MissionPlanner, FreeSpaceTakesTheShortestVariantEverywhere)
{
    const Mission m = Mission::load(shippedFile("a_free_space.yaml"));
    const MissionPlanner planner(m, testOptions());
    const MissionReport r = planner.plan(m);
    ASSERT_EQ(r.segments.size(), 5u);
    EXPECT_TRUE(r.ok());
    for (const SegmentReport &s : r.segments)
    {
        EXPECT_EQ(s.method, SegmentMethod::Variant) << s.from;
        EXPECT_TRUE(s.shortestVariant) << s.from;
        EXPECT_EQ(s.pieces.size(), 1u);
        EXPECT_EQ(s.scale, 1.0);
        EXPECT_FALSE(s.closerThan4rv);
        const CSCSolution sol = variantsAt(planner, s.start, s.goal, 1.0);
        EXPECT_NEAR(s.length, sol.shortest().length(), 1e-9 * s.length);
        EXPECT_TRUE(s.attempts.empty());
    }
    expectContinuous(m.waypoints, r);
    expectBruteForceFree(m.world, r);
}

// Fallback 1: the shortest variant hits the block (the brute force agrees), the next in order
// of length dips below the minimum altitude, the one after that clears.
TEST(MissionPlanner, OtherVariantInOrderOfLength)
{
    const Mission m = Mission::load(dataFile("other_variant.yaml"));
    const MissionPlanner planner(m, testOptions());
    const MissionReport r = planner.plan(m);
    ASSERT_EQ(r.segments.size(), 1u);
    const SegmentReport &s = r.segments[0];
    ASSERT_EQ(s.method, SegmentMethod::Variant) << failureText(s);
    EXPECT_FALSE(s.shortestVariant);
    ASSERT_EQ(s.pieces.size(), 1u);

    const CSCSolution sol = variantsAt(planner, s.start, s.goal, 1.0);
    ASSERT_TRUE(sol.ok());
    // The brute force confirms that the shortest variant collides ...
    EXPECT_TRUE(contains(bruteProblem(m.world, sol.shortest()), "block")) << bruteProblem(m.world, sol.shortest());
    // ... and every variant shorter than the one taken is invalid.
    int shorter = 0;
    for (const CSCPath &p : sol.variants)
        if (p.ok() && p.length() < s.length - 1e-9)
        {
            ++shorter;
            EXPECT_FALSE(bruteProblem(m.world, p).empty()) << variantName(p.variant);
        }
    EXPECT_GE(shorter, 2);
    EXPECT_EQ(s.attempts.size(), static_cast<std::size_t>(shorter));
    ASSERT_FALSE(s.flags.empty());
    EXPECT_TRUE(contains(flagTexts(s)[0], "shortest short-short hits block")) << flagTexts(s)[0];
    expectContinuous(m.waypoints, r);
    expectBruteForceFree(m.world, r);
}

// Fallback 2: every variant at k = 1 collides; the smallest k whose shortest variant clears, to
// the stated tolerance.
TEST(MissionPlanner, WiderTurnSmallestScaleThatClears)
{
    const Mission m = Mission::load(dataFile("wider_turn.yaml"));
    MissionPlannerOptions o = testOptions();
    o.tryPlanner = false;  // must not be needed
    const MissionPlanner planner(m, o);
    const MissionReport r = planner.plan(m);
    ASSERT_EQ(r.segments.size(), 1u);
    const SegmentReport &s = r.segments[0];
    ASSERT_EQ(s.method, SegmentMethod::WiderTurn) << failureText(s);
    EXPECT_GT(s.scale, 1.0);
    EXPECT_LE(s.scale, o.maxScale);
    EXPECT_TRUE(s.shortestVariant);
    ASSERT_EQ(s.pieces.size(), 1u);

    // All four variants at the vehicle's radii collide (brute force).
    const CSCSolution at1 = variantsAt(planner, s.start, s.goal, 1.0);
    for (const CSCPath &p : at1.variants)
        if (p.ok())
        {
            EXPECT_FALSE(bruteProblem(m.world, p).empty()) << variantName(p.variant);
        }

    // The piece is the shortest variant at k, with radii k r(psi) of its planes.
    const CSCSolution atK = variantsAt(planner, s.start, s.goal, s.scale);
    EXPECT_NEAR(atK.shortest().length(), s.length, 1e-9 * s.length);
    const Vehicle v = m.vehicle;
    const CSCPath &p = s.pieces[0].csc;
    EXPECT_NEAR(p.r1(), s.scale * v.turnRadiusForNormal(p.arc1.normal()), 1e-9 * p.r1());
    EXPECT_NEAR(p.r2(), s.scale * v.turnRadiusForNormal(p.arc2.normal()), 1e-9 * p.r2());

    // Smallest to the tolerance: just below k (by twice the tolerance) the shortest still hits.
    const CSCSolution below = variantsAt(planner, s.start, s.goal, s.scale - 2.0 * o.scaleTolerance);
    EXPECT_FALSE(bruteProblem(m.world, below.shortest()).empty());
    expectContinuous(m.waypoints, r);
    expectBruteForceFree(m.world, r);
}

// Fallback 3: nothing but the planner gets round the drum; a chain of CSC pieces, each clear by
// the brute force, within the time limit and the pitch bound. With the default planner and with
// csc3d's BoundedRRTstar.
TEST(MissionPlanner, PlannerGoesRoundWhatNothingElseClears)
{
    if (!hasPlannerFallback())
        GTEST_SKIP() << "built without the planner fallback (no OMPL)";
    const Mission m = Mission::load(dataFile("planner.yaml"));
    for (const std::string &name : {testOptions().planner, std::string("BoundedRRTstar")})
    {
        SCOPED_TRACE(name);
        MissionPlannerOptions o = testOptions();
        o.planner = name;
        const MissionPlanner planner(m, o);
        const auto t0 = std::chrono::steady_clock::now();
        const MissionReport r = planner.plan(m);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        ASSERT_EQ(r.segments.size(), 1u);
        const SegmentReport &s = r.segments[0];
        ASSERT_EQ(s.method, SegmentMethod::Planner) << failureText(s);
        EXPECT_EQ(s.planner, o.planner);
        EXPECT_GE(s.pieces.size(), 2u);
        EXPECT_GE(s.plannerStates, 2u);
        EXPECT_LT(seconds, o.plannerTimeLimit + 1.0);
        // What was tried first: four variants and the wider turns.
        ASSERT_GE(s.attempts.size(), 2u);
        EXPECT_TRUE(contains(attemptTexts(s).back(), "no wider turn with k up to 3 clears")) << attemptTexts(s).back();
        // A CSC path is never shorter than the chord; the drum forces a detour.
        EXPECT_GT(s.length, (s.goal.position - s.start.position).norm());
        EXPECT_LE(s.maxPitch, o.plannerMaxPitch + 1e-9);
        for (const FlyablePath &p : s.pieces)
            EXPECT_TRUE(m.world.checkPath(p).valid);
        expectContinuous(m.waypoints, r);
        expectBruteForceFree(m.world, r);
    }
}

// Pairs closer than 4 rv are planned and flagged.
TEST(MissionPlanner, ClosePairsArePlannedAndFlagged)
{
    const Mission m = Mission::load(dataFile("close_pair.yaml"));
    const MissionPlanner planner(m, testOptions());
    const MissionReport r = planner.plan(m);
    ASSERT_EQ(r.segments.size(), 2u);
    EXPECT_TRUE(r.ok()) << failureText(r.segments[0]) << failureText(r.segments[1]);
    for (const SegmentReport &s : r.segments)
    {
        EXPECT_TRUE(s.closerThan4rv) << s.from;
        EXPECT_LT(s.separation, 4.0 * m.vehicle.rv());
        ASSERT_FALSE(s.flags.empty());
        EXPECT_EQ(flagTexts(s)[0], "closer than 4 rv");
    }
    expectContinuous(m.waypoints, r);
    expectBruteForceFree(m.world, r);
}

// A pair that has no CSC path at all (13 cm apart, flying nearly opposite ways: every variant's
// straight segment reverses or the solver does not converge) still gets a path from the planner.
TEST(MissionPlanner, PairWithoutAnyCSCPathGoesToThePlanner)
{
    if (!hasPlannerFallback())
        GTEST_SKIP() << "built without the planner fallback (no OMPL)";
    World world;
    world.setBounds({-600, -600, 0}, {600, 600, 600});
    const Vehicle vehicle;
    const std::vector<Waypoint> wps = {
        {"P", Configuration({0, 0, 200}, {-0.587919, 0.727507, -0.353673}), 0},
        {"Q", Configuration({0.0988218, -0.0189626, 200.095}, {0.586431, -0.728744, 0.353598}), 0}};
    const MissionPlanner planner(vehicle, world, testOptions());
    const CSCSolution direct = variantsAt(planner, wps[0].configuration, wps[1].configuration, 1.0);
    const MissionReport r = planner.plan(wps);
    const SegmentReport &s = r.segments[0];
    EXPECT_TRUE(s.closerThan4rv);
    ASSERT_FALSE(direct.ok()) << "the solver finds a direct path here (" << direct.shortest().length() << " m)";
    EXPECT_TRUE(contains(flagTexts(s).at(1), "no CSC variant")) << flagTexts(s).at(1);
    ASSERT_EQ(s.method, SegmentMethod::Planner) << failureText(s);
    EXPECT_GE(s.pieces.size(), 2u);
    expectContinuous(wps, r);
    expectBruteForceFree(world, r);
}

// Continuity and collision-freedom over the whole tour (every fallback) and the city.
TEST(MissionPlanner, TourAndCityAreContinuousAndClear)
{
    if (!hasPlannerFallback())
        GTEST_SKIP() << "built without the planner fallback (no OMPL)";
    for (const char *name : {"tour.yaml", "e_city.yaml"})
    {
        const Mission m = Mission::load(shippedFile(name));
        const MissionPlanner planner(m, testOptions());
        const MissionReport r = planner.plan(m);
        EXPECT_TRUE(r.ok()) << name;
        if (std::string(name) == "tour.yaml")
        {
            EXPECT_EQ(r.count(SegmentMethod::WiderTurn), 1u);
            EXPECT_EQ(r.count(SegmentMethod::Planner), 1u);
            EXPECT_FALSE(r.segments[0].shortestVariant);
            EXPECT_TRUE(r.segments[4].closerThan4rv);
        }
        double total = 0.0;
        for (const SegmentReport &s : r.segments)
            total += s.length;
        EXPECT_NEAR(total, r.totalLength, 1e-9 * total);
        expectContinuous(m.waypoints, r);
        expectBruteForceFree(m.world, r);
    }
}

// A segment that cannot be joined fails with a message naming its waypoints and why; the others
// are planned all the same.
TEST(MissionPlanner, UnsolvableSegmentIsReportedAndTheRestPlanned)
{
    if (!hasPlannerFallback())
        GTEST_SKIP() << "built without the planner fallback (no OMPL)";
    const Mission m = Mission::load(dataFile("unsolvable.yaml"));
    MissionPlannerOptions o = testOptions();
    o.plannerTimeLimit = 1.2;  // long enough for one progress message
    std::vector<std::string> progress;
    o.progress = [&](const std::string &message) { progress.push_back(message); };
    const MissionPlanner planner(m, o);
    MissionReport r;
    ASSERT_NO_THROW(r = planner.plan(m));
    ASSERT_EQ(progress.size(), 1u);
    EXPECT_TRUE(contains(progress[0], "B -> C: RRTConnect still searching (1")) << progress[0];
    EXPECT_TRUE(contains(progress[0], "of 1.2 s)")) << progress[0];
    ASSERT_EQ(r.segments.size(), 3u);
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.failures(), 1u);
    EXPECT_TRUE(r.segments[0].ok());
    EXPECT_TRUE(r.segments[2].ok());
    const SegmentReport &s = r.segments[1];
    EXPECT_EQ(s.method, SegmentMethod::Failed);
    EXPECT_TRUE(s.pieces.empty());
    EXPECT_EQ(s.length, 0.0);
    EXPECT_TRUE(contains(failureText(s), "B -> C: no collision-free path")) << failureText(s);
    EXPECT_TRUE(contains(failureText(s), "cliff")) << failureText(s);
    EXPECT_TRUE(contains(failureText(s), "no wider turn")) << failureText(s);
    EXPECT_TRUE(contains(failureText(s), "RRTConnect found no path within the time limit (1.2 s)")) << failureText(s);
    EXPECT_NEAR(r.totalLength, r.segments[0].length + r.segments[2].length, 1e-9);
    expectContinuous(m.waypoints, r);
    expectBruteForceFree(m.world, r);

    // Without the planner the failure is immediate and says so too.
    o.tryPlanner = false;
    const SegmentReport quick = MissionPlanner(m, o).planSegment(m.waypoints[1], m.waypoints[2], 1);
    EXPECT_EQ(quick.method, SegmentMethod::Failed);
    EXPECT_TRUE(contains(failureText(quick), "B -> C")) << failureText(quick);
    EXPECT_LT(quick.timeMs, 400.0);
}

// A waypoint that is not a valid position (possible through the API, not through a mission
// file) fails its segments with a message naming it.
TEST(MissionPlanner, InvalidWaypointIsReported)
{
    World world;
    world.addCylinder("silo", {500, 0}, 30, 300);
    const std::vector<Waypoint> wps = {{"A", Configuration({0, 0, 100}, {1, 0, 0}), 0},
                                       {"B", Configuration({500, 0, 100}, {1, 0, 0}), 0},
                                       {"C", Configuration({1200, 0, 100}, {1, 0, 0}), 0}};
    const MissionReport r = MissionPlanner(Vehicle(), world, testOptions()).plan(wps);
    ASSERT_EQ(r.segments.size(), 2u);
    for (const SegmentReport &s : r.segments)
    {
        EXPECT_FALSE(s.ok());
        EXPECT_TRUE(contains(failureText(s), "waypoint B is not a valid position (inside silo)")) << failureText(s);
    }
}

// With RadiusModel::Kind::Fixed every arc has radius rv (k rv for a wider turn), and the mission is
// still continuous and clear.
TEST(MissionPlanner, FixedRadiusModeUsesRvEverywhere)
{
    if (!hasPlannerFallback())
        GTEST_SKIP() << "built without the planner fallback (no OMPL)";
    const Mission m = Mission::load(shippedFile("tour.yaml"));
    MissionPlannerOptions o = testOptions();
    o.radii = RadiusModel::Kind::Fixed;
    const MissionReport r = MissionPlanner(m, o).plan(m);
    EXPECT_EQ(r.radii, RadiusModel::Kind::Fixed);
    EXPECT_STREQ(r.radiusModelName(), "fixed");
    for (const SegmentReport &s : r.segments)
        for (const FlyablePath &piece : s.pieces)
        {
            const CSCPath &p = piece.csc;
            EXPECT_NEAR(p.r1(), s.scale * m.vehicle.rv(), 1e-9);
            EXPECT_NEAR(p.r2(), s.scale * m.vehicle.rv(), 1e-9);
        }
    expectContinuous(m.waypoints, r);
    expectBruteForceFree(m.world, r);
}

// A bound on the flight-path angle everywhere (beyond the paper): paths steeper than it are
// treated as colliding.
TEST(MissionPlanner, PitchBoundIsRespected)
{
    const Mission m = Mission::load(shippedFile("a_free_space.yaml"));
    MissionPlannerOptions o = testOptions();
    o.maxPitch = csc3d::degToRad(45.0);
    const MissionReport r = MissionPlanner(m, o).plan(m);
    for (const SegmentReport &s : r.segments)
        if (s.ok())
        {
            EXPECT_LE(s.maxPitch, o.maxPitch + 1e-9) << s.from;
        }
    expectContinuous(m.waypoints, r);
}

TEST(MissionPlanner, MaxAbsPitchIsExact)
{
    const CSCSolver solver(RadiusModel::planeDependent(Vehicle()));
    const CSCSolution sol = solver.solve(Configuration({0, 0, 0}, {1, 0, 0}), Configuration({300, 100, 400}, {0, 1, 0.3}));
    for (const CSCPath &p : sol.variants)
    {
        if (!p.ok())
            continue;
        double sampled = 0.0;
        for (int i = 0; i <= 20000; ++i)
            sampled = std::max(sampled, std::abs(p.sample(p.length() * i / 20000.0).tangent.z()));
        EXPECT_NEAR(std::sin(maxAbsPitch(p)), sampled, 1e-6) << variantName(p.variant);
        EXPECT_GE(std::sin(maxAbsPitch(p)), sampled - 1e-12);
    }
}

TEST(MissionPlanner, RejectsBadOptionsAndShortMissions)
{
    const Vehicle v;
    const World w;
    auto make = [&](auto change) {
        MissionPlannerOptions o;
        change(o);
        return MissionPlanner(v, w, o);
    };
    EXPECT_THROW(make([](MissionPlannerOptions &o) { o.maxScale = 0.5; }), std::invalid_argument);
    EXPECT_THROW(make([](MissionPlannerOptions &o) { o.scaleStep = 0.0; }), std::invalid_argument);
    EXPECT_THROW(make([](MissionPlannerOptions &o) { o.scaleTolerance = -1.0; }), std::invalid_argument);
    EXPECT_THROW(make([](MissionPlannerOptions &o) { o.plannerTimeLimit = 0.0; }), std::invalid_argument);
    EXPECT_THROW(make([](MissionPlannerOptions &o) { o.plannerSolutions = 0; }), std::invalid_argument);
    EXPECT_THROW(make([](MissionPlannerOptions &o) { o.maxPitch = 2.0; }), std::invalid_argument);
    EXPECT_THROW(make([](MissionPlannerOptions &o) { o.plannerMaxPitch = 0.0; }), std::invalid_argument);
    if (hasPlannerFallback())
    {
        try
        {
            make([](MissionPlannerOptions &o) { o.planner = "NoSuchPlanner"; });
            ADD_FAILURE() << "an unknown planner was accepted";
        }
        catch (const std::invalid_argument &e)
        {
            EXPECT_TRUE(contains(e.what(), "unknown planner 'NoSuchPlanner'")) << e.what();
            EXPECT_TRUE(contains(e.what(), "RRTConnect")) << e.what();
        }
    }
    const MissionPlanner p(v, w);
    EXPECT_THROW(p.plan(std::vector<Waypoint>{}), std::invalid_argument);
    EXPECT_THROW(p.plan(std::vector<Waypoint>{{"only", Configuration(), 0}}), std::invalid_argument);
}

// Buildings called like the world's limits are buildings: a path through one is avoided and
// reported as hitting that building, and a waypoint inside one is inside it.
TEST(MissionPlanner, BuildingsNamedLikeTheLimitsAreBuildings)
{
    for (const std::string name : {"ground", "bounds", "min_altitude"})
    {
        World world;
        world.setMinAltitude(20);
        world.setBounds({-2000, -2000, 0}, {3000, 2000, 1000});
        world.addBuilding("other", {0, 1500}, 10, 50);
        world.addBuilding(name, {600, 0}, 60, 400);
        const std::vector<Waypoint> wps = {{"A", Configuration({0, 0, 100}, {1, 0, 0}), 0},
                                           {"B", Configuration({1200, 0, 100}, {1, 0, 0}), 0},
                                           {"C", Configuration({600, 0, 200}, {1, 0, 0}), 0}};
        const MissionPlanner planner(Vehicle(), world, testOptions());
        const SegmentReport s = planner.planSegment(wps[0], wps[1]);
        ASSERT_TRUE(s.ok()) << name << ": " << failureText(s);
        ASSERT_FALSE(s.attempts.empty()) << name;
        const Attempt &first = s.attempts.front();
        EXPECT_EQ(first.stage, FallbackStage::Variant) << name;
        EXPECT_EQ(first.problem.kind, PathProblem::Kind::Hits) << name;
        EXPECT_EQ(first.problem.hit, HitKind::Obstacle) << name;
        EXPECT_EQ(first.problem.obstacle, 1) << name;
        EXPECT_TRUE(contains(attemptTexts(s).front(), "hits " + name + " at s = ")) << attemptTexts(s).front();
        MissionReport r;
        r.segments.push_back(s);
        expectBruteForceFree(world, r);

        const SegmentReport inside = planner.planSegment(wps[1], wps[2], 1);
        EXPECT_FALSE(inside.ok());
        EXPECT_EQ(inside.failure.kind, SegmentFailure::Kind::InvalidWaypoint);
        EXPECT_TRUE(inside.failure.goal);
        EXPECT_EQ(inside.failure.hit.kind, HitKind::Obstacle);
        EXPECT_EQ(inside.failure.hit.obstacle, 1);
        EXPECT_EQ(failureText(inside), "B -> C: waypoint C is not a valid position (inside " + name + ")");
    }
}
