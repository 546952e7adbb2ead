// The point-mass model: closed-form turns, the order of the RK4 step, the limits.
#include "csc3d/flight/PointMass.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace csc3d;

namespace
{
    /** Flies \e control from \e state for \e time seconds in steps of \e dt. */
    FlightState fly(const PointMassModel &m, FlightState state, const FlightControl &control, double time,
                    double dt, const Eigen::Vector3d &wind = Eigen::Vector3d::Zero())
    {
        const int n = static_cast<int>(std::lround(time / dt));
        for (int i = 0; i < n; ++i)
            state = m.step(state, control, wind, dt);
        return state;
    }

    /** A vehicle whose limits allow the manoeuvres below (load factor 3, bank 80 degrees). */
    PointMassModel agileModel()
    {
        FlightLimits l;
        l.maxLoadFactor = 3.0;
        l.maxBank = degToRad(80.0);
        return PointMassModel(Vehicle(15.0, 3.0, 9.81), l);
    }
}  // namespace

TEST(PointMass, LevelTurnAtBankHasTheRadiusOfTheFormula)
{
    const PointMassModel m = agileModel();
    const double va = 15.0, g = 9.81;
    for (double bankDeg : {15.0, 30.0, 45.0, 60.0})
    {
        const double phi = degToRad(bankDeg);
        const FlightControl c{1.0 / std::cos(phi), phi};  // level: n cos phi = 1
        const double expected = va * va / (g * std::tan(phi));
        FlightState s;
        s.position = {0.0, 0.0, 100.0};
        // Sample one full turn and measure the circle: centre = mean, radius = distance to it.
        const double period = 2.0 * pi * expected / va;
        const int n = 400;
        std::vector<Eigen::Vector3d> points;
        for (int i = 0; i < n; ++i)
        {
            points.push_back(s.position);
            s = fly(m, s, c, period / n, period / n / 4);
        }
        Eigen::Vector3d centre = Eigen::Vector3d::Zero();
        for (const auto &p : points)
            centre += p / n;
        double lo = 1e300, hi = 0.0;
        for (const auto &p : points)
        {
            lo = std::min(lo, (p - centre).norm());
            hi = std::max(hi, (p - centre).norm());
            EXPECT_NEAR(p.z(), 100.0, 1e-6) << "a level turn keeps its altitude";
        }
        EXPECT_NEAR(lo, expected, 1e-4 * expected) << bankDeg;
        EXPECT_NEAR(hi, expected, 1e-4 * expected) << bankDeg;
        EXPECT_NEAR((s.position - points.front()).norm(), 0.0, 1e-3 * expected) << "one period closes the turn";
    }
}

TEST(PointMass, PullUpAtLoadFactorHasTheRadiusOfTheFormulaAtTheBottom)
{
    const PointMassModel m = agileModel();
    const double va = 15.0, g = 9.81;
    for (double n : {1.2002, 1.5, 2.0, 3.0})
    {
        const double expected = va * va / (g * (n - 1.0));
        FlightState bottom;
        bottom.position = {0.0, 0.0, 100.0};
        bottom.heading = 0.3;
        const FlightControl c{n, 0.0};
        // The curvature at the bottom from the second difference of positions either side.
        const double h = 1e-3;
        const FlightState after = fly(m, bottom, c, h, h), before = fly(m, bottom, c, -h, -h);
        const Eigen::Vector3d second = (after.position - 2.0 * bottom.position + before.position) / (h * h);
        const double radius = va * va / second.norm();
        EXPECT_NEAR(radius, expected, 1e-4 * expected) << n;
        EXPECT_GT(second.z(), 0.0) << "the centre is above";
        EXPECT_NEAR(std::atan2(after.position.y(), after.position.x()), 0.3, 1e-9) << "stays in its vertical plane";
    }
}

TEST(PointMass, Rk4ErrorFallsSixteenfoldWhenTheStepHalves)
{
    const PointMassModel m = agileModel();
    FlightState s;
    s.position = {0.0, 0.0, 100.0};
    s.pitch = 0.2;
    const FlightControl c{1.25, 0.65};  // a descending spiral from a climb: every equation nonlinear
    const Eigen::Vector3d wind(3.0, -2.0, 0.5);
    const double T = 12.0;
    const FlightState reference = fly(m, s, c, T, 1.0 / 6400.0, wind);
    double previous = 0.0;
    for (double dt : {0.2, 0.1, 0.05})
    {
        const FlightState r = fly(m, s, c, T, dt, wind);
        const double error = (r.position - reference.position).norm();
        if (previous > 0.0)
        {
            const double order = std::log2(previous / error);
            EXPECT_GT(order, 3.7) << dt;
            EXPECT_LT(order, 4.3) << dt;
        }
        previous = error;
    }
}

TEST(PointMass, SaturateNeverExceedsTheLimits)
{
    const Vehicle v;
    const PointMassModel m(v);
    for (double n : {-5.0, -1.3, -1.0, 0.0, 1.0, 1.2002, 1.3, 50.0})
        for (double b : {-3.0, -1.2, 0.0, 0.5, 1.0, 1.1, 3.0})
        {
            const FlightControl c = m.saturate({n, b});
            EXPECT_LE(std::abs(c.loadFactor), v.loadFactor());
            EXPECT_LE(std::abs(c.bank), m.limits().maxBank);
            if (std::abs(n) <= v.loadFactor())
            {
                EXPECT_EQ(c.loadFactor, n);
            }
        }
    const FlightControl bad = m.saturate({std::nan(""), 0.2});
    EXPECT_EQ(bad.loadFactor, 1.0);
    EXPECT_EQ(bad.bank, 0.0);
}

TEST(PointMass, StepKeepsThePitchWithinItsLimitAndTheHeadingWrapped)
{
    const PointMassModel m = agileModel();
    FlightState s;
    s = fly(m, s, {3.0, 0.0}, 20.0, 0.02);  // a full-power pull: would loop
    EXPECT_LE(std::abs(s.pitch), m.limits().maxPitch);
    EXPECT_TRUE(s.position.allFinite());
    FlightState t;
    t = fly(m, t, {2.0, 1.0}, 60.0, 0.02);
    EXPECT_GT(t.heading, -pi);
    EXPECT_LE(t.heading, pi);
}

TEST(PointMass, InvalidLimitsAreRefused)
{
    FlightLimits l;
    l.maxPitch = halfPi;
    EXPECT_THROW(PointMassModel(Vehicle(), l), std::invalid_argument);
    l = FlightLimits();
    l.maxLoadFactor = 1.0;
    EXPECT_THROW(PointMassModel(Vehicle(), l), std::invalid_argument);
    l = FlightLimits();
    l.maxBank = std::nan("");
    EXPECT_THROW(PointMassModel(Vehicle(), l), std::invalid_argument);
}
