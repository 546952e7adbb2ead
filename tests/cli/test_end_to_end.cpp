// End-to-end tests of the csc3d program: run the built binary (CSC3D_CLI_PATH) and check its
// exit status, stdout and stderr, and the numbers it prints against docs/method.md appendix A and
// against the geometry of docs/method.md section 3, recomputed here from the printed values.

#include "CliRun.h"

#include "csc3d/core/Units.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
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

    /** Runs csc3d with \e args. */
    CliRun runCli(const std::vector<std::string> &args) { return csc3d_test::runProgram(CSC3D_CLI_PATH, args); }

    std::string num(double x)
    {
        char b[64];
        std::snprintf(b, sizeof b, "%.17g", x);
        return b;
    }

    /** "X,Y,Z,VX,VY,VZ" at full precision. */
    std::string config(const Eigen::Vector3d &p, const Eigen::Vector3d &v)
    {
        return num(p.x()) + "," + num(p.y()) + "," + num(p.z()) + "," + num(v.x()) + "," + num(v.y()) + "," +
               num(v.z());
    }

    Eigen::Vector3d headingPitch(double chiDeg, double gammaDeg)
    {
        const double c = csc3d::degToRad(chiDeg), g = csc3d::degToRad(gammaDeg);
        return {std::cos(g) * std::cos(c), std::cos(g) * std::sin(c), std::sin(g)};
    }

    Eigen::Vector3d vec(const json &j)
    {
        EXPECT_TRUE(j.is_array() && j.size() == 3) << j;
        if (!j.is_array() || j.size() != 3 || !j[0].is_number() || !j[1].is_number() || !j[2].is_number())
            return Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
        return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
    }

    double number(const json &j)
    {
        EXPECT_TRUE(j.is_number()) << j;
        return j.is_number() ? j.get<double>() : std::numeric_limits<double>::quiet_NaN();
    }

    /** The default vehicle of docs/method.md section 1. */
    constexpr double kVa = 15.0, kEta = 1.2002, kG = 9.81;
    const double kRv = kVa * kVa / (kG * (kEta - 1.0));
    const double kRh = kVa * kVa / (kG * std::sqrt(kEta * kEta - 1.0));

    /** r(psi) of docs/method.md section 1 for the plane with unit normal u. */
    double radiusForNormal(const Eigen::Vector3d &u, double va = kVa, double eta = kEta, double g = kG)
    {
        const double s = std::min(1.0, std::hypot(u.x(), u.y()));  // sin(psi), psi = acos(|u.z|)
        return va * va / (g * (-s + std::sqrt(eta * eta + s * s - 1.0)));
    }

    /** A problem and its configurations. */
    struct Problem
    {
        Eigen::Vector3d p0, v1, pf, v2;
        std::vector<std::string> args() const
        {
            return {"solve", "--start", config(p0, v1), "--goal", config(pf, v2)};
        }
    };

    /** Parses the stdout of a successful --json run. */
    json parseRun(const CliRun &run)
    {
        EXPECT_EQ(run.status, 0) << run.err;
        EXPECT_EQ(run.err, "");
        try
        {
            return json::parse(run.out);
        }
        catch (const std::exception &e)
        {
            ADD_FAILURE() << "not JSON: " << e.what() << "\n" << run.out;
            return json::object();
        }
    }

    /** Checks one printed variant against the geometry of docs/method.md section 3, using only the
        printed numbers: theta = acos(v . x), tangent points from the chord formula, closure
        P1 + S x = P2, centres at distance r from both ends of each arc, length a1 + S + a2, and,
        for plane-dependent radii, r = r(psi) of each arc's plane. */
    void checkGeometry(const json &v, const Problem &pb, bool planeDependent)
    {
        ASSERT_EQ(v["status"], "ok");
        const Eigen::Vector3d x = vec(v["direction"]);
        const double r1 = number(v["r1"]), r2 = number(v["r2"]);
        const double t1 = number(v["theta1"]), t2 = number(v["theta2"]);
        const double S = number(v["straight"]), L = number(v["length"]);
        const double s1 = v["arcs"][0] == "short" ? 1.0 : -1.0;
        const double s2 = v["arcs"][1] == "short" ? 1.0 : -1.0;
        const double scale = std::max(1.0, (pb.pf - pb.p0).norm());
        const double tol = 1e-8 * scale;

        EXPECT_NEAR(x.norm(), 1.0, 1e-12);
        EXPECT_NEAR(t1, std::acos(std::clamp(pb.v1.dot(x), -1.0, 1.0)), 1e-9);
        EXPECT_NEAR(t2, std::acos(std::clamp(pb.v2.dot(x), -1.0, 1.0)), 1e-9);
        EXPECT_GT(S, 0.0);

        const Eigen::Vector3d P1 = pb.p0 + s1 * r1 * std::tan(t1 / 2) * (pb.v1 + x);
        const Eigen::Vector3d P2 = pb.pf - s2 * r2 * std::tan(t2 / 2) * (x + pb.v2);
        EXPECT_LT((P1 + S * x - P2).norm(), tol) << "path does not close on the goal";
        EXPECT_LT((vec(v["tangent_points"][0]) - P1).norm(), tol);
        EXPECT_LT((vec(v["tangent_points"][1]) - P2).norm(), tol);

        const Eigen::Vector3d O1 = vec(v["centres"][0]), O2 = vec(v["centres"][1]);
        EXPECT_NEAR((O1 - pb.p0).norm(), r1, tol);
        EXPECT_NEAR((O1 - P1).norm(), r1, tol);
        EXPECT_NEAR((O1 - pb.p0).dot(pb.v1), 0.0, tol);
        EXPECT_NEAR((O1 - P1).dot(x), 0.0, tol);
        EXPECT_NEAR((O2 - pb.pf).norm(), r2, tol);
        EXPECT_NEAR((O2 - P2).norm(), r2, tol);
        EXPECT_NEAR((O2 - pb.pf).dot(pb.v2), 0.0, tol);
        EXPECT_NEAR((O2 - P2).dot(x), 0.0, tol);

        const double a1 = r1 * (s1 > 0 ? t1 : 2 * csc3d::pi - t1);
        const double a2 = r2 * (s2 > 0 ? t2 : 2 * csc3d::pi - t2);
        EXPECT_NEAR(L, a1 + S + a2, 1e-9 * L);

        if (planeDependent)
        {
            EXPECT_NEAR(r1, radiusForNormal(x.cross(pb.v1).normalized()), 1e-9 * r1);
            EXPECT_NEAR(r2, radiusForNormal(x.cross(pb.v2).normalized()), 1e-9 * r2);
        }
    }

    /** Checks the keys the issue asks for. */
    void checkKeys(const json &j, bool withSamples)
    {
        ASSERT_TRUE(j.is_object());
        ASSERT_TRUE(j.contains("vehicle"));
        for (const char *k : {"airspeed", "load_factor", "gravity", "rh", "rv"})
        {
            EXPECT_TRUE(j["vehicle"].contains(k)) << k;
            EXPECT_TRUE(j["vehicle"][k].is_number()) << k;
        }
        ASSERT_TRUE(j.contains("radius_model"));
        EXPECT_TRUE(j["radius_model"] == "plane-dependent" || j["radius_model"] == "fixed" ||
                    j["radius_model"] == "given")
            << j["radius_model"];
        ASSERT_TRUE(j.contains("variants"));
        ASSERT_TRUE(j["variants"].is_array());
        ASSERT_EQ(j["variants"].size(), 4u);
        const char *senses[4][2] = {{"short", "short"}, {"short", "long"}, {"long", "short"}, {"long", "long"}};
        for (int i = 0; i < 4; ++i)
        {
            const json &v = j["variants"][i];
            for (const char *k : {"arcs", "status", "length", "r1", "r2", "theta1", "theta2", "straight",
                                  "direction", "tangent_points", "centres"})
                EXPECT_TRUE(v.contains(k)) << "variant " << i << " lacks " << k;
            EXPECT_EQ(v["arcs"], json::array({senses[i][0], senses[i][1]})) << i;
            EXPECT_TRUE(v["status"].is_string());
            for (const char *k : {"length", "r1", "r2", "theta1", "theta2", "straight"})
                EXPECT_TRUE(v[k].is_number() || v[k].is_null()) << k;
            if (v["status"] == "ok")
            {
                for (const char *k : {"length", "r1", "r2", "theta1", "theta2", "straight"})
                    EXPECT_TRUE(v[k].is_number()) << "ok variant " << i << " has a null " << k;
            }
            EXPECT_EQ(v["direction"].size(), 3u);
            EXPECT_EQ(v["tangent_points"].size(), 2u);
            EXPECT_EQ(v["centres"].size(), 2u);
        }
        ASSERT_TRUE(j.contains("shortest"));
        // "shortest" is the ok variant of least length, or null when none is ok.
        int best = -1;
        for (int i = 0; i < 4; ++i)
        {
            const json &v = j["variants"][i];
            if (v["status"] == "ok" &&
                (best < 0 || v["length"].get<double>() < j["variants"][best]["length"].get<double>()))
                best = i;
        }
        if (best < 0)
            EXPECT_TRUE(j["shortest"].is_null()) << j["shortest"];
        else
        {
            ASSERT_TRUE(j["shortest"].is_number_integer()) << j["shortest"];
            EXPECT_EQ(j["variants"][j["shortest"].get<int>()]["length"], j["variants"][best]["length"]);
        }
        EXPECT_EQ(j.contains("samples"), withSamples);
    }

    /** One row of docs/method.md appendix A. */
    struct Row
    {
        const char *variant;
        double length, r1, r2, straight, fixedLength;
    };

    struct ReferenceCase
    {
        const char *name;
        Problem problem;
        Row rows[4];
    };

    const ReferenceCase &caseA()
    {
        static const ReferenceCase c{"A",
                                     {{0, 0, 100}, headingPitch(0, 0), {600, 300, 250}, headingPitch(90, 0)},
                                     {{"short-short", 700.1798, 68.387, 49.885, 609.564, 717.5618},
                                      {"short-long", 992.2717, 62.308, 49.910, 697.381, 1388.6764},
                                      {"long-short", 1127.3366, 68.398, 49.006, 671.758, 1434.6418},
                                      {"long-long", 1374.7440, 62.292, 48.984, 762.130, 2101.0580}}};
        return c;
    }

    const ReferenceCase &caseB()
    {
        static const ReferenceCase c{"B",
                                     {{100, -200, 50}, headingPitch(45, 10), {-400, 500, 300}, headingPitch(200, -15)},
                                     {{"short-short", 942.9097, 54.540, 63.294, 779.994, 987.2082},
                                      {"short-long", 1293.3796, 53.185, 63.351, 898.938, 1632.1769},
                                      {"long-short", 1248.2553, 54.601, 62.200, 880.693, 1637.4402},
                                      {"long-long", 1574.3307, 53.137, 62.153, 1008.911, 2244.5215}}};
        return c;
    }

    /** Lengths are printed to 4 decimals, radii and S to 3. */
    constexpr double kLengthTol = 1e-3, kRadiusTol = 2e-3;

    void checkReference(const ReferenceCase &c)
    {
        SCOPED_TRACE(std::string("case ") + c.name);
        const json j = parseRun(runCli([&] {
            auto a = c.problem.args();
            a.push_back("--json");
            return a;
        }()));
        checkKeys(j, false);
        EXPECT_EQ(j["radius_model"], "plane-dependent");
        EXPECT_NEAR(number(j["vehicle"]["rv"]), kRv, 1e-9);
        EXPECT_NEAR(number(j["vehicle"]["rh"]), kRh, 1e-9);
        for (int i = 0; i < 4; ++i)
        {
            const Row &row = c.rows[i];
            SCOPED_TRACE(row.variant);
            const json &v = j["variants"][i];
            ASSERT_EQ(v["status"], "ok");
            EXPECT_NEAR(number(v["length"]), row.length, kLengthTol);
            EXPECT_NEAR(number(v["r1"]), row.r1, kRadiusTol);
            EXPECT_NEAR(number(v["r2"]), row.r2, kRadiusTol);
            EXPECT_NEAR(number(v["straight"]), row.straight, kRadiusTol);
            checkGeometry(v, c.problem, true);
        }
        EXPECT_EQ(j["shortest"], 0);  // short-short is the shortest in both cases

        // The conventional path with R = rv.
        auto fixedArgs = c.problem.args();
        fixedArgs.insert(fixedArgs.end(), {"--fixed-radius", num(kRv), "--json"});
        const json f = parseRun(runCli(fixedArgs));
        checkKeys(f, false);
        EXPECT_EQ(f["radius_model"], "fixed");
        for (int i = 0; i < 4; ++i)
        {
            SCOPED_TRACE(std::string("fixed-rv ") + c.rows[i].variant);
            const json &v = f["variants"][i];
            ASSERT_EQ(v["status"], "ok");
            EXPECT_NEAR(number(v["length"]), c.rows[i].fixedLength, kLengthTol);
            EXPECT_NEAR(number(v["r1"]), kRv, 1e-9);
            EXPECT_NEAR(number(v["r2"]), kRv, 1e-9);
            checkGeometry(v, c.problem, false);
            // The variable-radius path is never longer than the conventional flyable one.
            EXPECT_LE(number(j["variants"][i]["length"]), number(v["length"]) + 1e-9);
        }
    }

    /** Checks that an invalid command line is reported as the issue asks. */
    void expectArgumentError(const std::vector<std::string> &args, const std::string &argument)
    {
        SCOPED_TRACE(::testing::PrintToString(args));
        const CliRun run = runCli(args);
        EXPECT_EQ(run.status, 2);
        EXPECT_EQ(run.out, "") << "stdout must stay empty on error";
        ASSERT_FALSE(run.err.empty());
        EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
        EXPECT_EQ(run.err.back(), '\n');
        const std::string prefix = "csc3d: " + argument + ": ";
        EXPECT_EQ(run.err.rfind(prefix, 0), 0u) << run.err;
        EXPECT_GT(run.err.size(), prefix.size() + 1) << "no message: " << run.err;
    }

    std::vector<std::string> caseAArgs(std::vector<std::string> extra = {})
    {
        auto a = caseA().problem.args();
        a.insert(a.end(), extra.begin(), extra.end());
        return a;
    }

    std::vector<std::string> splitLines(const std::string &text)
    {
        std::vector<std::string> lines;
        std::istringstream in(text);
        for (std::string line; std::getline(in, line);)
            lines.push_back(line);
        return lines;
    }
}  // namespace

