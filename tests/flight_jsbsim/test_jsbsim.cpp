// The six-degree-of-freedom aircraft (docs/fly6dof.md): the exchange with JSBSim fails with a
// clear error when the executable or the aircraft file is missing or broken; the Aerosonde's
// trim is steady level flight at its airspeed, and its angle of attack is the one the book's
// coefficients give, worked out here; a steady turn at the planner's load factor has the
// point mass's radius; the inner loops' step responses are within their bounds; and a shipped
// mission is flown clear. Without a JSBSim executable in the build the tests skip, saying so.
#include "csc3d/flight/Flight.h"
#include "csc3d/flight_jsbsim/JSBSimAircraft.h"
#include "csc3d/mission/Mission.h"
#include "csc3d/mission/MissionPlanner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#ifndef CSC3D_JSBSIM_FOUND
#define CSC3D_JSBSIM_FOUND 0
#endif

namespace
{
    using namespace csc3d;
    namespace fs = std::filesystem;

#define REQUIRE_JSBSIM()                                                                                  \
    do                                                                                                    \
    {                                                                                                     \
        if (!CSC3D_JSBSIM_FOUND)                                                                          \
            GTEST_SKIP() << "no JSBSim executable in this build (scripts/install-deps.sh installs it)";    \
    } while (false)

    /** The message of the JSBSimError \e f throws ("" when it throws none). */
    template <class F>
    std::string errorOf(F &&f)
    {
        try
        {
            f();
        }
        catch (const JSBSimError &e)
        {
            return e.what();
        }
        return "";
    }

    /** A folder of its own under the temporary folder. */
    fs::path tempRoot(const std::string &name)
    {
        const fs::path p = fs::temp_directory_path() / ("csc3d-test-" + name + "-" + std::to_string(::getpid()));
        fs::remove_all(p);
        fs::create_directories(p);
        return p;
    }

    /** The least-squares circle through the horizontal positions \e p: its radius. */
    double fittedRadius(const std::vector<Eigen::Vector2d> &p)
    {
        // x^2 + y^2 = 2 a x + 2 b y + c, linear in a, b, c
        Eigen::MatrixXd A(static_cast<Eigen::Index>(p.size()), 3);
        Eigen::VectorXd rhs(static_cast<Eigen::Index>(p.size()));
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            const auto k = static_cast<Eigen::Index>(i);
            A.row(k) << 2 * p[i].x(), 2 * p[i].y(), 1.0;
            rhs(k) = p[i].squaredNorm();
        }
        const Eigen::Vector3d s = A.colPivHouseholderQr().solve(rhs);
        return std::sqrt(s(2) + s(0) * s(0) + s(1) * s(1));
    }

    /** The Aerosonde with its own vehicle, started level and heading east at height \e h in still
        air. */
    std::unique_ptr<JSBSimAircraft> startedAt(double h)
    {
        auto a = std::make_unique<JSBSimAircraft>(JSBSimAircraftOptions().vehicle);
        FlightState s;
        s.position = {0, 0, h};
        a->start(s, Eigen::Vector3d::Zero());
        return a;
    }

    /** Holds height \e h by the load factor while banked \e bank (JSBSim's sense), \e seconds. */
    void holdHeight(JSBSimAircraft &a, double bank, double n0, double h, double seconds,
                    std::vector<Eigen::Vector2d> *track = nullptr)
    {
        const double dt = a.options().setup.rate > 0 ? 1.0 / a.options().setup.rate : 0.01;
        for (double t = 0; t < seconds; t += dt)
        {
            const double n = n0 + 0.02 * (h - a.state().position.z()) - 0.1 * a.groundVelocity().z();
            a.hold({bank, n, a.options().vehicle.airspeed()}, dt);
            if (track)
                track->push_back(a.state().position.head<2>());
        }
    }
}  // namespace

