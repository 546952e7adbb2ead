// Mission files: the good ones load, each kind of bad one gives one message with the file, the
// line and the field or the name at fault.
#include "csc3d/mission/Mission.h"

#include <gtest/gtest.h>
#include <cmath>
#include <filesystem>
#include <fstream>

using namespace csc3d;

namespace
{
    const std::string kData = CSC3D_MISSION_FILES_DATA;
    const std::string kMissions = CSC3D_MISSIONS_DIR;

    /** The error loading \e file (fails the test when it loads). */
    MissionError errorOf(const std::string &file)
    {
        try
        {
            Mission::load(file);
        }
        catch (const MissionError &e)
        {
            return e;
        }
        ADD_FAILURE() << file << " loaded";
        return MissionError(file, 0, 0, "");
    }

    MissionError errorOfText(const std::string &text)
    {
        try
        {
            Mission::parse(text, "inline.yaml");
        }
        catch (const MissionError &e)
        {
            return e;
        }
        ADD_FAILURE() << "loaded:\n" << text;
        return MissionError("inline.yaml", 0, 0, "");
    }

    bool contains(const std::string &s, const std::string &part) { return s.find(part) != std::string::npos; }

    const std::string kHead = "vehicle: {airspeed: 15, load_factor: 1.2002}\n";
    const std::string kTwoWaypoints = "waypoints:\n"
                                      "  - {name: W1, position: [0, 0, 100], heading: 90}\n"
                                      "  - {name: W2, position: [600, 400, 300], heading: 0}\n";
}  // namespace

TEST(Mission, GoodFileLoads)
{
    const Mission m = Mission::load(kData + "/good.yaml");
    EXPECT_EQ(m.file, kData + "/good.yaml");
    EXPECT_EQ(m.vehicle.airspeed(), 18);
    EXPECT_EQ(m.vehicle.loadFactor(), 1.5);
    EXPECT_EQ(m.vehicle.gravity(), 9.81);
    EXPECT_TRUE(m.world.hasBounds());
    EXPECT_EQ(m.world.boundsMin(), Eigen::Vector3d(-500, -500, 0));
    EXPECT_EQ(m.world.boundsMax(), Eigen::Vector3d(1500, 1500, 1200));
    EXPECT_EQ(m.world.minAltitude(), 20);
    EXPECT_EQ(m.safetyMargin, 5);
    ASSERT_EQ(m.world.size(), 2u);
    const Obstacle *t = m.world.findObstacle("tower-a");
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(t->kind, Obstacle::Kind::Building);
    EXPECT_NEAR(t->radius, 60 / std::sqrt(2.0) + 5, 1e-12);
    EXPECT_EQ(t->height, 500);
    const Obstacle *mast = m.world.findObstacle("mast");
    ASSERT_NE(mast, nullptr);
    EXPECT_EQ(mast->kind, Obstacle::Kind::Cylinder);
    EXPECT_EQ(mast->radius, 10);  // plain cylinders: no margin
    ASSERT_EQ(m.waypoints.size(), 3u);
    EXPECT_EQ(m.waypoints[0].name, "W1");
    EXPECT_EQ(m.waypoints[0].line, 15);
    EXPECT_NEAR((m.waypoints[0].configuration.direction - Eigen::Vector3d(0, 1, 0)).norm(), 0, 1e-12);
    EXPECT_NEAR((m.waypoints[1].configuration.direction - Eigen::Vector3d(1, 0, 0.2).normalized()).norm(), 0, 1e-12);
    EXPECT_NEAR((m.waypoints[2].configuration.direction - Eigen::Vector3d(1, -1, 0).normalized()).norm(), 0, 1e-12);
    EXPECT_EQ(m.waypoints[2].configuration.position, Eigen::Vector3d(1000, 1000, 200));
    EXPECT_EQ(m.findWaypoint("W2"), &m.waypoints[1]);
    EXPECT_EQ(m.findWaypoint("W9"), nullptr);
    EXPECT_EQ(m.configurations().size(), 3u);
}

