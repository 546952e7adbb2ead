// The path families among buildings: CSCMotionValidator with FCLValidityChecker checks a
// Dubins-airplane motion exactly (against a brute force written out in the test), and stock
// planners in the space of each family return paths whose every edge, flown from state i to
// state i + 1, clears the buildings by the brute force and passes the flyability check.
#include "ReadmeScene.h"
#include "TestSeed.h"
#include "WorldTestUtil.h"
#include "csc3d/core/Flyability.h"
#include "csc3d/core/PathFamily.h"
#include "csc3d/ompl/CSCMotionValidator.h"
#include "csc3d/ompl/CSCStateSpace.h"
#include "csc3d/ompl/Setup.h"
#include "csc3d/world_ompl/FCLValidityChecker.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <gtest/gtest.h>

#include <functional>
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
    std::shared_ptr<CSCStateSpace> familySpace(PathFamily family)
    {
        auto space = std::make_shared<CSCStateSpace>(csc3d::RadiusModel::planeDependent(csc3d::Vehicle()));
        space->setBounds(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2000, 2000, 1000));
        space->setPathFamily(family);
        return space;
    }

    /** The brute force along a path of either family: a sample every metre, obstacles grown
        by 0, bounds and floor exact. */
    BruteResult brute(const csc3d::World &w, const csc3d::FlyablePath &path)
    {
        return bruteCheckAlong(w, path.length(), [&](double s) { return path.sample(s).position; }, 1.0, 0.0, 0.0);
    }
}  // namespace

// On random pairs among random buildings, the validator's verdict on a Dubins-airplane motion is
// the brute force's: a path the brute force finds hitting is rejected, and a path the validator
// rejects has its first invalid point within a metre's walk of one the brute force finds (or
// touches a building between samples).
TEST(PathFamiliesAmongBuildings, DubinsAirplaneMotionsAreCheckedExactly)
{
    std::mt19937_64 rng(csc3d_test::seedFor(3105));
    auto space = familySpace(PathFamily::DubinsAirplane);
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
    int valid = 0, invalid = 0, both = 0;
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
        ASSERT_EQ(c.path.family, PathFamily::DubinsAirplane);
        const bool ok = mv->checkMotion(a.get(), b.get());
        const BruteResult r = brute(*world, c.path);
        const double exit = space->firstBoundsExit(c.path);
        if (ok)
            ++valid;
        else
        {
            ++invalid;
            // the first invalid point: no later than the brute force's or the bounds exit, and
            // where earlier than both (by more than the brute force's step), a graze between its
            // samples: a point on a building's surface
            const double at = mv->firstInvalidLength(a.get(), b.get());
            const double expected = std::min(r.first, exit);
            EXPECT_LE(at, expected + 1e-9) << "pair " << i;
            if (at < expected - 1.0)
            {
                EXPECT_LT(world->clearance(c.path.sample(at).position), 1e-6) << "pair " << i;
            }
            else if (!r.valid)
                ++both;
        }
    }
    EXPECT_GT(valid, 20);
    EXPECT_GT(both, 20);
}

namespace
{
    using PlannerFactory = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr &)>;

    template <class P>
    PlannerFactory factory()
    {
        return [](const ob::SpaceInformationPtr &si) { return std::make_shared<P>(si); };
    }

    struct FamilyPlannerCase
    {
        PathFamily family;
        std::string planner;
        PlannerFactory make;
    };

    void PrintTo(const FamilyPlannerCase &c, std::ostream *os)
    {
        *os << csc3d::pathFamilyName(c.family) << " " << c.planner;
    }

    std::vector<FamilyPlannerCase> familyPlannerCases()
    {
        std::vector<FamilyPlannerCase> cases;
        for (PathFamily f : {PathFamily::DubinsAirplane, PathFamily::ShortestFlyable})
        {
            cases.push_back({f, "RRTConnect", factory<og::RRTConnect>()});
            cases.push_back({f, "RRT", factory<og::RRT>()});
            cases.push_back({f, "RRTstar", factory<og::RRTstar>()});
            cases.push_back({f, "PRM", factory<og::PRM>()});
        }
        return cases;
    }

    class FamilyPlanner : public ::testing::TestWithParam<FamilyPlannerCase>
    {
    };
}  // namespace

// configure(ss, planner) in the space of the family, the README's scene: an exact solution whose
// every edge, as the space joins state i to state i + 1, is a path of the family (either, for
// shortest-flyable) that clears the world by the exact check and by the brute force, passes the
// flyability check, and whose lengths add up to the solution's.
TEST_P(FamilyPlanner, SolvesAndEveryEdgeIsAFlyableClearPath)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const FamilyPlannerCase &pc = GetParam();
    auto world = csc3d_demo::readmeWorld();
    auto space = familySpace(pc.family);
    og::SimpleSetup ss(space);
    ss.setStateValidityChecker(std::make_shared<csc3d::ompl::FCLValidityChecker>(ss.getSpaceInformation(), world));
    csc3d::ompl::configure(ss, pc.make(ss.getSpaceInformation()));
    csc3d_demo::setReadmeStartAndGoal(ss, space);
    ss.setup();
    // the first exact solution (an infinite cost threshold stops the optimising planners there)
    ss.getProblemDefinition()->getOptimizationObjective()->setCostThreshold(
        ob::Cost(std::numeric_limits<double>::infinity()));
    ASSERT_EQ(ss.solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);

    const og::PathGeometric &path = ss.getSolutionPath();
    const csc3d::Vehicle vehicle;
    csc3d::FlyabilityOptions fly;
    fly.maxPitch = space->getMaxPitch();
    double sum = 0.0;
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
    {
        const CSCConnection c = space->connect(path.getState(i), path.getState(i + 1));
        if (c.kind == CSCConnection::Kind::Identical)
            continue;
        ASSERT_EQ(c.kind, CSCConnection::Kind::Path) << "edge " << i;
        if (pc.family != PathFamily::ShortestFlyable)
        {
            EXPECT_EQ(c.path.family, pc.family) << "edge " << i;
        }
        EXPECT_TRUE(world->checkPath(c.path).valid) << "edge " << i;
        const BruteResult r = brute(*world, c.path);
        EXPECT_TRUE(r.valid) << "edge " << i << " hits " << r.what << " at " << r.first << " m";
        EXPECT_FALSE(std::isfinite(space->firstBoundsExit(c.path))) << "edge " << i;
        EXPECT_TRUE(csc3d::checkFlyability(vehicle, c.path, fly).flyable()) << "edge " << i;
        sum += c.path.length();
    }
    EXPECT_NEAR(path.length(), sum, 1e-6 * sum);
    EXPECT_TRUE(space->equalStates(path.getState(0), ss.getProblemDefinition()->getStartState(0)));
    EXPECT_TRUE(space->equalStates(path.getState(path.getStateCount() - 1),
                                   ss.getGoal()->as<ob::GoalState>()->getState()));
}

INSTANTIATE_TEST_SUITE_P(PathFamilies, FamilyPlanner, ::testing::ValuesIn(familyPlannerCases()),
                         [](const ::testing::TestParamInfo<FamilyPlannerCase> &info) {
                             std::string name = std::string(csc3d::pathFamilyName(info.param.family)) + "_" +
                                                info.param.planner;
                             for (char &ch : name)
                                 if (ch == '-')
                                     ch = '_';
                             return name;
                         });