TEST(JSBSim, AMissingExecutableOrAircraftIsAClearError)
{
    JSBSimSetup setup;
    setup.executable = "/nonexistent/JSBSim";
    EXPECT_NE(errorOf([&] { JSBSimSession s(setup, {}); }).find("no executable '/nonexistent/JSBSim'"), std::string::npos);

    JSBSimSetup other;
    other.aircraft = "no-such-aircraft";
    if (CSC3D_JSBSIM_FOUND)
    {
        const std::string e = errorOf([&] { JSBSimSession s(other, {}); });
        EXPECT_NE(e.find("no aircraft file"), std::string::npos) << e;
        EXPECT_NE(e.find("no-such-aircraft.xml"), std::string::npos) << e;
    }
}

TEST(JSBSim, ABrokenAircraftFileIsAClearError)
{
    REQUIRE_JSBSIM();
    const fs::path root = tempRoot("broken");
    fs::create_directories(root / "aircraft" / "cut");
    std::ofstream(root / "aircraft" / "cut" / "cut.xml") << "<?xml version=\"1.0\"?>\n<fdm_config name=\"cut\">\n";
    fs::create_directories(root / "aircraft" / "junk");
    std::ofstream(root / "aircraft" / "junk" / "junk.xml")
        << "<?xml version=\"1.0\"?>\n<fdm_config name=\"junk\" version=\"2.0\">\n<metrics> <wingarea> x </metrics>\n</fdm_config>\n";
    JSBSimSetup setup;
    setup.aircraftRoot = root.string();
    setup.timeout = 10.0;
    setup.aircraft = "cut";
    std::string e = errorOf([&] { JSBSimSession s(setup, {}); });
    EXPECT_NE(e.find("is not a JSBSim aircraft file (no </fdm_config>)"), std::string::npos) << e;
    setup.aircraft = "junk";
    e = errorOf([&] { JSBSimSession s(setup, {}); });
    EXPECT_NE(e.find("JSBSim: it stopped before it answered"), std::string::npos) << e;
    fs::remove_all(root);
}

TEST(JSBSim, AnUnknownPropertyIsNamed)
{
    REQUIRE_JSBSIM();
    JSBSimSession s(JSBSimSetup{}, JSBSimInitial{});
    const std::string e = errorOf([&] { s.get({"velocities/vt-fps", "no/such-property"}); });
    EXPECT_NE(e.find("the property 'no/such-property' is not known"), std::string::npos) << e;
    EXPECT_GT(s.get({"velocities/vt-fps"}).front(), 40.0);  // the run goes on
}

// Trimmed by flying it: steady level flight at 25 m/s, what is left of the accelerations near
// zero, and the angle of attack and elevator of the book's model solved here by hand: lift
// C_L0 + C_La a + C_Lde de = W / (q S) with no pitching moment C_m0 + C_ma a + C_mde de = 0.
TEST(JSBSim, TheTrimIsSteadyLevelFlightAtTheAirspeed)
{
    REQUIRE_JSBSIM();
    JSBSimAircraft a(Vehicle(25.0, 1.5));
    const JSBSimTrim t = a.trim(100.0);
    EXPECT_NEAR(t.airspeed, 25.0, 0.02);
    EXPECT_LT(std::abs(t.udot), 0.01);
    EXPECT_LT(std::abs(t.wdot), 0.01);
    EXPECT_LT(std::abs(t.qdot), 0.01);
    EXPECT_LT(std::abs(t.climbRate), 0.02);
    EXPECT_NEAR(t.altitude, 100.0, 2.0);

    const double rho = 1.2133;  // the standard atmosphere at 100 m
    const double qS = 0.5 * rho * 25.0 * 25.0 * 0.55, W = 13.5 * 9.80665;
    // [3.45 -0.36; -0.38 -0.5] [a; de] = [W / qS - 0.28; 0.02338]
    const double CL = W / qS - 0.28;
    const double det = 3.45 * -0.5 - (-0.36 * -0.38);
    const double alpha = (CL * -0.5 - (-0.36 * 0.02338)) / det;
    const double de = (3.45 * 0.02338 - (-0.38 * CL)) / det;
    EXPECT_NEAR(t.angleOfAttack, alpha, 0.002) << "alpha " << t.angleOfAttack << " against " << alpha;
    EXPECT_NEAR(t.surfaces.elevator, de, 0.003) << "elevator " << t.surfaces.elevator << " against " << de;
    EXPECT_NEAR(t.pitch, t.angleOfAttack, 0.002);  // level: theta = alpha
}