TEST(Mission, DemoMissionsLoad)
{
    for (const char *name : {"city.yaml", "downtown.yaml"})
    {
        const Mission m = Mission::load(kMissions + "/" + name);
        EXPECT_GE(m.waypoints.size(), 2u) << name;
        EXPECT_GT(m.world.size(), 0u) << name;
        for (const Waypoint &w : m.waypoints)
            EXPECT_TRUE(m.world.isStateValid(w.configuration.position)) << name << " " << w.name;
    }
}

TEST(Mission, BadFilesNameTheFileLineAndField)
{
    struct Case
    {
        const char *file;
        int line;
        std::vector<std::string> parts;
    };
    const std::vector<Case> cases = {
        {"bad_hieght.yaml", 5, {"building 'tower-b'", "unknown key 'hieght'", "did you mean 'height'?"}},
        {"bad_postion.yaml", 7, {"waypoint 'W2'", "unknown key 'postion'", "did you mean 'position'?"}},
        {"bad_missing_height.yaml", 4, {"cylinder 'mast'", "missing field 'height'"}},
        {"bad_negative_side.yaml", 4, {"building 'shed'", "field 'side' must be positive", "-6"}},
        {"bad_not_a_number.yaml", 6, {"building 'tower-b'", "field 'center'", "numbers", "'north'"}},
        {"bad_waypoint_inside.yaml", 8, {"waypoint 'W2'", "inside building 'tower-a'"}},
        {"bad_below_min_altitude.yaml", 6, {"waypoint 'low'", "below the minimum altitude 20 m"}},
        {"bad_outside_bounds.yaml", 6, {"waypoint 'far'", "outside the world bounds"}},
        {"bad_vehicle.yaml", 2, {"vehicle"}},
        // beyond what the solvers serve (csc3d/core/Bounds.h): a coordinate, and a waypoint farther
        // from the one before than PathBounds::maxSeparation
        {"bad_far_apart.yaml", 5, {"waypoint 'moon'", "coordinate of 1e+300 m", "PathBounds::maxCoordinate"}},
        {"bad_out_of_range.yaml", 6,
         {"waypoint 'W4' (from waypoint 'W3')", "510000 m apart", "PathBounds::maxSeparation = 500000 m"}},
    };
    for (const Case &c : cases)
    {
        const std::string path = kData + "/" + c.file;
        const MissionError e = errorOf(path);
        const std::string what = e.what();
        EXPECT_EQ(e.file(), path);
        EXPECT_EQ(e.line(), c.line) << what;
        EXPECT_TRUE(contains(what, path + ":" + std::to_string(c.line) + ":")) << what;
        for (const std::string &part : c.parts)
            EXPECT_TRUE(contains(what, part)) << c.file << ": '" << part << "' not in: " << what;
        EXPECT_EQ(what.find('\n'), std::string::npos) << "one line: " << what;
    }
}

TEST(Mission, MalformedYamlAndMissingFile)
{
    const MissionError e = errorOf(kData + "/bad_malformed.yaml");
    EXPECT_TRUE(contains(e.what(), "malformed YAML")) << e.what();
    EXPECT_GE(e.line(), 4) << e.what();
    const MissionError f = errorOf(kData + "/no_such_file.yaml");
    EXPECT_TRUE(contains(f.what(), "no_such_file.yaml")) << f.what();
    EXPECT_TRUE(contains(f.what(), "cannot open")) << f.what();
    // MissionError is a std::runtime_error
    EXPECT_THROW(Mission::load(kData + "/no_such_file.yaml"), std::runtime_error);
}

