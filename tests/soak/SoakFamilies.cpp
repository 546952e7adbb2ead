// The checks of the soak on the flyable families.
#include "SoakFamilies.h"

#include "csc3d/core/DubinsAirplaneSolver.h"
#include "csc3d/core/Flyability.h"
#include "csc3d/core/PathFamily.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace csc3d_soak
{
    using csc3d::Configuration;
    using csc3d::DubinsAirplanePath;
    using csc3d::FlyablePath;
    using csc3d::PathPoint;

    namespace
    {
        /** Spacing of the flyability check's samples: coarse, for a million pairs. */
        constexpr double kSoakFlyabilitySpacing = 2.0;

        /** Why \e p, solved, is not a flyable path from \e a to \e b ("" when it is). */
        std::string checkFlyable(const csc3d::Vehicle &v, const Configuration &a, const Configuration &b,
                                 const FlyablePath &p)
        {
            const double L = p.length();
            if (!std::isfinite(L) || L < 0.0)
                return "length not finite";
            const PathPoint s = p.sample(0.0), e = p.sample(L);
            const double tol = 1e-6 * std::max(1.0, L);
            if ((s.position - a.position).norm() > tol || (e.position - b.position).norm() > tol)
                return "does not join the pair";
            if ((e.tangent - b.direction.normalized()).norm() > 1e-6 ||
                (s.tangent - a.direction.normalized()).norm() > 1e-6)
                return "does not keep the end directions";
            csc3d::FlyabilityOptions o;
            o.spacing = kSoakFlyabilitySpacing;
            const csc3d::FlyabilityReport f = csc3d::checkFlyability(v, p, o);
            return f.flyable() ? "" : std::string("not flyable: ") + csc3d::flyabilityViolationName(f.violation);
        }
    }  // namespace

    void soakFamilies(const SoakedPair &pair, const csc3d::SolverOptions &solver, Report &report)
    {
        const csc3d::RadiusModel &model = pair.model.model;
        if (pair.index % 4 != 2 || model.kind() != csc3d::RadiusModel::Kind::PlaneDependent)
            return;
        const csc3d::Vehicle &v = model.vehicle();
        const Configuration &a = pair.a, &b = pair.b;
        FlyablePath airplane, shortest;
        try
        {
            airplane = csc3d::solveFlyable(v, model, a, b, csc3d::PathFamily::DubinsAirplane);
            csc3d::FlyableOptions options;
            options.solver = solver;
            shortest = csc3d::solveFlyable(v, model, a, b, csc3d::PathFamily::ShortestFlyable, options);
        }
        catch (const std::invalid_argument &)
        {
            return;  // out of the range the solvers serve, as the solver's own checks find
        }
        ++report.familySolves;
        const std::string where = pair.describe();
        for (const FlyablePath *p : {&airplane, &shortest})
            if (p->ok())
            {
                const std::string why = checkFlyable(v, a, b, *p);
                if (!why.empty())
                    report.fail(std::string("family path: ") + csc3d::pathFamilyName(p->family) + " " + why, where);
            }
        if (airplane.ok() && !(shortest.ok() && shortest.length() <= airplane.length()))
            report.fail("shortest flyable path longer than the Dubins-airplane path", where);
        // the scan at the bound solveFlyable() used, where it is the default one
        const csc3d::PitchLimits limits = v.pitchLimits(csc3d::defaultMaxPitch);
        const bool level = a.direction.z() == 0.0 && b.direction.z() == 0.0;
        if (level && limits.symmetric() && limits.climb == csc3d::defaultMaxPitch)
        {
            csc3d::DubinsAirplaneOptions scan;
            scan.scanLevelEnds = true;
            const DubinsAirplanePath q = csc3d::solveDubinsAirplane(v, a, b, scan);
            ++report.levelScans;
            const DubinsAirplanePath &p = airplane.dubinsAirplane;
            if (q.ok() && !(p.ok() && p.length() <= q.length() * (1.0 + 1e-9) + 1e-9))
                report.fail("Dubins-airplane path of level ends longer than the scan's", where);
        }
    }
}  // namespace csc3d_soak
