// Building footprints from GeoJSON in a mission (docs/autopilot.md section 3): the district of
// demos/geo, read here with nlohmann_json and converted by GeoFrame, has every point of every
// footprint's boundary within its covering cylinders less the safety margin, at the footprint's
// height, and plans and flies clear; bad features are refused with their index and what is
// wrong, or skipped and reported; local coordinates need no origin, WGS84 ones do.
#include "csc3d/flight/Flight.h"
#include "csc3d/mission/Mission.h"
#include "csc3d/mission/MissionPlanner.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <string>

namespace
{
    using namespace csc3d;
    const std::string kGeo = CSC3D_GEO_DIR;

    /** The obstacles of \e world named \e name or "name:k". */
    std::vector<const Obstacle *> coverOf(const World &world, const std::string &name)
    {
        std::vector<const Obstacle *> out;
        for (const Obstacle &o : world.obstacles())
            if (o.name == name || o.name.rfind(name + ":", 0) == 0)
                out.push_back(&o);
        return out;
    }

    std::string writeTemp(const std::string &suffix, const std::string &text)
    {
        char name[] = "/tmp/csc3d-footprints-XXXXXX";
        const int fd = mkstemp(name);
        if (fd >= 0)
            close(fd);
        std::remove(name);
        const std::string path = std::string(name) + suffix;
        std::ofstream(path) << text;
        return path;
    }
}  // namespace

TEST(Footprints, TheDistrictIsCoveredAndFlownClear)
{
    const Mission m = Mission::load(kGeo + "/district.yaml");
    ASSERT_TRUE(m.frame.has_value());
    EXPECT_TRUE(m.skippedFootprints.empty());
    std::ifstream in(kGeo + "/city.geojson");
    const nlohmann::json city = nlohmann::json::parse(in);
    std::size_t circles = 0;
    for (const nlohmann::json &f : city.at("features"))
    {
        const std::string name = f.at("id");
        SCOPED_TRACE(name);
        const std::vector<const Obstacle *> cover = coverOf(m.world, name);
        ASSERT_FALSE(cover.empty());
        circles += cover.size();
        const double height = f.at("properties").at("height");
        std::vector<Eigen::Vector2d> ring;
        for (const nlohmann::json &p : f.at("geometry").at("coordinates")[0])
            ring.push_back(m.frame->toLocal({p[1].get<double>(), p[0].get<double>(), m.frame->origin().altitude}).head<2>());
        for (std::size_t i = 0; i + 1 < ring.size(); ++i)
            for (double t = 0.0; t <= 1.0; t += 1e-3)
            {
                const Eigen::Vector2d q = ring[i] + t * (ring[i + 1] - ring[i]);
                bool in = false;
                for (const Obstacle *o : cover)
                    in = in || (q - o->centre).norm() <= o->radius - m.safetyMargin + 1e-9;
                ASSERT_TRUE(in) << "edge " << i << " at " << t;
            }
        for (const Obstacle *o : cover)
            EXPECT_DOUBLE_EQ(o->height, height);
    }
    EXPECT_EQ(m.world.size(), circles);
    EXPECT_GT(circles, 7u);  // the long and the bent ones are cut into several
    setPlannerSeed(1);
    MissionPlannerOptions o;
    o.trackingClearance = FlightPlanMargins::clearance;
    o.loadMargin = FlightPlanMargins::loadMargin;
    const MissionReport r = MissionPlanner(m, o).plan(m);
    ASSERT_TRUE(r.ok());
    const FlightReport f = flyMission(r, m.world, FlightOptions());
    EXPECT_EQ(f.end, FlightEnd::Completed);
    EXPECT_TRUE(f.total.clear);
}

TEST(Footprints, BadFeaturesAreRefusedOrSkippedByIndex)
{
    const std::string geojson = writeTemp(".geojson", R"({"type": "FeatureCollection", "features": [
 {"type": "Feature", "id": "good", "properties": {"height": 30}, "geometry": {"type": "Polygon", "coordinates": [[[0, 0], [40, 0], [40, 20], [0, 20], [0, 0]]]}},
 {"type": "Feature", "id": "open", "properties": {"height": 30}, "geometry": {"type": "Polygon", "coordinates": [[[100, 0], [140, 0], [140, 20], [100, 20]]]}},
 {"type": "Feature", "id": "bowtie", "properties": {"height": 30}, "geometry": {"type": "Polygon", "coordinates": [[[200, 0], [240, 20], [240, 0], [200, 20], [200, 0]]]}},
 {"type": "Feature", "id": "flat", "properties": {}, "geometry": {"type": "Polygon", "coordinates": [[[300, 0], [340, 0], [340, 20], [300, 0]]]}},
 {"type": "Feature", "id": "dot", "properties": {"height": 30}, "geometry": {"type": "Point", "coordinates": [400, 0]}}
]})");
    auto mission = [&](const std::string &invalid) {
        return "vehicle: {airspeed: 15, load_factor: 1.2002}\nworld:\n  footprints:\n    - {file: " + geojson +
               ", coordinates: local, invalid: " + invalid +
               "}\nwaypoints:\n  - {name: A, position: [0, -200, 100], heading: 0}\n"
               "  - {name: B, position: [900, -200, 100], heading: 0}\n";
    };
    try
    {
        Mission::parse(mission("refuse"), "m.yaml");
        FAIL() << "no error";
    }
    catch (const MissionError &e)
    {
        EXPECT_NE(std::string(e.what()).find("feature 1 ('open'): ring: not closed"), std::string::npos) << e.what();
    }
    const Mission m = Mission::parse(mission("skip"), "m.yaml");
    ASSERT_EQ(m.skippedFootprints.size(), 4u);
    const char *reasons[] = {"ring: not closed", "ring: self-intersecting", "no 'height' property",
                             "is not a Polygon or a MultiPolygon"};
    for (std::size_t k = 0; k < 4; ++k)
    {
        EXPECT_EQ(m.skippedFootprints[k].feature, k + 1);
        EXPECT_NE(m.skippedFootprints[k].reason.find(reasons[k]), std::string::npos) << m.skippedFootprints[k].reason;
    }
    EXPECT_EQ(coverOf(m.world, "good").size(), m.world.size());
    std::remove(geojson.c_str());
}

