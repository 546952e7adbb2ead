// Internal to CSCSolver.cpp, which includes it once: the starts of Newton's method: the seeds next to a half turn, the lattice over the sphere and the screened starts from it (docs/method.md section 5).
// Its functions keep internal linkage (an unnamed namespace), so that the compiler treats them as
// it did when they were one file with the solver; nothing else may include it.
#ifndef CSC3D_SRC_CORE_CSC_STARTS_H
#define CSC3D_SRC_CORE_CSC_STARTS_H

#include "CSCLengthBounds.h"
#include "CSCNewton.h"
#include "csc3d/core/CSCSolver.h"

namespace csc3d
{
    namespace
    {
        constexpr double kSeedScales[3] = {1.0, 0.3, 3.0};

        /** Starting directions (up to three; returns how many) for the roots that lie near a half turn of arc \e i (x close to
            -v_i), where X(x) swings quickly and the root's basin is narrow. There the chord of
            arc i tends to 2 s_i r_i e with e the unit perpendicular part of x, so X_perp = m -
            2 s_i r_i e with m the part of D - (other chord) perpendicular to v_i; a root needs
            X_perp = S eps e with eps > 0 small, which fixes e = +-unit(m) and eps. */
        int halfTurnSeeds(const Problem &pb, int i, bool wellSeparated, Eigen::Vector3d *out)
        {
            const Eigen::Vector3d &vi = i == 0 ? pb.v1 : pb.v2;
            const Eigen::Vector3d &vo = i == 0 ? pb.v2 : pb.v1;
            const double si = i == 0 ? pb.s1 : pb.s2, so = i == 0 ? pb.s2 : pb.s1;
            const Eigen::Vector3d x = -vi;
            ArcTerm other;
            evaluateArc(*pb.model, 1 - i, vo, x, other);
            if (!std::isfinite(other.t))
                return 0;
            const Eigen::Vector3d rest = pb.D - so * other.r * (other.sn * vo + (1.0 - other.c) * other.e);
            const Eigen::Vector3d m = rest - rest.dot(vi) * vi;
            const double mn = m.norm();
            const double S = std::max(1.0, std::abs(rest.dot(vi)));
            if (!(mn > 0.0))
                return 0;
            const Eigen::Vector3d e = si * m / mn;
            const double ri = pb.model->radius(i, vi.cross(e).normalized());
            // short arc: |m| = 2 r + S eps; long arc: |m| = 2 r - S eps
            const double eps = (si > 0 ? mn - 2.0 * ri : 2.0 * ri - mn) / S;
            // eps well below zero: this sense of the arc has no root next to the half turn (a
            // first-order argument, trusted only where the straight segment is long)
            if (wellSeparated && eps < -0.05)
                return 0;
            // the estimate is first-order: a few distances around it, each once (where eps is
            // large or tiny the scaled distances clamp to the same one, whose run would repeat)
            std::array<double, 3> distances{};
            int n = 0;
            for (int k = 0; k < 3; ++k)
            {
                const double t = std::max(1e-6, std::min(0.5, kSeedScales[k] * std::abs(eps)));
                if (std::find(distances.begin(), distances.begin() + n, t) != distances.begin() + n)
                    continue;
                distances[n] = t;
                out[n++] = (x + t * e).normalized();
            }
            return n;
        }

        /** Deterministic directions spread over the sphere (a Fibonacci lattice). */
        constexpr int kSphereStarts = 64;
        const std::array<Eigen::Vector3d, kSphereStarts> &sphereDirections()
        {
            static const std::array<Eigen::Vector3d, kSphereStarts> dirs = [] {
                std::array<Eigen::Vector3d, kSphereStarts> d;
                const double golden = pi * (3.0 - std::sqrt(5.0));
                for (int i = 0; i < kSphereStarts; ++i)
                {
                    const double z = 1.0 - (2.0 * i + 1.0) / kSphereStarts;
                    const double rr = std::sqrt(1.0 - z * z);
                    d[i] = Eigen::Vector3d(rr * std::cos(golden * i), rr * std::sin(golden * i), z);
                }
                return d;
            }();
            return dirs;
        }

        constexpr std::size_t kMaxScreenedStarts = 12;

        // CSCSolver::screeningCellRadius, the angle from any direction to its nearest lattice
        // direction with a margin, is that of this lattice (tests/core/test_solver.cpp measures
        // it again)
        static_assert(kSphereStarts == 64, "CSCSolver::screeningCellRadius is measured for 64 directions");

        /** A screened start and a lower bound on the length of any root of its variant in the
            lattice cell around it. */
        struct ScreenedStart
        {
            Eigen::Vector3d x;
            double bound;
            int lattice;  // its lattice direction
        };

        /** Starting directions from all over the sphere: X(x) is evaluated on the Fibonacci
            lattice, and the few mutually distant directions where X(x) is most nearly parallel
            to x are kept (a root's basin holds such a direction), in increasing order of the
            lower bound on the length of a root in their lattice cell. Returns how many. */
        template <class Screen>
        std::size_t screenedStarts(const Problem &pb, Screen &screen, ScreenedStart *out, double minCosToD)
        {
            // the candidates: lattice directions in the cone where X(x) is within 120 degrees of x (cos >= -0.5)
            std::array<std::pair<double, int>, kSphereStarts> misfit;
            std::size_t candidates = 0;
            const typename Screen::Cone cone(pb.D, minCosToD);
            for (int k = 0; k < kSphereStarts; ++k)
            {
                if (!cone.contains(k))
                    continue;  // outside the cone where the roots lie: not a start
                const Eigen::Vector3d X = pb.D - pb.s1 * screen.c1[k] - pb.s2 * screen.c2[k];
                const double Xn = X.norm();
                const double cosAngle = Xn > 0.0 ? X.dot(screen.x[k]) / Xn : -1.0;
                if (std::isfinite(cosAngle) && -cosAngle <= 0.5)
                    misfit[candidates++] = {-cosAngle, k};
            }
            std::sort(misfit.begin(), misfit.begin() + candidates);
            const double cell = CSCSolver::screeningCellRadius;
            const double d = pb.D.norm();
            const int j1 = pb.s1 > 0 ? 0 : 1, j2 = pb.s2 > 0 ? 0 : 1;
            const bool shortShort = pb.s1 > 0 && pb.s2 > 0;
            const double rmax = pb.model->maxRadius();
            std::size_t n = 0;
            for (std::size_t c = 0; c < candidates && n < kMaxScreenedStarts; ++c)
            {
                const int k = misfit[c].second;
                const Eigen::Vector3d &e = screen.x[k];
                bool distinct = true;
                for (std::size_t j = 0; j < n && distinct; ++j)
                    distinct = e.dot(out[j].x) < 0.98;
                if (!distinct)
                    continue;
                const auto &b = screen.cellBoundsFor(k, pb);
                double bound = std::max(
                    boundFromTurnExcess(d, b.r1, b.r2, b.turn[0][j1], b.excess[0][j1], b.turn[1][j2], b.excess[1][j2], 0.0),
                    boundFromProjection(d, b.angleToD, cell, b.r1, b.r2, b.rootTerm[0][j1], b.rootTerm[1][j2]));
                if (shortShort)
                    bound = std::max(bound, boundFromReach(d, b.angleToD, cell, rmax));
                out[n++] = {e, bound, k};
            }
            std::sort(out, out + n, [](const ScreenedStart &a, const ScreenedStart &b) { return a.bound < b.bound; });
            return n;
        }
    }  // namespace
}  // namespace csc3d

#endif
