// The guidance law: from an offset onto a straight line and onto a circle of the tightest
// radius r(psi) of its plane, never beyond the load limit.
#include "csc3d/flight/Guidance.h"

#include "csc3d/core/ArcGeometry.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace csc3d;

namespace
{
    /** What a guided flight from an offset did: the cross-track error at each step. */
    struct Trace
    {
        std::vector<double> time, error, loadFactor, demanded;
    };

    /** Follows \e path from \e state for \e seconds at 50 Hz in \e wind. */
    Trace follow(const ReferencePath &path, const Vehicle &vehicle, FlightState state, double seconds,
                 const Eigen::Vector3d &wind = Eigen::Vector3d::Zero())
    {
        const PointMassModel model(vehicle);
        const PathFollower law(model);
        const double dt = 0.02;
        Trace t;
        double s = path.nearest(state.position, 0.0, 20.0);  // the start (a closed circle ends there too)
        for (double time = 0.0; time < seconds; time += dt)
        {
            s = path.nearest(state.position, s - 2.0, s + 2.0);
            const PathSample ref = path.at(s);
            const GuidanceCommand c = law.command(state, wind, ref);
            t.time.push_back(time);
            t.error.push_back((state.position - ref.position).norm());
            t.loadFactor.push_back(c.control.loadFactor);
            t.demanded.push_back(c.demandedLoadFactor);
            state = model.step(state, c.control, wind, dt);
        }
        return t;
    }

    /** The largest of \e v over times in [from, to). */
    double maxOver(const Trace &t, const std::vector<double> &v, double from, double to)
    {
        double m = 0.0;
        for (std::size_t i = 0; i < v.size(); ++i)
            if (t.time[i] >= from && t.time[i] < to)
                m = std::max(m, std::abs(v[i]));
        return m;
    }

    /** \e laps turns round a circle of radius \e r about \e centre in the plane of unit normal
        \e normal, as half-turn arcs. */
    ReferencePath circle(const Eigen::Vector3d &centre, const Eigen::Vector3d &normal, double r, int laps)
    {
        Eigen::Vector3d radial = normal.cross(Eigen::Vector3d::UnitZ());
        if (radial.norm() < 1e-9)
            radial = Eigen::Vector3d::UnitY();
        radial.normalize();
        CircularArc arc;
        arc.centre = centre;
        arc.radial = radial;
        arc.startTangent = normal.cross(radial).normalized();
        arc.radius = r;
        arc.angle = pi;
        ReferencePath path;
        for (int i = 0; i < 2 * laps; ++i)
        {
            path.appendArc(arc);
            arc.radial = -arc.radial;
            arc.startTangent = -arc.startTangent;
        }
        return path;
    }
}  // namespace

TEST(Guidance, ReferencePathNearestIsTheClosestPoint)
{
    const Vehicle v;
    const ReferencePath path = circle({0, 0, 100}, Eigen::Vector3d(0.3, 0.1, 1.0).normalized(), v.rh() * 2, 2);
    ASSERT_NEAR(path.length(), 2 * 2 * pi * 2 * v.rh(), 1e-9);
    // Points near the path: the nearest arc length found by brute force agrees.
    for (double s0 : {3.0, 50.0, 200.0, 390.0, 700.0})
    {
        const PathSample q = path.at(s0);
        const Eigen::Vector3d p = q.position + 4.0 * q.curvature.normalized() + Eigen::Vector3d(0.5, -1.0, 2.0);
        const double lo = s0 - 20.0, hi = s0 + 20.0;
        const double found = path.nearest(p, lo, hi);
        double best = lo, bestD = 1e300;
        for (double s = lo; s <= hi; s += 1e-3)
            if ((path.at(s).position - p).norm() < bestD)
            {
                bestD = (path.at(s).position - p).norm();
                best = s;
            }
        EXPECT_NEAR(found, best, 2e-3) << s0;
        EXPECT_LE((path.at(found).position - p).norm(), bestD + 1e-9);
    }
}

TEST(Guidance, ConvergesOntoAStraightLineFromAnOffset)
{
    const Vehicle v;
    ReferencePath line;
    line.appendLine({0, 0, 150}, Eigen::Vector3d(1, 0.2, 0.05).normalized(), 4000.0);
    for (const Eigen::Vector3d &wind : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(-4, 3, 0)})
    {
        FlightState s;
        s.position = {0.0, 40.0, 170.0};
        s.heading = 0.6;
        s.pitch = -0.1;
        const Trace t = follow(line, v, s, 120.0, wind);
        EXPECT_GT(t.error.front(), 40.0);
        EXPECT_LT(t.error.back(), 0.05) << "on the line after 2 minutes";
        EXPECT_LT(maxOver(t, t.error, 60.0, 120.0), 0.5);
        EXPECT_LE(maxOver(t, t.loadFactor, 0.0, 120.0), v.loadFactor());
        EXPECT_GT(maxOver(t, t.demanded, 0.0, 10.0), v.loadFactor()) << "the offset is large: the command saturates";
    }
}

TEST(Guidance, ConvergesOntoACircleOfTheTightestRadiusOfItsPlane)
{
    const Vehicle v;
    for (double psiDeg : {0.0, 30.0, 60.0})
    {
        const double psi = degToRad(psiDeg);
        const Eigen::Vector3d normal(std::sin(psi), 0.0, std::cos(psi));
        const double r = v.turnRadius(psi);
        const int laps = 4;
        const ReferencePath path = circle({0, 0, 400}, normal, r, laps);
        const PathSample start = path.at(0.0);
        FlightState s;
        s.position = start.position - 12.0 * start.curvature.normalized() + 8.0 * normal;  // outside and above
        s.heading = std::atan2(start.tangent.y(), start.tangent.x());
        s.pitch = std::asin(start.tangent.z());
        const double lap = 2 * pi * r / v.airspeed();
        const Trace t = follow(path, v, s, laps * lap - 1.0);
        EXPECT_GT(t.error.front(), 12.0);
        EXPECT_LT(maxOver(t, t.error, (laps - 1) * lap, laps * lap), 1.0) << psiDeg << ": on the circle by the last lap";
        EXPECT_LE(maxOver(t, t.loadFactor, 0.0, laps * lap), v.loadFactor()) << psiDeg;
        // The circle is the tightest of its plane: following it takes the whole load factor.
        EXPECT_GT(maxOver(t, t.demanded, (laps - 1) * lap, laps * lap), 0.98 * v.loadFactor()) << psiDeg;
    }
}

TEST(Guidance, ATighterCircleThanThePlaneAllowsCannotBeHeld)
{
    const Vehicle v;
    const double psi = degToRad(45.0);
    const Eigen::Vector3d normal(std::sin(psi), 0.0, std::cos(psi));
    const double r = 0.7 * v.turnRadius(psi);
    const ReferencePath path = circle({0, 0, 400}, normal, r, 3);
    const PathSample start = path.at(0.0);
    FlightState s;
    s.position = start.position;
    s.heading = std::atan2(start.tangent.y(), start.tangent.x());
    s.pitch = std::asin(start.tangent.z());
    const double lap = 2 * pi * r / v.airspeed();
    const Trace t = follow(path, v, s, 3 * lap);
    EXPECT_GT(maxOver(t, t.demanded, 0.0, 3 * lap), v.loadFactor() * 1.05);
    EXPECT_LE(maxOver(t, t.loadFactor, 0.0, 3 * lap), v.loadFactor());
    EXPECT_GT(maxOver(t, t.error, 0.0, 3 * lap), 5.0) << "the error grows beyond what the feasible circle shows";
}
