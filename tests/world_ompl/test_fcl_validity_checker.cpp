// FCLValidityChecker in an OMPL space laid out like the CSC state space: position (R^3),
// heading (SO2), pitch (R).
#include "WorldTestUtil.h"
#include "csc3d/world_ompl/FCLValidityChecker.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>

#include <gtest/gtest.h>

namespace ob = ompl::base;
using namespace csc3d_world_test;

namespace
{
    ob::SpaceInformationPtr makeSpace()
    {
        auto position = std::make_shared<ob::RealVectorStateSpace>(3);
        ob::RealVectorBounds b(3);
        b.setLow(-1000);
        b.setHigh(1000);
        b.setLow(2, 0);
        b.setHigh(2, 500);
        position->setBounds(b);
        auto pitch = std::make_shared<ob::RealVectorStateSpace>(1);
        pitch->setBounds(-0.5, 0.5);
        auto space = std::make_shared<ob::CompoundStateSpace>();
        space->addSubspace(position, 1.0);
        space->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
        space->addSubspace(pitch, 1.0);
        return std::make_shared<ob::SpaceInformation>(space);
    }

    void set(ob::ScopedState<> &s, double x, double y, double z)
    {
        s[0] = x;
        s[1] = y;
        s[2] = z;
        s[3] = 0.0;
        s[4] = 0.0;
    }
}  // namespace

TEST(FCLValidityChecker, StatesClearanceAndPaths)
{
    auto world = std::make_shared<csc3d::World>();
    world->setMinAltitude(20);
    world->addBuilding("tower", {0, 0}, 40, 200, 2);
    const double r = 40 / std::sqrt(2.0) + 2;
    const ob::SpaceInformationPtr si = makeSpace();
    auto checker = std::make_shared<csc3d::ompl::FCLValidityChecker>(si, world);
    si->setStateValidityChecker(checker);
    si->setup();
    EXPECT_EQ(checker->getSpecs().clearanceComputationType, ob::StateValidityCheckerSpecs::EXACT);

    ob::ScopedState<> s(si);
    set(s, 100, 0, 50);
    EXPECT_TRUE(checker->isValid(s.get()));
    EXPECT_NEAR(checker->clearance(s.get()), std::min(100 - r, 30.0), 1e-9);
    double d = 0;
    EXPECT_TRUE(checker->isValid(s.get(), d));
    EXPECT_NEAR(d, 30.0, 1e-9);
    set(s, 300, 0, 250);
    EXPECT_NEAR(checker->clearance(s.get()), 230, 1e-9);  // the minimum altitude is nearest
    EXPECT_EQ(csc3d::ompl::FCLValidityChecker::position(s.get()), Eigen::Vector3d(300, 0, 250));
    set(s, 40, 0, 100);
    EXPECT_NEAR(checker->clearance(s.get()), 40 - r, 1e-9);  // the tower is nearest

    set(s, 10, 0, 50);  // inside the tower
    EXPECT_FALSE(checker->isValid(s.get()));
    EXPECT_LT(checker->clearance(s.get()), 0);
    set(s, 100, 0, 10);  // below the minimum altitude
    EXPECT_FALSE(checker->isValid(s.get()));
    set(s, 100, 0, 600);  // outside the state space's bounds
    EXPECT_FALSE(checker->isValid(s.get()));
    EXPECT_FALSE(si->isValid(s.get()));

    // the exact path check is the world's
    const csc3d::CSCPath through = makePath({-300, 0, 100}, {1, 0, 0}, {0, 1, 0}, 50, 0, 600, 0, 50, 0);
    const csc3d::PathCheckResult res = checker->checkPath(through);
    EXPECT_FALSE(res.valid);
    EXPECT_EQ(res.hit, csc3d::HitKind::Obstacle);
    EXPECT_EQ(world->hitName(res.hit, res.obstacle), "tower");
    EXPECT_NEAR(res.firstInvalidLength, 300 - r, 1e-9);
    const csc3d::CSCPath over = makePath({-300, 0, 250}, {1, 0, 0}, {0, 1, 0}, 50, 0, 600, 0, 50, 0);
    EXPECT_TRUE(checker->checkPath(over).valid);

    // usable through the base class pointer
    const csc3d::ompl::CSCPathValidityChecker *base = checker.get();
    EXPECT_FALSE(base->checkPath(through).valid);
    EXPECT_THROW(csc3d::ompl::FCLValidityChecker(si, nullptr), std::invalid_argument);
}
