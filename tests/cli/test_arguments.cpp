// Unit tests of the csc3d command-line parser (src/cli/Arguments.h).

#include "Arguments.h"
#include "Plan.h"
#include "Solve.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using csc3d::cli::ArgumentError;
using csc3d::cli::parseNumber;
using csc3d::cli::parseNumberList;
using csc3d::cli::parseSampleCount;
using csc3d::cli::parseSolveArguments;
using RadiusChoice = csc3d::RadiusModel::Kind;
using csc3d::cli::SolveArguments;

namespace
{
    const std::string kStart = "0,0,100,1,0,0";
    const std::string kGoal = "600,300,250,0,1,0";

    /** The arguments of a valid solve plus \e extra. */
    std::vector<std::string> withBase(const std::vector<std::string> &extra)
    {
        std::vector<std::string> args{"--start", kStart, "--goal", kGoal};
        args.insert(args.end(), extra.begin(), extra.end());
        return args;
    }

    /** The argument an ArgumentError of parseSolveArguments(args) names, or "<no error>". */
    std::string faultOf(const std::vector<std::string> &args, std::string *message = nullptr)
    {
        try
        {
            (void)parseSolveArguments(args);
        }
        catch (const ArgumentError &e)
        {
            if (message)
                *message = e.message();
            return e.argument();
        }
        return "<no error>";
    }

    bool lowerContains(std::string text, const std::string &word)
    {
        for (char &c : text)
            c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        return text.find(word) != std::string::npos;
    }
}  // namespace

TEST(CliNumber, AcceptsDecimalNumbers)
{
    EXPECT_EQ(parseNumber("1.5", "--x"), 1.5);
    EXPECT_EQ(parseNumber("-2e3", "--x"), -2000.0);
    EXPECT_EQ(parseNumber("+7", "--x"), 7.0);
    EXPECT_EQ(parseNumber("0", "--x"), 0.0);
    EXPECT_EQ(parseNumber(".25", "--x"), 0.25);
    EXPECT_EQ(parseNumber("1E-2", "--x"), 0.01);
    // Round trip at full precision.
    EXPECT_EQ(parseNumber("0.1000000000000000055511151231257827", "--x"), 0.1);
}

TEST(CliNumber, RejectsAnythingElse)
{
    for (const std::string bad : {"", " 1", "1 ", "1x", "x1", "0x10", "nan", "NaN", "inf", "-inf", "infinity",
                                  "1e400", "-1e400", "1.2.3", "+", "-", ".", "e5", "1e", "1,2", "--1"})
    {
        try
        {
            (void)parseNumber(bad, "--airspeed");
            ADD_FAILURE() << "accepted '" << bad << "'";
        }
        catch (const ArgumentError &e)
        {
            EXPECT_EQ(e.argument(), "--airspeed") << bad;
            EXPECT_FALSE(e.message().empty()) << bad;
            EXPECT_EQ(std::string(e.what()).rfind("--airspeed: ", 0), 0u) << e.what();
        }
    }
}

TEST(CliNumber, ListsNeedExactlyTheCount)
{
    const std::vector<double> v = parseNumberList("1,-2.5,3e1", 3, "--radii", "A,B,C");
    ASSERT_EQ(v.size(), 3u);
    EXPECT_EQ(v[0], 1.0);
    EXPECT_EQ(v[1], -2.5);
    EXPECT_EQ(v[2], 30.0);
    for (const std::string bad : {"1,2", "1,2,3,4", "1,,3", "1,2,", ",1,2", "1;2;3", "1, 2,3", "", ",", "1,2,nan",
                                  "1,inf,2", "1,2,3x"})
        EXPECT_THROW((void)parseNumberList(bad, 3, "--radii", "A,B,C"), ArgumentError) << bad;
}

TEST(CliNumber, ListErrorsSayWhatIsWrong)
{
    try
    {
        (void)parseNumberList("1,2,3,4,5", 6, "--start", "X,Y,Z,VX,VY,VZ");
        FAIL();
    }
    catch (const ArgumentError &e)
    {
        EXPECT_EQ(e.argument(), "--start");
        EXPECT_NE(e.message().find('6'), std::string::npos) << e.message();
        EXPECT_NE(e.message().find('5'), std::string::npos) << e.message();
    }
    try
    {
        (void)parseNumberList("1,2,,3,4,5", 6, "--start", "X,Y,Z,VX,VY,VZ");
        FAIL();
    }
    catch (const ArgumentError &e)
    {
        EXPECT_TRUE(lowerContains(e.message(), "empty")) << e.message();
        EXPECT_NE(e.message().find('3'), std::string::npos) << e.message();
    }
}

