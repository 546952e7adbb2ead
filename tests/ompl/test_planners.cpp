// Stock OMPL planners in the CSC state space: each solves a start/goal pair in an empty 2 km box,
// and the returned path is re-validated edge by edge, independently of the planner. A second
// group of tests shows which planners use an edge in a direction that was never checked.
#include "OmplTestUtil.h"

#include "csc3d/ompl/BoundedRRTstar.h"
#include "csc3d/ompl/CSCPathLengthObjective.h"
#include "csc3d/ompl/Compat.h"
#include "csc3d/ompl/Setup.h"

#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/prm/SPARS.h>
#include <ompl/geometric/planners/prm/SPARStwo.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyLBTRRT.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/SORRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/sst/SST.h>
#include <ompl/geometric/planners/stride/STRIDE.h>
#include <ompl/util/Console.h>
#if CSC3D_OMPL_HAS_EITSTAR
#include <ompl/geometric/planners/informedtrees/EIRMstar.h>
#include <ompl/geometric/planners/informedtrees/EITstar.h>
#endif
#if CSC3D_OMPL_HAS_2_0_PLANNERS
#include <ompl/geometric/planners/lazyinformedtrees/BLITstar.h>
#include <ompl/geometric/planners/rrt/AORRTC.h>
#include <ompl/geometric/planners/rrt/AOXRRTConnect.h>
#include <ompl/geometric/planners/rrt/ATRRT.h>
#include <ompl/geometric/planners/rrt/TRRTstar.h>
#endif

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <limits>
#include <string>

using namespace csc3d_ompl_test;
namespace og = ::ompl::geometric;
using csc3d::ompl::MotionDirections;

