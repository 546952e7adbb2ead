// "csc3d fly" end to end: its JSON and CSV agree with each other and with the load limit, and bad
// arguments exit with 2 before any file is written.
#include "CliRun.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

using csc3d_test::runProgram;

namespace
{
    const std::string kCli = CSC3D_CLI_PATH;
    const std::string kMissions = CSC3D_MISSIONS_DIR;
}  // namespace

TEST(FlyCli, JsonAndCsvOfAFlightAgree)
{
    const std::string csv = (std::filesystem::temp_directory_path() / "csc3d_fly_test.csv").string();
    std::filesystem::remove(csv);
    const auto r = runProgram(kCli, {"fly", kMissions + "/c_wider_turn.yaml", "--json", "--csv", csv, "--wind",
                                     "2,-1,0", "--rate", "40"});
    ASSERT_TRUE(r.status == 0 || r.status == 3) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    const double eta = j["vehicle"]["load_factor"].get<double>();
    const nlohmann::json &f = j["flight"];
    EXPECT_EQ(f["end"], "completed");
    EXPECT_EQ(f["ok"].get<bool>(), r.status == 0);
    EXPECT_LE(f["total"]["max_load_factor"].get<double>(), eta);
    double time = 0.0, worst = 0.0;
    for (const auto &s : f["segments"])
    {
        time += s["time"].get<double>();
        worst = std::max(worst, s["max_cross_track"].get<double>());
        EXPECT_LE(s["rms_cross_track"].get<double>(), s["max_cross_track"].get<double>());
    }
    EXPECT_NEAR(time, f["total"]["time"].get<double>(), 1e-6);
    EXPECT_DOUBLE_EQ(worst, f["total"]["max_cross_track"].get<double>());

    std::ifstream in(csv);
    std::string line;
    ASSERT_TRUE(std::getline(in, line));
    EXPECT_EQ(line.rfind("t,x,y,z,", 0), 0u);
    std::size_t rows = 0;
    double lastT = -1.0, maxN = 0.0;
    while (std::getline(in, line))
    {
        std::stringstream ss(line);
        std::string cell;
        std::vector<double> v;
        while (std::getline(ss, cell, ','))
            v.push_back(std::stod(cell));
        ASSERT_EQ(v.size(), 13u);
        EXPECT_GT(v[0], lastT);
        lastT = v[0];
        maxN = std::max(maxN, std::abs(v[6]));
        ++rows;
    }
    EXPECT_NEAR(lastT, f["total"]["time"].get<double>(), 1e-6);
    EXPECT_NEAR(static_cast<double>(rows), lastT * 40.0 + 1.0, 1.5);
    EXPECT_LE(maxN, eta);
    std::filesystem::remove(csv);
}

TEST(FlyCli, CompareFliesBothRadiusModels)
{
    const auto r = runProgram(kCli, {"fly", kMissions + "/a_free_space.yaml", "--compare", "--json"});
    ASSERT_TRUE(r.status == 0 || r.status == 3) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["flight"]["radius_model"], "plane-dependent");
    EXPECT_EQ(j["compare"]["radius_model"], "fixed");
}

TEST(FlyCli, BadArgumentsExitWithTwoAndWriteNothing)
{
    const std::string csv = (std::filesystem::temp_directory_path() / "csc3d_fly_bad.csv").string();
    std::filesystem::remove(csv);
    const std::string m = kMissions + "/tour.yaml";
    const std::vector<std::vector<std::string>> bad = {
        {"fly"},
        {"fly", m, "--rate", "0"},
        {"fly", m, "--rate", "1e9"},
        {"fly", m, "--rate", "nan"},
        {"fly", m, "--wind", "1,2"},
        {"fly", m, "--wind", "100,0,0", "--csv", csv},
        {"fly", m, "--rate", "1000", "--wind", "11,0,0", "--csv", csv},
        {"fly", m, "--fixed-radius", "--compare"},
        {"fly", m, "--unknown"},
        {"fly", m, "--model", "six-dof"},
        {"fly", m, m},
        {"fly", kMissions + "/no_such_file.yaml"},
    };
    for (const auto &args : bad)
    {
        const auto r = runProgram(kCli, args);
        EXPECT_EQ(r.status, 2) << args.back() << ": " << r.err;
        EXPECT_TRUE(r.out.empty());
        EXPECT_NE(r.err.find("csc3d: "), std::string::npos);
    }
    EXPECT_FALSE(std::filesystem::exists(csv));
    const auto help = runProgram(kCli, {"fly", "--help"});
    EXPECT_EQ(help.status, 0);
    EXPECT_NE(help.out.find("Usage: csc3d fly"), std::string::npos);
}

// --model jsbsim flies the six-degree-of-freedom aircraft with its own vehicle, and says so; a
// missing JSBSim is a clear error with exit status 1, not a crash.
TEST(FlyCli, TheSixDegreeOfFreedomModel)
{
    const std::string m = kMissions + "/downtown.yaml";
    const auto missing = runProgram(kCli, {"fly", m, "--model", "jsbsim"}, "CSC3D_JSBSIM=/nonexistent/JSBSim");
    EXPECT_EQ(missing.status, 1) << missing.err;
    EXPECT_NE(missing.err.find("JSBSim: no executable '/nonexistent/JSBSim'"), std::string::npos) << missing.err;
    if (!CSC3D_JSBSIM_FOUND)
        GTEST_SKIP() << "no JSBSim executable in this build (scripts/install-deps.sh installs it)";
    const auto r = runProgram(kCli, {"fly", m, "--model", "jsbsim", "--json"});
    ASSERT_EQ(r.status, 0) << r.err;
    const std::size_t brace = r.out.find('{');
    ASSERT_NE(brace, std::string::npos) << r.out;
    const nlohmann::json j = nlohmann::json::parse(r.out.substr(brace));
    EXPECT_EQ(j["model"], "jsbsim");
    EXPECT_DOUBLE_EQ(j["vehicle"]["airspeed"].get<double>(), 25.0);
    EXPECT_TRUE(j["flight"]["total"]["clear"].get<bool>()) << j["flight"]["total"].dump();
    EXPECT_NE(r.out.find("model: JSBSim's Aerosonde"), std::string::npos);
}
