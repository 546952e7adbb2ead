// CSCStateSpace in wind (setWind()): a zero wind is still air to the bit, the eight minimum-time
// level pairs of docs/wind.md, and for random pairs of every family in winds up to 0.6 va the
// ground path from one state's position to the other's with its direction, the lower bound, the
// maximum extent, interpolation along the ground path, and the settings refused.
#include "OmplTestUtil.h"
#include "TestSeed.h"
#include "WindReferenceCases.h"
#include "csc3d/core/PathFamily.h"
#include "csc3d/core/Wind.h"

#include <ompl/util/Exception.h>

#include <gtest/gtest.h>

using namespace csc3d_ompl_test;
using csc3d::DirectionKind;
using csc3d::PathFamily;
using csc3d::ompl::CSCConnection;

namespace
{
    /** A wind of \e fraction of the airspeed, in a random horizontal direction with a small
        vertical part. */
    Eigen::Vector3d randomWind(std::mt19937_64 &rng, double airspeed, double fraction)
    {
        std::uniform_real_distribution<double> angle(-csc3d::pi, csc3d::pi), up(-0.1, 0.1);
        const Eigen::Vector3d d = Eigen::Vector3d(std::cos(angle(rng)), std::sin(angle(rng)), up(rng)).normalized();
        return fraction * airspeed * d;
    }

    std::array<double, 5> values(const ob::State *s)
    {
        const auto *st = s->as<CSCStateSpace::StateType>();
        return {st->getX(), st->getY(), st->getZ(), st->getHeading(), st->getPitch()};
    }
}  // namespace

// setWind(0, va) changes nothing: distance, interpolation, the segment count, the lower bound and
// the extent equal a space never given a wind, bit for bit, in every family.
TEST(WindSpace, CalmWindIsStillAirToTheBit)
{
    for (PathFamily f : csc3d::allPathFamilies)
    {
        SCOPED_TRACE(csc3d::pathFamilyName(f));
        auto still = familySpace(f), calm = familySpace(f);
        calm->setWind(Eigen::Vector3d::Zero(), csc3d::Vehicle().airspeed());
        EXPECT_FALSE(calm->inWind());
        EXPECT_EQ(still->getMaximumExtent(), calm->getMaximumExtent());
        SampledStates s(still, 60);
        ob::ScopedState<CSCStateSpace> x(still), y(calm);
        for (std::size_t i = 0; i + 1 < s.states.size(); ++i)
        {
            const ob::State *a = s.states[i], *b = s.states[i + 1];
            EXPECT_EQ(still->distance(a, b), calm->distance(a, b)) << "pair " << i;
            EXPECT_EQ(still->distanceLowerBound(a, b), calm->distanceLowerBound(a, b)) << "pair " << i;
            EXPECT_EQ(still->validSegmentCount(a, b), calm->validSegmentCount(a, b)) << "pair " << i;
            still->interpolate(a, b, 0.37, x.get());
            calm->interpolate(a, b, 0.37, y.get());
            EXPECT_EQ(values(x.get()), values(y.get())) << "pair " << i;
        }
    }
}

// The eight level pairs of docs/wind.md, the directions air headings as in OMPL's
// TrochoidStateSpace: distance() is the air length (va times the flight time) to 0.1 %, in the
// CSC and the Dubins-airplane family and in the fixed-radius space at rh, and the ground path
// ends on the goal with its heading.
TEST(WindSpace, ReferenceLevelPairs)
{
    const csc3d::Vehicle v;
    std::vector<std::shared_ptr<CSCStateSpace>> spaces{familySpace(PathFamily::CSC),
                                                       familySpace(PathFamily::DubinsAirplane),
                                                       makeSpace(csc3d::RadiusModel::fixed(v.rh()))};
    for (auto &space : spaces)
    {
        space->setBounds(Eigen::Vector3d(-3000, -3000, -100), Eigen::Vector3d(3000, 3000, 100));
        space->setup();
        ob::ScopedState<CSCStateSpace> a(space), b(space);
        for (const csc3d_test::WindReferenceCase &c : csc3d_test::windReferenceCases())
        {
            SCOPED_TRACE(std::string(c.word) + " " + csc3d::pathFamilyName(space->getPathFamily()) + " " +
                         space->radiusModel().name());
            space->setWind(Eigen::Vector3d(c.wx, c.wy, 0.0), v.airspeed());
            setState(a.get(), 0, 0, 0, c.h0, 0);
            setState(b.get(), c.gx, c.gy, 0, c.h1, 0);
            const double d = space->distance(a.get(), b.get());
            EXPECT_NEAR(d, c.airLength, 1e-3 * c.airLength);
            EXPECT_LE(space->distanceLowerBound(a.get(), b.get()), d);
            const CSCConnection k = space->connect(a.get(), b.get());
            ASSERT_EQ(k.kind, CSCConnection::Kind::Path);
            EXPECT_LT((k.sample(d).position - b->getPosition()).norm(), 1e-6);
            EXPECT_LT((k.path.sample(d).tangent - b->direction()).norm(), 1e-9);
        }
    }
}