// Banked at acos(1 / eta) with the height held, the Aerosonde turns at the load factor eta and
// with the radius of the point mass, va^2 / (g tan phi), within 3 %: the rudder that keeps the
// sideslip at zero also pushes the aircraft into the turn (C_Ydr), which the point mass has not
// got, and makes the turn about 2 % tighter (docs/fly6dof.md section 4).
TEST(JSBSim, ASteadyTurnHasThePointMassRadius)
{
    REQUIRE_JSBSIM();
    const Vehicle v = JSBSimAircraftOptions().vehicle;
    const auto owned = startedAt(100.0);
    JSBSimAircraft &a = *owned;
    const double phi = std::acos(1.0 / v.loadFactor());
    holdHeight(a, phi, v.loadFactor(), 100.0, 30.0);
    std::vector<Eigen::Vector2d> track;
    holdHeight(a, phi, v.loadFactor(), 100.0, 20.0, &track);
    const double r = fittedRadius(track);
    const double flown = std::abs(a.airframe().bank), va = a.airframe().airspeed;
    const double pointMass = va * va / (9.80665 * std::tan(flown));  // at the bank and airspeed flown
    EXPECT_NEAR(r / pointMass, 1.0, 0.03) << "radius " << r << " m against " << pointMass << " m";
    EXPECT_LT(r, pointMass) << "the rudder's side force tightens the turn";
    EXPECT_NEAR(r / v.rh(), 1.0, 0.03) << "radius " << r << " m against rh " << v.rh() << " m";
    EXPECT_NEAR(a.airframe().loadFactor, v.loadFactor(), 0.02);
    EXPECT_NEAR(std::abs(a.airframe().bank), phi, 0.02);
    EXPECT_NEAR(a.airframe().airspeed, v.airspeed(), 0.1);
    EXPECT_LT(std::abs(a.airframe().sideslip), 0.005);
}

// Two runs under the same commands fly the same, to the digit: each frame's commands are read
// before it and its state after it, whatever the timing of the exchange.
TEST(JSBSim, TwoRunsUnderTheSameCommandsAreTheSame)
{
    REQUIRE_JSBSIM();
    std::vector<std::vector<double>> runs(2);
    for (auto &run : runs)
    {
        const auto a = startedAt(150.0);
        for (int k = 0; k < 40; ++k)
        {
            a->hold({k % 20 < 10 ? 0.5 : -0.3, 1.1, 25.0}, 0.1);
            const FlightState st = a->state();
            run.insert(run.end(), {st.position.x(), st.position.y(), st.position.z(), st.heading, a->airframe().loadFactor});
        }
    }
    ASSERT_EQ(runs[0].size(), runs[1].size());
    for (std::size_t i = 0; i < runs[0].size(); ++i)
        ASSERT_EQ(runs[0][i], runs[1][i]) << "value " << i;
}

// In a steady wind the aircraft starts at its airspeed, along the start's heading through the
// air, carried by the wind over the ground (the wind is set once JSBSim's run has started: its
// initialisation clears it).
TEST(JSBSim, TheWindCarriesTheAircraftFromTheStart)
{
    REQUIRE_JSBSIM();
    JSBSimAircraft a(JSBSimAircraftOptions().vehicle);
    FlightState s;
    s.position = {0, 0, 100};
    s.heading = 1.0;
    const Eigen::Vector3d wind(10.0, -4.0, 0.0);
    a.start(s, wind);
    a.hold({0.0, 1.0, 25.0}, 0.05);
    EXPECT_NEAR(a.airframe().airspeed, 25.0, 0.1);
    EXPECT_NEAR(a.state().heading, 1.0, 0.01);
    const Eigen::Vector3d ground = 25.0 * s.direction() + wind;
    EXPECT_LT((a.groundVelocity() - ground).norm(), 0.2) << a.groundVelocity().transpose();
    holdHeight(a, 0.0, 1.0, 100.0, 10.0);
    EXPECT_NEAR(a.airframe().airspeed, 25.0, 0.2);
    EXPECT_LT((a.groundVelocity() - ground).head<2>().norm(), 0.5) << a.groundVelocity().transpose();
}