TEST(CliEndToEnd, HelpAndVersion)
{
    for (const std::vector<std::string> &args : {std::vector<std::string>{"--help"}, {"-h"}, {"help"}})
    {
        const CliRun run = runCli(args);
        EXPECT_EQ(run.status, 0);
        EXPECT_EQ(run.err, "");
        EXPECT_NE(run.out.find("Usage"), std::string::npos) << run.out;
        EXPECT_NE(run.out.find("solve"), std::string::npos) << run.out;
    }
    for (const std::vector<std::string> &args :
         {std::vector<std::string>{"solve", "--help"}, {"solve", "-h"}, {"solve", "--start", "1", "--help"}})
    {
        const CliRun run = runCli(args);
        EXPECT_EQ(run.status, 0);
        EXPECT_EQ(run.err, "");
        for (const char *option : {"--start", "--goal", "--airspeed", "--load-factor", "--gravity", "--fixed-radius",
                                   "--radii", "--samples", "--json"})
            EXPECT_NE(run.out.find(option), std::string::npos) << option;
    }
    const CliRun version = runCli({"--version"});
    EXPECT_EQ(version.status, 0);
    EXPECT_EQ(version.err, "");
    EXPECT_EQ(version.out, std::string("csc3d ") + CSC3D_VERSION + "\n");
}

