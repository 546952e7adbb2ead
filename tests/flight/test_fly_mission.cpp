// Flying planned missions: the shipped missions in still air stay on their paths and clear of
// the obstacles at a load factor never above eta; mission (a) joined at the fixed radius rh,
// tighter than its steep planes allow, saturates and drifts off.
#include "csc3d/flight/Flight.h"

#include "csc3d/mission/MissionPlanner.h"
#include "csc3d/mission/Mission.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

using namespace csc3d;

namespace
{
    const std::string kMissions = CSC3D_MISSIONS_DIR;

    MissionReport planned(const Mission &m, RadiusModel::Kind radii)
    {
        setPlannerSeed(1);
        MissionPlannerOptions o;
        o.radii = radii;
        return MissionPlanner(m, o).plan(m);
    }

    void expectWithinLimits(const FlightReport &f)
    {
        const double roll = f.limits.maxRollRate / f.options.rate;
        for (std::size_t i = 1; i < f.samples.size(); ++i)
            ASSERT_LE(std::abs(f.samples[i].control.bank - f.samples[i - 1].control.bank), roll * (1.0 + 1e-12))
                << "t = " << f.samples[i].time;
        for (const FlightSample &s : f.samples)
        {
            ASSERT_LE(std::abs(s.control.loadFactor), f.vehicle.loadFactor()) << "t = " << s.time;
            ASSERT_LE(std::abs(s.control.bank), f.limits.maxBank) << "t = " << s.time;
            ASSERT_LE(std::abs(s.state.pitch), f.limits.maxPitch) << "t = " << s.time;
            ASSERT_TRUE(s.state.position.allFinite());
        }
    }
}  // namespace

TEST(FlyMission, TheTourInStillAirStaysOnItsPathAndClearOfWhatThePlanClears)
{
    const Mission m = Mission::load(kMissions + "/tour.yaml");
    const MissionReport r = planned(m, RadiusModel::Kind::PlaneDependent);
    ASSERT_TRUE(r.ok());
    const FlightReport f = flyMission(r, m.world, FlightOptions());
    EXPECT_EQ(f.end, FlightEnd::Completed);
    ASSERT_EQ(f.segments.size(), r.segments.size());
    expectWithinLimits(f);
    for (const FlightFigures &s : f.segments)
    {
        EXPECT_GT(s.time, 0.0);
        EXPECT_LT(s.maxCrossTrack, 1.0) << "segment " << s.index + 1;
        EXPECT_LE(s.rmsCrossTrack, s.maxCrossTrack);
        // The flight goes no deeper into an obstacle's margin than its tracking error, and
        // touches one only where the plan itself passes within that error of it.
        EXPECT_GT(s.minClearance, -s.maxCrossTrack) << "segment " << s.index + 1;
        if (!s.clear)
        {
            const SegmentReport &planned = r.segments[s.index];
            double least = 1e300;
            for (double at = 0.0; at <= planned.length; at += 0.05)
                least = std::min(least, m.world.clearance(planned.sample(at).position));
            EXPECT_LT(least, s.maxCrossTrack) << "segment " << s.index + 1;
        }
    }
    // The flight takes about the planned length at the airspeed, and ends at the last waypoint.
    EXPECT_NEAR(f.total.time, r.totalLength / m.vehicle.airspeed(), 2.0);
    EXPECT_LT((f.samples.back().state.position - m.waypoints.back().configuration.position).norm(), 1.0);
    // The path is planned at the load limit: the guidance uses (nearly) all of it.
    EXPECT_GT(f.total.maxLoadFactor, 0.99 * m.vehicle.loadFactor());
}

