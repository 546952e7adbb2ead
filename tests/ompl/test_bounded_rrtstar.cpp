// BoundedRRTstar: RRT* that rules neighbour pairs out by lower bounds of their CSC length. With
// the bounds it must build, from the same random numbers, the very tree it builds solving every
// pair in full (its parent choice and its rewiring decide alike); each tree edge must be a valid
// motion in the direction flown, of the length the edge records; and the planner must refuse what
// it cannot plan in.
#include "BoundedPlannerRun.h"
#include "OmplTestUtil.h"
#include "TestSeed.h"

#include "csc3d/ompl/BoundedRRTstar.h"
#include "csc3d/ompl/CSCPathLengthObjective.h"
#include "csc3d/ompl/Setup.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/objectives/MaximizeMinClearanceObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/RandomNumbers.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

using namespace csc3d_ompl_test;
using csc3d::ompl::BoundedRRTstar;
namespace og = ompl::geometric;

namespace
{
    /** A tower: a vertical cylinder of radius 150 m about (1000, 900), up to 1500 m. */
    bool outsideTower(const ob::State *s)
    {
        const auto *st = s->as<CSCStateSpace::StateType>();
        return std::hypot(st->getX() - 1000.0, st->getY() - 900.0) > 150.0 || st->getZ() > 1500.0;
    }

    const csc3d::Configuration kStart = csc3d::Configuration::fromHeadingPitch({200.0, 200.0, 100.0}, 0.0, 0.0);
    const csc3d::Configuration kGoal =
        csc3d::Configuration::fromHeadingPitch({1600.0, 1500.0, 400.0}, csc3d::degToRad(90.0), 0.0);

    /** The planner from kStart to kGoal after \e iterations iterations from OMPL's seed \e seed. */
    struct PlannerRun : csc3d_test::BoundedPlannerRun
    {
        PlannerRun(unsigned seed, bool useBounds, bool tower, double rewireFactor, unsigned iterations,
                   csc3d::PathFamily family = csc3d::PathFamily::CSC)
          : BoundedPlannerRun(withFamily(family), tower ? ob::StateValidityCheckerFn(&outsideTower) : everywhere,
                              kStart, kGoal, seed, useBounds, rewireFactor)
        {
            runTo(iterations);
        }

        static std::shared_ptr<CSCStateSpace> withFamily(csc3d::PathFamily family)
        {
            auto space = variableSpace();
            space->setPathFamily(family);
            return space;
        }
        static bool everywhere(const ob::State *) { return true; }
    };
}  // namespace

// The bounds change what is solved, never what is decided: with them the planner builds the tree
// (every edge, its length, and the best path's cost) it builds solving every pair in full, from the
// same seed, in an empty box and around a tower, with OMPL's rewire factor (the whole tree is the
// neighbourhood) and with a small one (k nearest out of a larger tree), and with the shorter of the
// CSC and the Dubins-airplane path for each pair (whose lower bound is the straight line), while it
// solves fewer pairs.
TEST(BoundedRRTstar, BuildsTheTreeOfTheExhaustiveSearch)
{
    struct Case
    {
        bool tower;
        double rewireFactor;
        unsigned iterations;
        csc3d::PathFamily family;
    };
    for (const Case c : {Case{false, 1.1, 150, csc3d::PathFamily::CSC}, Case{true, 1.1, 150, csc3d::PathFamily::CSC},
                         Case{true, 0.02, 400, csc3d::PathFamily::CSC},
                         Case{true, 1.1, 100, csc3d::PathFamily::ShortestFlyable}})
        for (const auto seed : {static_cast<unsigned>(csc3d_test::seedFor(11)),
                                static_cast<unsigned>(csc3d_test::seedFor(12))})
        {
            SCOPED_TRACE("tower " + std::to_string(c.tower) + ", rewire factor " + std::to_string(c.rewireFactor) +
                         ", path family " + std::to_string(static_cast<int>(c.family)) + ", seed " +
                         std::to_string(seed));
            const PlannerRun bounded(seed, true, c.tower, c.rewireFactor, c.iterations, c.family);
            const PlannerRun exhaustive(seed, false, c.tower, c.rewireFactor, c.iterations, c.family);
            const std::vector<csc3d_test::TreeEdge> a = bounded.edges(), b = exhaustive.edges();
            ASSERT_GT(a.size(), 20u);
            EXPECT_TRUE(csc3d_test::sameTree(a, b));
            for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
                if (a[i].from != b[i].from || a[i].to != b[i].to || a[i].length != b[i].length)
                {
                    ADD_FAILURE() << "the trees part at edge " << i << " of " << a.size() << " and " << b.size();
                    break;
                }
            EXPECT_EQ(bounded.planner->bestCost().value(), exhaustive.planner->bestCost().value());
            // the bounds do rule pairs out, and the exhaustive search rules none out
            EXPECT_GT(bounded.planner->numPairsRuledOut(), 0u);
            EXPECT_EQ(exhaustive.planner->numPairsRuledOut(), 0u);
            EXPECT_LT(bounded.planner->numPairsSolved(), exhaustive.planner->numPairsSolved() / 2);
            std::cout << "  pairs solved: " << bounded.planner->numPairsSolved() << " with the bounds ("
                      << bounded.planner->numPairsRuledOut() << " ruled out), "
                      << exhaustive.planner->numPairsSolved() << " without" << std::endl;
        }
}