TEST(Footprints, WgsCoordinatesNeedAnOriginAndARange)
{
    const std::string geojson = writeTemp(".geojson", R"({"type": "FeatureCollection", "features": [
 {"type": "Feature", "id": "far", "properties": {"height": 30}, "geometry": {"type": "Polygon", "coordinates": [[[8.5, 95], [8.6, 95], [8.6, 95.1], [8.5, 95]]]}}]})");
    const std::string w = "waypoints:\n  - {name: A, position: [0, -200, 100], heading: 0}\n"
                          "  - {name: B, position: [900, -200, 100], heading: 0}\n";
    const std::string v = "vehicle: {airspeed: 15, load_factor: 1.2002}\n";
    for (const auto &[yaml, says] :
         {std::pair<std::string, std::string>{v + "world: {footprints: [{file: " + geojson + "}]}\n" + w,
                                              "footprints in WGS84 need the mission's 'origin'"},
          {v + "origin: {lat: 47, lon: 8.5, alt: 400}\nworld: {footprints: [{file: " + geojson + "}]}\n" + w,
           "feature 0 ('far'): latitude 95 is beyond +-90 degrees"},
          {v + "world: {footprints: [{file: /nonexistent.geojson, coordinates: local}]}\n" + w,
           "cannot open the footprint file"}})
    {
        try
        {
            Mission::parse(yaml, "m.yaml");
            ADD_FAILURE() << "no error: " << says;
        }
        catch (const MissionError &e)
        {
            EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
        }
    }
    std::remove(geojson.c_str());
}

// The file is read as a stream, one feature at a time: the collection's members may come in any
// order and foreign members (RFC 7946 section 6.1, here a "crs" whose array holds objects at the
// depth of features) are ignored; an element of 'features' that is not an object is reported by
// its index; a file that is not a FeatureCollection, or whose 'features' is not an array, is
// refused, and so is one that is cut short.
TEST(Footprints, TheCollectionIsReadAsAStream)
{
    const std::string feature = R"({"type": "Feature", "id": "NAME", "properties": {"height": 30}, )"
                                R"("geometry": {"type": "Polygon", "coordinates": [[[X, 0], [X1, 0], [X1, 20], [X, 20], [X, 0]]]}})";
    auto at = [&](const std::string &name, int x) {
        std::string f = feature;
        auto put = [&f](const std::string &key, const std::string &value) {
            for (std::size_t p; (p = f.find(key)) != std::string::npos;)
                f.replace(p, key.size(), value);
        };
        put("NAME", name);
        put("X1", std::to_string(x + 40));
        put("X", std::to_string(x));
        return f;
    };
    auto mission = [](const std::string &file) {
        return "vehicle: {airspeed: 15, load_factor: 1.2002}\nworld:\n  footprints:\n    - {file: " + file +
               ", coordinates: local, invalid: skip}\nwaypoints:\n  - {name: A, position: [0, -200, 100], heading: 0}\n"
               "  - {name: B, position: [900, -200, 100], heading: 0}\n";
    };
    const std::string good = writeTemp(".geojson", R"({"crs": {"type": "name", "list": [{"a": [1, 2]}, {"b": {}}]},
 "features": [)" + at("first", 0) + ", 17, " + at("second", 200) + R"(],
 "bbox": [0, 0, 240, 20], "type": "FeatureCollection"})");
    const Mission m = Mission::parse(mission(good), "m.yaml");
    EXPECT_EQ(coverOf(m.world, "first").size() + coverOf(m.world, "second").size(), m.world.size());
    EXPECT_FALSE(coverOf(m.world, "first").empty());
    EXPECT_FALSE(coverOf(m.world, "second").empty());
    ASSERT_EQ(m.skippedFootprints.size(), 1u);
    EXPECT_EQ(m.skippedFootprints[0].feature, 1u);
    EXPECT_NE(m.skippedFootprints[0].reason.find("feature 1 ('footprint-2'): not an object"), std::string::npos)
        << m.skippedFootprints[0].reason;
    std::remove(good.c_str());

    for (const auto &[text, says] : {std::pair<std::string, std::string>{
                                         R"({"type": "Feature", "features": [)" + at("a", 0) + "]}",
                                         "not a GeoJSON FeatureCollection with a 'features' array"},
                                     {R"({"type": "FeatureCollection", "features": {"x": )" + at("a", 0) + "}}",
                                      "not a GeoJSON FeatureCollection with a 'features' array"},
                                     {R"([)" + at("a", 0) + "]", "not a GeoJSON FeatureCollection"},
                                     {R"({"type": "FeatureCollection", "features": [)" + at("a", 0) + ",", "not GeoJSON"}})
    {
        const std::string bad = writeTemp(".geojson", text);
        try
        {
            Mission::parse(mission(bad), "m.yaml");
            ADD_FAILURE() << "no error: " << says;
        }
        catch (const MissionError &e)
        {
            EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
        }
        std::remove(bad.c_str());
    }
}