// max_climb and max_descent (degrees) bound the vehicle's flight-path angle; out of (0, 90] they
// are refused with the field.
TEST(Mission, ClimbAndDescentLimits)
{
    const std::string w = "waypoints:\n  - {name: A, position: [0, 0, 100], heading: 0}\n"
                          "  - {name: B, position: [900, 0, 100], heading: 0}\n";
    const Mission m = Mission::parse(
        "vehicle: {airspeed: 15, load_factor: 1.2002, max_climb: 12, max_descent: 35}\n" + w, "limits.yaml");
    EXPECT_NEAR(m.vehicle.pitchLimits().climb, csc3d::degToRad(12.0), 1e-15);
    EXPECT_NEAR(m.vehicle.pitchLimits().descent, csc3d::degToRad(35.0), 1e-15);
    const Mission plain = Mission::parse("vehicle: {airspeed: 15, load_factor: 1.2002}\n" + w, "plain.yaml");
    EXPECT_EQ(plain.vehicle.pitchLimits().climb, csc3d::halfPi);
    for (const std::string bad : {"max_climb: 0", "max_descent: 95", "max_climb: x"})
    {
        try
        {
            Mission::parse("vehicle: {airspeed: 15, load_factor: 1.2002, " + bad + "}\n" + w, "bad.yaml");
            ADD_FAILURE() << "no error for " << bad;
        }
        catch (const MissionError &e)
        {
            EXPECT_NE(std::string(e.what()).find(bad.substr(0, bad.find(':'))), std::string::npos) << e.what();
        }
    }
}

TEST(Mission, InlineMistakes)
{
    struct Case
    {
        std::string text;
        int line;
        std::vector<std::string> parts;
    };
    const std::vector<Case> cases = {
        {kHead + "waypoint:\n  - {name: W1, position: [0, 0, 100], heading: 90}\n", 2,
         {"unknown key 'waypoint'", "did you mean 'waypoints'?"}},
        {kHead + "world:\n  buildings:\n    - {name: a, centre: [0, 0], side: 5, height: 5}\n" + kTwoWaypoints, 4,
         {"building 'a'", "unknown key 'centre'", "did you mean 'center'?"}},
        {kHead + "world:\n  buildings:\n    - {name: a, center: [0, 0], side: 5, height: 5, color: red}\n" +
             kTwoWaypoints,
         4, {"building 'a'", "unknown key 'color'", "known keys: name, center, geo, side, height"}},
        {kHead + "world:\n  buildings:\n    - {name: a, center: [0, 0], side: 5, height: 5}\n"
                 "  cylinders:\n    - {name: a, center: [50, 0], radius: 5, height: 5}\n" +
             kTwoWaypoints,
         6, {"cylinder 'a'", "duplicate obstacle name"}},
        {kHead + "world:\n  min_altitude: 10\n  min_altitude: 20\n" + kTwoWaypoints, 4,
         {"duplicate key 'min_altitude'"}},
        {kHead + "world:\n  safety_margin: -2\n" + kTwoWaypoints, 3, {"safety_margin", "must not be negative"}},
        {kHead + "world:\n  bounds: {min: [0, 0, 0], max: [10, 10]}\n" + kTwoWaypoints, 3,
         {"world bounds", "'max'", "3 numbers"}},
        {kHead + "world:\n  bounds: {min: [0, 0, 0], max: [10, -10, 10]}\n" + kTwoWaypoints, 3,
         {"world bounds", "min must be below max", "axis y"}},
        {kHead + "waypoints:\n  - {name: W1, position: [0, 0, 100], heading: 90, direction: [1, 0, 0]}\n"
                 "  - {name: W2, position: [600, 400, 300], heading: 0}\n",
         3, {"waypoint 'W1'", "not both"}},
        {kHead + "waypoints:\n  - {name: W1, position: [0, 0, 100]}\n"
                 "  - {name: W2, position: [600, 400, 300], heading: 0}\n",
         3, {"waypoint 'W1'", "missing field 'heading'"}},
        {kHead + "waypoints:\n  - {name: W1, position: [0, 0, 100], heading: 90, pitch: 95}\n"
                 "  - {name: W2, position: [600, 400, 300], heading: 0}\n",
         3, {"waypoint 'W1'", "'pitch'", "[-90, 90]"}},
        {kHead + "waypoints:\n  - {name: W1, position: [0, 0, 100], direction: [0, 0, 0]}\n"
                 "  - {name: W2, position: [600, 400, 300], heading: 0}\n",
         3, {"waypoint 'W1'", "zero vector"}},
        {kHead + "waypoints:\n  - {name: W1, position: [0, 0, 100], heading: 90}\n"
                 "  - {name: W1, position: [600, 400, 300], heading: 0}\n",
         4, {"waypoint 'W1'", "duplicate waypoint name"}},
        {kHead + "waypoints:\n  - {name: W1, position: [0, 0, 100], heading: ninety}\n"
                 "  - {name: W2, position: [600, 400, 300], heading: 0}\n",
         3, {"waypoint 'W1'", "field 'heading' must be a number", "'ninety'"}},
        {kHead + "waypoints:\n  - {name: W1, position: [0, 0, 100], heading: 90}\n", 2,
         {"at least two waypoints"}},
        {kHead + "waypoints:\n  - {position: [0, 0, 100], heading: 90}\n"
                 "  - {name: W2, position: [600, 400, 300], heading: 0}\n",
         3, {"waypoint #1", "missing field 'name'"}},
        {kHead + "waypoints:\n  - {name: W1, position: [0, 0, -3], heading: 90}\n"
                 "  - {name: W2, position: [600, 400, 300], heading: 0}\n",
         3, {"waypoint 'W1'", "below the ground"}},
        {"vehicle: {airspeed: 15}\n" + kTwoWaypoints, 1, {"vehicle", "missing field 'load_factor'"}},
        {"vehicle: {airspeed: -15, load_factor: 1.2}\n" + kTwoWaypoints, 1, {"vehicle"}},
        {kTwoWaypoints, 1, {"missing field 'vehicle'"}},
        {"- just\n- a list\n", 1, {"must be a map"}},
    };
    for (const Case &c : cases)
    {
        const MissionError e = errorOfText(c.text);
        const std::string what = e.what();
        EXPECT_EQ(e.line(), c.line) << what;
        EXPECT_TRUE(contains(what, "inline.yaml:" + std::to_string(c.line) + ":")) << what;
        for (const std::string &part : c.parts)
            EXPECT_TRUE(contains(what, part)) << "'" << part << "' not in: " << what;
    }
    EXPECT_TRUE(contains(errorOfText("").what(), "empty"));
}

