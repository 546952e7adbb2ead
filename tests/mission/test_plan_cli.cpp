// "csc3d plan" end to end: run the built program (CSC3D_CLI_PATH) on mission files and check its
// exit status, output and files; rebuild every --json piece from its printed numbers.
#include "CliRun.h"
#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/DubinsAirplaneSolver.h"
#include "csc3d/core/PathFamily.h"
#include "csc3d/core/Units.h"
#include "csc3d/mission/MissionPlanner.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#ifndef CSC3D_CLI_PATH
#error "CSC3D_CLI_PATH must name the csc3d program"
#endif

using nlohmann::json;

namespace
{
    using csc3d_test::CliRun;

    std::string tempName(const char *suffix)
    {
        char name[] = "/tmp/csc3d-plan-test-XXXXXX";
        const int fd = mkstemp(name);
        if (fd >= 0)
            close(fd);
        std::remove(name);
        return std::string(name) + suffix;
    }

    std::string slurp(const std::string &path)
    {
        std::ifstream f(path);
        std::ostringstream o;
        o << f.rdbuf();
        return o.str();
    }

    /** Runs "csc3d plan ARGS" with \e env prepended to the command (e.g. "PATH=/x"). */
    CliRun plan(const std::vector<std::string> &args, const std::string &env = "")
    {
        std::vector<std::string> all{"plan"};
        all.insert(all.end(), args.begin(), args.end());
        return csc3d_test::runProgram(CSC3D_CLI_PATH, all, env);
    }

    std::string data(const std::string &name) { return std::string(CSC3D_MISSION_TEST_DATA) + "/" + name; }
    std::string shipped(const std::string &name) { return std::string(CSC3D_MISSIONS_DIR) + "/" + name; }
    std::string worldData(const std::string &name) { return std::string(CSC3D_MISSION_FILES_DATA) + "/" + name; }
    bool contains(const std::string &s, const std::string &part) { return s.find(part) != std::string::npos; }

    csc3d::Configuration configuration(const json &six)
    {
        return csc3d::Configuration(Eigen::Vector3d(six[0].get<double>(), six[1].get<double>(), six[2].get<double>()),
                                    Eigen::Vector3d(six[3].get<double>(), six[4].get<double>(), six[5].get<double>()));
    }

    csc3d::ArcSense sense(const std::string &s)
    {
        return s == "long" ? csc3d::ArcSense::Long : csc3d::ArcSense::Short;
    }
}  // namespace

// Every piece of --json rebuilds, from its start, goal, arcs, radii and direction alone, into a
// CSC path of the reported length that closes on its goal; lengths add up to the segments and
// the total.
TEST(PlanCli, JsonPiecesRebuildToTheReportedLengths)
{
    if (!csc3d::hasPlannerFallback())
        GTEST_SKIP() << "built without the planner fallback (no OMPL)";
    for (const char *mission : {"tour.yaml", "c_wider_turn.yaml", "d_planner.yaml"})
    {
        const CliRun r = plan({shipped(mission), "--json", "--time-limit", "2"});
        ASSERT_EQ(r.status, 0) << mission << ": " << r.err;
        const json j = json::parse(r.out);
        EXPECT_EQ(j["radius_model"], "plane-dependent");
        ASSERT_TRUE(j["segments"].is_array());
        double total = 0.0;
        int pieces = 0;
        for (const json &s : j["segments"])
        {
            ASSERT_NE(s["method"], "failed") << s.dump();
            double sum = 0.0;
            for (const json &p : s["pieces"])
            {
                const csc3d::Configuration a = configuration(p["start"]), b = configuration(p["goal"]);
                const csc3d::CSCVariant variant =
                    csc3d::makeVariant(sense(p["arcs"][0].get<std::string>()), sense(p["arcs"][1].get<std::string>()));
                EXPECT_EQ(p["variant"].get<std::string>(), csc3d::variantName(variant));
                const double r1 = p["r1"].get<double>(), r2 = p["r2"].get<double>();
                const Eigen::Vector3d x(p["direction"][0].get<double>(), p["direction"][1].get<double>(),
                                        p["direction"][2].get<double>());
                const csc3d::CSCSolver given(csc3d::RadiusModel::given(r1, r2));
                const csc3d::CSCPath rebuilt = given.pathForDirection(a, b, variant, x.normalized());
                const double length = p["length"].get<double>();
                // (pathForDirection() leaves the status to the caller: the residual says it closes)
                const double rebuiltLength = rebuilt.arc1.length() + rebuilt.straight + rebuilt.arc2.length();
                EXPECT_NEAR(rebuiltLength, length, 1e-9 * length) << mission << " " << s["from"];
                EXPECT_LT(rebuilt.residual, 1e-6) << mission << " " << s["from"];
                EXPECT_NEAR(rebuilt.theta1, p["theta1"].get<double>(), 1e-9);
                EXPECT_NEAR(rebuilt.theta2, p["theta2"].get<double>(), 1e-9);
                EXPECT_NEAR(rebuilt.straight, p["straight"].get<double>(), 1e-6);
                // Solving again with the given radii finds the same path.
                const csc3d::CSCPath solved = given.solve(a, b, variant);
                EXPECT_TRUE(solved.ok());
                EXPECT_NEAR(solved.length(), length, 1e-6 * length);
                sum += length;
                ++pieces;
            }
            EXPECT_NEAR(sum, s["length"].get<double>(), 1e-9 * sum);
            total += sum;
        }
        EXPECT_NEAR(total, j["total_length"].get<double>(), 1e-9 * total);
        EXPECT_GE(pieces, static_cast<int>(j["segments"].size()));
    }
}