// Random pairs of every family in winds of 0.2 to 0.6 va, with air headings and with ground
// courses: the ground path starts at the first state and ends at the second, its direction there
// the second state's (the air heading, or the ground course), distance() is the air length and
// lies between the lower bound and the maximum extent, and interpolate() gives the ground point
// of the path at the same fraction of the flight time.
TEST(WindSpace, RandomPairsJoinTheStatesOverTheGround)
{
    std::mt19937_64 rng(csc3d_test::seedFor(3535));
    const double va = csc3d::Vehicle().airspeed();
    for (PathFamily f : csc3d::allPathFamilies)
        for (DirectionKind kind : {DirectionKind::AirHeading, DirectionKind::GroundCourse})
        {
            SCOPED_TRACE(std::string(csc3d::pathFamilyName(f)) + " " + csc3d::directionKindName(kind));
            auto space = familySpace(f);
            SampledStates s(space, 61);
            ob::ScopedState<CSCStateSpace> mid(space);
            int paths = 0;
            for (std::size_t i = 0; i + 1 < s.states.size(); ++i)
            {
                space->setWind(randomWind(rng, va, 0.2 + 0.2 * static_cast<double>(i % 3)), va, kind);
                const ob::State *a = s.states[i], *b = s.states[i + 1];
                const CSCConnection c = space->connect(a, b);
                const double d = space->distance(a, b);
                if (c.kind != CSCConnection::Kind::Path)
                {
                    EXPECT_EQ(d, space->noPathDistance()) << "pair " << i;
                    continue;
                }
                ++paths;
                const auto *sa = a->as<CSCStateSpace::StateType>(), *sb = b->as<CSCStateSpace::StateType>();
                EXPECT_EQ(d, c.path.length()) << "pair " << i;
                EXPECT_LE(d, space->getMaximumExtent()) << "pair " << i;
                EXPECT_LE(space->distanceLowerBound(a, b), d * (1.0 + 1e-12)) << "pair " << i;
                const double scale = std::max(1.0, d);
                EXPECT_LT((c.sample(0.0).position - sa->getPosition()).norm(), 1e-9 * scale) << "pair " << i;
                EXPECT_LT((c.sample(d).position - sb->getPosition()).norm(), 1e-6 * scale) << "pair " << i;
                const Eigen::Vector3d end = kind == DirectionKind::AirHeading ? c.path.sample(d).tangent
                                                                               : c.sample(d).tangent;
                EXPECT_LT((end - sb->direction()).norm(), 1e-6) << "pair " << i;
                space->interpolate(a, b, 0.6, mid.get());
                EXPECT_LT((mid->getPosition() - c.sample(0.6 * d).position).norm(), 1e-9 * scale) << "pair " << i;
            }
            EXPECT_GT(paths, 20);
        }
}

// A wind at or above the airspeed, a non-finite one, an airspeed that is not positive, or one
// that is not the plane-dependent model's vehicle's, is refused with an ompl::Exception.
TEST(WindSpace, WindsThatCannotBeFlownAreRefused)
{
    auto space = variableSpace();
    const double va = csc3d::Vehicle().airspeed();
    EXPECT_THROW(space->setWind(Eigen::Vector3d(va, 0, 0), va), ompl::Exception);
    EXPECT_THROW(space->setWind(Eigen::Vector3d(0, 0, std::nan("")), va), ompl::Exception);
    EXPECT_THROW(space->setWind(Eigen::Vector3d(1, 0, 0), 0.0), ompl::Exception);
    EXPECT_THROW(space->setWind(Eigen::Vector3d(1, 0, 0), va + 1.0), ompl::Exception);
    EXPECT_FALSE(space->inWind());
    EXPECT_NO_THROW(space->setWind(Eigen::Vector3d(0.6 * va, 0, 0), va));
    EXPECT_TRUE(space->inWind());
    // the fixed-radius space takes any airspeed above the wind
    auto fixed = fixedSpace();
    EXPECT_NO_THROW(fixed->setWind(Eigen::Vector3d(5, 0, 0), 20.0));
    EXPECT_EQ(fixed->getAirspeed(), 20.0);
}
