// NearestNeighborsCSC: exact nearest neighbours under the asymmetric CSC distance. Every query is
// compared with a brute force over all elements in the order (distance, insertion), on random
// sets with close clusters, exact duplicates (ties) and pairs with no path (ties at the no-path
// distance); and the lower bound it prunes with is checked against the distance itself.
#include "TestSeed.h"
#include "OmplTestUtil.h"

#include "csc3d/ompl/NearestNeighborsCSC.h"
#include "csc3d/ompl/Setup.h"

#include <ompl/base/OptimizationObjective.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <iostream>
#include <limits>

using namespace csc3d_ompl_test;
using csc3d::ompl::NearestNeighborsCSC;
namespace og = ompl::geometric;

namespace
{
    constexpr std::uint64_t kSeed = 20261216;

    /** Random states: a third in a tight cluster (close pairs), a few exact copies of earlier
        states (ties), steep pitches (pairs with no pitch-limited path), the rest uniform. */
    std::vector<ob::State *> randomStates(const CSCStateSpace &space, std::mt19937_64 &rng, int n)
    {
        std::uniform_real_distribution<double> u(0.0, 2000.0), c(900.0, 1100.0), h(-180.0, 180.0), g(-55.0, 55.0),
            unit(0.0, 1.0);
        std::vector<ob::State *> out;
        for (int i = 0; i < n; ++i)
        {
            ob::State *s = space.allocState();
            const double r = unit(rng);
            if (r < 0.1 && !out.empty())
                space.copyState(s, out[static_cast<std::size_t>(unit(rng) * out.size()) % out.size()]);
            else if (r < 0.4)
                setState(s, c(rng), c(rng), c(rng), h(rng), g(rng));
            else
                setState(s, u(rng), u(rng), u(rng), h(rng), g(rng));
            out.push_back(s);
        }
        return out;
    }

    using Ranked = std::vector<std::pair<double, std::size_t>>;

    /** Every element ranked by (distance to the query, index), the order the structure promises. */
    Ranked bruteForce(const CSCStateSpace &space, const std::vector<ob::State *> &elements, const ob::State *query)
    {
        Ranked r;
        for (std::size_t i = 0; i < elements.size(); ++i)
            r.emplace_back(space.distance(elements[i], query), i);
        std::sort(r.begin(), r.end());
        return r;
    }

    std::vector<std::size_t> indicesOf(const std::vector<ob::State *> &elements, const std::vector<ob::State *> &found)
    {
        std::vector<std::size_t> idx;
        for (const ob::State *f : found)
            idx.push_back(static_cast<std::size_t>(std::find(elements.begin(), elements.end(), f) - elements.begin()));
        return idx;
    }

    struct NearestNeighborsCSCTest : ::testing::Test
    {
        std::shared_ptr<CSCStateSpace> space = variableSpace();
        // the brute force's own space: its pair cache is not the structure's
        std::shared_ptr<CSCStateSpace> reference = variableSpace();
        std::mt19937_64 rng{csc3d_test::seedFor(kSeed)};
        std::vector<ob::State *> elements, queries;

        void SetUp() override
        {
            std::cout << "seed " << csc3d_test::seedFor(kSeed) << std::endl;
            space->setup();
            reference->setup();
            elements = randomStates(*space, rng, 400);
            queries = randomStates(*space, rng, 60);
            // queries equal to stored elements: distance 0
            for (int i = 0; i < 5; ++i)
                space->copyState(queries[static_cast<std::size_t>(i)], elements[static_cast<std::size_t>(7 * i)]);
        }
        void TearDown() override
        {
            for (ob::State *s : elements)
                space->freeState(s);
            for (ob::State *s : queries)
                space->freeState(s);
        }
        void fill(NearestNeighborsCSC<ob::State *> &nn) const
        {
            const CSCStateSpace *sp = space.get();
            nn.setDistanceFunction([sp](ob::State *const &a, ob::State *const &b) { return sp->distance(a, b); });
            nn.add(elements);
        }
    };
}  // namespace