TEST(CliEndToEnd, BadCommandLines)
{
    expectArgumentError({}, "command");
    expectArgumentError({"frobnicate"}, "frobnicate");
    expectArgumentError({"--frobnicate"}, "--frobnicate");
    expectArgumentError(caseAArgs({"--frobnicate"}), "--frobnicate");

    const std::string goal = config(caseA().problem.pf, caseA().problem.v2);
    const std::string start = config(caseA().problem.p0, caseA().problem.v1);
    const auto solve = [](std::vector<std::string> a) {
        a.insert(a.begin(), "solve");
        return a;
    };
    expectArgumentError(solve({"--goal", goal}), "--start");
    expectArgumentError(solve({"--start", start}), "--goal");
    expectArgumentError(solve({"--start", "1,2,,3", "--goal", goal}), "--start");
    expectArgumentError(solve({"--start", "1,2,,3,1,0", "--goal", goal}), "--start");
    expectArgumentError(solve({"--start", "1,2,3,1,0", "--goal", goal}), "--start");
    expectArgumentError(solve({"--start", start, "--goal", "1,2,3,1,0,0,5"}), "--goal");
    expectArgumentError(solve({"--start", start, "--goal", "1,2,3,1,0,0m"}), "--goal");
    expectArgumentError(solve({"--start", start, "--goal", "nan,2,3,1,0,0"}), "--goal");
    expectArgumentError(solve({"--start", start, "--goal", "1,2,3,1,inf,0"}), "--goal");
    expectArgumentError(solve({"--start", start, "--goal", "1,2,3,1,1e999,0"}), "--goal");
    expectArgumentError(solve({"--start", "0,0,0,0,0,0", "--goal", goal}), "--start");
    expectArgumentError(solve({"--start", start, "--goal", "9,9,9,0,-0,0"}), "--goal");
    expectArgumentError(caseAArgs({"--airspeed", "0"}), "--airspeed");
    expectArgumentError(caseAArgs({"--airspeed", "-1"}), "--airspeed");
    expectArgumentError(caseAArgs({"--load-factor", "1"}), "--load-factor");
    expectArgumentError(caseAArgs({"--load-factor", "0.5"}), "--load-factor");
    expectArgumentError(caseAArgs({"--gravity", "0"}), "--gravity");
    expectArgumentError(caseAArgs({"--fixed-radius", "50", "--radii", "40,60"}), "--fixed-radius");
    expectArgumentError(caseAArgs({"--fixed-radius", "0"}), "--fixed-radius");
    expectArgumentError(caseAArgs({"--fixed-radius", "-3"}), "--fixed-radius");
    expectArgumentError(caseAArgs({"--radii", "40,-60"}), "--radii");
    expectArgumentError(caseAArgs({"--radii", "40"}), "--radii");
    expectArgumentError(caseAArgs({"--samples", "1"}), "--samples");
    expectArgumentError(caseAArgs({"--samples", "3.5"}), "--samples");
    expectArgumentError(caseAArgs({"--samples", "x"}), "--samples");
    expectArgumentError(caseAArgs({"--samples"}), "--samples");
    expectArgumentError(caseAArgs({"--json=1"}), "--json");
    // A message with a newline in it still makes one line.
    expectArgumentError(caseAArgs({"--bad\noption"}), "--bad?option");
}

