// First, alone: the forwarding header of the old path, kept for one release, must still give Vehicle.
#include "csc3d/Vehicle.h"
#include "PathProperties.h"
#include "csc3d/core/RadiusModel.h"
#include "csc3d/core/Units.h"
#include "csc3d/core/Vehicle.h"

#include <gtest/gtest.h>
#include <cmath>
#include <stdexcept>
#include <limits>

using namespace csc3d;

namespace
{
    std::string messageOf(double va, double eta, double g)
    {
        try
        {
            Vehicle v(va, eta, g);
        }
        catch (const std::invalid_argument &e)
        {
            return e.what();
        }
        return "";
    }
}  // namespace

TEST(Vehicle, RadiusMatchesSpecFormulaAndIncreasesWithTilt)
{
    const Vehicle v(22.0, 1.5, 9.81);
    double prev = 0.0;
    for (int i = 0; i <= 90; ++i)
    {
        const double psi = csc3d::degToRad(i);
        const double r = v.turnRadius(psi);
        EXPECT_NEAR(r, csc3d_test::specRadius(v, psi), 1e-9 * r);
        EXPECT_GT(r, prev);
        prev = r;
    }
    EXPECT_NEAR(v.rh(), 22.0 * 22.0 / (9.81 * std::sqrt(1.5 * 1.5 - 1)), 1e-9);
    EXPECT_NEAR(v.rv(), 22.0 * 22.0 / (9.81 * 0.5), 1e-9);
    EXPECT_NEAR(v.turnRadius(0.0), v.rh(), 1e-12);
    EXPECT_NEAR(v.turnRadius(csc3d::halfPi), v.rv(), 1e-9);
}

TEST(Vehicle, RadiusForNormalUsesTheTiltOfThePlane)
{
    const Vehicle v;
    EXPECT_NEAR(v.turnRadiusForNormal({0, 0, 1}), v.rh(), 1e-12);
    EXPECT_NEAR(v.turnRadiusForNormal({0, 0, -3}), v.rh(), 1e-12);
    EXPECT_NEAR(v.turnRadiusForNormal({1, 0, 0}), v.rv(), 1e-9);
    EXPECT_NEAR(v.turnRadiusForNormal({1, 1, std::sqrt(2.0)}), v.turnRadius(csc3d::pi / 4), 1e-9);
}

TEST(Vehicle, RefusesValuesThatAreNotAVehicle)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_NE(messageOf(15, 1.0, 9.81).find("load factor"), std::string::npos);
    EXPECT_NE(messageOf(15, 0.5, 9.81).find("load factor"), std::string::npos);
    EXPECT_NE(messageOf(15, nan, 9.81).find("load factor"), std::string::npos);
    EXPECT_NE(messageOf(0, 1.2, 9.81).find("airspeed"), std::string::npos);
    EXPECT_NE(messageOf(-3, 1.2, 9.81).find("airspeed"), std::string::npos);
    EXPECT_NE(messageOf(inf, 1.2, 9.81).find("airspeed"), std::string::npos);
    EXPECT_NE(messageOf(15, 1.2, 0).find("gravity"), std::string::npos);
    EXPECT_NE(messageOf(15, 1.2, -9.81).find("gravity"), std::string::npos);
    EXPECT_EQ(messageOf(15, 1.2002, 9.81), "");
    EXPECT_THROW(Vehicle().turnRadius(nan), std::invalid_argument);
}

