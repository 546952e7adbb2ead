// CSCMotionValidator: along the CSC path (not the chord), exact bounds, checkPath() when the
// validity checker offers it, sampling resolution otherwise, lastValid, both directions.
#include "OmplTestUtil.h"

#include "csc3d/ompl/CSCPathValidityChecker.h"
#include "csc3d/ompl/Setup.h"

#include <gtest/gtest.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include <atomic>

using namespace csc3d_ompl_test;
using csc3d::ompl::CSCConnection;
using csc3d::ompl::CSCMotionValidator;
using csc3d::ompl::MotionDirections;

namespace
{
    // A wall: the slab 900 <= x <= 1100 is invalid below z = 1500.
    bool outsideWall(const Eigen::Vector3d &p)
    {
        return !(p.x() >= 900.0 && p.x() <= 1100.0 && p.z() <= 1500.0);
    }

    // A plain validity checker that counts its calls.
    class CountingChecker : public ob::StateValidityChecker
    {
    public:
        explicit CountingChecker(const ob::SpaceInformationPtr &si) : ob::StateValidityChecker(si) {}
        bool isValid(const ob::State *s) const override
        {
            ++calls;
            return outsideWall(s->as<CSCStateSpace::StateType>()->getPosition());
        }
        mutable std::atomic<int> calls{0};
    };

    // An exact checker: checkPath() walks the path finely; isValid() is the wall test. Counts both.
    class ExactChecker : public csc3d::ompl::CSCPathValidityChecker
    {
    public:
        explicit ExactChecker(const ob::SpaceInformationPtr &si) : csc3d::ompl::CSCPathValidityChecker(si) {}
        bool isValid(const ob::State *s) const override
        {
            ++stateCalls;
            return outsideWall(s->as<CSCStateSpace::StateType>()->getPosition());
        }
        csc3d::PathCheckResult checkPath(const csc3d::CSCPath &path) const override
        {
            ++pathCalls;
            csc3d::PathCheckResult r;
            const double L = path.length();
            const int n = 20000;
            for (int k = 0; k <= n; ++k)
            {
                const double s = L * k / n;
                if (!outsideWall(path.sample(s).position))
                {
                    r.valid = false;
                    r.firstInvalidLength = s;
                    r.piece = path.pieceAt(s);
                    r.hit = csc3d::HitKind::Obstacle;
                    r.obstacle = 0;
                    return r;
                }
            }
            return r;
        }
        mutable std::atomic<int> stateCalls{0};
        mutable std::atomic<int> pathCalls{0};
    };

    struct Fixture
    {
        std::shared_ptr<CSCStateSpace> space = variableSpace();
        ob::SpaceInformationPtr si = std::make_shared<ob::SpaceInformation>(space);
        std::shared_ptr<CSCMotionValidator> mv;
        explicit Fixture(bool exact)
        {
            if (exact)
                si->setStateValidityChecker(std::make_shared<ExactChecker>(si));
            else
                si->setStateValidityChecker(std::make_shared<CountingChecker>(si));
            mv = csc3d::ompl::installMotionValidator(si);
            si->setup();
        }
    };

    // A path that crosses the wall at mid height: from x = 300 to x = 1700, level at z = 500.
    void crossingPair(ob::State *a, ob::State *b)
    {
        setState(a, 300.0, 1000.0, 500.0, 0.0, 0.0);
        setState(b, 1700.0, 1000.0, 500.0, 0.0, 0.0);
    }
}  // namespace

TEST(CSCMotionValidator, RequiresACSCStateSpace)
{
    auto si = std::make_shared<ob::SpaceInformation>(std::make_shared<ob::RealVectorStateSpace>(3));
    EXPECT_THROW(CSCMotionValidator mv(si), ::ompl::Exception);
}