TEST(Mission, BuildingsNamedLikeTheLimitsAreBuildings)
{
    // A waypoint inside a building called "ground", "bounds" or "min_altitude" is inside that
    // building, not below the ground or out of bounds.
    for (const std::string name : {"ground", "bounds", "min_altitude"})
    {
        const std::string text = kHead + "world:\n  min_altitude: 5\n  bounds: {min: [-900, -900, 0], max: [900, 900, 900]}\n"
                                         "  buildings:\n    - {name: " + name +
                                 ", center: [0, 0], side: 40, height: 200}\n" +
                                 "waypoints:\n  - {name: W1, position: [0, 0, 100], heading: 90}\n"
                                 "  - {name: W2, position: [600, 400, 300], heading: 0}\n";
        const MissionError e = errorOfText(text);
        EXPECT_EQ(e.line(), 8) << e.what();  // the waypoint W1
        EXPECT_TRUE(contains(e.what(), "is inside building '" + name + "'")) << e.what();
        EXPECT_FALSE(contains(e.what(), "below")) << e.what();
        EXPECT_FALSE(contains(e.what(), "outside")) << e.what();
    }
}

TEST(Mission, ObstacleNames)
{
    // any text but an empty one, each once
    const std::string unicode = "Turm \xC3\xBC" "ber dem Flu\xC3\x9F";
    const std::string longName(2000, 'q');
    const Mission m = Mission::parse(kHead + "world:\n  buildings:\n    - {name: \"" + unicode +
                                         "\", center: [100, 0], side: 10, height: 50}\n"
                                         "    - {name: " + longName + ", center: [-100, 0], side: 10, height: 50}\n" +
                                         kTwoWaypoints,
                                     "inline.yaml");
    ASSERT_EQ(m.world.size(), 2u);
    EXPECT_EQ(m.world.obstacles()[0].name, unicode);
    EXPECT_EQ(m.world.obstacles()[1].name, longName);
    const MissionError inside = errorOfText(kHead + "world:\n  buildings:\n    - {name: \"" + unicode +
                                            "\", center: [0, 0], side: 40, height: 200}\n" + kTwoWaypoints);
    EXPECT_TRUE(contains(inside.what(), "is inside building '" + unicode + "'")) << inside.what();
    const MissionError empty =
        errorOfText(kHead + "world:\n  buildings:\n    - {name: \"\", center: [0, 0], side: 4, height: 2}\n" + kTwoWaypoints);
    EXPECT_EQ(empty.line(), 4) << empty.what();
    const MissionError twice = errorOfText(kHead + "world:\n  buildings:\n"
                                                   "    - {name: ground, center: [300, 0], side: 4, height: 2}\n"
                                                   "    - {name: ground, center: [400, 0], side: 4, height: 2}\n" +
                                           kTwoWaypoints);
    EXPECT_EQ(twice.line(), 5) << twice.what();
    EXPECT_TRUE(contains(twice.what(), "duplicate obstacle name")) << twice.what();
}