// The inner loops' steps: bank 0 to 30 degrees, load factor 1 to 1.2, airspeed 25 to 26 m/s.
TEST(JSBSim, TheInnerLoopsStepsAreWithinTheirBounds)
{
    REQUIRE_JSBSIM();
    const Vehicle v = JSBSimAircraftOptions().vehicle;
    const auto owned = startedAt(200.0);
    JSBSimAircraft &a = *owned;
    const double dt = 0.01, target = 30.0 * M_PI / 180.0;
    double rise = -1.0, peak = 0.0;
    for (double t = 0; t < 3.0; t += dt)
    {
        a.hold({target, 1.0 / std::cos(target), v.airspeed()}, dt);
        const double bank = -a.airframe().bank;
        if (rise < 0.0 && bank >= 0.9 * target)
            rise = t + dt;
        peak = std::max(peak, bank);
    }
    EXPECT_GT(rise, 0.0);
    EXPECT_LT(rise, 0.6) << "90 % rise time";
    EXPECT_LT(peak, 1.15 * target) << "overshoot";
    EXPECT_NEAR(-a.airframe().bank, target, 0.035) << "after 3 s";

    const auto second = startedAt(200.0);
    JSBSimAircraft &b = *second;
    double reached = -1.0, most = 0.0;
    for (double t = 0; t < 1.5; t += dt)
    {
        b.hold({0.0, 1.2, v.airspeed()}, dt);
        if (reached < 0.0 && b.airframe().loadFactor >= 1.17)
            reached = t + dt;
        most = std::max(most, b.airframe().loadFactor);
    }
    EXPECT_GT(reached, 0.0);
    EXPECT_LT(reached, 1.0) << "load factor within 0.03 of 1.2";
    EXPECT_LT(most, 1.3) << "overshoot";

    const auto third = startedAt(200.0);
    JSBSimAircraft &c = *third;
    holdHeight(c, 0.0, 1.0, 200.0, 0.01);
    for (double t = 0; t < 10.0; t += dt)
        c.hold({0.0, 1.0 + 0.02 * (200.0 - c.state().position.z()) - 0.1 * c.groundVelocity().z(), 26.0}, dt);
    EXPECT_NEAR(c.airframe().airspeed, 26.0, 0.2) << "airspeed after 10 s";
}

// A shipped mission among buildings, planned for the Aerosonde's own vehicle with the margins of a plan that is
// flown, is flown clear in 6-DOF, and close to its plan.
TEST(JSBSim, AShippedMissionIsFlownClear)
{
    REQUIRE_JSBSIM();
    Mission m = Mission::load(std::string(CSC3D_MISSIONS_DIR) + "/downtown.yaml");
    JSBSimAircraftOptions o;
    m.vehicle = o.vehicle;
    MissionPlannerOptions p;
    p.trackingClearance = FlightPlanMargins::clearance;
    p.loadMargin = FlightPlanMargins::loadMargin;
    const MissionReport plan = MissionPlanner(m, p).plan(m);
    ASSERT_TRUE(plan.ok());
    JSBSimAircraft a(m.vehicle, o);
    FlightOptions fo;
    fo.guidance.lookahead = o.lookahead;
    const FlightReport f = flyMission(plan, m.world, fo, a);
    EXPECT_EQ(f.end, FlightEnd::Completed);
    EXPECT_TRUE(f.total.clear);
    EXPECT_LT(f.total.maxCrossTrack, 5.0);
    EXPECT_GT(f.total.minAirspeed, 20.0);
    EXPECT_LT(f.total.maxAngleOfAttack, 0.35);
    std::printf("downtown in 6-DOF: cross-track max %.3f m rms %.3f m, load factor %.3f (asked %.3f), roll rate "
                "%.1f deg/s, alpha %.2f deg, airspeed %.2f to %.2f m/s\n",
                f.total.maxCrossTrack, f.total.rmsCrossTrack, f.total.maxLoadFactor, f.total.maxDemandedLoadFactor,
                f.total.maxRollRate * 180.0 / M_PI, f.total.maxAngleOfAttack * 180.0 / M_PI, f.total.minAirspeed,
                f.total.maxAirspeed);
}