TEST(RadiusModel, KindsAndValidation)
{
    const Vehicle v;
    const RadiusModel pd = RadiusModel::planeDependent(v);
    EXPECT_EQ(pd.name(), "plane-dependent");
    EXPECT_NEAR(pd.radius(0, Eigen::Vector3d(0, 0, 1)), v.rh(), 1e-12);
    EXPECT_NEAR(pd.maxRadius(), v.rv(), 1e-12);
    const RadiusModel k2 = RadiusModel::planeDependent(v, 2.0);
    EXPECT_NEAR(k2.radius(1, Eigen::Vector3d(0, 1, 0)), 2 * v.rv(), 1e-9);
    const RadiusModel f = RadiusModel::fixed(50);
    EXPECT_EQ(f.name(), "fixed");
    EXPECT_EQ(f.radius(0, Eigen::Vector3d(1, 0, 0)), 50);
    EXPECT_EQ(f.radius(1, Eigen::Vector3d(0, 0, 1)), 50);
    const RadiusModel g = RadiusModel::given(40, 70);
    EXPECT_EQ(g.name(), "given");
    EXPECT_EQ(g.radius(0, Eigen::Vector3d(1, 0, 0)), 40);
    EXPECT_EQ(g.radius(1, Eigen::Vector3d(1, 0, 0)), 70);
    EXPECT_EQ(g.maxRadius(), 70);
    EXPECT_EQ(g.minRadius(), 40);
    EXPECT_THROW(RadiusModel::fixed(0), std::invalid_argument);
    EXPECT_THROW(RadiusModel::fixed(-1), std::invalid_argument);
    EXPECT_THROW(RadiusModel::fixed(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
    EXPECT_THROW(RadiusModel::given(10, 0), std::invalid_argument);
    EXPECT_THROW(RadiusModel::planeDependent(v, 0.9), std::invalid_argument);
}

TEST(Configuration, NormalisesAndRefusesBadDirections)
{
    const Configuration c({1, 2, 3}, {0, 3, 4});
    EXPECT_NEAR(c.direction.norm(), 1.0, 1e-15);
    EXPECT_NEAR(c.direction.y(), 0.6, 1e-15);
    EXPECT_THROW(Configuration({0, 0, 0}, {0, 0, 0}), std::invalid_argument);
    EXPECT_THROW(Configuration({0, 0, 0}, {std::numeric_limits<double>::quiet_NaN(), 1, 0}), std::invalid_argument);
    EXPECT_THROW(Configuration({0, std::numeric_limits<double>::infinity(), 0}, {1, 0, 0}), std::invalid_argument);
    const Configuration h = Configuration::fromHeadingPitch({0, 0, 0}, 0.5, 0.25);
    EXPECT_NEAR(h.heading(), 0.5, 1e-15);
    EXPECT_NEAR(h.pitch(), 0.25, 1e-15);
    const Configuration huge({0, 0, 0}, {1e308, 1e308, 0});
    EXPECT_NEAR(huge.direction.x(), std::sqrt(0.5), 1e-15);
    const Configuration tiny({0, 0, 0}, {0, 1e-300, 1e-300});
    EXPECT_NEAR(tiny.direction.z(), std::sqrt(0.5), 1e-15);
    try
    {
        Configuration({0, 0, 0}, {0, 0, 0});
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_EQ(std::string(e.what()), "direction is zero");
    }
}

// turningVehicle() of planeDependent(vehicle, k) turns k times wider in every plane, at the load
// factor kept; a fixed or given model has no vehicle to give.
TEST(RadiusModel, TurningVehicleScalesEveryRadius)
{
    const csc3d::Vehicle v(17.0, 1.4);
    for (double k : {1.0, 1.7, 3.0})
    {
        const csc3d::RadiusModel m = csc3d::RadiusModel::planeDependent(v, k);
        const csc3d::Vehicle w = m.turningVehicle();
        EXPECT_DOUBLE_EQ(w.loadFactor(), v.loadFactor());
        for (double sigma : {0.0, 0.3, 0.7, 1.0})
        {
            EXPECT_NEAR(w.turnRadiusFromSinPsi(sigma), k * v.turnRadiusFromSinPsi(sigma), 1e-12 * v.rv() * k);
            EXPECT_NEAR(m.radius(0, sigma, nullptr), w.turnRadiusFromSinPsi(sigma), 1e-12 * v.rv() * k);
        }
    }
    EXPECT_THROW(csc3d::RadiusModel::fixed(40.0).turningVehicle(), std::logic_error);
    EXPECT_THROW(csc3d::RadiusModel::given(40.0, 50.0).turningVehicle(), std::logic_error);
}