// The bound the structure prunes with never exceeds the distance.
TEST_F(NearestNeighborsCSCTest, LowerBoundNeverExceedsTheDistance)
{
    int noPath = 0, tight = 0;
    for (const ob::State *q : queries)
        for (const ob::State *e : elements)
        {
            const double d = space->distance(e, q), b = space->distanceLowerBound(e, q);
            ASSERT_LE(b, d) << "lower bound above the distance";
            ASSERT_GE(b, 0.0);
            noPath += d == space->noPathDistance();
            tight += b > 0.8 * d;
        }
    EXPECT_GT(noPath, 10) << "the sets must hold pairs with no path";
    // the bounded distance: exact below its bound, at least the bound otherwise
    int below = 0, above = 0;
    for (std::size_t i = 0; i < queries.size(); ++i)
        for (std::size_t j = 0; j < elements.size(); j += 3)
        {
            const double d = reference->distance(elements[j], queries[i]);
            const double bound = (i % 2 ? 1.05 : 0.95) * d + static_cast<double>(j % 5) * 20.0;
            const double w = space->distanceWithin(elements[j], queries[i], bound);
            if (d < bound)
            {
                ASSERT_DOUBLE_EQ(w, d) << "query " << i << " element " << j;
                ++below;
            }
            else
            {
                ASSERT_GE(w, bound) << "query " << i << " element " << j;
                ++above;
            }
        }
    EXPECT_GT(below, 100);
    EXPECT_GT(above, 100);
    EXPECT_GT(tight, 1000) << "the bound must be tight on many pairs to prune";
}

TEST_F(NearestNeighborsCSCTest, NearestAndNearestKMatchBruteForce)
{
    NearestNeighborsCSC<ob::State *> nn;
    fill(nn);
    ASSERT_EQ(nn.size(), elements.size());
    for (const ob::State *qc : queries)
    {
        ob::State *q = const_cast<ob::State *>(qc);
        const Ranked all = bruteForce(*reference, elements, q);
        EXPECT_EQ(nn.nearest(q), elements[all.front().second]);
        for (std::size_t k : {1u, 5u, 20u, 500u})
        {
            std::vector<ob::State *> found;
            nn.nearestK(q, k, found);
            ASSERT_EQ(found.size(), std::min(k, elements.size()));
            const std::vector<std::size_t> got = indicesOf(elements, found);
            for (std::size_t j = 0; j < got.size(); ++j)
                ASSERT_EQ(got[j], all[j].second) << "k " << k << " rank " << j << " distance " << all[j].first
                                                 << " got's distance " << reference->distance(elements[got[j]], q)
                                                 << " in the structure's space " << space->distance(elements[got[j]], q)
                                                 << " / " << space->distance(elements[all[j].second], q);
        }
    }
    // pruning: far fewer distance calls than a brute force's 400 per query
    std::cout << "distance calls per query: " << static_cast<double>(nn.distanceCalls()) / nn.queries() << " of "
              << elements.size() << std::endl;
    EXPECT_LT(nn.distanceCalls(), nn.queries() * elements.size() / 2);
}

TEST_F(NearestNeighborsCSCTest, NearestRMatchesBruteForce)
{
    NearestNeighborsCSC<ob::State *> nn;
    fill(nn);
    for (const ob::State *qc : queries)
    {
        ob::State *q = const_cast<ob::State *>(qc);
        const Ranked all = bruteForce(*reference, elements, q);
        for (double radius : {0.0, 150.0, 600.0, space->noPathDistance()})
        {
            std::vector<ob::State *> found;
            nn.nearestR(q, radius, found);
            std::vector<std::size_t> want;
            for (const auto &r : all)
                if (r.first <= radius)
                    want.push_back(r.second);
            ASSERT_EQ(indicesOf(elements, found), want) << "radius " << radius;
        }
    }
}