TEST(CliEndToEnd, ReferenceCaseA) { checkReference(caseA()); }

TEST(CliEndToEnd, ReferenceCaseB) { checkReference(caseB()); }

TEST(CliEndToEnd, DirectionsNeedNotBeUnit)
{
    const Problem &pb = caseB().problem;
    const json unit = parseRun(runCli([&] {
        auto a = pb.args();
        a.push_back("--json");
        return a;
    }()));
    const json scaled = parseRun(runCli({"solve", "--start", config(pb.p0, 7.5 * pb.v1), "--goal",
                                         config(pb.pf, 0.01 * pb.v2), "--json"}));
    ASSERT_EQ(unit["variants"].size(), 4u);
    ASSERT_EQ(scaled["variants"].size(), 4u);
    for (int i = 0; i < 4; ++i)
    {
        ASSERT_EQ(scaled["variants"][i]["status"], "ok");
        EXPECT_NEAR(number(scaled["variants"][i]["length"]), number(unit["variants"][i]["length"]), 1e-7);
    }
    EXPECT_NEAR((vec(scaled["start"]["direction"]) - pb.v1).norm(), 0.0, 1e-12);
}

TEST(CliEndToEnd, GivenRadii)
{
    const Problem &pb = caseA().problem;
    const json j = parseRun(runCli(caseAArgs({"--radii", "40,60", "--json"})));
    checkKeys(j, false);
    EXPECT_EQ(j["radius_model"], "given");
    int ok = 0;
    for (const json &v : j["variants"])
        if (v["status"] == "ok")
        {
            ++ok;
            EXPECT_EQ(number(v["r1"]), 40.0);
            EXPECT_EQ(number(v["r2"]), 60.0);
            checkGeometry(v, pb, false);
        }
    EXPECT_EQ(ok, 4);

    // Given radii rv, rv are the conventional fixed-rv path of the reference table.
    const json g = parseRun(runCli(caseAArgs({"--radii", num(kRv) + "," + num(kRv), "--json"})));
    for (int i = 0; i < 4; ++i)
    {
        ASSERT_EQ(g["variants"][i]["status"], "ok");
        EXPECT_NEAR(number(g["variants"][i]["length"]), caseA().rows[i].fixedLength, kLengthTol);
    }
}

