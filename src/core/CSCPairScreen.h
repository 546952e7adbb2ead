// Internal to CSCSolver.cpp, which includes it once: the pair's screen of the lattice of starts, shared by the four variants (docs/method.md section 5).
#ifndef CSC3D_SRC_CORE_CSC_PAIR_SCREEN_H
#define CSC3D_SRC_CORE_CSC_PAIR_SCREEN_H

#include "CSCLengthBounds.h"
#include "CSCNewton.h"
#include "CSCStarts.h"
#include "csc3d/core/CSCSolver.h"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>

namespace csc3d
{
    /** The lattice directions of one pair with each arc's chord there (for a short arc: the
        chord of a long arc is its negative), computed once and shared by the four variants:
        X(x) = D - s1 C1(x) - s2 C2(x). */
    struct CSCSolver::PairScreen
    {
        bool boundsReady{false};
        PairBounds bounds;

        /** Forgets what depends on D (the pair's bounds, each cell's angle to D), keeping what
            depends on the directions alone (the lattice's arcs, the cells' turns): for the same
            pair with D scaled (ScaledPairSolver). What it keeps is what a new screen would
            compute again, bit for bit. */
        void forgetSeparation()
        {
            boundsReady = false;
            for (unsigned char &ready : cellBoundsReady)
                ready = static_cast<unsigned char>(ready & ~1u);
        }

        const PairBounds &boundsFor(const RadiusModel &model, const Eigen::Vector3d &D, const Eigen::Vector3d &v1,
                                    const Eigen::Vector3d &v2)
        {
            if (!boundsReady)
                bounds = pairBounds(model, D, v1, v2);
            boundsReady = true;
            return bounds;
        }

        std::array<bool, kSphereStarts> ready{};
        std::array<Eigen::Vector3d, kSphereStarts> x, c1, c2;
        /** Each arc's terms at each direction: a Newton run started there needs no evaluation. */
        std::array<ArcTerm, kSphereStarts> arc1, arc2;

        /** The evaluation of one variant's X at lattice direction k. */
        Evaluation evaluationAt(int k, const Problem &pb) const
        {
            Evaluation ev;
            ev.a1 = arc1[k];
            ev.a2 = arc2[k];
            ev.X = pb.D - pb.s1 * c1[k] - pb.s2 * c2[k];
            return ev;
        }

        /** Which lattice directions lie within the cone {e : e . D >= minCosToD |D|} (all of
            them where minCosToD < -1). */
        struct Cone
        {
            Cone(const Eigen::Vector3d &D, double minCosToD)
              : D(D), minDot(minCosToD * D.norm()), whole(minCosToD < -1.0), dirs(sphereDirections())
            {
            }
            bool contains(int k) const { return whole || dirs[k].dot(D) >= minDot; }

        private:
            const Eigen::Vector3d &D;
            double minDot;
            bool whole;
            const std::array<Eigen::Vector3d, kSphereStarts> &dirs;
        };

        /** Computes the lattice directions in the cone that are not yet computed. */
        void prepare(const RadiusModel &model, const Eigen::Vector3d &v1, const Eigen::Vector3d &v2,
                     const Eigen::Vector3d &D, double minCosToD)
        {
            const auto &dirs = sphereDirections();
            const Cone cone(D, minCosToD);
            for (int k = 0; k < kSphereStarts; ++k)
            {
                if (ready[k] || !cone.contains(k))
                    continue;
                x[k] = offSingular(dirs[k], v1, v2);
                ArcTerm &a = arc1[k], &b = arc2[k];
                evaluateArc(model, 0, v1, x[k], a);
                c1[k] = a.r * (a.sn * v1 + (1.0 - a.c) * a.e);
                evaluateArc(model, 1, v2, x[k], b);
                c2[k] = b.r * (b.sn * v2 + (1.0 - b.c) * b.e);
                ready[k] = true;
            }
        }

        /** What bounds the roots in the lattice cell of direction k, for every variant: the
            least radius of each arc, the angle from the cell's direction to D, and for
            each arc and sense the least turn, its turnExcess and its leastRootTurnTerm. Each part
            is computed the first time a variant asks for it, and kept for the pair. */
        struct CellBounds
        {
            double r1, r2, angleToD;
            /** Each arc's angle from its tangent to the cell's direction. */
            std::array<double, 2> angle;
            /** [arc][0 for a short arc, 1 for a long one]. */
            std::array<std::array<double, 2>, 2> turn, excess, rootTerm;
        };
        std::array<CellBounds, kSphereStarts> cellBounds;
        /** Which parts of cellBounds[k] are computed: bit 0 the pair's part, bit 1 + 2 arc + j
            the part of arc (0, 1) in sense j, bit 5 + arc the angle of arc (0, 1). (Flags alone
            are cleared: a screen is made for every pair.) */
        std::array<unsigned char, kSphereStarts> cellBoundsReady{};
        /** steepness() of v1 and v2, once computed. */
        bool steepnessReady{false};
        double steep1{0.0}, steep2{0.0};

        /** The bounds of lattice cell k (prepared) for arcs of senses s1 and s2. */
        const CellBounds &cellBoundsFor(int k, const Problem &pb)
        {
            const double cell = CSCSolver::screeningCellRadius;
            CellBounds &b = cellBounds[k];
            unsigned char &ready = cellBoundsReady[k];
            if (!(ready & 1u))
            {
                if (!steepnessReady)
                {
                    steep1 = steepness(pb.v1);
                    steep2 = steepness(pb.v2);
                    steepnessReady = true;
                }
                const Eigen::Vector3d &e = x[k];
                const double d = pb.D.norm();
                const double climb = steepness(e) - cell;
                b.r1 = leastRadius(*pb.model, 0, std::max(steep1, climb));
                b.r2 = leastRadius(*pb.model, 1, std::max(steep2, climb));
                b.angleToD = d > 0.0 ? std::acos(std::max(-1.0, std::min(1.0, e.dot(pb.D) / d))) : 0.0;
                ready |= 1u;
            }
            for (int arc = 0; arc < 2; ++arc)
            {
                const double s = arc == 0 ? pb.s1 : pb.s2;
                const int j = s > 0 ? 0 : 1;
                const unsigned char bit = static_cast<unsigned char>(1u << (1 + 2 * arc + j));
                if (ready & bit)
                    continue;
                const unsigned char angleBit = static_cast<unsigned char>(1u << (5 + arc));
                if (!(ready & angleBit))
                {
                    const ArcTerm &term = arc == 0 ? arc1[k] : arc2[k];
                    b.angle[arc] = std::atan2(term.sn, term.c);
                    ready |= angleBit;
                }
                const double t = b.angle[arc];
                b.turn[arc][j] = leastTurn(s, t - cell, t + cell);
                b.excess[arc][j] = turnExcess(b.turn[arc][j]);
                b.rootTerm[arc][j] = leastRootTurnTerm(s, t - cell, t + cell);
                ready |= bit;
            }
            return b;
        }
    };
}  // namespace csc3d

#endif