TEST(CliNumber, SampleCounts)
{
    EXPECT_EQ(parseSampleCount("2", "--samples"), 2u);
    EXPECT_EQ(parseSampleCount("1000", "--samples"), 1000u);
    EXPECT_EQ(parseSampleCount("007", "--samples"), 7u);
    EXPECT_EQ(parseSampleCount(std::to_string(csc3d::cli::maxSamples), "--samples"), csc3d::cli::maxSamples);
    for (const std::string &bad : std::vector<std::string>{"", "0", "1", "-3", "+5", "5.0", "2e3", "abc", " 5", "5 ",
                                  "99999999999999999999999999", std::to_string(csc3d::cli::maxSamples + 1)})
    {
        try
        {
            (void)parseSampleCount(bad, "--samples");
            ADD_FAILURE() << "accepted '" << bad << "'";
        }
        catch (const ArgumentError &e)
        {
            EXPECT_EQ(e.argument(), "--samples");
        }
    }
}

TEST(CliParse, MinimalSolve)
{
    const SolveArguments a = parseSolveArguments(withBase({}));
    EXPECT_FALSE(a.help);
    EXPECT_FALSE(a.json);
    EXPECT_FALSE(a.samples.has_value());
    EXPECT_EQ(a.radiusChoice, RadiusChoice::PlaneDependent);
    EXPECT_EQ(a.start.position, Eigen::Vector3d(0, 0, 100));
    EXPECT_EQ(a.start.direction, Eigen::Vector3d(1, 0, 0));
    EXPECT_EQ(a.goal.position, Eigen::Vector3d(600, 300, 250));
    EXPECT_EQ(a.goal.direction, Eigen::Vector3d(0, 1, 0));
    EXPECT_DOUBLE_EQ(a.vehicle.airspeed(), 15.0);
    EXPECT_DOUBLE_EQ(a.vehicle.loadFactor(), 1.2002);
    EXPECT_DOUBLE_EQ(a.vehicle.gravity(), 9.81);
    EXPECT_EQ(a.radiusModel().kind(), csc3d::RadiusModel::Kind::PlaneDependent);
}

TEST(CliParse, DirectionsAreNormalised)
{
    const SolveArguments a = parseSolveArguments({"--start", "1,2,3,3,0,4", "--goal", "-5,6,-7,0,-0.5,0"});
    EXPECT_NEAR(a.start.direction.x(), 0.6, 1e-15);
    EXPECT_NEAR(a.start.direction.y(), 0.0, 1e-15);
    EXPECT_NEAR(a.start.direction.z(), 0.8, 1e-15);
    EXPECT_NEAR(a.start.direction.norm(), 1.0, 1e-15);
    EXPECT_EQ(a.start.position, Eigen::Vector3d(1, 2, 3));
    EXPECT_NEAR(a.goal.direction.y(), -1.0, 1e-15);
    EXPECT_EQ(a.goal.position, Eigen::Vector3d(-5, 6, -7));
}

TEST(CliParse, AllOptionsBothSpellings)
{
    const SolveArguments a = parseSolveArguments({"--json", "--goal=" + kGoal, "--airspeed", "20",
                                                  "--load-factor=1.5", "--gravity", "9.8", "--samples=17",
                                                  "--start", kStart, "--radii", "40,60.5"});
    EXPECT_TRUE(a.json);
    ASSERT_TRUE(a.samples.has_value());
    EXPECT_EQ(*a.samples, 17u);
    EXPECT_EQ(a.vehicle.airspeed(), 20.0);
    EXPECT_EQ(a.vehicle.loadFactor(), 1.5);
    EXPECT_EQ(a.vehicle.gravity(), 9.8);
    EXPECT_EQ(a.radiusChoice, RadiusChoice::Given);
    EXPECT_EQ(a.radii[0], 40.0);
    EXPECT_EQ(a.radii[1], 60.5);
    const csc3d::RadiusModel m = a.radiusModel();
    EXPECT_EQ(m.kind(), csc3d::RadiusModel::Kind::Given);
    EXPECT_EQ(m.radius(0, 0.3, nullptr), 40.0);
    EXPECT_EQ(m.radius(1, 0.3, nullptr), 60.5);
}

TEST(CliParse, FixedRadius)
{
    const SolveArguments a = parseSolveArguments(withBase({"--fixed-radius", "114.5"}));
    EXPECT_EQ(a.radiusChoice, RadiusChoice::Fixed);
    EXPECT_EQ(a.fixedRadius, 114.5);
    const csc3d::RadiusModel m = a.radiusModel();
    EXPECT_EQ(m.kind(), csc3d::RadiusModel::Kind::Fixed);
    EXPECT_EQ(m.radius(0, 1.0, nullptr), 114.5);
    EXPECT_EQ(m.radius(1, 0.0, nullptr), 114.5);
}

