// Missions with every path family (PathFamily: csc, dubins-airplane, shortest-flyable): on the
// test and shipped missions every planned segment starts and ends exactly at its waypoints, is
// tangent-continuous between and inside its pieces (evaluated independently), clears the world
// by the brute force of MissionTestUtil.h and passes the flyability check; shortest-flyable's
// variant stage is never longer than either family's; a Dubins-airplane planner chain is
// re-validated piece by piece in the direction flown; options that cannot work are refused, and
// the flight layer refuses Dubins-airplane pieces.
#include "MissionTestUtil.h"

#include "csc3d/core/DubinsAirplaneSolver.h"
#include "csc3d/core/Flyability.h"
#include "csc3d/core/PathFamily.h"
#include "csc3d/core/Units.h"
#include "csc3d/flight/Flight.h"
#include "csc3d/mission/MissionPlanner.h"
#include "csc3d/report/MissionOutput.h"
#include "csc3d/mission/Mission.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

using namespace csc3d;
using namespace csc3d_mission_test;

namespace
{
    /** Options for tests: planner runs kept short. */
    MissionPlannerOptions familyOptions(PathFamily family)
    {
        MissionPlannerOptions o;
        o.family = family;
        o.plannerTimeLimit = 1.0;
        o.plannerSolutions = 1;
        return o;
    }

    /** familyOptions() with the variant stage alone: no wider turn, no planner. */
    MissionPlannerOptions variantStageOptions(PathFamily family)
    {
        MissionPlannerOptions o = familyOptions(family);
        o.tryWiderTurn = false;
        o.tryPlanner = false;
        return o;
    }

    bool contains(const std::string &s, const std::string &part) { return s.find(part) != std::string::npos; }

    /** The missions every family is planned on. */
    std::vector<std::string> missionFiles()
    {
        return {dataFile("close_pair.yaml"),       dataFile("other_variant.yaml"),  dataFile("wider_turn.yaml"),
                dataFile("unsolvable.yaml"),       shippedFile("a_free_space.yaml"), shippedFile("b_other_variant.yaml"),
                shippedFile("c_wider_turn.yaml"), shippedFile("d_planner.yaml"),   shippedFile("tour.yaml"),
                shippedFile("city.yaml"),         shippedFile("downtown.yaml"),    shippedFile("e_city.yaml"),
                dataFile("planner.yaml")};
    }

    /** Checks the pieces of every planned segment: the family asked for, the pitch bound, and
        the flyability check stored and done again on each piece. */
    void expectFamilyAndFlyable(const MissionPlanner &planner, const MissionReport &r, const std::string &file)
    {
        const PathFamily family = planner.options().family;
        EXPECT_EQ(r.family, family);
        EXPECT_EQ(r.maxPitch, planner.pitchBound());
        EXPECT_EQ(r.unflyable(), 0u) << file;
        FlyabilityOptions fo;
        fo.maxPitch = planner.pitchBound();
        for (const SegmentReport &s : r.segments)
        {
            const std::string label = file + " " + s.from + " -> " + s.to;
            if (!s.ok())
            {
                EXPECT_FALSE(s.flyability.flyable()) << label;  // no path: nothing to fly
                continue;
            }
            EXPECT_TRUE(s.flyability.flyable()) << label << ": " << flyabilityText(s.flyability);
            EXPECT_EQ(s.family, family);
            for (const FlyablePath &p : s.pieces)
            {
                if (family != PathFamily::ShortestFlyable)
                {
                    EXPECT_EQ(p.family, family) << label;
                }
                EXPECT_TRUE(checkFlyability(planner.vehicle(), p, fo).flyable()) << label;
                if (s.method != SegmentMethod::Planner && family != PathFamily::CSC)
                {
                    EXPECT_LE(maxAbsPitch(p), planner.pitchBound() + 1e-9) << label;
                }
            }
            bool turns = false;  // a Dubins-airplane path may be one straight climb
            for (const FlyablePath &p : s.pieces)
                turns = turns || !pieceRadii(p).empty();
            EXPECT_EQ(s.minRadius() > 0.0, turns) << label;
            EXPECT_GE(s.maxRadius(), s.minRadius()) << label;
        }
    }
}  // namespace

