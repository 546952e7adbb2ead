// Independent checks of a CSC path, shared by the test suites. Everything here is computed from
// the path's public fields and sample(), with the formulas of docs/method.md written out again (acos, tan,
// r(psi) from the angle), not with the solver's internals.
#ifndef CSC3D_TESTS_PATH_PROPERTIES_H
#define CSC3D_TESTS_PATH_PROPERTIES_H

#include "csc3d/core/CSCPath.h"
#include "csc3d/core/RadiusModel.h"
#include "csc3d/core/Units.h"

#include <cmath>
#include <sstream>
#include <string>

namespace csc3d_test
{
    /** r(psi) of docs/method.md section 1, exactly as written there. */
    inline double specRadius(const csc3d::Vehicle &v, double psi)
    {
        const double s = std::sin(psi);
        return v.airspeed() * v.airspeed() /
               (v.gravity() * (-s + std::sqrt(v.loadFactor() * v.loadFactor() + s * s - 1.0)));
    }

    /** Radius the model prescribes for arc \e i lying in the plane with unit normal \e n. */
    inline double expectedRadius(const csc3d::RadiusModel &m, int i, const Eigen::Vector3d &n)
    {
        if (m.kind() == csc3d::RadiusModel::Kind::PlaneDependent)
        {
            // psi = angle between the normal and ez; atan2 keeps it accurate where acos(|u.ez|)
            // is not (near a horizontal plane acos turns a rounding error of 1e-16 into 1e-8)
            const double psi = std::atan2(std::hypot(n.x(), n.y()), std::abs(n.z()));
            return m.scale() * specRadius(m.vehicle(), psi);
        }
        const Eigen::Vector3d any = Eigen::Vector3d::UnitZ();
        return m.radius(i, any);  // fixed and given radii do not depend on the plane
    }

