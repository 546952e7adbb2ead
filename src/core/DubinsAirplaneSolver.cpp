// The construction of docs/dubins-airplane.md: the plan view in DubinsPlanView.h, the height
// balance, root search and building in DubinsAirplaneBuild.h, the climb on the straight and the
// steep cases in DubinsAirplaneSteep.h, the cases in order here. Every search is a bounded scan
// followed by a bounded bisection, so nothing here loops without bound; a root is accepted only
// when the function is small there (a sign change across a jump of a Dubins length is not a
// root), and a path only when sampling its end closes on the goal.
#include "csc3d/core/DubinsAirplaneSolver.h"

#include "DubinsAirplaneBuild.h"
#include "DubinsAirplaneLevel.h"
#include "DubinsAirplaneSteep.h"
#include "DubinsPlanView.h"
#include "csc3d/core/ArcGeometry.h"
#include "csc3d/core/Bounds.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

namespace csc3d
{
    double transitionRadius(const Vehicle &vehicle, double fromPitch, double toPitch)
    {
        if (toPitch > fromPitch)
        {
            // Pull-up: the principal normal is (-sin g h, cos g), its elevation component
            // cos g is largest at the pitch closest to level.
            const double nearest = (fromPitch <= 0.0 && toPitch >= 0.0)
                                       ? 0.0
                                       : std::min(std::abs(fromPitch), std::abs(toPitch));
            return vehicle.turnRadiusFromSinPsi(levelCos(nearest));
        }
        // Push-over: the principal normal points below the horizontal.
        return vehicle.turnRadiusFromSinPsi(0.0);
    }

    DubinsAirplanePath solveDubinsAirplane(const Vehicle &vehicle, const Configuration &start,
                                           const Configuration &goal, const DubinsAirplaneOptions &options)
    {
        checkPairInRange(start, goal, "solveDubinsAirplane");
        DubinsAirplanePath out;
        out.start = start;
        out.goal = goal;
        out.horizontalRadius = vehicle.rh();
        const double gmax = options.maxPitch;
        const double n1 = start.direction.norm(), n2 = goal.direction.norm();
        if (!(std::isfinite(gmax) && gmax > 0.0 && gmax < halfPi) || !start.position.allFinite() ||
            !goal.position.allFinite() || !start.direction.allFinite() || !goal.direction.allFinite() ||
            !(n1 > 0.0) || !(n2 > 0.0) || !std::isfinite(n1) || !std::isfinite(n2))
        {
            out.status = DubinsAirplaneStatus::InvalidInput;
            return out;
        }
        // The path keeps the configurations as given (as a CSCPath does): the construction works
        // on unit copies of their directions.
        const Eigen::Vector3d v1 = start.direction / n1, v2 = goal.direction / n2;
        // a level direction's pitch without the call
        auto pitchOf = [](double z) { return z == 0.0 ? 0.0 : std::asin(std::clamp(z, -1.0, 1.0)); };
        const double g1 = pitchOf(v1.z()), g2 = pitchOf(v2.z());
        if (std::abs(g1) > gmax + 1e-12 || std::abs(g2) > gmax + 1e-12)
        {
            out.status = DubinsAirplaneStatus::EndPitchBeyondBound;
            return out;
        }
        Problem pb{vehicle,
                   out.start.position,
                   out.goal.position,
                   fastAtan2(v1.y(), v1.x()),
                   std::clamp(g1, -gmax, gmax),
                   fastAtan2(v2.y(), v2.x()),
                   std::clamp(g2, -gmax, gmax),
                   gmax,
                   vehicle.rh(),
                   std::clamp(options.scanPoints, 8, 100000)};
        // (cos chi, sin chi) is the unit horizontal part of the direction (not vertical: its
        // pitch is within gmax < pi / 2)
        const Eigen::Vector2d u1 = v1.head<2>().normalized(), u2 = v2.head<2>().normalized();
        pb.h1 = Eigen::Vector3d(u1.x(), u1.y(), 0.0);
        pb.h2 = Eigen::Vector3d(u2.x(), u2.y(), 0.0);
        pb.head1 = headingOf(pb.chi1, u1);
        pb.head2 = headingOf(pb.chi2, u2);
        const SinCos e1 = sinCosOf(pb.g1), e2 = sinCosOf(pb.g2);
        pb.sinG1 = e1.sin;
        pb.cosG1 = e1.cos;
        pb.sinG2 = e2.sin;
        pb.cosG2 = e2.cos;
        const double scale = std::max(1.0, (pb.pf - pb.p0).norm());

        DubinsAirplanePath best;
        bool steep = true;
        if (pb.g1 == 0.0 && pb.g2 == 0.0 && !options.scanLevelEnds)
            steep = levelLowCase(pb, scale, best);
        else
            scannedLowCase(pb, scale, best);
        // Medium and high: too steep for a word at gamma_max.
        if (steep)
        {
            keep(best, steepCase(pb, 1));
            keep(best, steepCase(pb, -1));
        }

        if (!best.ok())
        {
            out.status = DubinsAirplaneStatus::NoPathWithinPitch;
            return out;
        }
        best.start = start;
        best.goal = goal;
        return best;
    }

    DubinsAirplanePath solveDubinsAirplane(const Vehicle &vehicle, const Configuration &start,
                                           const Configuration &goal, double maxPitch)
    {
        DubinsAirplaneOptions o;
        o.maxPitch = maxPitch;
        return solveDubinsAirplane(vehicle, start, goal, o);
    }

    DubinsAirplanePath solveDubinsAirplane(const Vehicle &vehicle, const Configuration &start,
                                           const Configuration &goal, const PitchLimits &limits)
    {
        if (limits.symmetric())
            return solveDubinsAirplane(vehicle, start, goal, limits.climb);
        const bool climbing = goal.position.z() >= start.position.z();
        DubinsAirplanePath p = solveDubinsAirplane(vehicle, start, goal, climbing ? limits.climb : limits.descent);
        if (p.ok())
        {
            const auto [lo, hi] = pitchRange(p);
            if (hi > limits.climb + kPitchTolerance || -lo > limits.descent + kPitchTolerance)
                p.status = DubinsAirplaneStatus::NoPathWithinPitch;
        }
        return p;
    }
}  // namespace csc3d