TEST(PlanCli, TableCompareCsvAndProgress)
{
    if (!csc3d::hasPlannerFallback())
        GTEST_SKIP() << "built without the planner fallback (no OMPL)";
    const std::string csv = tempName(".csv");
    const CliRun r = plan({shipped("tour.yaml"), "--compare", "--csv", csv, "--spacing", "5"});
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char *part : {"mission: ", "radius model: plane-dependent", "radius model: fixed", "wider-turn",
                             "planner", "closer than 4 rv", "variable (m)", "fixed rv (m)", "saving"})
        EXPECT_TRUE(contains(r.out, part)) << part << "\n" << r.out;
    const std::string text = slurp(csv);
    EXPECT_EQ(text.substr(0, text.find('\n')), "s,x,y,z,tx,ty,tz,segment,piece");
    EXPECT_GT(std::count(text.begin(), text.end(), '\n'), 800);
    std::remove(csv.c_str());
}

TEST(PlanCli, UnsolvableSegmentExitsWith3AndSaysWhich)
{
    if (!csc3d::hasPlannerFallback())
        GTEST_SKIP() << "built without the planner fallback (no OMPL)";
    const CliRun r = plan({data("unsolvable.yaml"), "--time-limit", "0.5"});
    EXPECT_EQ(r.status, 3) << r.err;
    EXPECT_TRUE(contains(r.out, "failed: B -> C: no collision-free path")) << r.out;
    EXPECT_TRUE(contains(r.out, "2 of 3 segments planned")) << r.out;
    const CliRun j = plan({data("unsolvable.yaml"), "--no-planner", "--json"});
    EXPECT_EQ(j.status, 3);
    const json o = json::parse(j.out);
    EXPECT_FALSE(o["ok"].get<bool>());
    EXPECT_EQ(o["failures"], 1);
    EXPECT_EQ(o["segments"][1]["method"], "failed");
    EXPECT_TRUE(o["segments"][1]["length"].is_null());
    EXPECT_TRUE(contains(o["segments"][1]["failure"].get<std::string>(), "B -> C"));
}

// Malformed missions: exit status 2 and one line naming the file, the line and what is wrong.
TEST(PlanCli, MalformedMissionsGiveClearErrors)
{
    struct Case
    {
        const char *file;
        const char *says;
    };
    for (const Case &c : {Case{"bad_malformed.yaml", ""}, Case{"bad_hieght.yaml", "did you mean"},
                          Case{"bad_missing_height.yaml", "height"}, Case{"bad_not_a_number.yaml", ""},
                          Case{"bad_waypoint_inside.yaml", ""}, Case{"bad_vehicle.yaml", ""}})
    {
        const std::string file = worldData(c.file);
        const CliRun r = plan({file});
        EXPECT_EQ(r.status, 2) << c.file;
        EXPECT_EQ(r.out, "") << c.file;
        EXPECT_EQ(r.err.rfind("csc3d: " + file + ":", 0), 0u) << r.err;
        EXPECT_TRUE(contains(r.err, c.says)) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    }
    const CliRun missing = plan({"/nonexistent/mission.yaml"});
    EXPECT_EQ(missing.status, 2);
    EXPECT_TRUE(contains(missing.err, "cannot open the mission file")) << missing.err;
}

