// Planning in wind (CSCStateSpace::setWind()) among buildings: CSCMotionValidator with
// FCLValidityChecker checks the ground path (against a brute force along it), and stock planners
// return paths whose every edge, flown in the wind from state i to state i + 1, ends on state
// i + 1 and clears the buildings by the brute force.
#include "ReadmeScene.h"
#include "TestSeed.h"
#include "WorldTestUtil.h"
#include "csc3d/core/PathFamily.h"
#include "csc3d/ompl/CSCMotionValidator.h"
#include "csc3d/ompl/CSCStateSpace.h"
#include "csc3d/ompl/Setup.h"
#include "csc3d/world_ompl/FCLValidityChecker.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace ob = ompl::base;
namespace og = ompl::geometric;
using csc3d::PathFamily;
using csc3d::ompl::CSCConnection;
using csc3d::ompl::CSCStateSpace;
using namespace csc3d_world_test;

namespace
{
    std::shared_ptr<CSCStateSpace> windSpace(PathFamily family, const Eigen::Vector3d &wind)
    {
        auto space = std::make_shared<CSCStateSpace>(csc3d::RadiusModel::planeDependent(csc3d::Vehicle()));
        space->setBounds(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2000, 2000, 1000));
        space->setPathFamily(family);
        space->setWind(wind, csc3d::Vehicle().airspeed());
        return space;
    }

    /** The brute force along the ground path of \e c: a sample every metre of air arc length
        (every 1.6 m of ground at most, in winds up to 0.6 va), obstacles grown by 0. */
    BruteResult brute(const csc3d::World &w, const CSCConnection &c)
    {
        return bruteCheckAlong(w, c.path.length(), [&](double s) { return c.sample(s).position; }, 1.0, 0.0, 0.0);
    }
}  // namespace

// On random pairs among random buildings in a wind of 0.4 va, the validator's verdict is the
// brute force's along the ground path: a path the brute force finds hitting (or leaving the
// bounds) is rejected, and where the validator rejects earlier than the brute force, the point
// is within the chord tolerance of a building (a graze between the samples).
TEST(WindPlanning, MotionsAreCheckedOnTheGroundPath)
{
    std::mt19937_64 rng(csc3d_test::seedFor(3536));
    auto space = windSpace(PathFamily::CSC, Eigen::Vector3d(-4.8, 3.6, 0.0));
    auto world = std::make_shared<csc3d::World>();
    std::uniform_real_distribution<double> x(100, 1900), z(150, 900);
    for (int i = 0; i < 25; ++i)
        world->addCylinder("c" + std::to_string(i), {x(rng), x(rng)}, 20 + 60 * std::abs(x(rng)) / 1900, z(rng));
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(std::make_shared<csc3d::ompl::FCLValidityChecker>(si, world));
    auto mv = csc3d::ompl::installMotionValidator(si);
    si->setup();
    auto sampler = si->allocStateSampler();
    ob::ScopedState<CSCStateSpace> a(space), b(space);
    const Eigen::Vector3d lo(0, 0, 0), hi(2000, 2000, 1000);
    int valid = 0, both = 0;
    for (int i = 0; i < 150; ++i)
    {
        do
            sampler->sampleUniform(a.get());
        while (!si->isValid(a.get()));
        do
            sampler->sampleUniform(b.get());
        while (!si->isValid(b.get()));
        const CSCConnection c = space->connect(a.get(), b.get());
        if (c.kind != CSCConnection::Kind::Path)
            continue;
        ASSERT_TRUE(c.inWind());
        const bool ok = mv->checkMotion(a.get(), b.get());
        const BruteResult r = brute(*world, c);
        // the bounds, walked every 0.1 m of air arc length
        double exit = std::numeric_limits<double>::infinity();
        const double L = c.path.length();
        for (double s = 0.0; s <= L && !std::isfinite(exit); s += 0.1)
        {
            const Eigen::Vector3d p = c.sample(s).position;
            if ((p.array() < lo.array() - 1e-9).any() || (p.array() > hi.array() + 1e-9).any())
                exit = s;
        }
        if (ok)
        {
            ++valid;
            EXPECT_TRUE(r.valid) << "pair " << i << " hits " << r.what << " at " << r.first << " m";
            EXPECT_FALSE(std::isfinite(exit)) << "pair " << i << " leaves the bounds at " << exit << " m";
            continue;
        }
        const double at = mv->firstInvalidLength(a.get(), b.get());
        const double expected = std::min(r.first, exit);
        EXPECT_LE(at, expected + 1e-9) << "pair " << i;
        if (at < expected - 1.0)
        {
            const Eigen::Vector3d p = c.sample(at).position;
            const bool nearBounds = (p - lo).minCoeff() < 3e-3 || (hi - p).minCoeff() < 3e-3;
            EXPECT_TRUE(nearBounds || world->clearance(p) < 3e-3) << "pair " << i;
        }
        else if (!r.valid || std::isfinite(exit))
            ++both;
    }
    EXPECT_GT(valid, 20);
    EXPECT_GT(both, 20);
}

// RRT and RRT* in a wind of 0.4 va over the README's scene, through configure(): an exact
// solution whose every edge, as the space joins state i to state i + 1 in the wind, ends on
// state i + 1 over the ground, clears the world by the exact check and by the brute force, and
// whose air lengths add up to the solution's length.
TEST(WindPlanning, PlannersReturnGroundPathsThatClearTheWorld)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    for (const std::string &name : {std::string("RRT"), std::string("RRTstar")})
    {
        SCOPED_TRACE(name);
        auto world = csc3d_demo::readmeWorld();
        auto space = windSpace(PathFamily::CSC, Eigen::Vector3d(0.0, -6.0, 0.0));
        og::SimpleSetup ss(space);
        ss.setStateValidityChecker(std::make_shared<csc3d::ompl::FCLValidityChecker>(ss.getSpaceInformation(), world));
        ob::PlannerPtr planner;
        if (name == "RRT")
            planner = std::make_shared<og::RRT>(ss.getSpaceInformation());
        else
            planner = std::make_shared<og::RRTstar>(ss.getSpaceInformation());
        csc3d::ompl::configure(ss, planner);
        csc3d_demo::setReadmeStartAndGoal(ss, space);
        ss.setup();
        ss.getProblemDefinition()->getOptimizationObjective()->setCostThreshold(
            ob::Cost(std::numeric_limits<double>::infinity()));
        ASSERT_EQ(ss.solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);

        const og::PathGeometric &path = ss.getSolutionPath();
        double sum = 0.0;
        for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        {
            const CSCConnection c = space->connect(path.getState(i), path.getState(i + 1));
            if (c.kind == CSCConnection::Kind::Identical)
                continue;
            ASSERT_EQ(c.kind, CSCConnection::Kind::Path) << "edge " << i;
            const double L = c.path.length();
            const auto *next = path.getState(i + 1)->as<CSCStateSpace::StateType>();
            EXPECT_LT((c.sample(L).position - next->getPosition()).norm(), 1e-6 * std::max(1.0, L)) << "edge " << i;
            EXPECT_TRUE(world->checkPath(c.windPath()).valid) << "edge " << i;
            const BruteResult r = brute(*world, c);
            EXPECT_TRUE(r.valid) << "edge " << i << " hits " << r.what << " at " << r.first << " m";
            sum += L;
        }
        EXPECT_NEAR(path.length(), sum, 1e-6 * sum);
        EXPECT_TRUE(space->equalStates(path.getState(path.getStateCount() - 1),
                                       ss.getGoal()->as<ob::GoalState>()->getState()));
    }
}
