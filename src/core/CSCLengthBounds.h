// Internal to CSCSolver.cpp, which includes it once: the closed-form lower bounds on the length of a variant's paths (docs/method.md section 11).
// Its functions keep internal linkage (an unnamed namespace), so that the compiler treats them as
// it did when they were one file with the solver; nothing else may include it.
#ifndef CSC3D_SRC_CORE_CSC_LENGTH_BOUNDS_H
#define CSC3D_SRC_CORE_CSC_LENGTH_BOUNDS_H

#include "CSCNewton.h"

namespace csc3d
{
    namespace
    {
        /** f(phi) = phi - 2 sin(phi / 2): how much an arc turning phi is longer than its chord
            (increasing and convex on [0, 2 pi]). */
        double turnExcess(double phi) { return phi - 2.0 * std::sin(0.5 * phi); }

        /** A lower bound on the length of a path |D| = d apart whose arcs, of radius at least
            r1 and r2, turn at least phi1 and phi2, and together at least minTotal (docs/method.md
            section 11): L >= d + sum r_i f(phi_i) and L >= sum r_i phi_i, given each arc's
            f(phi_i) = turnExcess(phi_i) as \e excess1 and \e excess2. */
        double boundFromTurnExcess(double d, double r1, double r2, double phi1, double excess1, double phi2,
                                   double excess2, double minTotal)
        {
            const double rmin = std::min(r1, r2);
            const double together = minTotal > 0.0 ? 2.0 * rmin * turnExcess(0.5 * minTotal) : 0.0;
            const double byChord = d + std::max(r1 * excess1 + r2 * excess2, together);
            const double byTurn = std::max(r1 * phi1 + r2 * phi2, rmin * minTotal);
            // a margin for rounding: the bound must never exceed a length the solver reports
            return std::max(byChord, byTurn) * (1.0 - 1e-12) - 1e-9;
        }

        /** boundFromTurnExcess, the turn excesses computed from phi1 and phi2. */
        double boundFromTurns(double d, double r1, double r2, double phi1, double phi2, double minTotal)
        {
            return boundFromTurnExcess(d, r1, r2, phi1, turnExcess(phi1), phi2, turnExcess(phi2), minTotal);
        }

        /** What an arc turning \e theta in sense \e s adds to x . D in the length of a root,
            per unit radius (docs/method.md section 11): theta - sin theta for a short arc,
            2 pi - theta + sin theta for a long one. Both are at least 0; the first increases
            and is convex on [0, pi], the second decreases. */
        double rootTurnTerm(double s, double theta)
        {
            return s > 0 ? theta - std::sin(theta) : 2.0 * pi - theta + std::sin(theta);
        }

        /** The least rootTurnTerm of an arc whose tangent turns through between thetaLow and
            thetaHigh (clamped to [0, pi]). */
        double leastRootTurnTerm(double s, double thetaLow, double thetaHigh)
        {
            return s > 0 ? rootTurnTerm(s, std::max(0.0, thetaLow)) : rootTurnTerm(s, std::min(pi, thetaHigh));
        }

        /** A lower bound on the length of a root x that lies within \e cap of a direction at
            angle \e angleToD from D (|D| = d), from the root's length
            L = x . D + r1 h1 + r2 h2 (docs/method.md section 11), with h_i at least \e h1,
            \e h2 and the radii at least \e r1, \e r2. */
        double boundFromProjection(double d, double angleToD, double cap, double r1, double r2, double h1, double h2)
        {
            const double along = d * std::cos(std::min(pi, angleToD + cap));
            // a margin for rounding: the bound must never exceed a length the solver reports
            return (along + r1 * h1 + r2 * h2) * (1.0 - 1e-12) - 1e-9;
        }