TEST(PlanCli, BadCommandLines)
{
    struct Case
    {
        std::vector<std::string> args;
        const char *says;
    };
    const std::string m = shipped("a_free_space.yaml");
    for (const Case &c : {Case{{}, "missing the mission file"},
                          Case{{m, m}, "unexpected argument"},
                          Case{{m, "--bogus"}, "unknown option"},
                          Case{{m, "--fixed-radius", "--compare"}, "cannot be combined"},
                          Case{{m, "--time-limit", "0"}, "must be positive"},
                          Case{{m, "--max-scale", "0.5"}, "at least 1"},
                          Case{{m, "--planner", "Nope"}, "unknown planner"},
                          Case{{m, "--spacing", "2"}, "needs --csv"},
                          Case{{m, "--csv"}, "missing value"},
                          Case{{m, "--json=1"}, "takes no value"},
                          Case{{m, "--seed", "x"}, "expected an integer"},
                          Case{{m, "--export-spacing", "5"}, "needs --qgc, --wpl or --setpoints"},
                          Case{{m, "--qgc", "x.plan", "--export-spacing", "-1"}, "must be a positive number"},
                          Case{{m, "--qgc", "x.plan", "--export-spacing", "5", "--export-tolerance", "1"},
                               "cannot be combined"}})
    {
        const CliRun r = plan(c.args);
        EXPECT_EQ(r.status, 2) << c.says;
        EXPECT_TRUE(contains(r.err, c.says)) << r.err;
        EXPECT_EQ(r.out, "");
    }
    const CliRun help = plan({"--help"});
    EXPECT_EQ(help.status, 0);
    EXPECT_TRUE(contains(help.out, "Usage: csc3d plan MISSION.yaml")) << help.out;
}

// --qgc, --wpl and --setpoints write their files (read back in tests/report); an export spacing
// that would write without bound is refused with exit 2 before any file is written.
TEST(PlanCli, ExportsAreWrittenOrRefusedBeforeAnyFile)
{
    const std::string qgc = tempName(".plan"), wpl = tempName(".txt"), table = tempName(".csv");
    const std::string m = shipped("a_free_space.yaml");
    const CliRun ok = plan({m, "--qgc", qgc, "--wpl", wpl, "--setpoints", table});
    ASSERT_EQ(ok.status, 0) << ok.err;
    std::ifstream in(qgc);
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j.at("fileType"), "Plan");
    EXPECT_GT(j.at("mission").at("items").size(), 10u);
    std::ifstream w(wpl);
    std::string first;
    std::getline(w, first);
    EXPECT_EQ(first, "QGC WPL 110");
    for (const std::string &f : {qgc, wpl, table})
        std::remove(f.c_str());
    const CliRun bad = plan({m, "--qgc", qgc, "--setpoints", table, "--export-spacing", "0.001"});
    EXPECT_EQ(bad.status, 2);
    EXPECT_TRUE(contains(bad.err, "--export-spacing")) << bad.err;
    EXPECT_TRUE(contains(bad.err, "more than 100000")) << bad.err;
    EXPECT_FALSE(std::ifstream(qgc).good());
    EXPECT_FALSE(std::ifstream(table).good());
}

TEST(PlanCli, PlotWithoutGnuplotSaysHowToInstallIt)
{
    const std::string png = tempName(".png");
    const CliRun r = plan({shipped("a_free_space.yaml"), "--plot", png}, "CSC3D_GNUPLOT=/nonexistent/gnuplot");
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(contains(r.err, "apt-get install gnuplot-nox")) << r.err;
    EXPECT_EQ(r.out, "");
}

TEST(PlanCli, PlotWritesAPicture)
{
    if (std::system("command -v gnuplot >/dev/null 2>&1") != 0)
        GTEST_SKIP() << "gnuplot is not installed";
    const std::string png = tempName(".png");
    const CliRun r = plan({shipped("c_wider_turn.yaml"), "--compare", "--plot", png});
    EXPECT_EQ(r.status, 0) << r.err;
    const std::string bytes = slurp(png);
    ASSERT_GT(bytes.size(), 1000u);
    EXPECT_EQ(bytes.substr(1, 3), "PNG");
    std::remove(png.c_str());
}