namespace
{
    using PlannerFactory = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr &)>;

    struct PlannerCase
    {
        std::string name;
        PlannerFactory make;
        double seconds{1.0};  // time limit (the issue allows 2 s)
    };

    // How gtest shows a case (instead of its bytes).
    void PrintTo(const PlannerCase &c, std::ostream *os)
    {
        *os << c.name;
    }

    template <class P>
    PlannerCase plannerCase(const std::string &name, double seconds = 1.0)
    {
        return {name, [](const ob::SpaceInformationPtr &si) { return std::make_shared<P>(si); }, seconds};
    }

    // FMT*, BFMT* and SST with OMPL's defaults: configure() gives them the settings measured
    // for the space (applyMeasuredSettings()). FMT* and BFMT* stop at their first path, after
    // 0.5 to 1 s (3 s is a margin); SST runs until the time limit.
    template <class P>
    PlannerCase marchingTreesCase(const std::string &name)
    {
        return plannerCase<P>(name, 3.0);
    }

    PlannerCase sstCase() { return plannerCase<og::SST>("SST", 2.0); }

    // SPARStwo (refused by configure(), see DirectionAudit.ShortcutPathLeavesPiecesOfEdgesUnchecked)
    // finds a path here only with a dense delta of 0.1 of the maximum extent (536 m) instead of
    // 0.001 (5 m): a state it samples near a new one must have a CSC path of at most that length
    // from it, which a state sampled within 5 m almost never has, so it samples without end.
    PlannerCase sparsTwoCase()
    {
        return {"SPARStwo", [](const ob::SpaceInformationPtr &si) {
                    auto p = std::make_shared<og::SPARStwo>(si);
                    p->setDenseDeltaFraction(0.1);
                    return p;
                }};
    }

    // The planners of OMPL releases newer than 1.5, where the OMPL in use has them (none with
    // OMPL 1.5 and 1.6): EIT* and EIRM* from 1.7; BLIT*, AORRTC, AOXRRTConnect, ATRRT and TRRT*
    // from 2.0 (and TRRT* with setDelayCC(false), which configure() refuses). The survey runs
    // them all; the tests below take theirs by name.
    std::vector<PlannerCase> newerPlanners()
    {
        std::vector<PlannerCase> v;
#if CSC3D_OMPL_HAS_EITSTAR
        v.push_back(plannerCase<og::EITstar>("EITstar"));
        v.push_back(plannerCase<og::EIRMstar>("EIRMstar"));
#endif
#if CSC3D_OMPL_HAS_2_0_PLANNERS
        v.push_back(plannerCase<og::BLITstar>("BLITstar"));
        v.push_back(plannerCase<og::AORRTC>("AORRTC"));
        v.push_back(plannerCase<og::AOXRRTConnect>("AOXRRTConnect"));
        v.push_back(plannerCase<og::ATRRT>("ATRRT"));
        v.push_back(plannerCase<og::TRRTstar>("TRRTstar"));
        v.push_back({"TRRTstar(delayCC=false)", [](const ob::SpaceInformationPtr &si) {
                         auto p = std::make_shared<og::TRRTstar>(si);
                         p->setDelayCC(false);
                         return p;
                     }});
#endif
        return v;
    }

    // Those of newerPlanners() named in \e names that the OMPL in use has.
    std::vector<PlannerCase> newerPlanners(const std::vector<std::string> &names)
    {
        std::vector<PlannerCase> v;
        for (const PlannerCase &pc : newerPlanners())
            if (std::find(names.begin(), names.end(), pc.name) != names.end())
                v.push_back(pc);
        return v;
    }

    // The newer planners that are valid here (forward checks, what configure() picks for them).
    const std::vector<std::string> kValidNewer{"AOXRRTConnect"};
    // The newer planners configure() refuses (invalidPlannerReason()).
    const std::vector<std::string> kRefusedNewer{"EITstar", "EIRMstar", "BLITstar", "AORRTC", "ATRRT",
                                                 "TRRTstar(delayCC=false)"};
    // Not refused, not audited: TRRT* checks its edges as RRT* does, but found no path here in 30 s.
    const std::vector<std::string> kAcceptedNewer{"AOXRRTConnect", "TRRTstar"};

    std::vector<PlannerCase> requiredPlanners()
    {
        return {plannerCase<og::RRT>("RRT"),         plannerCase<og::RRTConnect>("RRTConnect"),
                plannerCase<og::RRTstar>("RRTstar"), plannerCase<og::PRMstar>("PRMstar"),
                plannerCase<og::BITstar>("BITstar"), plannerCase<og::KPIECE1>("KPIECE1"),
                plannerCase<og::EST>("EST"),         plannerCase<og::LazyPRMstar>("LazyPRMstar"),
                marchingTreesCase<og::FMT>("FMT"),   sstCase(),
                plannerCase<csc3d::ompl::BoundedRRTstar>("BoundedRRTstar")};
    }

    // Bidirectional planners that check goal-tree edges away from the goal: valid with the
    // MotionDirections::Both that configure() picks for them (which makes them slower: 2 s).
    std::vector<PlannerCase> bidirectionalPlanners()
    {
        return {plannerCase<og::BiEST>("BiEST", 2.0), plannerCase<og::SBL>("SBL", 2.0),
                plannerCase<og::BKPIECE1>("BKPIECE1", 2.0), marchingTreesCase<og::BFMT>("BFMT")};
    }

    constexpr double kTimeLimit = 1.0;  // seconds per run of the tree planners' audits
    constexpr double kStart[3] = {300.0, 300.0, 200.0};
    constexpr double kGoal[3] = {500.0, 400.0, 1400.0};

    // A planning problem in the empty 2 km box, with a recording validator.
    struct Problem
    {
        std::shared_ptr<CSCStateSpace> space = variableSpace();
        og::SimpleSetup ss{space};
        std::shared_ptr<RecordingMotionValidator> recorder;
        MotionDirections directions{MotionDirections::Forward};

        Problem(const PlannerCase &pc, bool autoDirections)
        {
            ss.setStateValidityChecker([](const ob::State *) { return true; });
            ob::ScopedState<CSCStateSpace> start(space), goal(space);
            // The goal is 1200 m above the start but only 224 m away horizontally: the direct
            // CSC path would climb at more than 60 degrees, so every path needs several edges.
            setState(start.get(), kStart[0], kStart[1], kStart[2], 0.0, 0.0);
            setState(goal.get(), kGoal[0], kGoal[1], kGoal[2], -180.0, 0.0);
            ss.setStartAndGoalStates(start, goal);
            auto planner = pc.make(ss.getSpaceInformation());
            // objective, validator, directions; the survey also runs planners configure() refuses
            if (csc3d::ompl::invalidPlannerReason(*planner) == nullptr)
                csc3d::ompl::configure(ss, planner);
            else
            {
                ss.setPlanner(planner);
                csc3d::ompl::configure(ss);
            }
            directions = autoDirections ? csc3d::ompl::requiredMotionDirections(planner->getName())
                                        : MotionDirections::Forward;
            recorder = std::make_shared<RecordingMotionValidator>(ss.getSpaceInformation(), directions);
            ss.getSpaceInformation()->setMotionValidator(recorder);
        }

        bool solve(double seconds)
        {
            ss.setup();
            const ob::PlannerStatus st = ss.solve(seconds);
            return st == ob::PlannerStatus::EXACT_SOLUTION && ss.haveExactSolutionPath();
        }

        /** Solves until the first exact solution, at most \e cap seconds: every path satisfies
            the objective (an infinite cost threshold), so the optimising planners stop there
            too, and the outcome does not depend on the machine's speed or load. */
        bool solveToFirstSolution(double cap)
        {
            ss.setup();
            ss.getProblemDefinition()->getOptimizationObjective()->setCostThreshold(
                ob::Cost(std::numeric_limits<double>::infinity()));
            return solve(cap);
        }
    };

    struct EdgeAudit
    {
        std::size_t edges{0};
        std::size_t flownUnchecked{0};  // accepted only in the other direction (or never)
        std::size_t invalidForward{0};  // not a valid forward motion at all
    };

    // Re-validates the solution path of p independently: a fresh space information with a fresh
    // forward CSCMotionValidator, lengths from the core solver. Returns the audit of directions.
    EdgeAudit revalidate(Problem &p, bool expectValid)
    {
        EdgeAudit audit;
        const og::PathGeometric &path = p.ss.getSolutionPath();
        auto si = std::make_shared<ob::SpaceInformation>(p.space);
        si->setStateValidityChecker([](const ob::State *) { return true; });
        auto fresh = std::make_shared<csc3d::ompl::CSCMotionValidator>(si);
        si->setMotionValidator(fresh);
        si->setup();

        double sum = 0.0;
        int singleArcs = 0;
        for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        {
            const ob::State *a = path.getState(i), *b = path.getState(i + 1);
            ++audit.edges;
            const bool forwardOk = fresh->checkMotion(a, b);
            if (!forwardOk)
                ++audit.invalidForward;
            const bool checked = p.recorder->accepted(a, b) ||
                                 (p.directions == MotionDirections::Both && p.recorder->accepted(b, a));
            if (!checked)
                ++audit.flownUnchecked;
            if (!expectValid)
                continue;

            EXPECT_TRUE(forwardOk) << "edge " << i << " is not a valid CSC motion";
            EXPECT_TRUE(checked) << "edge " << i << " was never checked in the direction it is flown";
            const auto *sa = a->as<CSCStateSpace::StateType>();
            const auto *sb = b->as<CSCStateSpace::StateType>();
            const double d = p.space->distance(a, b);
            if (p.space->equalStates(a, b))
                continue;
            const ReferencePath ref = referencePath(*p.space, sa->configuration(), sb->configuration());
            if (!ref.ambiguous)
            {
                EXPECT_TRUE(ref.found) << "edge " << i << " has no ok CSC path";
                if (ref.found)
                {
                    EXPECT_NEAR(d, ref.length, 1e-7 * std::max(1.0, d)) << "edge " << i;
                }
                if (ref.singleArc)
                    ++singleArcs;
            }
            sum += ref.found ? ref.length : d;
        }
        if (expectValid)
        {
            EXPECT_NEAR(path.length(), sum, 1e-6 * std::max(1.0, sum));
            if (singleArcs > 0)
                std::cout << "  (" << singleArcs << " edges are single arcs)" << std::endl;
            // Start and goal are the requested ones.
            const ob::State *goal = p.ss.getProblemDefinition()->getGoal()->as<ob::GoalState>()->getState();
            EXPECT_TRUE(p.space->equalStates(path.getState(path.getStateCount() - 1), goal));
            EXPECT_TRUE(p.space->equalStates(path.getState(0), p.ss.getProblemDefinition()->getStartState(0)));
        }
        return audit;
    }

    class RequiredPlanner : public ::testing::TestWithParam<PlannerCase>
    {
    };
}  // namespace