TEST(CliEndToEnd, VehicleOptions)
{
    // A faster vehicle with a larger load factor: rh, rv and the radii follow docs/method.md section 1.
    const Problem &pb = caseB().problem;
    const double va = 22.0, eta = 1.5, g = 9.80665;
    const json j = parseRun(runCli({"solve", "--start", config(pb.p0, pb.v1), "--goal", config(pb.pf, pb.v2),
                                    "--airspeed", num(va), "--load-factor", num(eta), "--gravity", num(g),
                                    "--json"}));
    checkKeys(j, false);
    EXPECT_EQ(number(j["vehicle"]["airspeed"]), va);
    EXPECT_EQ(number(j["vehicle"]["load_factor"]), eta);
    EXPECT_EQ(number(j["vehicle"]["gravity"]), g);
    EXPECT_NEAR(number(j["vehicle"]["rh"]), va * va / (g * std::sqrt(eta * eta - 1)), 1e-9);
    EXPECT_NEAR(number(j["vehicle"]["rv"]), va * va / (g * (eta - 1)), 1e-9);
    for (const json &v : j["variants"])
        if (v["status"] == "ok")
        {
            const Eigen::Vector3d x = vec(v["direction"]);
            EXPECT_NEAR(number(v["r1"]), radiusForNormal(x.cross(pb.v1).normalized(), va, eta, g), 1e-8);
            EXPECT_NEAR(number(v["r2"]), radiusForNormal(x.cross(pb.v2).normalized(), va, eta, g), 1e-8);
        }
}