// An option above its bound is refused with exit status 2 and one line naming it and the bound,
// and no output file is made; for --spacing the bound is on the points it gives over the
// planned length, so the refusal comes after planning but before the file is opened.
TEST(PlanCli, OptionsAboveTheirBoundsWriteNothing)
{
    struct Case
    {
        std::vector<std::string> options;
        const char *says;
    };
    for (const Case &c : {Case{{"--spacing", "1e-9"}, "csc3d: --spacing 1e-09: "},
                          Case{{"--spacing", "5e-324"}, "csc3d: --spacing "},
                          Case{{"--time-limit", "1e6"}, "csc3d: --time-limit: must be at most 3600"},
                          Case{{"--max-scale", "1e300"}, "csc3d: --max-scale: must be at most 10"}})
    {
        const std::string csv = tempName(".csv");
        std::vector<std::string> args{shipped("a_free_space.yaml"), "--csv", csv};
        args.insert(args.end(), c.options.begin(), c.options.end());
        const CliRun r = plan(args);
        EXPECT_EQ(r.status, 2) << c.says;
        EXPECT_EQ(r.out, "");
        EXPECT_EQ(r.err.rfind(c.says, 0), 0u) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_FALSE(std::ifstream(csv).good()) << csv << " was written for " << c.options[0];
        std::remove(csv.c_str());
    }
    const std::string csv = tempName(".csv");
    const CliRun r = plan({shipped("a_free_space.yaml"), "--csv", csv, "--spacing", "1e-9"});
    EXPECT_TRUE(contains(r.err, "samples over ")) << r.err;
    EXPECT_TRUE(contains(r.err, " m, at most 1000000; use a spacing of at least ")) << r.err;
    const CliRun unwritable = plan({shipped("a_free_space.yaml"), "--csv", "/nonexistent/dir/p.csv"});
    EXPECT_EQ(unwritable.status, 2);
    EXPECT_TRUE(contains(unwritable.err, "--csv: cannot write")) << unwritable.err;
}

// A mission of 20,000 waypoints in free space plans and writes its CSV: the waypoint bound is
// well above it.
TEST(PlanCli, TwentyThousandWaypointsPlan)
{
    const std::string mission = tempName(".yaml");
    {
        std::ofstream f(mission);
        f << "vehicle: {airspeed: 15, load_factor: 1.2002}\nwaypoints:\n";
        for (int i = 0; i < 20000; ++i)
            f << "  - {name: W" << i + 1 << ", position: [" << 200 * (i % 100) << ", " << 300 * (i / 100)
              << ", 100], heading: " << ((i / 100) % 2 == 0 ? 90 : 270) << "}\n";
    }
    const std::string csv = tempName(".csv");
    const CliRun r = plan({mission, "--no-planner", "--csv", csv, "--spacing", "50"});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "waypoints: 20000 (19999 segments)")) << r.out.substr(0, 400);
    EXPECT_TRUE(std::ifstream(csv).good());
    std::remove(csv.c_str());
    std::remove(mission.c_str());
}