        /** A lower bound on the length of a short-short root x that lies within \e cap of a
            direction at angle \e angleToD from D (|D| = d), from what its arcs must reach across
            x (docs/method.md section 11). The part of D across x, d sin phi (phi the angle from
            D to x), is at most the arcs' reaches p_i = r_i (1 - cos theta_i), each at most
            2 rmax; an arc that reaches p adds at least rmax F(p / rmax) to the root's length
            L = x . D + sum r_i (theta_i - sin theta_i), with F(u) = theta - sin theta at
            cos theta = 1 - u, convex. So L >= w(phi) = d cos phi + 2 rmax F(d sin phi / (2 rmax)),
            and S > 0 needs phi < pi / 2. On [0, pi / 2] w rises while sin phi < d / (4 rmax) and
            falls beyond: its least over the cap's range of phi is at an end. Infinity where no
            short-short root can lie. */
        double boundFromReach(double d, double angleToD, double cap, double rmax)
        {
            const double phiLow = std::max(0.0, angleToD - cap);
            if (phiLow >= 0.5 * pi || d * std::sin(phiLow) > 4.0 * rmax)
                return std::numeric_limits<double>::infinity();
            const double phiHigh = std::min(0.5 * pi, angleToD + cap);
            auto w = [d, rmax](double phi) {
                // u = 1 - cos theta of each arc, clamped where phi reaches past the arcs' reach
                const double u = std::min(2.0, d * std::sin(phi) / (2.0 * rmax));
                return d * std::cos(phi) + 2.0 * rmax * rootTurnTerm(1.0, std::acos(1.0 - u));
            };
            // a margin for rounding: the bound must never exceed a length the solver reports
            return std::min(w(phiLow), w(phiHigh)) * (1.0 - 1e-12) - 1e-9;
        }

        /** The smallest radius arc \e arc can have in a plane tilted by at least psiLow: the
            plane holds the arc's tangents, so it is tilted at least as steeply as each of them
            climbs (docs/method.md section 11), and r(psi) grows with psi. */
        double leastRadius(const RadiusModel &model, int arc, double psiLow)
        {
            const double sigma = psiLow > 0.0 ? std::sin(std::min(psiLow, 0.5 * pi)) : 0.0;
            return model.radius(arc, sigma, nullptr);
        }

        /** asin(|z|) of a unit vector: how steeply it climbs or dives. */
        double steepness(const Eigen::Vector3d &u) { return std::asin(std::min(1.0, std::abs(u.z()))); }

        /** The turn of an arc whose tangent turns through at least thetaLow and at most
            thetaHigh (both in [0, pi]), in sense \e s: short arcs turn theta, long arcs 2 pi - theta. */
        double leastTurn(double s, double thetaLow, double thetaHigh)
        {
            return s > 0 ? std::max(0.0, thetaLow) : 2.0 * pi - std::min(pi, thetaHigh);
        }
    }  // namespace

    namespace internal
    {
        /** What the pair alone says of every path between it (docs/method.md section 11),
            whatever the variant: the straight direction lies within beta of unit(D); the angles
            alpha_i between v_i and D; the least radius of each arc; the angle between v1 and v2. */
        struct PairBounds
        {
            double d, beta, alpha1, alpha2, r1, r2, between;
            /** min(1, 4 rmax / d): the sine of the cone's half-angle before its narrowing,
                asin(4 rmax / d) beyond 4 rmax (1 up to it, and at d = 0), which the measured rules
                of solveVariant() keep (docs/method.md section 5). */
            double chordSine;
        };
    }  // namespace internal

    namespace
    {
        using internal::PairBounds;

        PairBounds pairBounds(const RadiusModel &model, const Eigen::Vector3d &D, const Eigen::Vector3d &v1,
                              const Eigen::Vector3d &v2)
        {
            PairBounds p;
            p.d = D.norm();
            // x lies within beta of unit(D): |D - S x| is at most the two chords, 4 rmax
            const double rmax = model.maxRadius();
            p.chordSine = p.d > 0.0 ? std::min(1.0, 4.0 * rmax / p.d) : 1.0;
            p.beta = p.d > 4.0 * rmax ? std::asin(p.chordSine) : pi;
            auto angle = [](const Eigen::Vector3d &a, const Eigen::Vector3d &b) {
                return std::atan2(a.cross(b).norm(), a.dot(b));
            };
            p.alpha1 = p.d > 0.0 ? angle(v1, D) : 0.0;
            p.alpha2 = p.d > 0.0 ? angle(v2, D) : 0.0;
            // and then within what the chords can reach (docs/method.md section 11): arc i turns
            // its tangent through theta_i <= alpha_i + beta, so its chord is at most
            // 2 rmax sin(theta_i / 2)
            if (p.d > 4.0 * rmax)
            {
                const double reach = 2.0 * rmax *
                                     (std::sin(0.5 * std::min(pi, p.alpha1 + p.beta)) +
                                      std::sin(0.5 * std::min(pi, p.alpha2 + p.beta)));
                p.beta = std::min(p.beta, std::asin(std::min(1.0, reach / p.d)));
            }
            // each arc's plane holds its end tangent and x, which climbs at least steepness(D) - beta
            const double climb = p.d > 0.0 ? steepness(D / p.d) - p.beta : 0.0;
            p.r1 = leastRadius(model, 0, std::max(steepness(v1), climb));
            p.r2 = leastRadius(model, 1, std::max(steepness(v2), climb));
            p.between = angle(v1, v2);
            return p;
        }

