// Helpers of the mission tests: the independent brute-force check of a planned segment, and the
// continuity of a planned mission at its waypoints.
#ifndef CSC3D_TESTS_MISSION_TEST_UTIL_H
#define CSC3D_TESTS_MISSION_TEST_UTIL_H

#include "WorldTestUtil.h"  // tests/world: pathAt(), bruteCheck(), insideCylinder()

#include "csc3d/world/Mission.h"
#include "csc3d/mission/MissionPlanner.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

namespace csc3d_mission_test
{
    /** The test missions of tests/mission/data. */
    inline std::string dataFile(const std::string &name) { return std::string(CSC3D_MISSION_TEST_DATA) + "/" + name; }

    /** The shipped missions of demos/missions. */
    inline std::string shippedFile(const std::string &name) { return std::string(CSC3D_MISSIONS_DIR) + "/" + name; }

    /** Sample spacing of the brute force, metres. */
    constexpr double kBruteStep = 0.05;

    /** What the brute force finds wrong with \e path: every kBruteStep metres along it, evaluated
        independently of CSCPath::sample() (rotations of the arcs' radius vectors), a point inside
        an obstacle (the analytic point-in-cylinder test), below the floor or outside the bounds.
        Empty when it finds nothing. */
    inline std::string bruteProblem(const csc3d::World &world, const csc3d::CSCPath &path)
    {
        const csc3d_world_test::BruteResult b = csc3d_world_test::bruteCheck(world, path, kBruteStep, 0.0, 1e-7);
        if (b.valid)
            return std::string();
        std::ostringstream o;
        o << b.what << " at s = " << b.first;
        return o.str();
    }

    /** Checks every piece of every planned segment of \e report by brute force. */
    inline void expectBruteForceFree(const csc3d::World &world, const csc3d::MissionReport &report)
    {
        for (const csc3d::SegmentReport &s : report.segments)
            for (std::size_t k = 0; k < s.pieces.size(); ++k)
            {
                const std::string p = bruteProblem(world, s.pieces[k]);
                EXPECT_TRUE(p.empty()) << s.from << " -> " << s.to << " piece " << k + 1 << " ("
                                       << csc3d::methodName(s.method) << "): " << p;
            }
    }

    /** Checks that a planned mission is continuous in position and direction: each segment starts
        exactly at its waypoint, consecutive pieces meet, and the end of the last piece (evaluated
        independently) is the next waypoint, in position to 1e-6 m and direction to 1e-9. */
    inline void expectContinuous(const std::vector<csc3d::Waypoint> &waypoints, const csc3d::MissionReport &report)
    {
        ASSERT_EQ(report.segments.size() + 1, waypoints.size());
        for (std::size_t i = 0; i < report.segments.size(); ++i)
        {
            const csc3d::SegmentReport &s = report.segments[i];
            EXPECT_EQ(s.from, waypoints[i].name);
            EXPECT_EQ(s.to, waypoints[i + 1].name);
            if (!s.ok())
                continue;
            ASSERT_FALSE(s.pieces.empty());
            const csc3d::Configuration &a = waypoints[i].configuration, &b = waypoints[i + 1].configuration;
            EXPECT_EQ(s.pieces.front().start.position, a.position) << s.from;
            EXPECT_EQ(s.pieces.front().start.direction, a.direction) << s.from;
            EXPECT_EQ(s.pieces.back().goal.position, b.position) << s.to;
            EXPECT_EQ(s.pieces.back().goal.direction, b.direction) << s.to;
            double total = 0.0;
            for (std::size_t k = 0; k < s.pieces.size(); ++k)
            {
                const csc3d::CSCPath &p = s.pieces[k];
                ASSERT_TRUE(p.ok()) << s.from << " -> " << s.to << " piece " << k + 1;
                total += p.length();
                // The piece starts at its start configuration (position and tangent) ...
                EXPECT_LT((csc3d_world_test::arcAt(p.arc1, 0.0) - p.start.position).norm(), 1e-6);
                EXPECT_LT((csc3d_world_test::arcTangentAt(p.arc1, 0.0) - p.start.direction).norm(), 1e-9);
                // ... and ends at its goal configuration, evaluated independently.
                const double L = csc3d_world_test::pathLength(p);
                EXPECT_NEAR(L, p.length(), 1e-9 * std::max(1.0, L));
                EXPECT_LT((csc3d_world_test::pathAt(p, L) - p.goal.position).norm(), 1e-6)
                    << s.from << " -> " << s.to << " piece " << k + 1;
                EXPECT_LT((csc3d_world_test::arcTangentAt(p.arc2, p.arc2.angle) - p.goal.direction).norm(), 1e-9)
                    << s.from << " -> " << s.to << " piece " << k + 1;
                // G1 inside the piece: the straight segment is tangent to both arcs.
                EXPECT_LT((csc3d_world_test::arcTangentAt(p.arc1, p.arc1.angle) - p.direction).norm(), 1e-9);
                EXPECT_LT((p.arc2.startTangent - p.direction).norm(), 1e-9);
                if (k + 1 < s.pieces.size())
                {
                    EXPECT_EQ(p.goal.position, s.pieces[k + 1].start.position);
                    EXPECT_EQ(p.goal.direction, s.pieces[k + 1].start.direction);
                }
            }
            EXPECT_NEAR(total, s.length, 1e-9 * std::max(1.0, total));
        }
    }
}  // namespace csc3d_mission_test

#endif