// Names are data: an obstacle called "ground", "bounds" or "min_altitude" is reported as that
// obstacle, in the text and in the JSON, and the world's own limits read otherwise; a UTF-8
// name is shown as written.
TEST(PlanCli, ObstaclesNamedLikeTheLimitsAreObstacles)
{
    const std::string waypointName = "B \xE2\x9C\x88 \xC3\xBC";  // "B ✈ ü"
    for (const std::string name : {"ground", "bounds", "min_altitude"})
    {
        const std::string world = "vehicle: {airspeed: 15, load_factor: 1.2002}\n"
                                  "world:\n"
                                  "  min_altitude: 20\n"
                                  "  bounds: {min: [-900, -900, 0], max: [900, 900, 900]}\n"
                                  "  buildings:\n"
                                  "    - {name: " + name + ", center: [450, 300], side: 80, height: 300}\n";
        const std::string inside = tempName(".yaml");
        std::ofstream(inside) << world
                              << "waypoints:\n  - {name: A, position: [450, 300, 100], heading: 0}\n"
                                 "  - {name: B, position: [600, 0, 100], heading: 0}\n";
        const CliRun refused = plan({inside});
        EXPECT_EQ(refused.status, 2) << name;
        EXPECT_TRUE(contains(refused.err, inside + ":8:")) << refused.err;
        EXPECT_TRUE(contains(refused.err, "is inside building '" + name + "'")) << refused.err;
        EXPECT_FALSE(contains(refused.err, "below") || contains(refused.err, "outside")) << refused.err;
        std::remove(inside.c_str());

        // A -> "B ✈ ü" dives below the minimum altitude whatever it does; "B ✈ ü" -> C meets the
        // building first.
        const std::string mission = tempName(".yaml");
        std::ofstream(mission) << world
                               << "waypoints:\n  - {name: A, position: [0, 0, 30], heading: 0, pitch: -60}\n"
                                  "  - {name: \"" + waypointName + "\", position: [600, 0, 100], heading: 0}\n"
                                  "  - {name: C, position: [300, 600, 100], heading: 0}\n";
        const CliRun j = plan({mission, "--no-planner", "--max-scale", "1", "--json"});
        EXPECT_EQ(j.status, 3) << j.err;
        const json o = json::parse(j.out);
        const json &dive = o["segments"][0], &blocked = o["segments"][1];
        EXPECT_EQ(dive["to"], waypointName);
        EXPECT_EQ(blocked["from"], waypointName);
        ASSERT_FALSE(dive["attempts"].empty());
        ASSERT_FALSE(blocked["attempts"].empty());
        for (const json &a : dive["attempts"])
        {
            EXPECT_TRUE(contains(a.get<std::string>(), "goes below the minimum altitude at s = ")) << a;
            EXPECT_FALSE(contains(a.get<std::string>(), name)) << a;
        }
        const std::string first = blocked["attempts"][0].get<std::string>();
        EXPECT_TRUE(contains(first, "hits " + name + " at s = ")) << first;
        EXPECT_FALSE(contains(first, "below") || contains(first, "leaves")) << first;
        const CliRun t = plan({mission, "--no-planner", "--max-scale", "1"});
        EXPECT_EQ(t.status, 3);
        EXPECT_TRUE(contains(t.out, "hits " + name + " at s = ")) << t.out;
        EXPECT_TRUE(contains(t.out, "goes below the minimum altitude at s = ")) << t.out;
        EXPECT_TRUE(contains(t.out, waypointName)) << t.out;
        std::remove(mission.c_str());
    }
}

// --family end to end: the JSON says the family of the report, each segment and each piece, a
// Dubins-airplane piece rebuilds (solved again from its start and goal) to its reported length
// and word, every planned segment passes the flyability check, and the table has the family
// column; an unknown family is refused, naming the valid ones.
TEST(PlanCli, FamilyOptionEndToEnd)
{
    const std::string m = shipped("a_free_space.yaml");
    for (const char *family : {"csc", "dubins-airplane", "shortest-flyable"})
    {
        const CliRun r = plan({m, "--json", "--family", family, "--time-limit", "1"});
        ASSERT_EQ(r.status, 0) << family << ": " << r.err;
        const json j = json::parse(r.out);
        EXPECT_EQ(j["family"], family);
        EXPECT_EQ(j["unflyable"], 0);
        if (std::string(family) == "csc")
            EXPECT_TRUE(j["max_pitch_deg"].is_null());  // the paper's paths: no bound
        else
            EXPECT_NEAR(j["max_pitch_deg"].get<double>(), 60.0, 1e-9);
        for (const json &s : j["segments"])
        {
            EXPECT_EQ(s["family"], family);
            ASSERT_TRUE(s["flyability"].is_object()) << s.dump();
            EXPECT_TRUE(s["flyability"]["flyable"].get<bool>()) << s.dump();
            double sum = 0.0;
            for (const json &p : s["pieces"])
            {
                sum += p["length"].get<double>();
                if (std::string(family) != "shortest-flyable")
                {
                    EXPECT_EQ(p["family"], family);
                }
                if (p["family"] != "dubins-airplane")
                    continue;
                csc3d::DubinsAirplaneOptions o;
                o.maxPitch = csc3d::degToRad(j["max_pitch_deg"].get<double>());
                const csc3d::DubinsAirplanePath again =
                    csc3d::solveDubinsAirplane(csc3d::Vehicle(15, 1.2002), configuration(p["start"]),
                                               configuration(p["goal"]), o);
                ASSERT_TRUE(again.ok());
                EXPECT_NEAR(again.length(), p["length"].get<double>(), 1e-9 * again.length());
                EXPECT_EQ(again.wordName(), p["word"]);
                if (s["pieces"].size() == 1)
                {
                    EXPECT_EQ(s["variant"], p["word"]);
                }
            }
            EXPECT_NEAR(sum, s["length"].get<double>(), 1e-9 * sum);
        }
        const CliRun table = plan({m, "--family", family, "--time-limit", "1"});
        ASSERT_EQ(table.status, 0) << table.err;
        EXPECT_EQ(contains(table.out, "flyability check: 5 of 5 planned segments flyable"),
                  std::string(family) != "csc")
            << table.out;
    }
    const CliRun bad = plan({m, "--family", "dubins"});
    EXPECT_EQ(bad.status, 2);
    EXPECT_TRUE(contains(bad.err, "unknown path family 'dubins' (one of csc, dubins-airplane, shortest-flyable)"))
        << bad.err;
    EXPECT_EQ(bad.out, "");
    const CliRun fixed = plan({m, "--family", "dubins-airplane", "--fixed-radius"});
    EXPECT_EQ(fixed.status, 2);
    EXPECT_TRUE(contains(fixed.err, "cannot be combined with --fixed-radius")) << fixed.err;
    // The default family writes what it always wrote: the same JSON with and without --family csc
    // but for the times.
    json a = json::parse(plan({m, "--json"}).out), b = json::parse(plan({m, "--json", "--family", "csc"}).out);
    for (json *x : {&a, &b})
    {
        x->erase("total_time_ms");
        for (json &s : (*x)["segments"])
            s.erase("time_ms");
    }
    EXPECT_EQ(a, b);
}

