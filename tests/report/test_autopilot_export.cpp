// The exports an autopilot and a ground station take (docs/autopilot.md), read back by readers
// written here: the QGroundControl plan file field by field, the QGC WPL 110 columns, and the
// setpoint table; the geographic coordinates against GeographicLib's own converter, CartConvert,
// run as a separate program (1 cm); every chord between exported waypoints within the tolerance
// of the planned ground path, walked densely through SegmentReport::sample(); every setpoint's
// curvature against the change of the path's tangent; the bounds refused before anything is
// written.
#include "CartConvert.h"
#include "csc3d/geo/GeoFrame.h"
#include "csc3d/mission/Mission.h"
#include "csc3d/mission/MissionPlanner.h"
#include "csc3d/report/AutopilotOutput.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace
{
    using namespace csc3d;

    const char *const kGeoMission = R"(
vehicle: {airspeed: 15, load_factor: 1.2002}
origin: {lat: 47.3769, lon: 8.5417, alt: 408}
world:
  safety_margin: 5
  buildings:
    - {name: hall, geo: [47.3790, 8.5450], side: 40, height: 150}
waypoints:
  - {name: W1, geo: [47.3769, 8.5417, 508], heading: 0}
  - {name: W2, geo: [47.3820, 8.5480, 558], heading: 90}
  - {name: W3, position: [0, 1000, 508], heading: 180}
)";

    MissionReport planned(const Mission &m, const Eigen::Vector3d &wind = Eigen::Vector3d::Zero())
    {
        MissionPlannerOptions o;
        o.wind = wind;
        const MissionReport r = MissionPlanner(m, o).plan(m);
        EXPECT_TRUE(r.ok());
        return r;
    }

    /** The ground point of \e report at mission air arc length \e s, by its segments' own
        sample() (not the export's path). */
    Eigen::Vector3d groundAt(const MissionReport &report, double s)
    {
        for (const SegmentReport &seg : report.segments)
        {
            if (s <= seg.length || &seg == &report.segments.back())
                return seg.sample(std::min(s, seg.length)).position;
            s -= seg.length;
        }
        return Eigen::Vector3d::Zero();
    }

    double distanceToChord(const Eigen::Vector3d &p, const Eigen::Vector3d &a, const Eigen::Vector3d &b)
    {
        const Eigen::Vector3d ab = b - a;
        const double t = ab.squaredNorm() > 0.0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
        return (a + t * ab - p).norm();
    }

    std::vector<std::string> split(const std::string &line, char c)
    {
        std::vector<std::string> out;
        std::string field;
        std::istringstream in(line);
        while (std::getline(in, field, c))
            out.push_back(field);
        return out;
    }
}  // namespace