// Names are data: any UTF-8 text from one byte to MissionLimits::maxNameBytes, shown as
// written; an empty one, a longer one or one that is not UTF-8 is refused at its line.
TEST(Mission, NameLengthAndEncoding)
{
    const auto withWaypointName = [](const std::string &name) {
        return kHead + "waypoints:\n  - {name: \"" + name + "\", position: [0, 0, 100], heading: 90}\n"
                                                           "  - {name: W2, position: [600, 400, 300], heading: 0}\n";
    };
    const std::string longest(MissionLimits::maxNameBytes, 'w');
    EXPECT_EQ(Mission::parse(withWaypointName(longest)).waypoints[0].name, longest);
    const std::string greek = "\xCE\xB1\xCE\xB2\xCE\xB3 \xE2\x9C\x88 \xF0\x9F\x9B\xA9";  // "αβγ ✈ 🛩"
    EXPECT_EQ(Mission::parse(withWaypointName(greek)).waypoints[0].name, greek);

    const MissionError tooLong = errorOfText(withWaypointName(std::string(10000, 'w')));
    EXPECT_EQ(tooLong.line(), 3) << tooLong.what();
    EXPECT_TRUE(contains(tooLong.what(), "waypoint #1: field 'name' is 10000 bytes long, at most 4096"))
        << tooLong.what();
    const MissionError oneOver = errorOfText(withWaypointName(std::string(MissionLimits::maxNameBytes + 1, 'w')));
    EXPECT_EQ(oneOver.line(), 3) << oneOver.what();

    const MissionError empty = errorOfText(withWaypointName(""));
    EXPECT_EQ(empty.line(), 3) << empty.what();
    EXPECT_TRUE(contains(empty.what(), "inline.yaml:3:")) << empty.what();
    EXPECT_TRUE(contains(empty.what(), "non-empty name")) << empty.what();

    for (const std::string bad : {"\xFF", "a\xC3", "\xC0\xAF", "\xED\xA0\x80", "\xF4\x90\x80\x80"})
    {
        const MissionError e = errorOfText(kHead + "waypoints:\n  - {name: W1, position: [0, 0, 100], heading: 90}\n"
                                                   "  - {name: " + bad + ", position: [600, 400, 300], heading: 0}\n");
        EXPECT_EQ(e.line(), 4) << e.what();
        EXPECT_TRUE(contains(e.what(), "waypoint #2: field 'name' is not UTF-8 text")) << e.what();
    }
}