// The default roll-rate limit (75 degrees a second) holds on the tour. Without the roll
// anticipation of the guidance the bank is held to the limit at arc ends and the tour strays
// further from its plan; with anticipation it rolls below the limit; with no roll-rate limit at
// all the bank jumps.
TEST(FlyMission, TheBankRollsWithinItsLimitAndTheGuidanceAnticipatesIt)
{
    const Mission m = Mission::load(kMissions + "/tour.yaml");
    const MissionReport r = planned(m, RadiusModel::Kind::PlaneDependent);
    ASSERT_TRUE(r.ok());
    auto largestRoll = [](const FlightReport &f) {
        double most = 0.0;
        for (std::size_t i = 1; i < f.samples.size(); ++i)
            most = std::max(most, std::abs(f.samples[i].control.bank - f.samples[i - 1].control.bank));
        return most * f.options.rate;
    };
    const FlightReport limited = flyMission(r, m.world, FlightOptions());
    expectWithinLimits(limited);
    FlightOptions unanticipated;
    unanticipated.guidance.anticipateRoll = false;
    const FlightReport late = flyMission(r, m.world, unanticipated);
    expectWithinLimits(late);
    EXPECT_NEAR(largestRoll(late), defaultMaxRollRate, 1e-9);
    EXPECT_GT(late.total.maxCrossTrack, 2.0 * limited.total.maxCrossTrack);
    FlightOptions free;
    free.limits = FlightLimits::of(m.vehicle);
    free.limits.maxRollRate = std::numeric_limits<double>::infinity();
    free.explicitLimits = true;
    EXPECT_GT(largestRoll(flyMission(r, m.world, free)), 5.0 * defaultMaxRollRate);
}

TEST(FlyMission, EveryShippedMissionFliesClearInStillAir)
{
    for (const char *name : {"a_free_space", "b_other_variant", "c_wider_turn", "d_planner", "e_city"})
    {
        const Mission m = Mission::load(kMissions + "/" + name + ".yaml");
        const MissionReport r = planned(m, RadiusModel::Kind::PlaneDependent);
        ASSERT_TRUE(r.ok()) << name;
        const FlightReport f = flyMission(r, m.world, FlightOptions());
        EXPECT_TRUE(f.ok()) << name;
        expectWithinLimits(f);
    }
}

TEST(FlyMission, APathJoinedTighterThanThePlanesAllowSaturatesAndDrifts)
{
    // Mission (a) climbs and dives between its waypoints: its arcs lie in steep planes, where
    // rh is far tighter than r(psi).
    const Mission m = Mission::load(kMissions + "/a_free_space.yaml");
    ReferencePath tight, feasible;
    ASSERT_TRUE(shortestPathsBetween(m.configurations(), RadiusModel::fixed(m.vehicle.rh()), tight));
    ASSERT_TRUE(shortestPathsBetween(m.configurations(), RadiusModel::planeDependent(m.vehicle), feasible));
    const FlightReport t = flyPath(tight, m.vehicle, FlightOptions());
    const FlightReport f = flyPath(feasible, m.vehicle, FlightOptions());
    expectWithinLimits(t);
    expectWithinLimits(f);
    EXPECT_GT(t.total.maxDemandedLoadFactor, 1.05 * m.vehicle.loadFactor()) << "the command asks beyond eta";
    EXPECT_GT(t.total.saturatedTime, 10.0 * std::max(f.total.saturatedTime, 1.0));
    EXPECT_GT(t.total.maxCrossTrack, 10.0 * std::max(f.total.maxCrossTrack, 1.0));
}

TEST(FlyMission, BadOptionsAreRefusedBeforeFlying)
{
    ReferencePath line;
    line.appendLine({0, 0, 100}, {1, 0, 0}, 1000.0);
    const Vehicle v;
    FlightOptions o;
    o.rate = 0.5;
    EXPECT_THROW(flyPath(line, v, o), std::invalid_argument);
    o = FlightOptions();
    o.rate = std::nan("");
    EXPECT_THROW(flyPath(line, v, o), std::invalid_argument);
    o = FlightOptions();
    o.wind = {0.9 * v.airspeed(), 0, 0};
    EXPECT_THROW(flyPath(line, v, o), std::invalid_argument);
    for (double rollRate : {0.0, -1.0, std::nan("")})
    {
        o = FlightOptions();
        o.limits.maxRollRate = rollRate;
        EXPECT_THROW(flyPath(line, v, o), std::invalid_argument) << "roll-rate limit " << rollRate;
    }
    o = FlightOptions();
    o.rate = 1000.0;
    ReferencePath longLine;
    longLine.appendLine({0, 0, 100}, {1, 0, 0}, 1e6);
    EXPECT_THROW(flyPath(longLine, v, o), std::invalid_argument) << "more than FlightBounds::maxSteps steps";
    EXPECT_THROW(flyPath(ReferencePath(), v, FlightOptions()), std::invalid_argument);
    MissionReport failed;
    failed.segments.resize(1);
    EXPECT_THROW(missionPath(failed), std::invalid_argument);
}
