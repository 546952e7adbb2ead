// Unit tests of the JSON building of the csc3d program (src/cli/Json.h).

#include "TestSeed.h"
#include "Arguments.h"
#include "Json.h"

#include "csc3d/core/CSCSolver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>

using nlohmann::json;

namespace
{
    const char *const kPathKeys[] = {"arcs",     "status",    "length",    "r1",
                                     "r2",       "theta1",    "theta2",    "straight",
                                     "direction", "tangent_points", "centres"};

    bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
}  // namespace

TEST(CliJson, NonFiniteNumbersAreNull)
{
    EXPECT_TRUE(csc3d::jsonNumber(std::numeric_limits<double>::infinity()).is_null());
    EXPECT_TRUE(csc3d::jsonNumber(-std::numeric_limits<double>::infinity()).is_null());
    EXPECT_TRUE(csc3d::jsonNumber(std::numeric_limits<double>::quiet_NaN()).is_null());
    EXPECT_EQ(csc3d::jsonNumber(1.5).get<double>(), 1.5);
    const json v = csc3d::jsonVector(Eigen::Vector3d(1.0, std::nan(""), -2.0));
    ASSERT_TRUE(v.is_array());
    ASSERT_EQ(v.size(), 3u);
    EXPECT_EQ(v[0].get<double>(), 1.0);
    EXPECT_TRUE(v[1].is_null());
    EXPECT_EQ(v[2].get<double>(), -2.0);
}

TEST(CliJson, NumbersRoundTripExactly)
{
    std::mt19937_64 rng(csc3d_test::seedFor(12345));
    std::uniform_real_distribution<double> u(-1e4, 1e4);
    for (int i = 0; i < 1000; ++i)
    {
        const double x = u(rng) / 3.0;
        const json back = json::parse(csc3d::jsonNumber(x).dump());
        EXPECT_TRUE(sameBits(back.get<double>(), x)) << x;
    }
    const double tricky[] = {0.1 + 0.2, 1e-300, 5e-324, 1.7976931348623157e308, 114.56426396106856, -0.0};
    for (double x : tricky)
        EXPECT_EQ(json::parse(csc3d::jsonNumber(x).dump()).get<double>(), x) << x;
}

TEST(CliJson, UnsolvedPathHasAllKeysAndNoNonFinite)
{
    csc3d::CSCPath path;
    path.variant = csc3d::CSCVariant::LongShort;
    const json j = csc3d::pathJson(path);
    for (const char *key : kPathKeys)
        EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_EQ(j["status"], csc3d::statusName(csc3d::CSCStatus::Unsolved));
    EXPECT_EQ(j["arcs"], json::array({"long", "short"}));
    EXPECT_TRUE(j["length"].is_null()) << j["length"];
    const std::string text = j.dump();
    EXPECT_EQ(text.find("nan"), std::string::npos) << text;
    EXPECT_EQ(text.find("inf"), std::string::npos) << text;
    json parsed;
    EXPECT_NO_THROW(parsed = json::parse(text));
}

TEST(CliJson, SolveObjectMatchesTheSolution)
{
    const csc3d::cli::SolveArguments args =
        csc3d::cli::parseSolveArguments({"--start", "0,0,100,1,0,0", "--goal", "600,300,250,0,1,0"});
    const csc3d::RadiusModel model = args.radiusModel();
    const csc3d::CSCSolution solution = csc3d::CSCSolver(model).solve(args.start, args.goal);
    ASSERT_TRUE(solution.ok());
    const std::vector<csc3d::PathPoint> samples = solution.shortest().samples(5);
    const json j = csc3d::cli::solveJson(args, model, solution, &samples);

    for (const char *key : {"airspeed", "load_factor", "gravity", "rh", "rv"})
        EXPECT_TRUE(j["vehicle"].contains(key)) << key;
    EXPECT_EQ(j["vehicle"]["rv"].get<double>(), args.vehicle.rv());
    EXPECT_EQ(j["vehicle"]["rh"].get<double>(), args.vehicle.rh());
    EXPECT_EQ(j["radius_model"], "plane-dependent");
    ASSERT_EQ(j["variants"].size(), 4u);
    for (int i = 0; i < 4; ++i)
    {
        const csc3d::CSCPath &p = solution.variants[i];
        const json &v = j["variants"][i];
        for (const char *key : kPathKeys)
            EXPECT_TRUE(v.contains(key)) << key;
        EXPECT_EQ(v["status"], csc3d::statusName(p.status));
        if (p.ok())
        {
            // Exactly the solver's numbers: nothing is rounded on the way.
            EXPECT_EQ(v["length"].get<double>(), p.length());
            EXPECT_EQ(v["theta1"].get<double>(), p.theta1);
            EXPECT_EQ(v["r2"].get<double>(), p.r2());
            EXPECT_EQ(v["direction"][2].get<double>(), p.direction.z());
            EXPECT_EQ(v["centres"][1][0].get<double>(), p.arc2.centre.x());
        }
    }
    EXPECT_EQ(j["shortest"].get<int>(), solution.shortestIndex);
    ASSERT_EQ(j["samples"].size(), 5u);
    EXPECT_EQ(j["samples"][4][1].get<double>(), samples[4].position.y());

    // Round trip through text keeps every number.
    const json back = json::parse(j.dump());
    EXPECT_EQ(back, j);
}

TEST(CliJson, NoPathMeansNullShortestAndSamples)
{
    const csc3d::cli::SolveArguments args =
        csc3d::cli::parseSolveArguments({"--start", "0,0,100,1,0,0", "--goal", "600,300,250,0,1,0"});
    const csc3d::CSCSolution none;  // four unsolved variants
    const std::vector<csc3d::PathPoint> samples;
    const json j = csc3d::cli::solveJson(args, args.radiusModel(), none, &samples);
    EXPECT_TRUE(j["shortest"].is_null());
    EXPECT_TRUE(j.contains("samples"));
    EXPECT_TRUE(j["samples"].is_null());
    const json without = csc3d::cli::solveJson(args, args.radiusModel(), none, nullptr);
    EXPECT_FALSE(without.contains("samples"));
}