// Every required planner, set up with csc3d::ompl::configure(ss, planner): an exact solution
// whose every edge is an ok CSC motion the validator accepts (and was checked in the direction it
// is flown), with the path length equal to the sum of the CSC lengths.
TEST_P(RequiredPlanner, SolvesAndEveryEdgeIsAValidCSCMotion)
{
    Problem p(GetParam(), true);
    // the planner's usual time is GetParam().seconds; it may take longer on a loaded machine
    const double cap = std::max(30.0, 10.0 * GetParam().seconds);
    ASSERT_TRUE(p.solveToFirstSolution(cap)) << GetParam().name << " found no exact solution in " << cap << " s";
    const EdgeAudit audit = revalidate(p, true);
    EXPECT_GE(audit.edges, 1u);
    std::cout << "[ " << GetParam().name << " ] " << audit.edges << " edges, length "
              << p.ss.getSolutionPath().length() << " m (straight line "
              << (Eigen::Vector3d(kGoal[0], kGoal[1], kGoal[2]) - Eigen::Vector3d(kStart[0], kStart[1], kStart[2])).norm()
              << " m)"
              << std::endl;
}

INSTANTIATE_TEST_SUITE_P(CSCStateSpace, RequiredPlanner, ::testing::ValuesIn(requiredPlanners()),
                         [](const ::testing::TestParamInfo<PlannerCase> &info) { return info.param.name; });
