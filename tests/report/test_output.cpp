// The reports of a mission: the table, the comparison, the CSV samples and the gnuplot picture.
#include "MissionTestUtil.h"

#include "csc3d/core/Bounds.h"
#include "csc3d/report/MissionOutput.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

using namespace csc3d;
using namespace csc3d_mission_test;

namespace
{
    bool contains(const std::string &s, const std::string &part) { return s.find(part) != std::string::npos; }

    /** The unsolvable test mission planned once (planner off: quick). */
    struct Planned
    {
        Mission mission = Mission::load(dataFile("unsolvable.yaml"));
        MissionReport report;
        Planned()
        {
            MissionPlannerOptions o;
            o.tryPlanner = false;
            report = MissionPlanner(mission, o).plan(mission);
        }
    };

    std::vector<std::string> split(const std::string &line, char sep)
    {
        std::vector<std::string> out;
        std::stringstream ss(line);
        std::string item;
        while (std::getline(ss, item, sep))
            out.push_back(item);
        return out;
    }
}  // namespace

TEST(MissionOutput, TableHasOneRowPerSegmentTotalsAndFailures)
{
    const Planned p;
    std::ostringstream out;
    printMissionTable(out, p.report);
    const std::string t = out.str();
    for (const char *column : {"#", "from", "to", "method", "variant", "k", "radii (m)", "length (m)", "time (ms)",
                               "notes"})
        EXPECT_TRUE(contains(t, column)) << column;
    EXPECT_TRUE(contains(t, "failed: B -> C: no collision-free path")) << t;
    EXPECT_TRUE(contains(t, "2 of 3 segments planned")) << t;
    EXPECT_TRUE(contains(t, "methods: 2 variant, 0 wider-turn, 0 planner, 1 failed")) << t;
    EXPECT_TRUE(contains(t, "short-short")) << t;
}

TEST(MissionOutput, ComparisonGivesTheSavingInPercent)
{
    const Mission m = Mission::load(shippedFile("a_free_space.yaml"));
    MissionPlannerOptions o;
    const MissionReport v = MissionPlanner(m, o).plan(m);
    o.radii = RadiusModel::Kind::Fixed;
    const MissionReport f = MissionPlanner(m, o).plan(m);
    std::ostringstream out;
    printComparisonTable(out, v, f);
    const std::string t = out.str();
    EXPECT_TRUE(contains(t, "variable (m)")) << t;
    EXPECT_TRUE(contains(t, "fixed rv (m)")) << t;
    std::ostringstream expected;
    expected.setf(std::ios::fixed);
    expected.precision(1);
    expected << savingPercent(v.totalLength, f.totalLength) << " %";
    EXPECT_TRUE(contains(t, expected.str())) << t;
    EXPECT_GT(savingPercent(v.totalLength, f.totalLength), 0.0);
    EXPECT_DOUBLE_EQ(savingPercent(90.0, 100.0), 10.0);
    EXPECT_TRUE(std::isnan(savingPercent(1.0, 0.0)));
}

TEST(MissionOutput, CsvSamplesFollowThePathAtTheSpacing)
{
    const Planned p;
    std::ostringstream out;
    writeSamplesCsv(out, p.report, 2.5);
    std::istringstream in(out.str());
    std::string line;
    ASSERT_TRUE(std::getline(in, line));
    EXPECT_EQ(line, "s,x,y,z,tx,ty,tz,segment,piece");
    double previous = -1.0;
    int rows = 0;
    std::size_t lastSegment = 0;
    double offset = 0.0;  // start of the current segment in s
    while (std::getline(in, line))
    {
        const std::vector<std::string> f = split(line, ',');
        ASSERT_EQ(f.size(), 9u) << line;
        const double s = std::stod(f[0]);
        const std::size_t segment = std::stoul(f[7]), piece = std::stoul(f[8]);
        ASSERT_GE(segment, 1u);
        ASSERT_NE(segment, 2u) << "the failed segment has no points";
        const SegmentReport &seg = p.report.segments[segment - 1];
        ASSERT_TRUE(seg.ok());
        ASSERT_GE(piece, 1u);
        ASSERT_LE(piece, seg.pieces.size());
        if (segment != lastSegment)
        {
            offset = previous < 0 ? 0.0 : previous;
            if (lastSegment != 0)
            {
                EXPECT_EQ(s, previous) << "a segment after a failed one starts where the last ended in s";
            }
            lastSegment = segment;
        }
        else
            EXPECT_GT(s, previous);
        const double fraction = std::fmod(s, 2.5);
        const bool endOrStart = std::abs(s - offset) < 1e-9 || std::abs(s - offset - seg.length) < 1e-9;
        EXPECT_TRUE(endOrStart || fraction < 1e-9 || 2.5 - fraction < 1e-9) << s;
        const PathPoint q = seg.sample(s - offset);
        EXPECT_NEAR(std::stod(f[1]), q.position.x(), 1e-9);
        EXPECT_NEAR(std::stod(f[2]), q.position.y(), 1e-9);
        EXPECT_NEAR(std::stod(f[3]), q.position.z(), 1e-9);
        EXPECT_NEAR(std::hypot(std::hypot(std::stod(f[4]), std::stod(f[5])), std::stod(f[6])), 1.0, 1e-12);
        previous = s;
        ++rows;
    }
    EXPECT_NEAR(previous, p.report.totalLength, 1e-9);
    EXPECT_GT(rows, static_cast<int>(p.report.totalLength / 2.5));
    EXPECT_EQ(missionSamples(p.report, 2.5).size(), static_cast<std::size_t>(rows)) << "the CSV writes the samples";
    EXPECT_THROW(writeSamplesCsv(out, p.report, 0.0), std::invalid_argument);
    // a spacing that gives more than PathBounds::maxSamples points over the planned length is
    // refused before any point is made or any line written (not a std::bad_alloc)
    for (double spacing : {1e-12, 1e-300, p.report.totalLength / (static_cast<double>(PathBounds::maxSamples) * 1.01)})
    {
        std::ostringstream csv;
        try
        {
            writeSamplesCsv(csv, p.report, spacing);
            ADD_FAILURE() << "spacing " << spacing << " was taken";
        }
        catch (const std::invalid_argument &e)
        {
            EXPECT_TRUE(contains(e.what(), "missionSamples: spacing = ")) << e.what();
            EXPECT_TRUE(contains(e.what(), "PathBounds::maxSamples = 1000000")) << e.what();
        }
        EXPECT_TRUE(csv.str().empty());
        EXPECT_THROW(missionSamples(p.report, spacing), std::invalid_argument);
    }
    const double least = p.report.totalLength / static_cast<double>(PathBounds::maxSamples);
    EXPECT_LE(missionSamples(p.report, least * (1.0 + 1e-9)).size(),
              PathBounds::maxSamples + 2 * p.report.segments.size());
}