// A name given twice is refused at its second line, naming the first.
TEST(Mission, RepeatedNamesNameBothLines)
{
    const MissionError obstacles = errorOfText(kHead + "world:\n  buildings:\n"
                                                       "    - {name: tower, center: [300, 0], side: 4, height: 2}\n"
                                                       "  cylinders:\n"
                                                       "    - {name: tower, center: [400, 0], radius: 4, height: 2}\n" +
                                               kTwoWaypoints);
    EXPECT_EQ(obstacles.line(), 6) << obstacles.what();
    EXPECT_TRUE(contains(obstacles.what(), "cylinder 'tower': duplicate obstacle name, also at line 4"))
        << obstacles.what();
    const MissionError waypoints =
        errorOfText(kHead + "waypoints:\n  - {name: W1, position: [0, 0, 100], heading: 90}\n"
                            "  - {name: W2, position: [600, 400, 300], heading: 0}\n"
                            "  - {name: W1, position: [0, 900, 100], heading: 90}\n");
    EXPECT_EQ(waypoints.line(), 5) << waypoints.what();
    EXPECT_TRUE(contains(waypoints.what(), "waypoint 'W1': duplicate waypoint name, also at line 3"))
        << waypoints.what();
    // A waypoint may share the name of an obstacle: they are told apart by where they stand.
    EXPECT_NO_THROW(Mission::parse(kHead + "world:\n  buildings:\n"
                                           "    - {name: W1, center: [300, -300], side: 4, height: 2}\n" +
                                   kTwoWaypoints));
}

// The counts that memory grows with are bounded, and so is the file; each bound itself is
// accepted (the waypoints and obstacles here are checked for their count before their fields).
TEST(Mission, CountsAndSizeAreBounded)
{
    const auto items = [](std::size_t n) {
        std::string s = "[";
        for (std::size_t i = 0; i < n; ++i)
            s += i == 0 ? "0" : ",0";
        return s + "]";
    };
    const MissionError waypoints = errorOfText(kHead + "waypoints: " + items(MissionLimits::maxWaypoints + 1) + "\n");
    EXPECT_EQ(waypoints.line(), 2) << waypoints.message();
    EXPECT_EQ(waypoints.message(), "waypoints: 100001 waypoints, at most 100000");
    const MissionError atBound = errorOfText(kHead + "waypoints: " + items(MissionLimits::maxWaypoints) + "\n");
    EXPECT_TRUE(contains(atBound.message(), "waypoint #1: must be a map")) << atBound.message();

    const std::size_t most = MissionLimits::maxObstacles;
    const MissionError buildings =
        errorOfText(kHead + "world:\n  buildings: " + items(most + 1) + "\n" + kTwoWaypoints);
    EXPECT_EQ(buildings.line(), 3) << buildings.message();
    EXPECT_EQ(buildings.message(), "world buildings: " + std::to_string(most + 1) + " obstacles, at most " +
                                       std::to_string(most));
    const MissionError together = errorOfText(kHead + "world:\n  buildings: " + items(most / 2) +
                                              "\n  cylinders: " + items(most - most / 2 + 1) + "\n" + kTwoWaypoints);
    EXPECT_EQ(together.line(), 4) << together.message();
    EXPECT_TRUE(contains(together.message(), "world cylinders: " + std::to_string(most + 1) +
                                                 " obstacles (buildings and cylinders together), at most " +
                                                 std::to_string(most)))
        << together.message();

    const MissionError big = errorOfText(std::string(MissionLimits::maxFileBytes + 1, '#'));
    EXPECT_TRUE(contains(big.message(), "bytes long, at most 67108864")) << big.message();
    const std::string file = (std::filesystem::temp_directory_path() / "csc3d_big_mission.yaml").string();
    {
        std::ofstream(file) << "#";
    }
    std::filesystem::resize_file(file, MissionLimits::maxFileBytes + 4096);  // sparse: nothing written
    const MissionError bigFile = errorOf(file);
    EXPECT_TRUE(contains(bigFile.message(), "at most 67108864")) << bigFile.message();
    std::filesystem::remove(file);
}