namespace
{
    /** Plans every test and shipped mission with \e family and checks every segment: continuous,
        clear, flyable. */
    void expectEveryMissionPlansWell(PathFamily family)
    {
        for (const std::string &file : missionFiles())
        {
            SCOPED_TRACE(std::string(pathFamilyName(family)) + " " + file);
            const Mission m = Mission::load(file);
            const MissionPlanner planner(m, familyOptions(family));
            const MissionReport r = planner.plan(m);
            expectContinuous(m.waypoints, r);
            expectBruteForceFree(m.world, r);
            expectFamilyAndFlyable(planner, r, file);
        }
    }
}  // namespace

// Every family on every test and shipped mission (one test each, so that they run in parallel).
TEST(MissionFamilies, CscPlansContinuousClearFlyablePaths) { expectEveryMissionPlansWell(PathFamily::CSC); }
TEST(MissionFamilies, DubinsAirplanePlansContinuousClearFlyablePaths)
{
    expectEveryMissionPlansWell(PathFamily::DubinsAirplane);
}
TEST(MissionFamilies, ShortestFlyablePlansContinuousClearFlyablePaths)
{
    expectEveryMissionPlansWell(PathFamily::ShortestFlyable);
}

// The variant stage of shortest-flyable takes the first of both families' candidates that
// clears: never longer than the CSC family's (at the same pitch bound) or the Dubins-airplane
// family's variant-stage path, and it succeeds whenever either does.
TEST(MissionFamilies, ShortestFlyableVariantStageIsNeverLongerThanEitherFamily)
{
    for (const std::string &file : missionFiles())
    {
        const Mission m = Mission::load(file);
        const MissionPlannerOptions o = variantStageOptions(PathFamily::ShortestFlyable);
        const MissionPlanner sf(m, o);
        MissionPlannerOptions c = o;
        c.family = PathFamily::CSC;
        c.maxPitch = sf.pitchBound();  // the bound the shortest-flyable CSC candidates keep
        MissionPlannerOptions d = o;
        d.family = PathFamily::DubinsAirplane;
        const MissionReport rs = sf.plan(m), rc = MissionPlanner(m, c).plan(m), rd = MissionPlanner(m, d).plan(m);
        ASSERT_EQ(rs.segments.size(), rc.segments.size());
        ASSERT_EQ(rs.segments.size(), rd.segments.size());
        for (std::size_t i = 0; i < rs.segments.size(); ++i)
        {
            const SegmentReport &s = rs.segments[i];
            SCOPED_TRACE(file + " " + s.from + " -> " + s.to);
            for (const SegmentReport *other : {&rc.segments[i], &rd.segments[i]})
            {
                if (!other->ok())
                    continue;
                ASSERT_EQ(s.method, SegmentMethod::Variant);
                EXPECT_LE(s.length, other->length * (1.0 + 1e-12));
            }
            if (s.ok())
            {
                EXPECT_TRUE(rc.segments[i].ok() || rd.segments[i].ok());  // it is one of theirs
            }
        }
    }
}

// The planner fallback with Dubins-airplane paths: every piece is the Dubins-airplane path
// between its ends, solved again in the direction flown, clear of the world by the exact check
// and the brute force, within the planner's pitch bound and flyable.
TEST(MissionFamilies, DubinsAirplanePlannerChainIsRevalidatedPieceByPiece)
{
    if (!hasPlannerFallback())
        GTEST_SKIP() << "built without the planner fallback (no OMPL)";
    const Mission m = Mission::load(dataFile("planner.yaml"));
    MissionPlannerOptions o = familyOptions(PathFamily::DubinsAirplane);
    o.plannerTimeLimit = 2.0;
    o.plannerSolutions = 1;
    const MissionPlanner planner(m, o);
    const MissionReport r = planner.plan(m);
    ASSERT_EQ(r.segments.size(), 1u);
    const SegmentReport &s = r.segments[0];
    ASSERT_EQ(s.method, SegmentMethod::Planner) << failureText(s);
    ASSERT_FALSE(s.pieces.empty());
    DubinsAirplaneOptions dao;
    dao.maxPitch = std::min(o.plannerMaxPitch, planner.pitchBound());
    for (std::size_t k = 0; k < s.pieces.size(); ++k)
    {
        const FlyablePath &p = s.pieces[k];
        SCOPED_TRACE("piece " + std::to_string(k + 1));
        ASSERT_EQ(p.family, PathFamily::DubinsAirplane);
        const DubinsAirplanePath again = solveDubinsAirplane(m.vehicle, p.start(), p.goal(), dao);
        ASSERT_TRUE(again.ok());
        EXPECT_NEAR(again.length(), p.length(), 1e-9 * p.length());
        EXPECT_EQ(again.wordName(), p.dubinsAirplane.wordName());
        EXPECT_TRUE(m.world.checkPath(again).valid);
        EXPECT_EQ(bruteProblem(m.world, FlyablePath(again)), "");
        EXPECT_LE(maxAbsPitch(p), dao.maxPitch + 1e-9);
    }
    EXPECT_TRUE(s.flyability.flyable()) << flyabilityText(s.flyability);
    expectContinuous(m.waypoints, r);
    expectBruteForceFree(m.world, r);
}

