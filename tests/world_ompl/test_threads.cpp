// Planners in threads: two planners solving at once on one SpaceInformation (one CSC state space
// with its per-thread pair cache, one world whose broad phase is built on the first query), and
// OMPL's ParallelPlan. Run under ThreadSanitizer by scripts/tsan-tests.sh; in the plain build
// they check that what the threads return is valid. Every returned path is re-validated edge by
// edge in the direction flown, by the world's exact check of the space's own CSC path.
#include "csc3d/ompl/CSCStateSpace.h"
#include "csc3d/ompl/Setup.h"
#include "csc3d/world/World.h"
#include "csc3d/world_ompl/FCLValidityChecker.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/tools/multiplan/ParallelPlan.h>
#include <ompl/util/Console.h>

#include <gtest/gtest.h>

#include <array>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace ob = ompl::base;
namespace og = ompl::geometric;
using csc3d::ompl::CSCStateSpace;

namespace
{
    std::shared_ptr<csc3d::World> city()
    {
        auto w = std::make_shared<csc3d::World>();
        w->setBounds({0, 0, 0}, {2000, 2000, 800});
        w->setMinAltitude(20);
        for (int i = 0; i < 5; ++i)
            for (int j = 0; j < 5; ++j)
                w->addBuilding("b" + std::to_string(5 * i + j), {300.0 + 350.0 * i, 300.0 + 350.0 * j}, 80,
                               150.0 + 40.0 * ((i + j) % 4));
        return w;
    }

    std::shared_ptr<CSCStateSpace> space()
    {
        auto s = std::make_shared<CSCStateSpace>(csc3d::RadiusModel::planeDependent(csc3d::Vehicle()));
        s->setBounds(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2000, 2000, 800));
        return s;
    }

    void setState(ob::State *s, double x, double y, double z, double heading)
    {
        auto *st = s->as<CSCStateSpace::StateType>();
        st->setXYZ(x, y, z);
        st->setHeading(heading);
        st->setPitch(0.0);
    }

    /** A SimpleSetup of the CSC space through \e world, configured for it (FCL checker, CSC
        motion validator and objective). */
    std::unique_ptr<og::SimpleSetup> citySetup(const std::shared_ptr<CSCStateSpace> &s,
                                               const std::shared_ptr<csc3d::World> &world)
    {
        auto ss = std::make_unique<og::SimpleSetup>(s);
        ss->setStateValidityChecker(
            std::make_shared<csc3d::ompl::FCLValidityChecker>(ss->getSpaceInformation(), world));
        csc3d::ompl::configure(*ss);
        return ss;
    }

    /** The number of edges of \e path that are not a valid CSC motion in the direction flown, by
        the world's exact check of the space's path (or that have no path); -1 for no path. */
    int invalidEdges(const CSCStateSpace &s, const csc3d::World &world, const og::PathGeometric &path)
    {
        if (path.getStateCount() < 2)
            return -1;
        int bad = 0;
        for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        {
            const csc3d::ompl::CSCConnection c = s.connect(path.getState(i), path.getState(i + 1));
            if (c.kind == csc3d::ompl::CSCConnection::Kind::NoPath)
                ++bad;
            else if (c.kind == csc3d::ompl::CSCConnection::Kind::Path && !world.checkPath(c.path).valid)
                ++bad;
        }
        return bad;
    }
}  // namespace

TEST(Threads, TwoPlannersSolveAtOnceOnOneSpaceInformation)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const auto world = city();
    const auto s = space();
    const auto setup = citySetup(s, world);
    og::SimpleSetup &ss = *setup;
    const ob::SpaceInformationPtr &si = ss.getSpaceInformation();
    si->setup();

    // two problems on the one SpaceInformation, each with its own planner and thread
    std::array<ob::ProblemDefinitionPtr, 2> pdefs;
    std::array<ob::PlannerPtr, 2> planners{std::make_shared<og::RRTConnect>(si), std::make_shared<og::RRT>(si)};
    const std::array<std::array<double, 4>, 4> ends{{{120, 120, 100, 0.0},
                                                     {1880, 1880, 300, 1.5},
                                                     {1880, 120, 200, 3.1},
                                                     {120, 1880, 120, -1.5}}};
    for (std::size_t k = 0; k < 2; ++k)
    {
        ob::ScopedState<CSCStateSpace> a(s), b(s);
        setState(a.get(), ends[2 * k][0], ends[2 * k][1], ends[2 * k][2], ends[2 * k][3]);
        setState(b.get(), ends[2 * k + 1][0], ends[2 * k + 1][1], ends[2 * k + 1][2], ends[2 * k + 1][3]);
        pdefs[k] = std::make_shared<ob::ProblemDefinition>(si);
        pdefs[k]->setStartAndGoalStates(a, b, 1.0);
        planners[k]->setProblemDefinition(pdefs[k]);
        csc3d::ompl::installNearestNeighbors(planners[k]);
        planners[k]->setup();
    }
    std::array<bool, 2> solved{};
    std::vector<std::thread> threads;
    for (std::size_t k = 0; k < 2; ++k)
        threads.emplace_back([&, k] { solved[k] = static_cast<bool>(planners[k]->solve(10.0)); });
    for (auto &t : threads)
        t.join();
    for (std::size_t k = 0; k < 2; ++k)
    {
        ASSERT_TRUE(solved[k]) << planners[k]->getName();
        ASSERT_TRUE(pdefs[k]->hasExactSolution()) << planners[k]->getName();
        const auto path = pdefs[k]->getSolutionPath()->as<og::PathGeometric>();
        EXPECT_EQ(invalidEdges(*s, *world, *path), 0) << planners[k]->getName();
    }
}

TEST(Threads, ParallelPlanSolvesAndEveryEdgeIsValid)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const auto world = city();
    const auto s = space();
    const auto setup = citySetup(s, world);
    og::SimpleSetup &ss = *setup;
    ob::ScopedState<CSCStateSpace> a(s), b(s);
    setState(a.get(), 120, 120, 100, 0.0);
    setState(b.get(), 1880, 1880, 300, 1.5);
    ss.setStartAndGoalStates(a, b, 1.0);
    ss.setup();
    ompl::tools::ParallelPlan pp(ss.getProblemDefinition());
    for (int k = 0; k < 2; ++k)
    {
        auto p = std::make_shared<og::RRTConnect>(ss.getSpaceInformation());
        csc3d::ompl::installNearestNeighbors(p);
        pp.addPlanner(p);
    }
    // two threads; the first exact solution ends the run (no hybridisation, which would splice
    // paths without the space's motion check)
    ASSERT_TRUE(static_cast<bool>(pp.solve(10.0, 1, 2, false)));
    ASSERT_TRUE(ss.getProblemDefinition()->hasExactSolution());
    const auto path = ss.getProblemDefinition()->getSolutionPath()->as<og::PathGeometric>();
    EXPECT_EQ(invalidEdges(*s, *world, *path), 0);
}
