// Helpers of the mission tests: the independent brute-force check of a planned segment, and the
// continuity of a planned mission at its waypoints.
#ifndef CSC3D_TESTS_MISSION_TEST_UTIL_H
#define CSC3D_TESTS_MISSION_TEST_UTIL_H

#include "WorldTestUtil.h"  // tests/world: pathAt(), bruteCheck(), insideCylinder()

#include "csc3d/mission/Mission.h"
#include "csc3d/mission/MissionPlanner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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

    /** Position and tangent of the Dubins-airplane piece \e q after arc length \e s, written out
        afresh here from its fields (not DubinsAirplanePiece::at()): a straight line at the
        heading and pitch; a helix about a vertical axis (horizontal radius R, turned s cos(gamma)
        / R); an arc of the vertical plane of the heading whose pitch changes by s / radius. */
    inline csc3d::PathPoint airplanePieceAt(const csc3d::DubinsAirplanePiece &q, double s)
    {
        const double h0 = q.heading, g0 = q.startPitch;
        csc3d::PathPoint p;
        switch (q.kind)
        {
            case csc3d::DubinsPieceKind::Straight:
                p.tangent = Eigen::Vector3d(std::cos(g0) * std::cos(h0), std::cos(g0) * std::sin(h0), std::sin(g0));
                p.position = q.start + s * p.tangent;
                break;
            case csc3d::DubinsPieceKind::Helix:
            {
                const double sg = q.sense, R = q.radius;
                const double h = h0 + sg * s * std::cos(g0) / R;
                const Eigen::Vector3d centre = q.start + sg * R * Eigen::Vector3d(-std::sin(h0), std::cos(h0), 0.0);
                p.position = centre + sg * R * Eigen::Vector3d(std::sin(h), -std::cos(h), 0.0);
                p.position.z() = q.start.z() + s * std::sin(g0);
                p.tangent = Eigen::Vector3d(std::cos(g0) * std::cos(h), std::cos(g0) * std::sin(h), std::sin(g0));
                break;
            }
            case csc3d::DubinsPieceKind::Transition:
            {
                const double sg = q.sense, rho = q.radius;
                const double g = g0 + sg * s / rho;
                const double d = sg * rho * (std::sin(g) - std::sin(g0));
                const double z = -sg * rho * (std::cos(g) - std::cos(g0));
                p.position = q.start + Eigen::Vector3d(d * std::cos(h0), d * std::sin(h0), z);
                p.tangent = Eigen::Vector3d(std::cos(g) * std::cos(h0), std::cos(g) * std::sin(h0), std::sin(g));
                break;
            }
        }
        return p;
    }

    /** Position and tangent of the Dubins-airplane path \e path at arc length \e s, from
        airplanePieceAt() (clamped to the path). */
    inline csc3d::PathPoint airplaneAt(const csc3d::DubinsAirplanePath &path, double s)
    {
        for (std::size_t k = 0; k < path.pieces.size(); ++k)
        {
            const csc3d::DubinsAirplanePiece &q = path.pieces[k];
            if (s <= q.length || k + 1 == path.pieces.size())
                return airplanePieceAt(q, std::clamp(s, 0.0, q.length));
            s -= q.length;
        }
        return {path.start.position, path.start.direction};
    }

    /** What the brute force finds wrong with \e path: every kBruteStep metres along it, evaluated
        independently of the library's sampling (rotations of the arcs' radius vectors for a CSC
        path, airplaneAt() for a Dubins-airplane path), a point inside an obstacle (the analytic
        point-in-cylinder test), below the floor or outside the bounds. Empty when it finds
        nothing. */
    inline std::string bruteProblem(const csc3d::World &world, const csc3d::FlyablePath &path)
    {
        const csc3d_world_test::BruteResult b =
            path.family == csc3d::PathFamily::DubinsAirplane
                ? csc3d_world_test::bruteCheckAlong(
                      world, path.length(),
                      [&path](double s) { return airplaneAt(path.dubinsAirplane, s).position; }, kBruteStep, 0.0, 1e-7)
                : csc3d_world_test::bruteCheck(world, path.csc, kBruteStep, 0.0, 1e-7);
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

    /** Checks one CSC piece \e p independently: it starts at its start configuration, ends at its
        goal one, and is tangent-continuous inside (the straight segment tangent to both arcs). */
    inline void expectCscPiece(const csc3d::CSCPath &p, const std::string &label)
    {
        EXPECT_LT((csc3d_world_test::arcAt(p.arc1, 0.0) - p.start.position).norm(), 1e-6) << label;
        EXPECT_LT((csc3d_world_test::arcTangentAt(p.arc1, 0.0) - p.start.direction).norm(), 1e-9) << label;
        const double L = csc3d_world_test::pathLength(p);
        EXPECT_NEAR(L, p.length(), 1e-9 * std::max(1.0, L)) << label;
        EXPECT_LT((csc3d_world_test::pathAt(p, L) - p.goal.position).norm(), 1e-6) << label;
        EXPECT_LT((csc3d_world_test::arcTangentAt(p.arc2, p.arc2.angle) - p.goal.direction).norm(), 1e-9) << label;
        EXPECT_LT((csc3d_world_test::arcTangentAt(p.arc1, p.arc1.angle) - p.direction).norm(), 1e-9) << label;
        EXPECT_LT((p.arc2.startTangent - p.direction).norm(), 1e-9) << label;
    }

    /** Checks one Dubins-airplane piece \e p independently (airplanePieceAt()): its first piece
        starts at its start configuration, each piece ends where the next starts in position and
        tangent, and the last ends at its goal configuration. */
    inline void expectAirplanePiece(const csc3d::DubinsAirplanePath &p, const std::string &label)
    {
        ASSERT_FALSE(p.pieces.empty()) << label;
        const csc3d::PathPoint first = airplanePieceAt(p.pieces.front(), 0.0);
        // The construction closes to 1e-6 max(1, L) m and 1e-8 in direction (docs/dubins-airplane.md).
        const double closure = 1e-6 * std::max(1.0, p.length());
        EXPECT_LT((first.position - p.start.position).norm(), 1e-9 * std::max(1.0, p.length())) << label;
        EXPECT_LT((first.tangent - p.start.direction).norm(), 1e-9) << label;
        double total = 0.0;
        for (std::size_t k = 0; k < p.pieces.size(); ++k)
        {
            const csc3d::PathPoint end = airplanePieceAt(p.pieces[k], p.pieces[k].length);
            total += p.pieces[k].length;
            if (k + 1 < p.pieces.size())
            {
                const csc3d::PathPoint next = airplanePieceAt(p.pieces[k + 1], 0.0);
                EXPECT_LT((end.position - next.position).norm(), 1e-6) << label << " join " << k + 1;
                EXPECT_LT((end.tangent - next.tangent).norm(), 1e-8) << label << " join " << k + 1;
            }
            else
            {
                EXPECT_LT((end.position - p.goal.position).norm(), closure) << label;
                EXPECT_LT((end.tangent - p.goal.direction).norm(), 1e-8) << label;
            }
        }
        EXPECT_NEAR(total, p.length(), 1e-9 * std::max(1.0, total)) << label;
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
            EXPECT_EQ(s.pieces.front().start().position, a.position) << s.from;
            EXPECT_EQ(s.pieces.front().start().direction, a.direction) << s.from;
            EXPECT_EQ(s.pieces.back().goal().position, b.position) << s.to;
            EXPECT_EQ(s.pieces.back().goal().direction, b.direction) << s.to;
            double total = 0.0;
            for (std::size_t k = 0; k < s.pieces.size(); ++k)
            {
                const csc3d::FlyablePath &p = s.pieces[k];
                const std::string label = s.from + " -> " + s.to + " piece " + std::to_string(k + 1);
                ASSERT_TRUE(p.ok()) << label;
                total += p.length();
                if (p.family == csc3d::PathFamily::DubinsAirplane)
                    expectAirplanePiece(p.dubinsAirplane, label);
                else
                    expectCscPiece(p.csc, label);
                if (k + 1 < s.pieces.size())
                {
                    EXPECT_EQ(p.goal().position, s.pieces[k + 1].start().position) << label;
                    EXPECT_EQ(p.goal().direction, s.pieces[k + 1].start().direction) << label;
                }
            }
            EXPECT_NEAR(total, s.length, 1e-9 * std::max(1.0, total));
        }
    }
}  // namespace csc3d_mission_test

#endif