        /** What every path of one variant must do: its arcs' least turns, and the least turn of
            both together. */
        struct TurnBounds
        {
            double phi1, phi2, together;
        };

        /** The least turn of arc \e arc (0, 1) in sense \e s: x within beta of unit(D), the arc's
            tangent within beta of its angle alpha to D. */
        double arcLeastTurn(const PairBounds &p, int arc, double s)
        {
            const double alpha = arc == 0 ? p.alpha1 : p.alpha2;
            return leastTurn(s, alpha - p.beta, alpha + p.beta);
        }

        /** The least turn of both arcs of \e variant together: the short-short arcs turn v1 into
            v2 between them, theta1 + theta2 >= angle(v1, v2); 0 for the others. */
        double togetherTurn(const PairBounds &p, CSCVariant variant)
        {
            return variant == CSCVariant::ShortShort ? p.between : 0.0;
        }

        TurnBounds turnBounds(const PairBounds &p, CSCVariant variant)
        {
            TurnBounds t;
            t.phi1 = arcLeastTurn(p, 0, static_cast<double>(firstArcSense(variant)));
            t.phi2 = arcLeastTurn(p, 1, static_cast<double>(secondArcSense(variant)));
            t.together = togetherTurn(p, variant);
            return t;
        }

        /** The lower bounds on the length of every path of each variant, indexed by the
            variant: the terms of each arc in each sense (a short arc, a long one) are shared by
            the two variants that have it. */
        std::array<double, 4> variantBounds(const PairBounds &p)
        {
            // [arc][0 for a short arc, 1 for a long one]: the arc's least turn, its turnExcess and
            // its least rootTurnTerm, each arc's turn within beta of alpha_i
            double phi[2][2], excess[2][2], rootTerm[2][2];
            for (int arc = 0; arc < 2; ++arc)
            {
                const double alpha = arc == 0 ? p.alpha1 : p.alpha2;
                for (int j = 0; j < 2; ++j)
                {
                    const double s = j == 0 ? 1.0 : -1.0;
                    phi[arc][j] = arcLeastTurn(p, arc, s);
                    excess[arc][j] = turnExcess(phi[arc][j]);
                    rootTerm[arc][j] = leastRootTurnTerm(s, alpha - p.beta, alpha + p.beta);
                }
            }
            std::array<double, 4> bounds;
            for (CSCVariant variant : allVariants)
            {
                const int j1 = firstArcSense(variant) == ArcSense::Short ? 0 : 1;
                const int j2 = secondArcSense(variant) == ArcSense::Short ? 0 : 1;
                const double together = togetherTurn(p, variant);
                // the root's length; for the short-short arcs, h(theta) = theta - sin theta is
                // convex: h(theta1) + h(theta2) >= 2 h(together / 2)
                double turns = p.r1 * rootTerm[0][j1] + p.r2 * rootTerm[1][j2];
                if (variant == CSCVariant::ShortShort)
                    turns = std::max(turns, 2.0 * std::min(p.r1, p.r2) * rootTurnTerm(1.0, 0.5 * together));
                const double byProjection = boundFromProjection(p.d, 0.0, p.beta, 1.0, 1.0, turns, 0.0);
                const double byTurns = boundFromTurnExcess(p.d, p.r1, p.r2, phi[0][j1], excess[0][j1], phi[1][j2],
                                                           excess[1][j2], together);
                bounds[static_cast<int>(variant)] = std::max({0.0, byTurns, byProjection});
            }
            return bounds;
        }
    }  // namespace
}  // namespace csc3d

#endif