TEST(MissionOutput, PlotScriptHasEveryLayer)
{
    const Planned p;
    PlotOptions o;
    o.title = "a \"quoted\" title";
    o.compare = &p.report;
    const std::string s = missionPlotScript(p.mission.world, p.mission.waypoints, p.report, "/tmp/x.png", o);
    for (const char *part : {"$WALLS << EOD", "$DISCS << EOD", "$SIDES << EOD", "$WAYPOINTS << EOD",
                             "$PATH_VARIANT << EOD", "$PATH_FAILED << EOD", "$PATH_COMPARE << EOD", "splot ",
                             "top view", "side view", "with vectors", "set output \"/tmp/x.png\"", "pngcairo",
                             "a \\\"quoted\\\" title", "unset multiplot"})
        EXPECT_TRUE(contains(s, part)) << part;
    EXPECT_FALSE(contains(s, "$PATH_PLANNER")) << "no planner segment, no planner layer";
}

TEST(MissionOutput, PlotIsDrawnWhenGnuplotIsInstalled)
{
    if (findGnuplot().empty())
        GTEST_SKIP() << gnuplotInstallHint();
    const Planned p;
    char name[] = "/tmp/csc3d-test-plot-XXXXXX";
    const int fd = mkstemp(name);
    ASSERT_GE(fd, 0);
    close(fd);
    const std::string png = std::string(name) + ".png";
    PlotOptions o;
    o.width = 600;
    o.height = 360;
    ASSERT_NO_THROW(plotMission(p.mission.world, p.mission.waypoints, p.report, png, o));
    std::ifstream f(png, std::ios::binary);
    char magic[8] = {};
    f.read(magic, 8);
    EXPECT_EQ(std::string(magic + 1, 3), "PNG");
    std::remove(name);
    std::remove(png.c_str());
}

TEST(MissionOutput, MissingGnuplotSaysHowToInstallIt)
{
    const char *old = std::getenv("CSC3D_GNUPLOT");
    const std::string saved = old ? old : "";
    setenv("CSC3D_GNUPLOT", "/nonexistent/gnuplot", 1);
    EXPECT_EQ(findGnuplot(), "");
    try
    {
        runGnuplot("set terminal png\n");
        ADD_FAILURE() << "no error without gnuplot";
    }
    catch (const PlotError &e)
    {
        EXPECT_TRUE(contains(e.what(), "apt-get install gnuplot-nox")) << e.what();
    }
    if (old)
        setenv("CSC3D_GNUPLOT", saved.c_str(), 1);
    else
        unsetenv("CSC3D_GNUPLOT");
}

TEST(MissionOutput, GnuplotErrorsArePassedOn)
{
    if (findGnuplot().empty())
        GTEST_SKIP() << gnuplotInstallHint();
    try
    {
        runGnuplot("this is not gnuplot\n");
        ADD_FAILURE() << "no error for a bad script";
    }
    catch (const PlotError &e)
    {
        EXPECT_TRUE(contains(e.what(), "gnuplot failed")) << e.what();
    }
}