// Elements that are planner motions (a pointer to a type with a state member), and removal.
TEST_F(NearestNeighborsCSCTest, MotionElementsAndRemoval)
{
    struct Motion
    {
        ob::State *state;
    };
    std::vector<Motion> motions;
    for (ob::State *s : elements)
        motions.push_back({s});
    NearestNeighborsCSC<Motion *> nn;
    const CSCStateSpace *sp = space.get();
    nn.setDistanceFunction([sp](Motion *const &a, Motion *const &b) { return sp->distance(a->state, b->state); });
    for (Motion &m : motions)
        nn.add(&m);
    // remove every third element; the structure then answers as a brute force over the rest
    std::vector<ob::State *> kept;
    for (std::size_t i = 0; i < motions.size(); ++i)
    {
        if (i % 3 == 0)
            ASSERT_TRUE(nn.remove(&motions[i]));
        else
            kept.push_back(motions[i].state);
    }
    Motion absent{queries[0]};
    EXPECT_FALSE(nn.remove(&absent));
    ASSERT_EQ(nn.size(), kept.size());
    std::vector<Motion *> listed;
    nn.list(listed);
    ASSERT_EQ(listed.size(), kept.size());
    for (std::size_t i = 0; i < kept.size(); ++i)
        EXPECT_EQ(listed[i]->state, kept[i]);
    for (ob::State *q : queries)
    {
        Motion query{q};
        const Ranked all = bruteForce(*reference, kept, q);
        std::vector<Motion *> found;
        nn.nearestK(&query, 10, found);
        ASSERT_EQ(found.size(), 10u);
        for (std::size_t j = 0; j < found.size(); ++j)
            ASSERT_EQ(found[j]->state, kept[all[j].second]) << "rank " << j;
    }
    nn.clear();
    EXPECT_EQ(nn.size(), 0u);
    Motion query{queries[0]};
    EXPECT_THROW(nn.nearest(&query), ompl::Exception);
}

// configure() gives the tree planners the exact structure and leaves the others alone; RRT*
// with it still returns a path whose every edge, flown from state i to state i + 1, is valid.
TEST(NearestNeighborsCSCSetup, ConfigureInstallsItWhereItApplies)
{
    auto space = variableSpace();
    og::SimpleSetup ss(space);
    ss.setStateValidityChecker([](const ob::State *s) { return s->as<CSCStateSpace::StateType>()->getZ() >= 50.0; });
    auto prm = std::make_shared<og::PRM>(ss.getSpaceInformation());
    EXPECT_FALSE(csc3d::ompl::installNearestNeighbors(prm));
    EXPECT_TRUE(csc3d::ompl::installNearestNeighbors(std::make_shared<og::RRTConnect>(ss.getSpaceInformation())));

    auto rrtstar = std::make_shared<og::RRTstar>(ss.getSpaceInformation());
    csc3d::ompl::configure(ss, rrtstar);
    ob::ScopedState<CSCStateSpace> start(space), goal(space);
    setState(start.get(), 200, 200, 100, 0, 0);
    setState(goal.get(), 1600, 1500, 400, 90, 0);
    ss.setStartAndGoalStates(start, goal);
    // until the first exact solution (a time limit would make the test depend on the machine's
    // speed and load), at most a minute: any path satisfies the objective, so RRT* stops there
    ss.setup();
    ss.getProblemDefinition()->getOptimizationObjective()->setCostThreshold(
        ob::Cost(std::numeric_limits<double>::infinity()));
    ASSERT_EQ(ss.solve(60.0), ob::PlannerStatus::EXACT_SOLUTION);
    const og::PathGeometric &path = ss.getSolutionPath();
    const auto si = ss.getSpaceInformation();
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
    {
        EXPECT_TRUE(si->checkMotion(path.getState(i), path.getState(i + 1))) << "edge " << i;
        EXPECT_LT(space->distance(path.getState(i), path.getState(i + 1)), space->noPathDistance()) << "edge " << i;
    }
}
