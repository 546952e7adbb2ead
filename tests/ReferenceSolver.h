// An independent root finder for the CSC equation X(x) = S x, used to check that the library's
// solver finds every variant's shortest root. It shares no code with src/core/CSCSolver.cpp: X(x) is
// written with docs/method.md section 3's formulas as printed (acos, tan, r(psi) from the angle), and the
// root search is a Gauss-Newton iteration with a finite-difference Jacobian started from many
// directions spread over the sphere.
#ifndef CSC3D_TESTS_REFERENCE_SOLVER_H
#define CSC3D_TESTS_REFERENCE_SOLVER_H

#include "PathProperties.h"
#include "csc3d/core/CSCPath.h"
#include "csc3d/core/Configuration.h"
#include "csc3d/core/RadiusModel.h"
#include "csc3d/core/Units.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <vector>

namespace csc3d_test
{
    struct SpecEval
    {
        Eigen::Vector3d X;
        double length;  // a1 + S + a2 with S = X . x
    };

    inline double specArcRadius(const csc3d::RadiusModel &m, int i, const Eigen::Vector3d &x, const Eigen::Vector3d &v)
    {
        const Eigen::Vector3d U = x.cross(v);
        if (U.norm() < 1e-14)
            return expectedRadius(m, i, Eigen::Vector3d::UnitZ());
        return expectedRadius(m, i, U.normalized());
    }

    inline SpecEval specX(const csc3d::RadiusModel &m, const csc3d::Configuration &a, const csc3d::Configuration &b,
                          csc3d::CSCVariant variant, Eigen::Vector3d x)
    {
        using csc3d::pi;
        x.normalize();
        const double s1 = static_cast<double>(csc3d::firstArcSense(variant));
        const double s2 = static_cast<double>(csc3d::secondArcSense(variant));
        const Eigen::Vector3d &v1 = a.direction, &v2 = b.direction;
        const double th1 = std::acos(std::max(-1.0, std::min(1.0, v1.dot(x))));
        const double th2 = std::acos(std::max(-1.0, std::min(1.0, v2.dot(x))));
        const double r1 = specArcRadius(m, 0, x, v1), r2 = specArcRadius(m, 1, x, v2);
        SpecEval e;
        e.X = (b.position - a.position) - s1 * r1 * std::tan(th1 / 2) * (x + v1) - s2 * r2 * std::tan(th2 / 2) * (x + v2);
        const double S = e.X.dot(x);
        e.length = r1 * (s1 > 0 ? th1 : 2 * pi - th1) + S + r2 * (s2 > 0 ? th2 : 2 * pi - th2);
        return e;
    }

    /** One root of a variant: its length and the direction x of its straight segment. */
    struct ReferenceRoot
    {
        double length;
        Eigen::Vector3d x;
    };

    /** All the roots of one variant that a many-start search finds (S > 0, closure below 1e-8
        of the separation), one per start that converges (a root may repeat). */
    inline std::vector<ReferenceRoot> referenceRootsWithDirections(const csc3d::RadiusModel &m,
                                                                    const csc3d::Configuration &a,
                                                                    const csc3d::Configuration &b,
                                                                    csc3d::CSCVariant variant, int nStarts = 96)
    {
        std::vector<ReferenceRoot> roots;
        using csc3d::pi;
        const double golden = pi * (3.0 - std::sqrt(5.0));
        const double scale = std::max(1.0, (b.position - a.position).norm());
        for (int i = 0; i < nStarts; ++i)
        {
            const double z = 1.0 - (2.0 * i + 1.0) / nStarts;
            const double rr = std::sqrt(1.0 - z * z);
            Eigen::Vector3d x(rr * std::cos(golden * i), rr * std::sin(golden * i), z);
            Eigen::Vector3d q = x * scale;
            bool converged = false;
            for (int it = 0; it < 60; ++it)
            {
                const Eigen::Vector3d H = q - specX(m, a, b, variant, q).X;
                if (!H.allFinite())
                    break;
                if (H.norm() < 1e-10 * scale)
                {
                    converged = true;
                    break;
                }
                Eigen::Matrix3d J;
                for (int k = 0; k < 3; ++k)
                {
                    const double h = 1e-6 * q.norm();
                    Eigen::Vector3d qp = q, qm = q;
                    qp[k] += h;
                    qm[k] -= h;
                    J.col(k) = ((qp - specX(m, a, b, variant, qp).X) - (qm - specX(m, a, b, variant, qm).X)) / (2 * h);
                }
                Eigen::Vector3d step = J.colPivHouseholderQr().solve(-H);
                if (!step.allFinite())
                    break;
                // keep steps modest so that the search does not leap between basins
                const double maxStep = 0.3 * q.norm();
                if (step.norm() > maxStep)
                    step *= maxStep / step.norm();
                q += step;
                if (q.norm() < 1e-9 * scale)
                    break;
            }
            if (!converged)
                continue;
            const SpecEval e = specX(m, a, b, variant, q);
            const Eigen::Vector3d xn = q.normalized();
            const double S = e.X.dot(xn);
            if (S > 1e-6 * scale && (e.X - S * xn).norm() < 1e-8 * scale && std::isfinite(e.length))
                roots.push_back({e.length, xn});
        }
        return roots;
    }

    /** The lengths of referenceRootsWithDirections(). */
    inline std::vector<double> referenceRoots(const csc3d::RadiusModel &m, const csc3d::Configuration &a,
                                              const csc3d::Configuration &b, csc3d::CSCVariant variant,
                                              int nStarts = 96)
    {
        std::vector<double> lengths;
        for (const ReferenceRoot &r : referenceRootsWithDirections(m, a, b, variant, nStarts))
            lengths.push_back(r.length);
        return lengths;
    }
}  // namespace csc3d_test

#endif