TEST(CliParse, NegativeValuesAreValuesNotOptions)
{
    const SolveArguments a = parseSolveArguments({"--start", "-1,-2,-3,-1,0,0", "--goal", "-500,-2,-3,-1,0,0"});
    EXPECT_EQ(a.start.position, Eigen::Vector3d(-1, -2, -3));
    EXPECT_EQ(a.start.direction, Eigen::Vector3d(-1, 0, 0));
}

TEST(CliParse, HelpWins)
{
    EXPECT_TRUE(parseSolveArguments({"--help"}).help);
    EXPECT_TRUE(parseSolveArguments({"-h"}).help);
    EXPECT_TRUE(parseSolveArguments({"--start", "garbage", "--help"}).help);
}

TEST(CliParse, ErrorsNameTheArgument)
{
    struct Case
    {
        std::vector<std::string> args;
        std::string argument;
    };
    const std::vector<Case> cases{
        {withBase({"--frobnicate", "3"}), "--frobnicate"},
        {withBase({"-x"}), "-x"},
        {withBase({"stray"}), "stray"},
        {{"--goal", kGoal}, "--start"},
        {{"--start", kStart}, "--goal"},
        {{}, "--start"},
        {{"--start", "1,2,,3,1,0", "--goal", kGoal}, "--start"},
        {{"--start", "1,2,,3", "--goal", kGoal}, "--start"},
        {{"--start", "1,2,3,1,0", "--goal", kGoal}, "--start"},
        {{"--start", "1,2,3,1,0,0,0", "--goal", kGoal}, "--start"},
        {{"--start", kStart, "--goal", "1,2,3,1,0,0x"}, "--goal"},
        {{"--start", kStart, "--goal", "1,2,nan,1,0,0"}, "--goal"},
        {{"--start", kStart, "--goal", "1,2,3,inf,0,0"}, "--goal"},
        {{"--start", "0,0,0,0,0,0", "--goal", kGoal}, "--start"},
        {{"--start", kStart, "--goal", "1,1,1,0,0,0"}, "--goal"},
        {{"--start", kStart, "--goal", "1,1,1,0,0,-0"}, "--goal"},
        // beyond what the solvers serve (csc3d/core/Bounds.h)
        {{"--start", "1e300,0,100,1,0,0", "--goal", kGoal}, "--start"},
        {{"--start", kStart, "--goal", "1e300,0,100,0,1,0"}, "--goal"},
        {{"--start", kStart, "--goal", "600000,0,100,0,1,0"}, "--goal"},
        {withBase({"--airspeed", "0"}), "--airspeed"},
        {withBase({"--airspeed", "-15"}), "--airspeed"},
        {withBase({"--airspeed", "fast"}), "--airspeed"},
        {withBase({"--load-factor", "1"}), "--load-factor"},
        {withBase({"--load-factor", "0.9"}), "--load-factor"},
        {withBase({"--load-factor", "-2"}), "--load-factor"},
        {withBase({"--gravity", "0"}), "--gravity"},
        {withBase({"--gravity", "-9.81"}), "--gravity"},
        {withBase({"--fixed-radius", "50", "--radii", "40,60"}), "--fixed-radius"},
        {withBase({"--radii", "40,60", "--fixed-radius", "50"}), "--fixed-radius"},
        {withBase({"--fixed-radius", "0"}), "--fixed-radius"},
        {withBase({"--fixed-radius", "-5"}), "--fixed-radius"},
        {withBase({"--radii", "40,0"}), "--radii"},
        {withBase({"--radii", "-1,40"}), "--radii"},
        {withBase({"--radii", "40"}), "--radii"},
        {withBase({"--radii", "40,50,60"}), "--radii"},
        {withBase({"--samples", "1"}), "--samples"},
        {withBase({"--samples", "0"}), "--samples"},
        {withBase({"--samples", "2.5"}), "--samples"},
        {withBase({"--samples", "-4"}), "--samples"},
        {withBase({"--samples", "many"}), "--samples"},
        {withBase({"--samples"}), "--samples"},
        {withBase({"--samples", "--json"}), "--samples"},
        {withBase({"--airspeed="}), "--airspeed"},
        {withBase({"--json=yes"}), "--json"},
        {withBase({"--json", "--json"}), "--json"},
        {withBase({"--start", kStart}), "--start"},
    };
    for (const Case &c : cases)
    {
        std::string message;
        EXPECT_EQ(faultOf(c.args, &message), c.argument) << ::testing::PrintToString(c.args);
        EXPECT_FALSE(message.empty()) << ::testing::PrintToString(c.args);
    }
}