INSTANTIATE_TEST_SUITE_P(Bidirectional, RequiredPlanner, ::testing::ValuesIn(bidirectionalPlanners()),
                         [](const ::testing::TestParamInfo<PlannerCase> &info) { return info.param.name; });
// The valid planners of newer OMPL releases (no case with OMPL 1.5 and 1.6).
INSTANTIATE_TEST_SUITE_P(NewerOMPL, RequiredPlanner, ::testing::ValuesIn(newerPlanners(kValidNewer)),
                         [](const ::testing::TestParamInfo<PlannerCase> &info) { return info.param.name; });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(RequiredPlanner);

namespace
{
    // Solves pc with forward-only checks, up to \e attempts times and until some path edge was
    // checked only in the direction opposite to the one flown; prints the counts summed over
    // the attempts into \e total.
    void auditForwardOnly(const PlannerCase &pc, int attempts, EdgeAudit &total)
    {
        for (int attempt = 0; attempt < attempts && total.flownUnchecked == 0; ++attempt)
        {
            Problem p(pc, false);
            ASSERT_EQ(p.directions, MotionDirections::Forward);
            if (!p.solve(pc.seconds))
                continue;
            const EdgeAudit a = revalidate(p, false);
            total.flownUnchecked += a.flownUnchecked;
            total.invalidForward += a.invalidForward;
            total.edges += a.edges;
        }
        std::cout << "[ " << pc.name << ", forward-only checks ] " << total.flownUnchecked << " of "
                  << total.edges << " path edges were checked only in the opposite direction; "
                  << total.invalidForward << " of them are not valid forward motions" << std::endl;
    }
}  // namespace

// The reason PRM-family planners need MotionDirections::Both: with forward-only checks, PRM*
// flies some roadmap edges in the direction opposite to the one it checked.
TEST(DirectionAudit, PRMstarFliesEdgesAgainstTheCheckedDirection)
{
    EdgeAudit total;
    auditForwardOnly(plannerCase<og::PRMstar>("PRMstar"), 6, total);
    EXPECT_GT(total.flownUnchecked, 0u);
}

// The same for a bidirectional planner that grows its goal tree away from the goal: with
// forward-only checks BKPIECE1 returns paths whose goal-side edges were checked backwards.
TEST(DirectionAudit, BKPIECE1FliesGoalTreeEdgesAgainstTheCheckedDirection)
{
    EdgeAudit total;
    auditForwardOnly(plannerCase<og::BKPIECE1>("BKPIECE1"), 4, total);
    EXPECT_GT(total.flownUnchecked, 0u);
}

// The same for BFMT: it checks a goal-tree edge from the parent (nearer the goal) to the child, and
// the path flies it from the child to the parent.
TEST(DirectionAudit, BFMTFliesGoalTreeEdgesAgainstTheCheckedDirection)
{
    EdgeAudit total;
    auditForwardOnly(marchingTreesCase<og::BFMT>("BFMT"), 4, total);
    EXPECT_GT(total.flownUnchecked, 0u);
}

