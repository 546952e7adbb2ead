// "csc3d solve --wind": the minimum-time path in a steady wind, end to end. The JSON's ground
// goal is checked against the goal given, its flight time against the closed form on a line and
// against the air path's length, and a wind the aircraft cannot fly in is refused with exit 2.
#include "CliRun.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#ifndef CSC3D_CLI_PATH
#error "CSC3D_CLI_PATH must name the csc3d program"
#endif

namespace
{
    csc3d_test::CliRun runCli(const std::vector<std::string> &args)
    {
        return csc3d_test::runProgram(CSC3D_CLI_PATH, args);
    }
}  // namespace

// A crosswind of 9 m/s on a 1 km line: the aircraft crabs by asin(9 / 15) and takes
// 1000 / sqrt(15^2 - 9^2) s, in every family.
TEST(SolveWind, CrosswindOnALineHasTheClosedForm)
{
    for (const char *family : {"csc", "dubins-airplane", "shortest-flyable"})
    {
        const csc3d_test::CliRun r = runCli({"solve", "--start", "0,0,0,1,0,0", "--goal", "1000,0,0,1,0,0", "--wind",
                                             "0,9,0", "--family", family, "--json"});
        ASSERT_EQ(r.status, 0) << r.err;
        const nlohmann::json j = nlohmann::json::parse(r.out);
        const nlohmann::json &w = j.at("wind");
        EXPECT_EQ(w.at("status"), "solved");
        EXPECT_EQ(w.at("directions"), "course");
        EXPECT_NEAR(w.at("time").get<double>(), 1000.0 / 12.0, 1e-9);
        EXPECT_NEAR(w.at("air_length").get<double>(), 15.0 * w.at("time").get<double>(), 1e-9);
        EXPECT_NEAR(w.at("ground_length").get<double>(), 1000.0, 1e-6);
        EXPECT_NEAR(std::abs(w.at("crab_angle_deg")[0].get<double>()), std::asin(0.6) * 180.0 / M_PI, 1e-9);
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(w.at("ground_goal")[k].get<double>(), k == 0 ? 1000.0 : 0.0, 1e-6);
    }
}

// The text names the wind, the flight time and the crab angles; --samples are on the ground and
// end at the ground goal.
TEST(SolveWind, TextAndGroundSamples)
{
    const csc3d_test::CliRun r = runCli({"solve", "--start", "0,0,0,1,0,0", "--goal", "300,400,20,0,1,0", "--wind",
                                         "-4,3,0", "--samples", "5"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("in wind (-4, 3, 0) m/s (33.3 % of the airspeed)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("flight time: "), std::string::npos);
    EXPECT_NE(r.out.find("crab angle"), std::string::npos);
    const std::size_t last = r.out.rfind('\n', r.out.size() - 2);
    double x = 0.0, y = 0.0, z = 0.0;
    ASSERT_EQ(std::sscanf(r.out.c_str() + last + 1, "%lf,%lf,%lf", &x, &y, &z), 3) << r.out.substr(last + 1);
    EXPECT_NEAR(x, 300.0, 1e-5);  // the last sample is the ground goal
    EXPECT_NEAR(y, 400.0, 1e-5);
    EXPECT_NEAR(z, 20.0, 1e-5);
}

TEST(SolveWind, AWindTheAircraftCannotFlyInIsRefused)
{
    const csc3d_test::CliRun r =
        runCli({"solve", "--start", "0,0,0,1,0,0", "--goal", "1000,0,0,1,0,0", "--wind", "12,9,0"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--wind: the wind of 15 m/s is not below the airspeed of 15 m/s"), std::string::npos) << r.err;
    const csc3d_test::CliRun h = runCli({"solve", "--start", "0,0,0,1,0,0", "--goal", "1000,0,0,1,0,0", "--heading"});
    EXPECT_EQ(h.status, 2);
    EXPECT_NE(h.err.find("--heading: only with --wind"), std::string::npos) << h.err;
}