// Every edge of the tree, flown from parent to child, is a valid motion (a fresh space and
// motion validator, nothing cached), as long as the edge records (the length its child's cost
// rests on); the path returned runs from the start to the goal and costs what the planner reports.
TEST(BoundedRRTstar, EveryTreeEdgeIsAValidMotionOfItsRecordedLength)
{
    const PlannerRun run(static_cast<unsigned>(csc3d_test::seedFor(13)), true, true, 1.1, 300);
    ASSERT_TRUE(run.ss.haveExactSolutionPath());

    auto fresh = variableSpace();
    auto si = std::make_shared<ob::SpaceInformation>(fresh);
    si->setStateValidityChecker(&outsideTower);
    si->setMotionValidator(std::make_shared<csc3d::ompl::CSCMotionValidator>(si));
    si->setup();
    ob::State *a = fresh->allocState(), *b = fresh->allocState();
    const std::vector<csc3d_test::TreeEdge> edges = run.edges();
    ASSERT_GT(edges.size(), 50u);
    for (std::size_t i = 0; i < edges.size(); ++i)
    {
        fresh->copyFromReals(a, edges[i].from);
        fresh->copyFromReals(b, edges[i].to);
        EXPECT_TRUE(si->checkMotion(a, b)) << "edge " << i;
        EXPECT_NEAR(fresh->distance(a, b), edges[i].length, 1e-9 * std::max(1.0, edges[i].length)) << "edge " << i;
        EXPECT_LT(edges[i].length, run.planner->getRange() + 1e-9) << "edge " << i;
    }
    fresh->freeState(a);
    fresh->freeState(b);

    const og::PathGeometric &path = run.ss.getSolutionPath();
    double sum = 0.0;
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        sum += fresh->distance(path.getState(i), path.getState(i + 1));
    EXPECT_NEAR(sum, run.planner->bestCost().value(), 1e-6 * sum);
    EXPECT_TRUE(run.space->equalStates(path.getState(0), run.ss.getProblemDefinition()->getStartState(0)));
    const ob::State *goal = run.ss.getProblemDefinition()->getGoal()->as<ob::GoalState>()->getState();
    EXPECT_TRUE(run.space->equalStates(path.getState(path.getStateCount() - 1), goal));
}