// "csc3d solve --family": the path found, its pieces and its flyability, as text and JSON.
TEST(PlanCli, SolveFamilyEndToEnd)
{
    const std::vector<std::string> ends{"solve", "--start", "0,0,100,1,0,0", "--goal", "600,300,250,0,1,0"};
    for (const char *family : {"dubins-airplane", "shortest-flyable"})
    {
        std::vector<std::string> args = ends;
        args.insert(args.end(), {"--family", family, "--json", "--samples", "5"});
        const CliRun r = csc3d_test::runProgram(CSC3D_CLI_PATH, args);
        ASSERT_EQ(r.status, 0) << r.err;
        const json j = json::parse(r.out);
        EXPECT_EQ(j["family"], family);
        EXPECT_TRUE(j["flyability"]["flyable"].get<bool>());
        EXPECT_EQ(j["samples"].size(), 5u);
        const csc3d::FlyablePath expect = csc3d::solveFlyable(
            csc3d::Vehicle(), csc3d::RadiusModel::planeDependent(csc3d::Vehicle()),
            configuration(json::array({0, 0, 100, 1, 0, 0})), configuration(json::array({600, 300, 250, 0, 1, 0})),
            csc3d::pathFamilyFromName(family));
        EXPECT_EQ(j["path"]["family"], csc3d::pathFamilyName(expect.family));
        EXPECT_NEAR(j["path"]["length"].get<double>(), expect.length(), 1e-9 * expect.length());
        std::vector<std::string> text = ends;
        text.insert(text.end(), {"--family", family});
        const CliRun t = csc3d_test::runProgram(CSC3D_CLI_PATH, text);
        ASSERT_EQ(t.status, 0) << t.err;
        EXPECT_TRUE(contains(t.out, "flyability check: flyable")) << t.out;
        EXPECT_TRUE(contains(t.out, std::string("family: ") + family)) << t.out;
    }
    std::vector<std::string> bad = ends;
    bad.insert(bad.end(), {"--family", "nope"});
    const CliRun r = csc3d_test::runProgram(CSC3D_CLI_PATH, bad);
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(contains(r.err, "one of csc, dubins-airplane, shortest-flyable")) << r.err;
    // The default family prints the four variants exactly as without --family.
    std::vector<std::string> csc = ends;
    csc.insert(csc.end(), {"--family", "csc"});
    EXPECT_EQ(csc3d_test::runProgram(CSC3D_CLI_PATH, csc).out, csc3d_test::runProgram(CSC3D_CLI_PATH, ends).out);
}
