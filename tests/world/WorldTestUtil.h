// Helpers of the world tests: hand-made CSC paths and an independent brute-force checker.
#ifndef CSC3D_TESTS_WORLD_TEST_UTIL_H
#define CSC3D_TESTS_WORLD_TEST_UTIL_H

#include "csc3d/core/CSCPath.h"
#include "csc3d/core/Units.h"
#include "csc3d/world/World.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace csc3d_world_test
{

    inline Eigen::Vector3d unitOrthogonal(const Eigen::Vector3d &v, double angle)
    {
        // a unit vector orthogonal to v, rotated by angle about v
        Eigen::Vector3d a = std::abs(v.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
        Eigen::Vector3d e = (a - a.dot(v) * v).normalized();
        return Eigen::AngleAxisd(angle, v) * e;
    }

    inline Eigen::Vector3d direction(double heading, double pitch)
    {
        return {std::cos(pitch) * std::cos(heading), std::cos(pitch) * std::sin(heading), std::sin(pitch)};
    }

    /** An arc starting at \e p with tangent \e t (unit), radius \e r, angle \e angle, whose
        centre lies in direction \e towardCentre (unit, orthogonal to t). */
    inline csc3d::CircularArc makeArc(const Eigen::Vector3d &p, const Eigen::Vector3d &t, const Eigen::Vector3d &towardCentre,
                                      double r, double angle)
    {
        csc3d::CircularArc a;
        a.radial = -towardCentre;
        a.startTangent = t;
        a.radius = r;
        a.angle = angle;
        a.centre = p + r * towardCentre;
        return a;
    }

    /** Independent evaluation of an arc: rotate the radius vector about the normal. */
    inline Eigen::Vector3d arcAt(const csc3d::CircularArc &a, double phi)
    {
        const Eigen::Vector3d n = a.radial.cross(a.startTangent).normalized();
        return a.centre + Eigen::AngleAxisd(phi, n) * (a.radius * a.radial);
    }
    inline Eigen::Vector3d arcTangentAt(const csc3d::CircularArc &a, double phi)
    {
        const Eigen::Vector3d n = a.radial.cross(a.startTangent).normalized();
        return Eigen::AngleAxisd(phi, n) * a.startTangent;
    }

    /** A G1 arc-straight-arc path starting at p0 with direction v1 (unit). */
    inline csc3d::CSCPath makePath(const Eigen::Vector3d &p0, const Eigen::Vector3d &v1, const Eigen::Vector3d &toward1,
                                   double r1, double theta1, double straight, double roll2, double r2, double theta2)
    {
        csc3d::CSCPath path;
        path.status = csc3d::CSCStatus::Ok;
        path.arc1 = makeArc(p0, v1, toward1, r1, theta1);
        const Eigen::Vector3d e1 = arcAt(path.arc1, theta1);
        const Eigen::Vector3d x = arcTangentAt(path.arc1, theta1).normalized();
        path.direction = x;
        path.straight = straight;
        const Eigen::Vector3d p2 = e1 + straight * x;
        path.arc2 = makeArc(p2, x, unitOrthogonal(x, roll2), r2, theta2);
        path.start.position = p0;
        path.start.direction = v1;
        path.goal.position = arcAt(path.arc2, theta2);
        path.goal.direction = arcTangentAt(path.arc2, theta2).normalized();
        path.theta1 = theta1;
        path.theta2 = theta2;
        return path;
    }

    /** A random path from around \e centre: radii in [rMin, rMax], straight in [0, sMax]. */
    inline csc3d::CSCPath randomPath(std::mt19937_64 &rng, const Eigen::Vector3d &centre, double spread, double rMin,
                                     double rMax, double sMax, double maxPitch)
    {
        std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
        const Eigen::Vector3d p0 = centre + spread * Eigen::Vector3d(u(rng), u(rng), 0.3 * u(rng));
        const Eigen::Vector3d v1 = direction(csc3d::pi * u(rng), maxPitch * u(rng));
        const Eigen::Vector3d t1 = unitOrthogonal(v1, csc3d::pi * u(rng));
        const double r1 = rMin + (rMax - rMin) * unit(rng), r2 = rMin + (rMax - rMin) * unit(rng);
        // angles: mostly below pi, sometimes long way round, sometimes zero
        auto angle = [&]() {
            const double w = unit(rng);
            if (w < 0.05)
                return 0.0;
            if (w < 0.25)
                return csc3d::pi + csc3d::pi * unit(rng) * 0.999;
            return csc3d::pi * unit(rng);
        };
        const double th1 = angle(), th2 = angle();
        return makePath(p0, v1, t1, r1, th1, sMax * unit(rng), csc3d::pi * u(rng), r2, th2);
    }

    /** Total length of a hand-made path. */
    inline double pathLength(const csc3d::CSCPath &p)
    {
        return p.arc1.radius * p.arc1.angle + p.straight + p.arc2.radius * p.arc2.angle;
    }

    /** Independent evaluation of a hand-made path at arc length s. */
    inline Eigen::Vector3d pathAt(const csc3d::CSCPath &p, double s)
    {
        const double a1 = p.arc1.radius * p.arc1.angle;
        if (s <= a1)
            return p.arc1.radius > 0 ? arcAt(p.arc1, s / p.arc1.radius) : p.arc1.centre;
        const Eigen::Vector3d e1 = p.arc1.radius > 0 ? arcAt(p.arc1, p.arc1.angle) : p.arc1.centre;
        if (s <= a1 + p.straight)
            return e1 + (s - a1) * p.direction;
        const double s2 = s - a1 - p.straight;
        return p.arc2.radius > 0 ? arcAt(p.arc2, std::min(s2 / p.arc2.radius, p.arc2.angle)) : p.arc2.centre;
    }

    /** Adds \e n buildings b0, b1, ... near random points of a path of length \e L whose point at
        arc length s is at(s): a third of them within 15 m of its side, the others up to 200 m
        away, each 5 to 45 m in radius and as tall as its point within 30 m. */
    template <typename At>
    void addBuildingsNear(csc3d::World &w, std::mt19937_64 &rng, double L, const At &at, int n)
    {
        std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
        for (int i = 0; i < n; ++i)
        {
            const Eigen::Vector3d q = at(L * unit(rng));
            const double radius = 5 + 40 * unit(rng);
            const double ang = csc3d::pi * u(rng);
            w.addBuilding("b" + std::to_string(i),
                          q.head<2>() + (radius + (unit(rng) < 0.3 ? 15 * u(rng) : 200 * unit(rng))) *
                                            Eigen::Vector2d(std::cos(ang), std::sin(ang)),
                          radius * std::sqrt(2.0), std::max(1.0, q.z() + 30 * u(rng)));
        }
    }

    /** Point-in-cylinder, closed, grown by g in radius and height: written out afresh here. */
    inline bool insideCylinder(const csc3d::Obstacle &o, const Eigen::Vector3d &p, double g)
    {
        const double rho = std::hypot(p.x() - o.centre.x(), p.y() - o.centre.y());
        return rho <= o.radius + g && p.z() >= -g && p.z() <= o.height + g;
    }

    /** What is wrong with point p, by brute force over all obstacles, with the obstacles grown by
        g; a point counts as below the floor (outside the bounds) when it is more than \e slack
        beyond it (a negative slack: when it is within -slack of it). Empty when nothing. */
    inline std::string bruteWhat(const csc3d::World &w, const Eigen::Vector3d &p, double g, double slack)
    {
        const double floor = std::max(0.0, w.minAltitude());
        if (p.z() < floor - slack)
            return w.minAltitude() > 0 ? "min_altitude" : "ground";
        if (w.hasBounds())
            for (int k = 0; k < 3; ++k)
                if (p[k] < w.boundsMin()[k] - slack || p[k] > w.boundsMax()[k] + slack)
                    return "bounds";
        for (const csc3d::Obstacle &o : w.obstacles())
            if (insideCylinder(o, p, g))
                return o.name;
        return std::string();
    }

    /** Brute force along a hand-made path, one sample every \e step metres (and both ends). */
    struct BruteResult
    {
        bool valid{true};
        double first{std::numeric_limits<double>::infinity()};
        std::string what;
    };

    /** Brute force along any path of length \e L whose point at arc length s is at(s). */
    template <typename At>
    BruteResult bruteCheckAlong(const csc3d::World &w, double L, const At &at, double step, double g, double slack)
    {
        BruteResult r;
        const std::size_t n = static_cast<std::size_t>(std::ceil(L / step)) + 1;
        for (std::size_t i = 0; i <= n; ++i)
        {
            const double s = std::min(L, L * static_cast<double>(i) / static_cast<double>(n));
            const std::string what = bruteWhat(w, at(s), g, slack);
            if (!what.empty())
            {
                r.valid = false;
                r.first = s;
                r.what = what;
                return r;
            }
        }
        return r;
    }

    /** Brute force along a hand-made path. */
    inline BruteResult bruteCheck(const csc3d::World &w, const csc3d::CSCPath &path, double step, double g,
                                  double slack)
    {
        return bruteCheckAlong(w, pathLength(path), [&](double s) { return pathAt(path, s); }, step, g, slack);
    }
}  // namespace csc3d_world_test

#endif
