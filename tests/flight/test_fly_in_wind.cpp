// Missions planned for a steady wind and flown in it (docs/wind.md section 7): each segment's
// ground path ends on its waypoint, the flight completes clear of every building by an
// independent distance test of the flown positions, keeps within 1 m of the plan, and its load
// factor, computed from the flown positions alone, never exceeds eta. Calm air plans are the
// still-air plans to the bit.
#include "csc3d/core/Units.h"
#include "csc3d/flight/Flight.h"
#include "csc3d/mission/Mission.h"
#include "csc3d/mission/MissionPlanner.h"

#include <gtest/gtest.h>
#include <cmath>
#include <cstring>
#include <string>

#ifndef CSC3D_MISSIONS_DIR
#error "CSC3D_MISSIONS_DIR must name the shipped missions"
#endif

namespace
{
    using namespace csc3d;

    /** The largest load factor of the air-relative motion of \e f flown in \e wind, from the
        flown positions alone: the air position p - W t differentiated twice (central
        differences), n = |a + g ez| / g. */
    double loadFactorFromPositions(const FlightReport &f, const Eigen::Vector3d &wind, double g)
    {
        double most = 0.0;
        for (std::size_t i = 1; i + 1 < f.samples.size(); ++i)
        {
            const FlightSample &a = f.samples[i - 1], &b = f.samples[i], &c = f.samples[i + 1];
            const double h = b.time - a.time;
            auto air = [&](const FlightSample &s) { return Eigen::Vector3d(s.state.position - wind * s.time); };
            const Eigen::Vector3d acc = (air(c) - 2.0 * air(b) + air(a)) / (h * h);
            most = std::max(most, (acc + g * Eigen::Vector3d::UnitZ()).norm() / g);
        }
        return most;
    }

    /** The least distance of the flown positions from the obstacles' surfaces (each a cylinder
        with its safety margin), negative inside one. */
    double leastDistance(const FlightReport &f, const World &world)
    {
        double least = std::numeric_limits<double>::infinity();
        for (const FlightSample &s : f.samples)
            for (const Obstacle &o : world.obstacles())
            {
                const Eigen::Vector3d &p = s.state.position;
                const double radial = (p.head<2>() - o.centre).norm() - o.radius, above = p.z() - o.height;
                const double d = radial > 0.0 && above > 0.0 ? std::hypot(radial, above) : std::max(radial, above);
                least = std::min(least, d);
            }
        return least;
    }
}  // namespace

TEST(FlyInWind, TourPlannedForItsWindIsFlownOnItsPlan)
{
    const Mission m = Mission::load(std::string(CSC3D_MISSIONS_DIR) + "/tour.yaml");
    for (const Eigen::Vector3d &wind : {Eigen::Vector3d(0.0, 6.0, 0.0), Eigen::Vector3d(-6.36, 6.36, 0.0)})
    {
        setPlannerSeed(1);
        MissionPlannerOptions o;
        o.wind = wind;
        o.trackingClearance = FlightPlanMargins::clearance;
        o.loadMargin = FlightPlanMargins::loadMargin;
        o.maxPitch = FlightLimits().maxPitch;
        const MissionReport plan = MissionPlanner(m, o).plan(m);
        ASSERT_TRUE(plan.ok());
        for (std::size_t i = 0; i < plan.segments.size(); ++i)
        {
            const SegmentReport &s = plan.segments[i];
            EXPECT_LT((s.sample(s.length).position - m.waypoints[i + 1].configuration.position).norm(), 1e-5);
            EXPECT_LT((s.sample(s.length).tangent - m.waypoints[i + 1].configuration.direction).norm(), 1e-6);
            EXPECT_TRUE(s.flyability.flyable()) << "segment " << i + 1;
        }
        FlightOptions fo;
        fo.wind = wind;
        const FlightReport f = flyMission(plan, m.world, fo);
        EXPECT_EQ(f.end, FlightEnd::Completed);
        EXPECT_TRUE(f.total.clear);
        EXPECT_GT(leastDistance(f, m.world), 0.0);
        EXPECT_LT(f.total.maxCrossTrack, 1.0);
        EXPECT_LE(loadFactorFromPositions(f, wind, m.vehicle.gravity()), m.vehicle.loadFactor() + 2e-3);
        // the still-air plan in the same wind strays far from its path
        FlightOptions still;
        still.wind = wind;
        setPlannerSeed(1);
        EXPECT_GT(flyMission(MissionPlanner(m).plan(m), m.world, still).total.maxCrossTrack, 5.0);
    }
}

TEST(FlyInWind, CalmPlansAreStillAirPlansToTheBit)
{
    const Mission m = Mission::load(std::string(CSC3D_MISSIONS_DIR) + "/c_wider_turn.yaml");
    MissionPlannerOptions calm;
    calm.wind = Eigen::Vector3d::Zero();
    const MissionReport a = MissionPlanner(m, calm).plan(m), b = MissionPlanner(m).plan(m);
    ASSERT_EQ(a.segments.size(), b.segments.size());
    for (std::size_t i = 0; i < a.segments.size(); ++i)
    {
        const double la = a.segments[i].length, lb = b.segments[i].length;
        EXPECT_EQ(std::memcmp(&la, &lb, sizeof la), 0);
        EXPECT_EQ(a.segments[i].method, b.segments[i].method);
    }
}

TEST(FlyInWind, AWindAtTheAirspeedIsRefused)
{
    const Mission m = Mission::load(std::string(CSC3D_MISSIONS_DIR) + "/tour.yaml");
    MissionPlannerOptions o;
    o.wind = Eigen::Vector3d(15.0, 0.0, 0.0);
    EXPECT_THROW(MissionPlanner(m, o), std::invalid_argument);
    EXPECT_THROW(Mission::parse("vehicle: {airspeed: 15, load_factor: 1.2}\nwind: [0, 16, 0]\nwaypoints:\n"
                                "  - {name: A, position: [0, 0, 100], heading: 0}\n"
                                "  - {name: B, position: [900, 0, 100], heading: 0}\n"),
                 MissionError);
    const std::string waypoints = "waypoints:\n  - {name: A, position: [0, 0, 100], heading: 0}\n"
                                  "  - {name: B, position: [900, 0, 100], heading: 0}\n";
    const Mission windy = Mission::parse("vehicle: {airspeed: 15, load_factor: 1.2}\nwind: [3, -1, 0]\n"
                                         "directions: heading\n" + waypoints);
    EXPECT_EQ(windy.wind, Eigen::Vector3d(3.0, -1.0, 0.0));
    EXPECT_EQ(windy.directions, DirectionKind::AirHeading);
    try
    {
        Mission::parse("vehicle: {airspeed: 15, load_factor: 1.2}\ndirections: sideways\n" + waypoints, "m.yaml");
        FAIL() << "directions: sideways was accepted";
    }
    catch (const MissionError &e)
    {
        EXPECT_EQ(e.line(), 2);
        EXPECT_NE(std::string(e.what()).find("'course'"), std::string::npos) << e.what();
    }
}