TEST(CSCMotionValidator, ChecksTheCurveNotTheChord)
{
    Fixture f(false);
    ob::ScopedState<CSCStateSpace> a(f.space), b(f.space);
    // Both states west of the wall, but the goal faces west so the path loops east into the wall:
    // the chord between them stays clear of the wall.
    setState(a.get(), 880.0, 1000.0, 500.0, 0.0, 0.0);
    setState(b.get(), 880.0, 1300.0, 500.0, 180.0, 0.0);
    const CSCConnection c = f.space->connect(a.get(), b.get());
    ASSERT_EQ(c.kind, CSCConnection::Kind::Path);
    double maxX = 0.0;
    for (int k = 0; k <= 1000; ++k)
        maxX = std::max(maxX, c.path.sample(c.path.length() * k / 1000.0).position.x());
    ASSERT_GT(maxX, 905.0) << "the test pair should loop into the wall";
    EXPECT_FALSE(f.si->checkMotion(a.get(), b.get()));
    // In an empty world the same motion is fine.
    f.si->setStateValidityChecker([](const ob::State *) { return true; });
    EXPECT_TRUE(f.si->checkMotion(a.get(), b.get()));
}

TEST(CSCMotionValidator, SamplesAtTheLongestValidSegmentResolution)
{
    Fixture f(false);
    auto *checker = static_cast<CountingChecker *>(f.si->getStateValidityChecker().get());
    ob::ScopedState<CSCStateSpace> a(f.space), b(f.space);
    setState(a.get(), 100.0, 100.0, 1700.0, 0.0, 0.0);  // above the wall
    setState(b.get(), 1800.0, 600.0, 1800.0, 30.0, 2.0);
    const double L = f.space->distance(a.get(), b.get());
    const double seg = f.space->getLongestValidSegmentLength();
    const int expected = static_cast<int>(std::ceil(L / seg));
    checker->calls = 0;
    EXPECT_TRUE(f.si->checkMotion(a.get(), b.get()));
    EXPECT_EQ(checker->calls.load(), expected);  // n - 1 interior samples and the end state
    // A finer fraction gives proportionally more samples.
    f.space->setLongestValidSegmentFraction(0.001);
    f.si->setup();
    checker->calls = 0;
    EXPECT_TRUE(f.si->checkMotion(a.get(), b.get()));
    EXPECT_EQ(checker->calls.load(), static_cast<int>(std::ceil(L / f.space->getLongestValidSegmentLength())));
}

TEST(CSCMotionValidator, UsesCheckPathWhenTheCheckerIsACSCPathValidityChecker)
{
    Fixture f(true);
    auto *checker = static_cast<ExactChecker *>(f.si->getStateValidityChecker().get());
    ob::ScopedState<CSCStateSpace> a(f.space), b(f.space);
    crossingPair(a.get(), b.get());
    checker->stateCalls = 0;
    checker->pathCalls = 0;
    EXPECT_FALSE(f.si->checkMotion(a.get(), b.get()));
    EXPECT_EQ(checker->pathCalls.load(), 1);
    EXPECT_EQ(checker->stateCalls.load(), 0);

    setState(b.get(), 800.0, 1600.0, 600.0, 90.0, 0.0);
    EXPECT_TRUE(f.si->checkMotion(a.get(), b.get()));
    EXPECT_EQ(checker->pathCalls.load(), 2);
}

TEST(CSCMotionValidator, LastValidIsAVerifiedPrefixBeforeTheObstacle)
{
    for (bool exact : {false, true})
    {
        Fixture f(exact);
        ob::ScopedState<CSCStateSpace> a(f.space), b(f.space), last(f.space);
        crossingPair(a.get(), b.get());
        std::pair<ob::State *, double> lv(last.get(), -1.0);
        EXPECT_FALSE(f.si->checkMotion(a.get(), b.get(), lv));
        ASSERT_GT(lv.second, 0.0) << "exact = " << exact;
        ASSERT_LT(lv.second, 1.0);
        // The reported state is on the path, before the wall, and its own path from a is the
        // prefix (so planners may keep a -> last as a valid motion).
        EXPECT_LT(last->getX(), 900.0);
        EXPECT_GT(last->getX(), 900.0 - 2.0 * f.space->getLongestValidSegmentLength());
        ob::ScopedState<CSCStateSpace> on(f.space);
        f.space->interpolate(a.get(), b.get(), lv.second, on.get());
        EXPECT_LT((on->getPosition() - last->getPosition()).norm(), 1e-6);
        EXPECT_TRUE(f.si->checkMotion(a.get(), last.get()));
        EXPECT_NEAR(f.space->distance(a.get(), last.get()), lv.second * f.space->distance(a.get(), b.get()), 1e-6);
        EXPECT_NEAR(f.mv->firstInvalidLength(a.get(), b.get()), 600.0, exact ? 0.2 : 1.0 + f.space->getLongestValidSegmentLength());
    }
}