// The reason configure() refuses SPARStwo: it shortens the paths it adds for roadmap quality with
// PathSimplifier::shortcutPath, which joins two points interpolated on edges of the path by a new,
// checked motion and keeps the pieces from an edge's start to the first point and from the second
// point to an edge's end without checking them (sound where motions are straight segments, a
// piece of a valid one being valid). Here, on RRT's paths, some of those pieces were never checked
// in the direction they are flown; SPARStwo adds them to its undirected roadmap, flown either way.
TEST(DirectionAudit, ShortcutPathLeavesPiecesOfEdgesUnchecked)
{
    std::size_t pieces = 0, edges = 0;
    for (int attempt = 0; attempt < 6 && pieces == 0; ++attempt)
    {
        Problem p(plannerCase<og::RRT>("RRT"), false);
        ASSERT_EQ(p.directions, MotionDirections::Forward);
        if (!p.solve(kTimeLimit))
            continue;
        og::PathSimplifier simplifier(p.ss.getSpaceInformation());
        if (!csc3d::ompl::compat::partialShortcutPath(simplifier, p.ss.getSolutionPath(), 100))
            continue;
        const EdgeAudit a = revalidate(p, false);
        pieces += a.flownUnchecked;
        edges += a.edges;
    }
    std::cout << "[ RRT, then PathSimplifier::shortcutPath ] " << pieces << " of " << edges
              << " path edges were never checked" << std::endl;
    EXPECT_GT(pieces, 0u);
}

// Tree planners check every edge in the direction it is flown, even with forward-only checks:
// RRTConnect checks goal-tree edges from child to parent; RRT* (with its default delayed
// collision checking) and BoundedRRTstar re-check a rewired edge in the new direction.
TEST(DirectionAudit, TreePlannersCheckTheDirectionTheyFly)
{
    for (const auto &pc : {plannerCase<og::RRTConnect>("RRTConnect"), plannerCase<og::RRTstar>("RRTstar"),
                           plannerCase<og::BITstar>("BITstar"), plannerCase<og::KPIECE1>("KPIECE1"),
                           plannerCase<csc3d::ompl::BoundedRRTstar>("BoundedRRTstar")})
    {
        Problem p(pc, false);
        ASSERT_TRUE(p.solve(kTimeLimit)) << pc.name;
        const EdgeAudit a = revalidate(p, false);
        EXPECT_EQ(a.flownUnchecked, 0u) << pc.name;
        EXPECT_EQ(a.invalidForward, 0u) << pc.name;
    }
}

// The reason configure() refuses EIT*, EIRM* and BLIT* (OMPL 1.7 and 2.0): they decide whether an
// edge is valid by states interpolated along it (then take it as valid both ways), and never ask
// the motion validator: not one motion was checked while they planned.
TEST(DirectionAudit, EITstarAndBLITstarNeverAskTheMotionValidator)
{
    const std::vector<PlannerCase> planners = newerPlanners({"EITstar", "EIRMstar", "BLITstar"});
    if (planners.empty())
        GTEST_SKIP() << "OMPL " << csc3d::ompl::compat::omplVersionString() << " has neither EIT* nor BLIT*";
    for (const PlannerCase &pc : planners)
    {
        Problem p(pc, false);
        ASSERT_TRUE(p.solveToFirstSolution(30.0)) << pc.name << " found no exact solution in 30 s";
        const EdgeAudit a = revalidate(p, false);
        std::cout << "[ " << pc.name << " ] " << a.edges << " path edges, " << a.flownUnchecked
                  << " of them never checked by the motion validator; " << p.recorder->acceptedCount()
                  << " motions checked in all" << std::endl;
        EXPECT_GE(a.edges, 1u) << pc.name;
        EXPECT_EQ(a.flownUnchecked, a.edges) << pc.name;
        EXPECT_EQ(p.recorder->acceptedCount(), 0u) << pc.name;
    }
}