TEST(AutopilotExport, GeographicWaypointsAgreeWithCartConvertAndTheMissionsOwnCoordinates)
{
    if (!csc3d_test::haveCartConvert(CSC3D_CARTCONVERT))
        GTEST_SKIP() << "CartConvert (Debian's geographiclib-tools) is not installed: scripts/install-deps.sh installs it";
    const Mission m = Mission::parse(kGeoMission, "geo.yaml");
    ASSERT_TRUE(m.frame.has_value());
    const MissionReport r = planned(m);
    const std::vector<ExportPoint> points = exportPoints(r);
    std::ostringstream plan;
    writeQgcPlan(plan, points, m.vehicle.airspeed(), m.frame);
    const nlohmann::json j = nlohmann::json::parse(plan.str());
    // the schema, field by field
    EXPECT_EQ(j.at("fileType"), "Plan");
    EXPECT_EQ(j.at("version"), 1);
    ASSERT_TRUE(j.at("geoFence").at("polygons").is_array());
    ASSERT_TRUE(j.at("rallyPoints").at("points").is_array());
    const nlohmann::json &mission = j.at("mission");
    EXPECT_EQ(mission.at("version"), 2);
    EXPECT_EQ(mission.at("vehicleType"), 1);
    EXPECT_DOUBLE_EQ(mission.at("cruiseSpeed").get<double>(), 15.0);
    const std::vector<double> home = mission.at("plannedHomePosition").get<std::vector<double>>();
    ASSERT_EQ(home.size(), 3u);
    EXPECT_DOUBLE_EQ(home[0], 47.3769);
    EXPECT_DOUBLE_EQ(home[1], 8.5417);
    EXPECT_DOUBLE_EQ(home[2], 408.0);
    const nlohmann::json &items = mission.at("items");
    ASSERT_EQ(items.size(), points.size());
    std::vector<Eigen::Vector3d> local;
    for (const ExportPoint &p : points)
        local.push_back(p.position);
    const auto reference = csc3d_test::cartConvertToGeographic(CSC3D_CARTCONVERT, 47.3769, 8.5417, 408.0, local);
    for (std::size_t i = 0; i < items.size(); ++i)
    {
        SCOPED_TRACE("item " + std::to_string(i));
        const nlohmann::json &it = items[i];
        EXPECT_EQ(it.at("type"), "SimpleItem");
        EXPECT_EQ(it.at("command"), 16);
        EXPECT_EQ(it.at("frame"), 3);
        EXPECT_EQ(it.at("doJumpId"), i + 1);
        EXPECT_TRUE(it.at("autoContinue").get<bool>());
        const nlohmann::json &params = it.at("params");
        ASSERT_EQ(params.size(), 7u);
        EXPECT_TRUE(params[3].is_null());
        const GeoPoint mine{params[4].get<double>(), params[5].get<double>(), params[6].get<double>() + 408.0};
        const GeoPoint theirs{reference[i][0], reference[i][1], reference[i][2]};
        EXPECT_LT(GeoFrame(theirs).toLocal(mine).norm(), 0.01);
        EXPECT_DOUBLE_EQ(it.at("Altitude").get<double>(), params[6].get<double>());
    }
    // the first and the segment's last waypoints are the mission's own coordinates, to 1 cm
    const GeoPoint first{items.front().at("params")[4].get<double>(), items.front().at("params")[5].get<double>(),
                         items.front().at("params")[6].get<double>() + 408.0};
    EXPECT_LT(GeoFrame({47.3769, 8.5417, 508.0}).toLocal(first).norm(), 0.01);
    bool sawW2 = false;
    for (const ExportPoint &p : points)
        if ((p.position - m.waypoints[1].configuration.position).norm() < 1e-6)
        {
            sawW2 = true;
            EXPECT_LT(GeoFrame({47.3820, 8.5480, 558.0}).toLocal(m.frame->toGeographic(p.position)).norm(), 0.01);
        }
    EXPECT_TRUE(sawW2);
}

TEST(AutopilotExport, TheWaypointListHasTwelveColumnsAndTheSameWaypoints)
{
    const Mission m = Mission::parse(kGeoMission, "geo.yaml");
    const MissionReport r = planned(m);
    const std::vector<ExportPoint> points = exportPoints(r);
    std::ostringstream wpl, plan;
    writeWaypointList(wpl, points, m.frame);
    writeQgcPlan(plan, points, m.vehicle.airspeed(), m.frame);
    const nlohmann::json items = nlohmann::json::parse(plan.str()).at("mission").at("items");
    std::istringstream in(wpl.str());
    std::string line;
    ASSERT_TRUE(std::getline(in, line));
    EXPECT_EQ(line, "QGC WPL 110");
    std::size_t index = 0;
    while (std::getline(in, line))
    {
        SCOPED_TRACE("line " + std::to_string(index + 1));
        const std::vector<std::string> c = split(line, '\t');
        ASSERT_EQ(c.size(), 12u);
        EXPECT_EQ(std::stoul(c[0]), index);
        EXPECT_EQ(std::stoi(c[1]), index == 0 ? 1 : 0);
        EXPECT_EQ(std::stoi(c[2]), index == 0 ? 0 : 3);
        EXPECT_EQ(std::stoi(c[3]), 16);
        EXPECT_EQ(std::stoi(c[11]), 1);
        if (index == 0)
        {
            EXPECT_DOUBLE_EQ(std::stod(c[8]), 47.3769);
            EXPECT_DOUBLE_EQ(std::stod(c[10]), 408.0);
        }
        else
        {
            const nlohmann::json &p = items[index - 1].at("params");
            EXPECT_NEAR(std::stod(c[8]), p[4].get<double>(), 1e-10);
            EXPECT_NEAR(std::stod(c[9]), p[5].get<double>(), 1e-10);
            EXPECT_NEAR(std::stod(c[10]), p[6].get<double>(), 1e-4);
        }
        ++index;
    }
    EXPECT_EQ(index, points.size() + 1);
}