// A rejected Dubins-airplane path is named by its word alone: the remark and the attempt carry
// the word of the path the variant stage tried, which the report prints.
TEST(MissionFamilies, ARejectedDubinsAirplanePathIsNamedByItsWord)
{
    const Mission m = Mission::load(dataFile("planner.yaml"));
    const MissionPlannerOptions o = variantStageOptions(PathFamily::DubinsAirplane);
    const MissionPlanner planner(m, o);
    const MissionReport r = planner.plan(m);
    ASSERT_EQ(r.segments.size(), 1u);
    const SegmentReport &s = r.segments[0];
    ASSERT_EQ(s.method, SegmentMethod::Failed);
    DubinsAirplaneOptions dao;
    dao.maxPitch = planner.pitchBound();
    const DubinsAirplanePath tried = solveDubinsAirplane(m.vehicle, s.start, s.goal, dao);
    ASSERT_TRUE(tried.ok());
    ASSERT_FALSE(m.world.checkPath(tried).valid) << "the segment's Dubins-airplane path clears: pick another mission";
    const DubinsFlownWord word = tried.flownWord();
    bool flagged = false;
    for (const SegmentFlag &f : s.flags)
        if (f.kind == SegmentFlag::Kind::ShortestRejected)
        {
            flagged = true;
            EXPECT_EQ(f.family, PathFamily::DubinsAirplane);
            EXPECT_EQ(f.airplaneWord.word, word.word);
            EXPECT_EQ(f.airplaneWord.restWord, word.restWord);
            EXPECT_EQ(f.airplaneWord.intermediateTurn, word.intermediateTurn);
            EXPECT_EQ(f.airplaneWord.name(), tried.wordName());
        }
    EXPECT_TRUE(flagged);
    ASSERT_FALSE(s.attempts.empty());
    EXPECT_EQ(s.attempts[0].family, PathFamily::DubinsAirplane);
    EXPECT_EQ(s.attempts[0].airplaneWord.name(), tried.wordName());
    EXPECT_TRUE(contains(failureText(s), "Dubins-airplane " + tried.wordName())) << failureText(s);
}

// A Dubins-airplane path the construction cannot find is said as data: the attempt's problem is
// PathProblem::Kind::AirplaneUnsolved with the construction's status.
TEST(MissionFamilies, AnUnsolvedDubinsAirplanePathSaysWhy)
{
    const Mission m = Mission::load(shippedFile("a_free_space.yaml"));
    const MissionPlannerOptions o = variantStageOptions(PathFamily::DubinsAirplane);
    const MissionPlanner planner(m, o);
    Waypoint a = m.waypoints[0], b = m.waypoints[1];
    a.configuration = Configuration::fromHeadingPitch(a.configuration.position, 0.0, degToRad(75.0));
    const SegmentReport s = planner.planSegment(a, b);
    ASSERT_FALSE(s.ok());
    ASSERT_EQ(s.attempts.size(), 1u);
    EXPECT_EQ(s.attempts[0].family, PathFamily::DubinsAirplane);
    EXPECT_EQ(s.attempts[0].problem.kind, PathProblem::Kind::AirplaneUnsolved);
    EXPECT_EQ(s.attempts[0].problem.airplaneStatus, DubinsAirplaneStatus::EndPitchBeyondBound);
    ASSERT_FALSE(s.flags.empty());
    EXPECT_EQ(s.flags.back().kind, SegmentFlag::Kind::NoVariantAtUnitScale);
    EXPECT_TRUE(contains(failureText(s), dubinsStatusName(DubinsAirplaneStatus::EndPitchBeyondBound))) << failureText(s);
}