// The reason configure() refuses AORRTC (OMPL 2.0): from its second search on, the AOXRRTConnect
// it runs looks for a state's neighbours within the distance from the state to the tree's root,
// measured the other way round from the tree's own distances (which assumes a symmetric distance);
// it finds none, reports it, and goes on with a null motion: the process dies. (AOXRRTConnect on
// its own runs only the first search, and is valid.)
TEST(DirectionAudit, AORRTCDiesWhenItFindsNoNeighbour)
{
    const std::vector<PlannerCase> planners = newerPlanners({"AORRTC"});
    if (planners.empty())
        GTEST_SKIP() << "OMPL " << csc3d::ompl::compat::omplVersionString() << " has no AORRTC";
    ::testing::FLAGS_gtest_death_test_style = "threadsafe";
    EXPECT_DEATH(
        {
            for (int attempt = 0; attempt < 6; ++attempt)
            {
                Problem p(planners.front(), false);
                p.solve(kTimeLimit);
            }
        },
        "Failed to find any neighbours");
}

// The reason configure() refuses ATRRT (OMPL 2.0): its solution path runs from the goal to the
// start (it appends the states of its cheapest start-to-goal sequence last to first), so every
// edge would be flown backwards.
TEST(DirectionAudit, ATRRTReturnsItsPathFromTheGoalToTheStart)
{
    const std::vector<PlannerCase> planners = newerPlanners({"ATRRT"});
    if (planners.empty())
        GTEST_SKIP() << "OMPL " << csc3d::ompl::compat::omplVersionString() << " has no ATRRT";
    Problem p(planners.front(), false);
    // ATRRT plans until the time limit whatever the objective says: 1 s at a time, continuing its
    // graph, until it has a path (at most 30 s), so that the outcome does not depend on the
    // machine's speed or load
    bool solved = false;
    for (int second = 0; second < 30 && !solved; ++second)
        solved = p.solve(1.0);
    ASSERT_TRUE(solved) << "ATRRT found no exact solution in 30 s";
    const og::PathGeometric &path = p.ss.getSolutionPath();
    ASSERT_GE(path.getStateCount(), 2u);
    const ob::State *start = p.ss.getProblemDefinition()->getStartState(0);
    const ob::State *goal = p.ss.getProblemDefinition()->getGoal()->as<ob::GoalState>()->getState();
    EXPECT_TRUE(p.space->equalStates(path.getState(0), goal));
    EXPECT_TRUE(p.space->equalStates(path.getState(path.getStateCount() - 1), start));
}

// configure() refuses the planners the survey found invalid, naming the planner and the reason,
// and leaves the setup as it was; it accepts the valid ones.
TEST(DirectionAudit, ConfigureRefusesInvalidPlanners)
{
    auto space = variableSpace();
    og::SimpleSetup ss(space);
    ss.setStateValidityChecker([](const ob::State *) { return true; });
    const auto si = ss.getSpaceInformation();
    auto lazyStar = std::make_shared<og::RRTstar>(si);
    lazyStar->setDelayCC(false);
    const std::vector<std::pair<ob::PlannerPtr, std::string>> refused = {
        {std::make_shared<og::RRTsharp>(si), "RRTsharp"},
        {std::make_shared<og::RRTXstatic>(si), "RRTXstatic"},
        {std::make_shared<og::PDST>(si), "PDST"},
        {std::make_shared<og::LBTRRT>(si), "LBTRRT"},
        {std::make_shared<og::LazyLBTRRT>(si), "LazyLBTRRT"},
        {std::make_shared<og::SPARStwo>(si), "SPARStwo"},
        {lazyStar, "RRTstar"}};
    std::vector<std::pair<ob::PlannerPtr, std::string>> refusedAll = refused;
    for (const PlannerCase &pc : newerPlanners(kRefusedNewer))
    {
        refusedAll.emplace_back(pc.make(si), pc.name);
        // OMPL 2.0.2's AORRTC dies in its destructor when it was never set up
        if (pc.name == "AORRTC")
        {
            refusedAll.back().first->setProblemDefinition(ss.getProblemDefinition());
            refusedAll.back().first->setup();
        }
    }
    for (const auto &r : refusedAll)
    {
        try
        {
            csc3d::ompl::configure(ss, r.first);
            ADD_FAILURE() << r.second << " accepted";
        }
        catch (const std::invalid_argument &e)
        {
            const std::string what = e.what();
            EXPECT_NE(what.find("planner " + r.first->getName() + " is not valid"), std::string::npos) << what;
            EXPECT_NE(what.find(csc3d::ompl::invalidPlannerReason(*r.first)), std::string::npos) << what;
        }
        EXPECT_FALSE(ss.getPlanner()) << r.second << ": the setup must be left as it was";
    }
    std::vector<ob::PlannerPtr> accepted{
        std::make_shared<og::RRTstar>(si), std::make_shared<og::RRTConnect>(si), std::make_shared<og::PRMstar>(si),
        std::make_shared<og::TRRT>(si),    std::make_shared<og::BiTRRT>(si),     std::make_shared<og::FMT>(si),
        std::make_shared<og::BFMT>(si),    std::make_shared<og::SST>(si)};
    for (const PlannerCase &pc : newerPlanners(kAcceptedNewer))
        accepted.push_back(pc.make(si));
    for (const ob::PlannerPtr &ok : accepted)
    {
        EXPECT_EQ(csc3d::ompl::invalidPlannerReason(*ok), nullptr) << ok->getName();
        EXPECT_NO_THROW(csc3d::ompl::configure(ss, ok)) << ok->getName();
    }
}