TEST(CliEndToEnd, JsonSamples)
{
    const Problem &pb = caseA().problem;
    const std::size_t n = 50;
    const json j = parseRun(runCli(caseAArgs({"--samples", std::to_string(n), "--json"})));
    checkKeys(j, true);
    ASSERT_TRUE(j["shortest"].is_number_integer());
    const double length = number(j["variants"][j["shortest"].get<int>()]["length"]);
    const json &s = j["samples"];
    ASSERT_TRUE(s.is_array());
    ASSERT_EQ(s.size(), n);
    double chords = 0.0;
    Eigen::Vector3d previous = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < n; ++i)
    {
        ASSERT_EQ(s[i].size(), 6u);
        const Eigen::Vector3d p(number(s[i][0]), number(s[i][1]), number(s[i][2]));
        const Eigen::Vector3d t(number(s[i][3]), number(s[i][4]), number(s[i][5]));
        EXPECT_NEAR(t.norm(), 1.0, 1e-9) << i;
        if (i > 0)
        {
            const double d = (p - previous).norm();
            EXPECT_LE(d, length / (n - 1) + 1e-9) << i;  // a chord is no longer than its arc
            chords += d;
        }
        previous = p;
    }
    EXPECT_NEAR(chords, length, 0.01 * length);
    const json &first = s.front(), &last = s.back();
    EXPECT_LT((Eigen::Vector3d(number(first[0]), number(first[1]), number(first[2])) - pb.p0).norm(), 1e-9);
    EXPECT_LT((Eigen::Vector3d(number(first[3]), number(first[4]), number(first[5])) - pb.v1).norm(), 1e-9);
    EXPECT_LT((Eigen::Vector3d(number(last[0]), number(last[1]), number(last[2])) - pb.pf).norm(), 1e-6);
    EXPECT_LT((Eigen::Vector3d(number(last[3]), number(last[4]), number(last[5])) - pb.v2).norm(), 1e-6);
}