// The pitch bound of a mission: the paper's (none) for CSC, plannerMaxPitch or a bounding
// maxPitch for the others; combinations that cannot work are refused.
TEST(MissionFamilies, PitchBoundAndRefusedOptions)
{
    const Mission m = Mission::load(shippedFile("a_free_space.yaml"));
    EXPECT_EQ(MissionPlanner(m, familyOptions(PathFamily::CSC)).pitchBound(), halfPi);
    MissionPlannerOptions o = familyOptions(PathFamily::DubinsAirplane);
    EXPECT_EQ(MissionPlanner(m, o).pitchBound(), o.plannerMaxPitch);
    o.maxPitch = degToRad(40.0);
    EXPECT_EQ(MissionPlanner(m, o).pitchBound(), o.maxPitch);
    for (const PathFamily family : {PathFamily::DubinsAirplane, PathFamily::ShortestFlyable})
    {
        MissionPlannerOptions fixed = familyOptions(family);
        fixed.radii = RadiusModel::Kind::Fixed;
        EXPECT_THROW(MissionPlanner(m, fixed), std::invalid_argument);
        MissionPlannerOptions unbounded = familyOptions(family);
        unbounded.plannerMaxPitch = halfPi;
        EXPECT_THROW(MissionPlanner(m, unbounded), std::invalid_argument);
    }
    MissionPlannerOptions bogus = familyOptions(PathFamily::CSC);
    bogus.family = static_cast<PathFamily>(7);
    EXPECT_THROW(MissionPlanner(m, bogus), std::invalid_argument);
}

// The report says the family and the Dubins-airplane word; the flight layer refuses the pieces
// it cannot follow, naming the segment.
TEST(MissionFamilies, ReportsSayTheFamilyAndFlightRefusesDubinsAirplanePieces)
{
    const Mission m = Mission::load(shippedFile("a_free_space.yaml"));
    const MissionReport r = MissionPlanner(m, familyOptions(PathFamily::DubinsAirplane)).plan(m);
    ASSERT_TRUE(r.ok());
    std::ostringstream table;
    printMissionTable(table, r);
    EXPECT_TRUE(contains(table.str(), "family")) << table.str();
    EXPECT_TRUE(contains(table.str(), r.segments[0].pieces[0].dubinsAirplane.wordName())) << table.str();
    EXPECT_TRUE(contains(table.str(), "flyability check: 5 of 5 planned segments flyable")) << table.str();
    try
    {
        (void)missionPath(r);
        ADD_FAILURE() << "missionPath took Dubins-airplane pieces";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_TRUE(contains(e.what(), "segment 1 (")) << e.what();
        EXPECT_TRUE(contains(e.what(), "CSC pieces only")) << e.what();
    }
    // The CSC table of the paper has neither the column nor the line.
    std::ostringstream csc;
    printMissionTable(csc, MissionPlanner(m, familyOptions(PathFamily::CSC)).plan(m));
    EXPECT_FALSE(contains(csc.str(), "family")) << csc.str();
    EXPECT_FALSE(contains(csc.str(), "flyability")) << csc.str();
}

// The flyability check passes the paper's CSC paths at the vehicle's own radii r(psi) and the
// fixed-radius paths at rv (the radius flyable in every plane), wider turns included.
TEST(MissionFamilies, CscPathsAtOwnRadiiAndAtRvAreFlyable)
{
    for (const char *file : {"a_free_space.yaml", "b_other_variant.yaml", "c_wider_turn.yaml"})
        for (const RadiusModel::Kind radii : {RadiusModel::Kind::PlaneDependent, RadiusModel::Kind::Fixed})
        {
            const Mission m = Mission::load(shippedFile(file));
            MissionPlannerOptions o = familyOptions(PathFamily::CSC);
            o.radii = radii;
            o.tryPlanner = false;
            const MissionReport r = MissionPlanner(m, o).plan(m);
            for (const SegmentReport &s : r.segments)
                if (s.ok())
                {
                    EXPECT_TRUE(s.flyability.flyable())
                        << file << " " << RadiusModel::kindName(radii) << " " << s.from << ": "
                        << flyabilityText(s.flyability);
                    EXPECT_GE(s.flyability.minRadiusRatio, 1.0 - 1e-3) << file << " " << s.from;
                }
            EXPECT_EQ(r.unflyable(), 0u) << file;
        }
}