TEST(CliParse, MessagesSayWhy)
{
    std::string message;
    ASSERT_EQ(faultOf({"--start", "5,5,5,0,0,0", "--goal", kGoal}, &message), "--start");
    EXPECT_TRUE(lowerContains(message, "zero")) << message;
    ASSERT_EQ(faultOf(withBase({"--frobnicate"}), &message), "--frobnicate");
    EXPECT_TRUE(lowerContains(message, "unknown")) << message;
    ASSERT_EQ(faultOf({"--goal", kGoal}, &message), "--start");
    EXPECT_TRUE(lowerContains(message, "missing")) << message;
    ASSERT_EQ(faultOf(withBase({"--fixed-radius", "1", "--radii", "1,2"}), &message), "--fixed-radius");
    EXPECT_NE(message.find("--radii"), std::string::npos) << message;
}

// The CSV points of --spacing are bounded like --samples: length / spacing at most maxSamples,
// and the refusal names the least spacing that keeps within the bound.
TEST(CliLimits, SpacingAgainstThePlannedLength)
{
    using csc3d::cli::checkSpacing;
    using csc3d::cli::maxSamples;
    const double length = 1234.5;
    EXPECT_NO_THROW(checkSpacing(1.0, length));
    EXPECT_NO_THROW(checkSpacing(1.0 / 1024.0, static_cast<double>(maxSamples) / 1024.0));  // at the bound
    EXPECT_THROW(checkSpacing(1.0 / 1024.0, static_cast<double>(maxSamples + 1) / 1024.0), ArgumentError);
    EXPECT_NO_THROW(checkSpacing(0.0013, length));  // the least spacing the refusal below names
    EXPECT_NO_THROW(checkSpacing(1e-9, 0.0));       // nothing planned: no points
    try
    {
        checkSpacing(1e-9, length);
        ADD_FAILURE() << "accepted a spacing of 1e-9 over " << length << " m";
    }
    catch (const ArgumentError &e)
    {
        EXPECT_EQ(e.argument(), "--spacing 1e-09");
        EXPECT_EQ(e.message(), "1.2345e+12 samples over 1234.5 m, at most 1000000; use a spacing of at least 0.0013 m");
    }
    EXPECT_THROW(checkSpacing(0.0012, length), ArgumentError);
    EXPECT_THROW(checkSpacing(5e-324, length), ArgumentError);
}

// --time-limit and --max-scale have upper bounds; the bounds themselves are accepted.
TEST(CliLimits, PlanOptionBounds)
{
    using csc3d::cli::parsePlanArguments;
    const auto bound = [](double v) {
        char text[32];
        std::snprintf(text, sizeof text, "%.17g", v);
        return std::string(text);
    };
    EXPECT_EQ(parsePlanArguments({"m.yaml", "--time-limit", bound(csc3d::cli::maxTimeLimit)}).timeLimit,
              csc3d::cli::maxTimeLimit);
    EXPECT_EQ(parsePlanArguments({"m.yaml", "--max-scale", bound(csc3d::cli::maxMaxScale)}).maxScale,
              csc3d::cli::maxMaxScale);
    for (const char *option : {"--time-limit", "--max-scale"})
        for (const char *value : {"1e6", "1e300"})
        {
            try
            {
                (void)parsePlanArguments({"m.yaml", option, value});
                ADD_FAILURE() << "accepted " << option << " " << value;
            }
            catch (const ArgumentError &e)
            {
                EXPECT_EQ(e.argument(), option);
                EXPECT_NE(e.message().find("at most"), std::string::npos) << e.message();
            }
        }
}

// --family of solve and plan: every name pathFamilyName() gives reads back to its family, the
// default is csc, and a bad name or a combination that cannot work names --family.
TEST(CliParse, FamilyOption)
{
    EXPECT_EQ(parseSolveArguments(withBase({})).family, csc3d::PathFamily::CSC);
    for (const csc3d::PathFamily f : csc3d::allPathFamilies)
    {
        EXPECT_EQ(parseSolveArguments(withBase({"--family", csc3d::pathFamilyName(f)})).family, f);
        EXPECT_EQ(csc3d::cli::parsePlanArguments({"m.yaml", "--family", csc3d::pathFamilyName(f)}).family, f);
        EXPECT_EQ(csc3d::cli::parsePlanArguments({"m.yaml", "--family", csc3d::pathFamilyName(f)})
                      .plannerOptions()
                      .family,
                  f);
    }
    std::string message;
    EXPECT_EQ(faultOf(withBase({"--family", "CSC"}), &message), "--family");
    EXPECT_TRUE(lowerContains(message, "one of csc, dubins-airplane, shortest-flyable")) << message;
    EXPECT_EQ(faultOf(withBase({"--family", "dubins-airplane", "--fixed-radius", "100"}), &message), "--family");
    EXPECT_EQ(faultOf(withBase({"--family", "csc", "--fixed-radius", "100"})), "<no error>");
    for (const char *flag : {"--fixed-radius", "--compare"})
        EXPECT_THROW(csc3d::cli::parsePlanArguments({"m.yaml", flag, "--family", "shortest-flyable"}), ArgumentError);
}