// In still air and in a wind of 0.4 va, with two tolerances and a spacing: every exported point
// lies on the planned ground path (SegmentReport::sample()), every chord keeps within the
// tolerance of the path walked every 5 cm between its ends, and the points are no further apart
// than the spacing.
TEST(AutopilotExport, EveryChordKeepsWithinTheToleranceOfThePath)
{
    const Mission m = Mission::parse(kGeoMission, "geo.yaml");
    for (const Eigen::Vector3d &wind : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(-4.2, 4.2, 0)})
    {
        const MissionReport r = planned(m, wind);
        const double va = m.vehicle.airspeed();
        for (double tol : {0.5, 0.05})
        {
            SCOPED_TRACE("wind " + std::to_string(wind.x()) + ", tolerance " + std::to_string(tol));
            ExportOptions o;
            o.chordTolerance = tol;
            const std::vector<ExportPoint> points = exportPoints(r, o);
            ASSERT_GE(points.size(), 4u);
            double worst = 0.0;
            for (std::size_t i = 0; i < points.size(); ++i)
            {
                const double s = points[i].time * va;
                EXPECT_LT((points[i].position - groundAt(r, s)).norm(), 1e-6) << "point " << i;
                if (i + 1 == points.size())
                    break;
                const double s1 = points[i + 1].time * va;
                EXPECT_GT(s1, s + 1e-6) << "point " << i;  // no waypoint twice
                for (double u = s; u <= s1; u += 0.05)
                    worst = std::max(worst, distanceToChord(groundAt(r, u), points[i].position, points[i + 1].position));
            }
            EXPECT_LE(worst, tol * (1.0 + 1e-6));
            EXPECT_GT(worst, 0.2 * tol);  // the cut is not needlessly fine
        }
        ExportOptions spaced;
        spaced.spacing = 20.0;
        const std::vector<ExportPoint> points = exportPoints(r, spaced);
        for (std::size_t i = 0; i + 1 < points.size(); ++i)
            EXPECT_LE((points[i + 1].time - points[i].time) * va, 20.0 + 1e-9);
    }
}

// Each setpoint's curvature vector is the change of the ground path's unit tangent per metre of
// ground, by central differences of SegmentReport::sample() 1 cm of air arc length either side,
// within each piece; its distance the ground length flown.
TEST(AutopilotExport, SetpointCurvatureIsThePathsGeometry)
{
    const Mission m = Mission::parse(kGeoMission, "geo.yaml");
    for (const Eigen::Vector3d &wind : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(3.0, -5.0, 0)})
    {
        const MissionReport r = planned(m, wind);
        const double va = m.vehicle.airspeed();
        ExportOptions o;
        o.spacing = 7.0;
        const std::vector<ExportPoint> points = exportPoints(r, o);
        int checked = 0;
        for (std::size_t i = 1; i + 1 < points.size(); ++i)
        {
            const double s = points[i].time * va, h = 0.01;
            const Eigen::Vector3d a = groundAt(r, s - h), b = groundAt(r, s), c = groundAt(r, s + h);
            const Eigen::Vector3d ta = (b - a).normalized(), tc = (c - b).normalized();
            const Eigen::Vector3d k = (tc - ta) / (0.5 * ((c - b).norm() + (b - a).norm()));
            // within a piece: the neighbours' own curvatures agree with this one's
            if ((points[i - 1].curvature - points[i].curvature).norm() > 1e-3 * (1.0 + points[i].curvature.norm()) ||
                (points[i + 1].curvature - points[i].curvature).norm() > 1e-3 * (1.0 + points[i].curvature.norm()))
                continue;
            ++checked;
            EXPECT_LT((k - points[i].curvature).norm(), 2e-4) << "point " << i;
            EXPECT_NEAR(points[i].tangent.dot(points[i].curvature), 0.0, 1e-9);
            EXPECT_NEAR(points[i].tangent.norm(), 1.0, 1e-12);
        }
        EXPECT_GT(checked, 50);
        // the ground distance: the sum of the chords, which it exceeds by little
        double chords = 0.0;
        for (std::size_t i = 0; i + 1 < points.size(); ++i)
            chords += (points[i + 1].position - points[i].position).norm();
        EXPECT_GE(points.back().distance, chords - 1e-6);
        EXPECT_LT(points.back().distance, chords * 1.001);
        std::ostringstream table;
        writeSetpointTable(table, points, m.frame);
        std::istringstream in(table.str());
        std::string header;
        std::getline(in, header);
        EXPECT_EQ(split(header, ',').size(), 16u);
        std::size_t rows = 0;
        for (std::string line; std::getline(in, line); ++rows)
            ASSERT_EQ(split(line, ',').size(), 16u);
        EXPECT_EQ(rows, points.size());
    }
}