TEST(CSCMotionValidator, RejectsPathsThatLeaveTheBounds)
{
    Fixture f(false);
    f.si->setStateValidityChecker([](const ob::State *) { return true; });
    ob::ScopedState<CSCStateSpace> a(f.space), b(f.space), last(f.space);
    // Near the east wall, heading east, the goal heads back west: the turn bulges out of x <= 2000.
    setState(a.get(), 1980.0, 500.0, 500.0, 0.0, 0.0);
    setState(b.get(), 1980.0, 900.0, 500.0, -180.0, 0.0);
    ASSERT_TRUE(f.space->satisfiesBounds(a.get()));
    ASSERT_TRUE(f.space->satisfiesBounds(b.get()));
    const CSCConnection c = f.space->connect(a.get(), b.get());
    ASSERT_EQ(c.kind, CSCConnection::Kind::Path);
    ASSERT_TRUE(std::isfinite(f.space->firstBoundsExit(c.path)));
    EXPECT_FALSE(f.si->checkMotion(a.get(), b.get()));
    std::pair<ob::State *, double> lv(last.get(), -1.0);
    EXPECT_FALSE(f.si->checkMotion(a.get(), b.get(), lv));
    EXPECT_GE(lv.second, 0.0);
    EXPECT_LT(lv.second * c.path.length(), f.space->firstBoundsExit(c.path));
    EXPECT_TRUE(f.space->satisfiesBounds(last.get()));
}

TEST(CSCMotionValidator, BothDirectionsNeedsTheReverseMotionToo)
{
    Fixture f(false);
    ob::ScopedState<CSCStateSpace> a(f.space), b(f.space);
    // West of the wall, flying north: forward is a gentle S-curve, the reverse motion (from b
    // back to a) must turn around, and its shortest turn loops east into the wall (b is 50 m
    // from the wall; the west loop is a little longer).
    setState(a.get(), 880.0, 400.0, 500.0, 90.0, 0.0);
    setState(b.get(), 850.0, 1400.0, 500.0, 90.0, 0.0);
    ASSERT_TRUE(f.si->checkMotion(a.get(), b.get()));
    const bool reverse = f.si->checkMotion(b.get(), a.get());
    f.mv->setDirections(MotionDirections::Both);
    EXPECT_EQ(f.si->checkMotion(a.get(), b.get()), reverse);
    EXPECT_FALSE(reverse) << "pick a pair whose reverse motion hits the wall";
}

TEST(CSCMotionValidator, RequiredDirectionsPerPlanner)
{
    EXPECT_EQ(csc3d::ompl::requiredMotionDirections("PRMstar"), MotionDirections::Both);
    EXPECT_EQ(csc3d::ompl::requiredMotionDirections("LazyPRMstar"), MotionDirections::Both);
    EXPECT_EQ(csc3d::ompl::requiredMotionDirections("PRM"), MotionDirections::Both);
    EXPECT_EQ(csc3d::ompl::requiredMotionDirections("BKPIECE1"), MotionDirections::Both);
    EXPECT_EQ(csc3d::ompl::requiredMotionDirections("SBL"), MotionDirections::Both);
    EXPECT_EQ(csc3d::ompl::requiredMotionDirections("BFMT"), MotionDirections::Both);
    EXPECT_EQ(csc3d::ompl::requiredMotionDirections("RRTConnect"), MotionDirections::Forward);
    EXPECT_EQ(csc3d::ompl::requiredMotionDirections("BITstar"), MotionDirections::Forward);
    EXPECT_EQ(csc3d::ompl::requiredMotionDirections("FMT"), MotionDirections::Forward);
    EXPECT_EQ(csc3d::ompl::requiredMotionDirections("SST"), MotionDirections::Forward);
}