// It plans in a CSCStateSpace for path length only, takes sensible settings only, and says so.
TEST(BoundedRRTstar, RefusesOtherSpacesObjectivesAndSettings)
{
    {
        og::SimpleSetup ss(variableSpace());
        BoundedRRTstar p(ss.getSpaceInformation());
        const auto refused = [](const std::function<void()> &set, const std::string &what) {
            try
            {
                set();
                ADD_FAILURE() << "accepted: " << what;
            }
            catch (const ompl::Exception &e)
            {
                EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
            }
        };
        refused([&] { p.setGoalBias(1.5); }, "goal bias");
        refused([&] { p.setGoalBias(std::nan("")); }, "goal bias");
        refused([&] { p.setRange(-1.0); }, "range");
        refused([&] { p.setRange(std::numeric_limits<double>::infinity()); }, "range");
        refused([&] { p.setRewireFactor(0.0); }, "rewire factor");
        refused([&] { p.setRewireFactor(std::nan("")); }, "rewire factor");
        EXPECT_EQ(p.getGoalBias(), 0.05);
        EXPECT_EQ(p.getRewireFactor(), 1.1);
        EXPECT_EQ(p.getRange(), 0.0);
    }

    auto plane = std::make_shared<ob::RealVectorStateSpace>(2);
    plane->setBounds(0.0, 1.0);
    auto planeSi = std::make_shared<ob::SpaceInformation>(plane);
    planeSi->setStateValidityChecker([](const ob::State *) { return true; });
    BoundedRRTstar inPlane(planeSi);
    try
    {
        inPlane.setup();
        ADD_FAILURE() << "setup() accepted a RealVectorStateSpace";
    }
    catch (const ompl::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("CSCStateSpace"), std::string::npos) << e.what();
    }

    og::SimpleSetup ss(variableSpace());
    ss.setStateValidityChecker([](const ob::State *) { return true; });
    auto planner = std::make_shared<BoundedRRTstar>(ss.getSpaceInformation());
    ss.setPlanner(planner);
    ss.setOptimizationObjective(std::make_shared<ob::MaximizeMinClearanceObjective>(ss.getSpaceInformation()));
    ob::ScopedState<CSCStateSpace> start(ss.getStateSpace()), goal(ss.getStateSpace());
    setState(start.get(), 200, 200, 100, 0, 0);
    setState(goal.get(), 1600, 1500, 400, 90, 0);
    ss.setStartAndGoalStates(start, goal);
    try
    {
        ss.setup();
        ADD_FAILURE() << "setup() accepted a clearance objective";
    }
    catch (const ompl::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("path length"), std::string::npos) << e.what();
    }
}

// solve() goes on from the tree it has; clear() starts over; a run that reaches no goal reports
// the state nearest to it as an approximate path; an invalid start is refused.
TEST(BoundedRRTstar, GoesOnStartsOverAndReportsWhatItReached)
{
    csc3d_test::BoundedPlannerRun run(variableSpace(), &outsideTower, kStart, kGoal,
                                      static_cast<unsigned>(csc3d_test::seedFor(14)));
    og::SimpleSetup &ss = run.ss;
    const auto &space = run.space;
    const auto &planner = run.planner;
    const ob::State *start = ss.getProblemDefinition()->getStartState(0);

    // steps of 20 m: three iterations cannot reach a goal 1.9 km away
    planner->setRange(20.0);
    const ob::PlannerStatus first = run.runTo(3);
    EXPECT_EQ(first, ob::PlannerStatus::APPROXIMATE_SOLUTION);
    ASSERT_TRUE(ss.haveSolutionPath());
    EXPECT_FALSE(ss.haveExactSolutionPath());
    EXPECT_TRUE(space->equalStates(ss.getSolutionPath().getState(0), start));
    EXPECT_FALSE(std::isfinite(planner->bestCost().value()));
    const unsigned int afterFirst = run.treeSize();

    planner->setRange(0.0);  // OMPL's default again, from the next setup
    planner->clear();
    EXPECT_EQ(planner->numIterations(), 0u);
    EXPECT_EQ(run.treeSize(), 0u);
    ss.getProblemDefinition()->clearSolutionPaths();
    ASSERT_EQ(run.runTo(200), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_GT(planner->getRange(), 100.0);
    const double cost200 = planner->bestCost().value();
    const unsigned int size200 = run.treeSize();
    EXPECT_GT(size200, afterFirst);
    // on from there: more states, a path no longer
    run.runTo(400);
    EXPECT_EQ(planner->numIterations(), 400u);
    EXPECT_GT(run.treeSize(), size200);
    EXPECT_LE(planner->bestCost().value(), cost200);

    // a start inside the tower
    csc3d_test::BoundedPlannerRun bad(variableSpace(), &outsideTower,
                                      csc3d::Configuration::fromHeadingPitch({1000.0, 900.0, 100.0}, 0.0, 0.0), kGoal,
                                      static_cast<unsigned>(csc3d_test::seedFor(15)));
    EXPECT_EQ(bad.runTo(10), ob::PlannerStatus::INVALID_START);
}