TEST(AutopilotExport, WithoutAnOriginTheExportsAreLocal)
{
    const Mission m = Mission::load(std::string(CSC3D_MISSIONS_DIR) + "/b_other_variant.yaml");
    ASSERT_FALSE(m.frame.has_value());
    const MissionReport r = planned(m);
    const std::vector<ExportPoint> points = exportPoints(r);
    std::ostringstream plan;
    writeQgcPlan(plan, points, m.vehicle.airspeed(), m.frame);
    const nlohmann::json items = nlohmann::json::parse(plan.str()).at("mission").at("items");
    ASSERT_EQ(items.size(), points.size());
    for (std::size_t i = 0; i < items.size(); ++i)
    {
        EXPECT_EQ(items[i].at("frame"), 4);
        for (int k = 0; k < 3; ++k)
            EXPECT_DOUBLE_EQ(items[i].at("params")[4 + k].get<double>(), points[i].position[k]);
    }
}

TEST(AutopilotExport, ExportsWithoutBoundAndBadGeographyAreRefused)
{
    const Mission m = Mission::parse(kGeoMission, "geo.yaml");
    const MissionReport r = planned(m);
    ExportOptions tiny;
    tiny.spacing = 0.001;
    try
    {
        exportPoints(r, tiny);
        FAIL() << "no error";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_NE(std::string(e.what()).find("more than 100000"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("a spacing of at least"), std::string::npos) << e.what();
    }
    ExportOptions none;
    none.chordTolerance = 0.0;
    EXPECT_THROW(exportPoints(r, none), std::invalid_argument);
    auto refused = [](const std::string &yaml, const std::string &expect) {
        try
        {
            Mission::parse(yaml, "bad.yaml");
            ADD_FAILURE() << "no error for " << expect;
        }
        catch (const MissionError &e)
        {
            EXPECT_NE(std::string(e.what()).find(expect), std::string::npos) << e.what();
        }
    };
    const std::string v = "vehicle: {airspeed: 15, load_factor: 1.2002}\n";
    const std::string w = "waypoints:\n  - {name: A, position: [0, 0, 100], heading: 0}\n"
                          "  - {name: B, position: [900, 0, 100], heading: 0}\n";
    refused(v + "origin: {lat: 95, lon: 8, alt: 400}\n" + w, "latitude 95 is beyond +-90 degrees");
    refused(v + "origin: {lat: 45, lon: 8, alt: 400, altitude: msl}\n" + w, "must be 'ellipsoid'");
    refused(v + "waypoints:\n  - {name: A, geo: [45, 8, 100], heading: 0}\n"
                "  - {name: B, position: [900, 0, 100], heading: 0}\n",
            "needs the mission's 'origin'");
    refused(v + "origin: {lat: 45, lon: 8, alt: 400}\nwaypoints:\n  - {name: A, geo: [-91, 8, 500], heading: 0}\n"
                "  - {name: B, position: [900, 0, 100], heading: 0}\n",
            "waypoint 'A': latitude -91 is beyond +-90 degrees");
    refused(v + "origin: {lat: 45, lon: 8, alt: 400}\nwaypoints:\n"
                "  - {name: A, geo: [45, 8, 500], position: [0, 0, 100], heading: 0}\n"
                "  - {name: B, position: [900, 0, 100], heading: 0}\n",
            "give either 'position' or 'geo'");
}