// A survey of more planners, for the table in docs/ompl.md. Not run by default (about 2 minutes):
//   test_ompl_planners --gtest_also_run_disabled_tests --gtest_filter='*Survey*'
// For each planner: 3 runs of 1 s (FMT, BFMT: up to 3 s; SST: 2 s; with the settings of the
// cases above) with forward-only checks (MotionDirections::Forward), and 3 with the directions
// csc3d::ompl::configure() picks; counts of exact solutions, path edges, edges flown in a
// direction that was never checked, and edges that are not valid motions.
TEST(DirectionAudit, DISABLED_Survey)
{
    std::vector<PlannerCase> planners = {
        plannerCase<og::RRT>("RRT"), plannerCase<og::RRTConnect>("RRTConnect"), plannerCase<og::RRTstar>("RRTstar"),
        {"RRTstar(delayCC=false)",
         [](const ob::SpaceInformationPtr &si) {
             auto p = std::make_shared<og::RRTstar>(si);
             p->setDelayCC(false);
             return p;
         }},
        plannerCase<og::LazyRRT>("LazyRRT"), plannerCase<og::TRRT>("TRRT"), plannerCase<og::BiTRRT>("BiTRRT"),
        // LBTRRT is left out: OMPL 1.5's LBTRRT aborts on an assertion in DynamicSSSP::addEdge
        // in this space (its lower-bound graph assumes a symmetric metric).
        plannerCase<og::RRTsharp>("RRTsharp"),
        plannerCase<og::RRTXstatic>("RRTXstatic"), plannerCase<og::InformedRRTstar>("InformedRRTstar"),
        plannerCase<og::SORRTstar>("SORRTstar"), plannerCase<og::BITstar>("BITstar"),
        plannerCase<og::ABITstar>("ABITstar"), plannerCase<og::AITstar>("AITstar"), marchingTreesCase<og::FMT>("FMT"),
        marchingTreesCase<og::BFMT>("BFMT"), plannerCase<og::PRM>("PRM"), plannerCase<og::PRMstar>("PRMstar"),
        plannerCase<og::LazyPRM>("LazyPRM"), plannerCase<og::LazyPRMstar>("LazyPRMstar"),
        plannerCase<og::SPARS>("SPARS"), sparsTwoCase(), plannerCase<og::EST>("EST"),
        plannerCase<og::BiEST>("BiEST"), plannerCase<og::ProjEST>("ProjEST"), plannerCase<og::SBL>("SBL"),
        plannerCase<og::KPIECE1>("KPIECE1"), plannerCase<og::BKPIECE1>("BKPIECE1"),
        plannerCase<og::LBKPIECE1>("LBKPIECE1"), plannerCase<og::STRIDE>("STRIDE"), plannerCase<og::PDST>("PDST"),
        sstCase()};
    // AORRTC is left out: it dies in this space (DirectionAudit.AORRTCDiesWhenItFindsNoNeighbour).
    for (const PlannerCase &pc : newerPlanners())
        if (pc.name != "AORRTC")
            planners.push_back(pc);
    // CSC3D_SURVEY=name1,name2 restricts the survey to those planners.
    const char *only = std::getenv("CSC3D_SURVEY");
    for (const auto &pc : planners)
        for (bool autoDirections : {false, true})
        {
            if (only != nullptr && ("," + std::string(only) + ",").find("," + pc.name + ",") == std::string::npos)
                continue;
            int solved = 0;
            EdgeAudit total;
            std::string error;
            for (int run = 0; run < 3; ++run)
            {
                try
                {
                    Problem p(pc, autoDirections);
                    if (!p.solve(pc.seconds))
                        continue;
                    ++solved;
                    const EdgeAudit a = revalidate(p, false);
                    total.edges += a.edges;
                    total.flownUnchecked += a.flownUnchecked;
                    total.invalidForward += a.invalidForward;
                }
                catch (const std::exception &e)
                {
                    error = e.what();
                    break;
                }
            }
            std::cout << "[ survey ] " << pc.name << (autoDirections ? " (configure)" : " (forward)") << ": solved "
                      << solved << "/3, edges " << total.edges << ", flown unchecked " << total.flownUnchecked
                      << ", invalid " << total.invalidForward << (error.empty() ? "" : ", exception: " + error)
                      << std::endl;
        }
}