    /** Checks every property an ok path must have; returns "" when all hold, or what failed. */
    inline std::string checkPath(const csc3d::CSCPath &p, const csc3d::RadiusModel &model, double closureTol = 1e-6,
                                 int lengthSteps = 4000)
    {
        std::ostringstream why;
        why.precision(12);
        using csc3d::pi;
        if (!p.ok())
            return "not ok";
        const double L = p.length();
        if (!std::isfinite(L) || L < 0)
            why << "length " << L << "; ";
        // start
        const csc3d::PathPoint s0 = p.sample(0.0);
        if ((s0.position - p.start.position).norm() > 1e-9 * std::max(1.0, L))
            why << "does not start at p0; ";
        if ((s0.tangent - p.start.direction).norm() > 1e-9)
            why << "does not start along v1; ";
        // closure: ends at the goal with the goal direction
        const csc3d::PathPoint e = p.sample(L);
        const double endErr = (e.position - p.goal.position).norm();
        if (endErr > closureTol)
            why << "ends " << endErr << " m from the goal; ";
        const double dirErr = (e.tangent - p.goal.direction).norm();
        if (dirErr > closureTol)
            why << "ends with direction error " << dirErr << "; ";
        // each arc: in its plane, of the prescribed radius, turning the right way
        const csc3d::CircularArc *arcs[2] = {&p.arc1, &p.arc2};
        const Eigen::Vector3d tangentsIn[2] = {p.start.direction, p.direction};
        const Eigen::Vector3d tangentsOut[2] = {p.direction, p.goal.direction};
        const double thetas[2] = {p.theta1, p.theta2};
        const csc3d::ArcSense senses[2] = {csc3d::firstArcSense(p.variant), csc3d::secondArcSense(p.variant)};
        for (int i = 0; i < 2; ++i)
        {
            const csc3d::CircularArc &a = *arcs[i];
            const double theta = std::acos(std::max(-1.0, std::min(1.0, tangentsIn[i].dot(tangentsOut[i]))));
            if (std::abs(theta - thetas[i]) > 1e-6)
                why << "arc " << i + 1 << ": theta " << thetas[i] << " but acos(v.x) = " << theta << "; ";
            const double expectAngle = senses[i] == csc3d::ArcSense::Short ? theta : 2 * pi - theta;
            if (std::abs(a.angle - expectAngle) > 1e-6)
                why << "arc " << i + 1 << ": turns " << a.angle << " expected " << expectAngle << "; ";
            const Eigen::Vector3d n = a.normal();
            if (std::abs(n.norm() - 1.0) > 1e-9)
                why << "arc " << i + 1 << ": normal not unit; ";
            // the plane holds both tangents (where theta > 0 it is the plane of v and x)
            if (std::abs(n.dot(tangentsIn[i])) > 1e-9 || std::abs(n.dot(tangentsOut[i])) > 1e-7)
                why << "arc " << i + 1 << ": plane does not hold its tangents; ";
            const double rExpected = expectedRadius(model, i, n);
            if (std::abs(a.radius - rExpected) > 1e-7 * rExpected)
                why << "arc " << i + 1 << ": radius " << a.radius << " but its plane needs " << rExpected << "; ";
            // sampled points lie on the circle, in the plane
            for (int k = 0; k <= 16; ++k)
            {
                const csc3d::PathPoint q = a.at(a.length() * k / 16.0);
                const Eigen::Vector3d d = q.position - a.centre;
                if (std::abs(d.norm() - a.radius) > 1e-8 * std::max(1.0, a.radius) || std::abs(d.dot(n)) > 1e-8 * a.radius)
                {
                    why << "arc " << i + 1 << ": a point leaves its circle; ";
                    break;
                }
            }
        }
        // tangent and position continuity across both tangent points
        const auto b = p.pieceBoundaries();
        for (int j = 1; j <= 2; ++j)
        {
            const double eps = 1e-6;
            if (b[j] - eps < 0 || b[j] + eps > L)
                continue;
            const csc3d::PathPoint l = p.sample(b[j] - eps), r = p.sample(b[j] + eps);
            const double rmin = std::min(p.r1(), p.r2());
            if ((l.position - r.position).norm() > 2 * eps + 1e-9)
                why << "position jumps at tangent point " << j << "; ";
            if ((l.tangent - r.tangent).norm() > 2 * eps / rmin + 1e-9)
                why << "tangent jumps at tangent point " << j << "; ";
        }
        // the straight segment joins the two tangent points along x
        const Eigen::Vector3d P1 = p.tangentPoint1(), P2 = p.tangentPoint2();
        if ((P1 + p.straight * p.direction - P2).norm() > closureTol)
            why << "straight segment misses P2; ";
        if (!(p.straight > 0) && L > 0)  // only the empty path from a configuration to itself has S = 0
            why << "straight length not positive; ";
        // length: sum of parts, and sum of small steps
        const double parts = p.arc1.length() + p.straight + p.arc2.length();
        if (std::abs(parts - L) > 1e-9 * std::max(1.0, L))
            why << "length is not the sum of its parts; ";
        const int N = lengthSteps;
        double polyline = 0.0;
        Eigen::Vector3d prev = p.sample(0.0).position;
        for (int k = 1; k <= N; ++k)
        {
            const Eigen::Vector3d cur = p.sample(L * k / N).position;
            polyline += (cur - prev).norm();
            prev = cur;
        }
        // a chord of arc length h on radius r is shorter by about h^3 / (24 r^2)
        const double h = L / N, rmin = std::min(p.r1(), p.r2());
        const double chordDeficit = N * h * h * h / (24 * rmin * rmin) + 1e-9 * L;
        if (polyline > L + 1e-9 * L || polyline < L - 2 * chordDeficit - 1e-7 * L)
            why << "sampled length " << polyline << " differs from " << L << "; ";
        return why.str();
    }

    /** True when no field of the path is NaN. */
    inline bool noNaN(const csc3d::CSCPath &p)
    {
        auto f = [](const Eigen::Vector3d &v) { return !v.hasNaN(); };
        return f(p.arc1.centre) && f(p.arc1.radial) && f(p.arc1.startTangent) && f(p.arc2.centre) &&
               f(p.arc2.radial) && f(p.arc2.startTangent) && f(p.direction) && !std::isnan(p.straight) &&
               !std::isnan(p.theta1) && !std::isnan(p.theta2) && !std::isnan(p.arc1.radius) &&
               !std::isnan(p.arc2.radius) && !std::isnan(p.arc1.angle) && !std::isnan(p.arc2.angle) &&
               !std::isnan(p.length()) && !std::isnan(p.residual);
    }
}  // namespace csc3d_test

#endif