TEST(CliEndToEnd, TextTableAndCsvSamples)
{
    const Problem &pb = caseA().problem;
    const CliRun run = runCli(caseAArgs({"--samples", "7"}));
    ASSERT_EQ(run.status, 0) << run.err;
    EXPECT_EQ(run.err, "");
    const json j = parseRun(runCli(caseAArgs({"--samples", "7", "--json"})));
    ASSERT_TRUE(j["shortest"].is_number_integer());
    const std::string shortestName = j["variants"][j["shortest"].get<int>()]["variant"];

    const std::vector<std::string> lines = splitLines(run.out);
    EXPECT_NE(run.out.find("rh"), std::string::npos);
    EXPECT_NE(run.out.find("rv"), std::string::npos);
    EXPECT_NE(run.out.find("34.558"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("114.564"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("plane-dependent"), std::string::npos);
    EXPECT_NE(run.out.find("deg"), std::string::npos) << "the header must say the angles are degrees";
    int variantLines = 0, marked = 0;
    for (const std::string &line : lines)
        for (const char *name : {"short-short", "short-long", "long-short", "long-long"})
            if (line.find(name) != std::string::npos && line.find("ok") != std::string::npos &&
                line.find(" m") == std::string::npos)
            {
                ++variantLines;
                if (line[0] == '*')
                {
                    ++marked;
                    EXPECT_NE(line.find(shortestName), std::string::npos) << line;
                }
            }
    EXPECT_EQ(variantLines, 4) << run.out;
    EXPECT_EQ(marked, 1) << run.out;
    // The table prints the reference length of short-short to its 4 decimals.
    EXPECT_NE(run.out.find("700.1798"), std::string::npos) << run.out;

    // The CSV: a header, then the seven samples, equal to the JSON ones.
    const auto header = std::find(lines.begin(), lines.end(), "x,y,z,tx,ty,tz");
    ASSERT_NE(header, lines.end()) << run.out;
    std::vector<std::vector<double>> rows;
    for (auto it = header + 1; it != lines.end() && !it->empty(); ++it)
    {
        std::vector<double> row;
        std::stringstream ss(*it);
        for (std::string cell; std::getline(ss, cell, ',');)
        {
            char *end = nullptr;
            row.push_back(std::strtod(cell.c_str(), &end));
            EXPECT_EQ(*end, '\0') << cell;
        }
        ASSERT_EQ(row.size(), 6u) << *it;
        rows.push_back(row);
    }
    ASSERT_EQ(rows.size(), 7u);
    for (std::size_t i = 0; i < 7; ++i)
        for (int k = 0; k < 6; ++k)
            EXPECT_EQ(rows[i][k], number(j["samples"][i][k])) << i << "," << k;
    EXPECT_LT((Eigen::Vector3d(rows[0][0], rows[0][1], rows[0][2]) - pb.p0).norm(), 1e-9);
    EXPECT_LT((Eigen::Vector3d(rows[6][0], rows[6][1], rows[6][2]) - pb.pf).norm(), 1e-6);
}

TEST(CliEndToEnd, DegenerateInputGivesValidJson)
{
    // Start and goal coincide: whatever the solver makes of it, the output is valid JSON with
    // no NaN or infinity, and samples are null exactly when no variant is ok.
    const CliRun run = runCli({"solve", "--start", "10,20,30,1,0,0", "--goal", "10,20,30,1,0,0", "--json",
                            "--samples", "3"});
    const json j = parseRun(run);
    checkKeys(j, true);
    if (j["shortest"].is_null())
        EXPECT_TRUE(j["samples"].is_null());
    else
        EXPECT_EQ(j["samples"].size(), 3u);
    for (const json &v : j["variants"])
        EXPECT_NE(v["status"], "");
    const CliRun text = runCli({"solve", "--start", "10,20,30,1,0,0", "--goal", "10,20,30,1,0,0"});
    EXPECT_EQ(text.status, 0) << text.err;
    EXPECT_EQ(text.out.find("nan"), std::string::npos) << text.out;
}

TEST(CliEndToEnd, CloseConfigurationsAreFlagged)
{
    // Closer than 4 rv: the program says so (docs/method.md section 7).
    const json near = parseRun(runCli({"solve", "--start", "0,0,0,1,0,0", "--goal", "200,100,0,1,0,0", "--json"}));
    checkKeys(near, false);
    EXPECT_EQ(near["existence_assured"], false);
    const json far = parseRun(runCli(caseAArgs({"--json"})));
    EXPECT_EQ(far["existence_assured"], true);
    const CliRun text = runCli({"solve", "--start", "0,0,0,1,0,0", "--goal", "200,100,0,1,0,0"});
    EXPECT_EQ(text.status, 0);
    EXPECT_NE(text.out.find("not assured"), std::string::npos) << text.out;
}

TEST(CliEndToEnd, PairsOutOfRangeAreRefused)
{
    // A goal 1e300 m away is refused with exit status 2 before anything is solved or printed;
    // the farthest pair within range is solved, and its existence is assured.
    for (const char *goal : {"1e300,0,100,0,1,0", "500001,0,100,0,1,0"})
    {
        const CliRun r = runCli({"solve", "--start", "0,0,100,1,0,0", "--goal", goal});
        EXPECT_EQ(r.status, 2) << goal;
        EXPECT_TRUE(r.out.empty()) << r.out;
        EXPECT_EQ(r.err.rfind("csc3d: --goal: ", 0), 0u) << r.err;
        EXPECT_NE(r.err.find("PathBounds::max"), std::string::npos) << r.err;
    }
    const CliRun edge = runCli({"solve", "--start", "0,0,100,1,0,0", "--goal", "500000,0,100,0,1,0"});
    EXPECT_EQ(edge.status, 0) << edge.err;
    EXPECT_NE(edge.out.find("(a path of some variant is assured)"), std::string::npos) << edge.out;
    const json j = parseRun(runCli({"solve", "--start", "0,0,100,1,0,0", "--goal", "500000,0,100,0,1,0", "--json"}));
    EXPECT_EQ(j["existence_assured"], true);
    EXPECT_FALSE(j["shortest"].is_null());
}

TEST(CliEndToEnd, TableRowsAgreeWithJson)
{
    // Several problems, some close enough that variants fail: each table row carries its
    // variant's status; an ok row shows the JSON length to 4 decimals, a failed row no numbers.
    const std::vector<std::vector<std::string>> problems{
        {"solve", "--start", "0,0,0,1,0,0", "--goal", "30,10,0,-1,0,0"},
        {"solve", "--start", "0,0,0,1,0,0", "--goal", "80,0,0,1,0,0"},
        {"solve", "--start", "0,0,0,0,1,0", "--goal", "0,-50,20,0,1,0"},
        caseB().problem.args(),
    };
    for (const auto &args : problems)
    {
        SCOPED_TRACE(::testing::PrintToString(args));
        const CliRun text = runCli(args);
        ASSERT_EQ(text.status, 0) << text.err;
        auto jsonArgs = args;
        jsonArgs.push_back("--json");
        const json j = parseRun(runCli(jsonArgs));
        checkKeys(j, false);
        const std::vector<std::string> lines = splitLines(text.out);
        for (const json &v : j["variants"])
        {
            const std::string name = v["variant"];
            const std::string status = v["status"];
            const auto row = std::find_if(lines.begin(), lines.end(), [&](const std::string &l) {
                return l.size() > 2 && l.compare(2, name.size() + 1, name + " ") == 0;
            });
            ASSERT_NE(row, lines.end()) << name << "\n" << text.out;
            EXPECT_NE(row->find(status), std::string::npos) << *row;
            const std::string numbers = row->substr(2 + name.size(), row->rfind(status) - 2 - name.size());
            if (status == "ok")
            {
                char expected[64];
                std::snprintf(expected, sizeof expected, "%.4f", v["length"].get<double>());
                EXPECT_NE(numbers.find(expected), std::string::npos) << *row;
            }
            else
                EXPECT_EQ(numbers.find_first_of("0123456789"), std::string::npos) << *row;
            EXPECT_EQ((*row)[0] == '*', j["shortest"].is_number() &&
                                            j["variants"][j["shortest"].get<int>()]["variant"] == name)
                << *row;
        }
    }
}