// configure() gives FMT*, BFMT* and SST the settings measured for the space where theirs are
// still OMPL's defaults, and leaves every setting the user changed alone.
TEST(Configure, GivesTheMeasuredSettingsOnlyWhereOMPLsDefaultsAre)
{
    using csc3d::ompl::MeasuredSettings;
    auto space = variableSpace();
    og::SimpleSetup ss(space);
    ss.setStateValidityChecker([](const ob::State *) { return true; });
    const ob::SpaceInformationPtr si = ss.getSpaceInformation();

    auto fmt = std::make_shared<og::FMT>(si);
    csc3d::ompl::configure(ss, fmt);
    EXPECT_EQ(fmt->getNumSamples(), MeasuredSettings::marchingTreeSamples);
    EXPECT_FALSE(fmt->getNearestK());
    EXPECT_EQ(fmt->getRadiusMultiplier(), MeasuredSettings::marchingTreeRadiusMultiplier);
    auto bfmt = std::make_shared<og::BFMT>(si);
    bfmt->setNumSamples(250);
    csc3d::ompl::configure(ss, bfmt);
    EXPECT_EQ(bfmt->getNumSamples(), 250u) << "a setting the user changed stays";
    EXPECT_FALSE(bfmt->getNearestK());
    EXPECT_EQ(bfmt->getRadiusMultiplier(), MeasuredSettings::marchingTreeRadiusMultiplier);
    auto sst = std::make_shared<og::SST>(si);
    csc3d::ompl::configure(ss, sst);
    EXPECT_DOUBLE_EQ(sst->getRange(), MeasuredSettings::sstRangeFraction * space->getMaximumExtent());
    EXPECT_GT(sst->getRange(), 4.0 * space->radiusModel().maxRadius()) << "steps beyond the assured separation";
    EXPECT_EQ(sst->getGoalBias(), MeasuredSettings::sstGoalBias);
    auto mine = std::make_shared<og::SST>(si);
    mine->setRange(123.0);
    mine->setGoalBias(0.5);
    EXPECT_EQ(csc3d::ompl::applyMeasuredSettings(mine), 0);
    EXPECT_EQ(mine->getRange(), 123.0);
    EXPECT_EQ(mine->getGoalBias(), 0.5);
    // other planners are not touched
    EXPECT_EQ(csc3d::ompl::applyMeasuredSettings(std::make_shared<og::RRT>(si)), 0);
    EXPECT_EQ(csc3d::ompl::applyMeasuredSettings(nullptr), 0);
}

// With OMPL's defaults, FMT* took 16 s and BFMT* 6 s to a first path here, and SST found none in
// 30 s. Through configure() alone each finds an exact path within a time limit of 5 s (about
// 0.2 s each on a quiet machine), every edge checked in the direction flown.
TEST(Configure, MarchingTreesAndSSTFindAnExactPathThroughConfigureAlone)
{
    for (const PlannerCase &pc : {plannerCase<og::FMT>("FMT"), plannerCase<og::BFMT>("BFMT"),
                                  plannerCase<og::SST>("SST")})
    {
        Problem p(pc, true);
        p.ss.setup();
        p.ss.getProblemDefinition()->getOptimizationObjective()->setCostThreshold(
            ob::Cost(std::numeric_limits<double>::infinity()));
        EXPECT_TRUE(p.solve(5.0)) << pc.name << " found no exact path within 5 s";
        if (p.ss.haveExactSolutionPath())
            revalidate(p, true);
    }
}
