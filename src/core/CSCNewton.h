// Internal to CSCSolver.cpp, which includes it once: the residual X(x), its Jacobian and Newton's method on H(q) = q - X(q / |q|) (docs/method.md sections 3 to 5).
// Its functions keep internal linkage (an unnamed namespace), so that the compiler treats them as
// it did when they were one file with the solver; nothing else may include it.
#ifndef CSC3D_SRC_CORE_CSC_NEWTON_H
#define CSC3D_SRC_CORE_CSC_NEWTON_H

#include "csc3d/core/CSCPath.h"
#include "csc3d/core/RadiusModel.h"
#include "csc3d/core/Units.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace csc3d
{
    namespace
    {
        /** The in-plane unit vector perpendicular to v, toward the centre, for the plane through
            v of least tilt: used where the arc's plane is undefined (theta = 0 or pi exactly). */
        Eigen::Vector3d leastTiltPerpendicular(const Eigen::Vector3d &v)
        {
            Eigen::Vector3d e = Eigen::Vector3d::UnitZ().cross(v);
            const double n = e.norm();
            if (n < 1e-12)
                return Eigen::Vector3d::UnitX();
            return e / n;
        }

        /** Geometry of one arc for a given straight direction x: everything X(x) needs, and
            what its derivative needs. */
        struct ArcTerm
        {
            double c;           // cos theta = v . x
            double sn;          // sin theta = |x x v|
            double t;           // tan(theta / 2)
            double r;           // radius of the arc's plane
            double sigma;       // sin psi of the arc's plane
            double drds;        // d r / d sigma
            double nz;          // z component of the normal x x v
            bool planeDefined;  // false at theta = 0 or pi exactly
            Eigen::Vector3d e;  // unit (x - c v) / sn: in-plane perpendicular to v, toward x
        };

        /** The fixed data of one variant's equation. */
        struct Problem
        {
            const RadiusModel *model;
            Eigen::Vector3d D, v1, v2;
            double s1, s2;
        };

        /** Evaluates arc \e arc (0 or 1) whose fixed tangent is \e v. */
        void evaluateArc(const RadiusModel &model, int arc, const Eigen::Vector3d &v, const Eigen::Vector3d &x,
                         ArcTerm &a)
        {
            a.c = std::max(-1.0, std::min(1.0, v.dot(x)));
            Eigen::Vector3d n = x.cross(v);
            n -= n.dot(v) * v;  // exactly normal to v, even where n is rounding noise
            const double h2 = n.x() * n.x() + n.y() * n.y();
            a.nz = n.z();
            a.sn = std::sqrt(h2 + a.nz * a.nz);
            a.planeDefined = a.sn > 1e-300;
            if (a.planeDefined)
            {
                // e = v x n / |n| (= (x - c v) / sn for unit v): perpendicular to v and to the
                // normal n by construction, so that the arc's plane, its radius (from n) and its
                // centre stay consistent even where n is rounding noise (x within 1e-16 of +-v)
                const double inverse = 1.0 / a.sn;
                a.e = v.cross(n) * inverse;
                a.sigma = std::min(1.0, std::sqrt(h2) * inverse);
            }
            else
            {
                a.e = leastTiltPerpendicular(v);
                a.sigma = std::min(1.0, std::abs(v.z()));
            }
            // tan(theta/2) in the form that is accurate on each side of a quarter turn
            if (a.c >= 0.0)
                a.t = a.sn / (1.0 + a.c);
            else
                a.t = a.planeDefined ? (1.0 - a.c) / a.sn : std::numeric_limits<double>::infinity();
            a.r = model.radius(arc, a.sigma, &a.drds);
        }

        /** Tangential gradient of r tan(theta/2) on the sphere at x (for the Jacobian). */
        Eigen::Vector3d chordScaleGradient(const ArcTerm &a, const Eigen::Vector3d &v, const Eigen::Vector3d &x)
        {
            if (!a.planeDefined)
                return Eigen::Vector3d::Zero();
            // grad theta = (c x - v) / sn on the sphere, and d tan(theta/2)/d theta = (1 + t^2) / 2
            const double inverseSn = 1.0 / a.sn;
            Eigen::Vector3d g = (a.r * 0.5 * (1.0 + a.t * a.t) * inverseSn) * (a.c * x - v);
            if (a.drds != 0.0 && a.sigma > 1e-12 && a.sigma < 1.0)
            {
                // sigma = sqrt(1 - uz^2), uz = nz / sn; grad nz = v x ez, grad sn = (x - c v) / sn = e.
                // At sigma = 0 (a horizontal plane) r has a kink; the zero subgradient is used.
                const double uz = a.nz * inverseSn;
                const Eigen::Vector3d gnz(v.y(), -v.x(), 0.0);
                g += (a.t * -a.drds * uz * inverseSn / a.sigma) * (gnz - uz * a.e);
            }
            return g;
        }

        /** X(x) of docs/method.md section 3, with its two arcs. */
        struct Evaluation
        {
            ArcTerm a1, a2;
            Eigen::Vector3d X;
        };

        void evaluate(const Problem &pb, const Eigen::Vector3d &x, Evaluation &ev)
        {
            evaluateArc(*pb.model, 0, pb.v1, x, ev.a1);
            evaluateArc(*pb.model, 1, pb.v2, x, ev.a2);
            // chord of an arc from v to x: r tan(theta/2) (v + x) = r (sn v + (1 - c) e)
            ev.X = pb.D - (pb.s1 * ev.a1.r) * (ev.a1.sn * pb.v1 + (1.0 - ev.a1.c) * ev.a1.e) -
                   (pb.s2 * ev.a2.r) * (ev.a2.sn * pb.v2 + (1.0 - ev.a2.c) * ev.a2.e);
        }

        /** The Newton step of H(q) = q - X(q / |q|) at q = qn x: the solution of J delta = -H
            with J = I - M (I - x x^T) / qn and M = dX/dx = -a I - sum_i s_i (v_i + x) g_i^T
            (d/dx [r t (v + x)] = r t I + (v + x) grad(r t)^T, g_i = grad(r_i t_i) of
            chordScaleGradient, a = s1 r1 t1 + s2 r2 t2). The g_i are tangent to the sphere at x,
            so J = A + u1 g1^T + u2 g2^T with A = alpha I + (1 - alpha) x x^T, alpha = 1 + a / qn,
            u_i = s_i (v_i + x) / qn: a matrix inverted in closed form plus a rank-2 update,
            solved by Woodbury's identity with a 2 x 2 system (docs/method.md section 4). False
            where J is singular (|det J| <= 1e-14). */
        bool newtonStepOf(const Problem &pb, const Eigen::Vector3d &x, const Evaluation &ev, double qn,
                          const Eigen::Vector3d &H, Eigen::Vector3d &step)
        {
            const Eigen::Vector3d g1 = chordScaleGradient(ev.a1, pb.v1, x);
            const Eigen::Vector3d g2 = chordScaleGradient(ev.a2, pb.v2, x);
            const double a = pb.s1 * ev.a1.r * ev.a1.t + pb.s2 * ev.a2.r * ev.a2.t;
            const double inverseQn = 1.0 / qn;
            const double alpha = 1.0 + a * inverseQn;
            const Eigen::Vector3d u1 = (pb.s1 * inverseQn) * (pb.v1 + x);
            const Eigen::Vector3d u2 = (pb.s2 * inverseQn) * (x + pb.v2);
            if (!(std::abs(alpha) > 1e-8))
            {
                // A is singular (J need not be): the full 3 x 3 system
                Eigen::Matrix3d J = alpha * Eigen::Matrix3d::Identity() + (1.0 - alpha) * x * x.transpose();
                J.noalias() += u1 * g1.transpose();
                J.noalias() += u2 * g2.transpose();
                bool invertible = false;
                Eigen::Matrix3d Jinv;
                double det;
                J.computeInverseAndDetWithCheck(Jinv, det, invertible, 1e-14);
                if (invertible)
                    step = -(Jinv * H);
                return invertible;
            }
            // A^-1 w = w / alpha + (1 - 1 / alpha) (x . w) x  (A x = x, A w = alpha w across x)
            const double inverseAlpha = 1.0 / alpha;
            const double along = 1.0 - inverseAlpha;
            auto solveA = [&](const Eigen::Vector3d &w) -> Eigen::Vector3d {
                return inverseAlpha * w + (along * x.dot(w)) * x;
            };
            const Eigen::Vector3d y = solveA(H), w1 = solveA(u1), w2 = solveA(u2);
            // C = I + V^T A^-1 U, V = [g1 g2], U = [u1 u2]; det J = det A det C, det A = alpha^2
            const double c11 = 1.0 + g1.dot(w1), c12 = g1.dot(w2), c21 = g2.dot(w1), c22 = 1.0 + g2.dot(w2);
            const double detC = c11 * c22 - c12 * c21;
            if (!(std::abs(alpha * alpha * detC) > 1e-14))
                return false;
            const double b1 = g1.dot(y), b2 = g2.dot(y);
            const double z1 = (c22 * b1 - c12 * b2) / detC, z2 = (c11 * b2 - c21 * b1) / detC;
            step = -(y - z1 * w1 - z2 * w2);
            return true;
        }

        /** Whether the straight direction of \e ev is within 0.2 rad of a half turn of either arc
            (x close to -v_i), where X swings quickly and a Newton run's course says little of
            where it ends: a run there is not given up for leaving the roots behind, nor for a
            Newton step that lands next to a root found. */
        bool nextToHalfTurn(const Evaluation &ev)
        {
            static const double cosNear = std::cos(pi - 0.2);
            return ev.a1.c <= cosNear || ev.a2.c <= cosNear;
        }

        bool finite(const Eigen::Vector3d &v)
        {
            return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
        }

        /** The length the solver's tolerances are relative to: the separation, or the largest
            radius where the pair is closer than that (a close pair's arcs set the size of its
            path, and of the rounding in X), and at least 1 m. */
        double lengthScale(const RadiusModel &model, double d) { return std::max({1.0, d, model.maxRadius()}); }

        /** Moves a start direction off the singular half-turn points x = -v1, x = -v2. */
        Eigen::Vector3d offSingular(Eigen::Vector3d x, const Eigen::Vector3d &v1, const Eigen::Vector3d &v2)
        {
            for (int k = 0; k < 2; ++k)
            {
                const Eigen::Vector3d &v = k == 0 ? v1 : v2;
                if (x.dot(v) < -1.0 + 1e-10)
                    x = (x + 1e-4 * leastTiltPerpendicular(v)).normalized();
            }
            return x;
        }

        /** Length a1 + S + a2 of the path of an evaluation at x. */
        double lengthOf(const Problem &pb, const Evaluation &ev, const Eigen::Vector3d &x)
        {
            const double th1 = std::atan2(ev.a1.sn, ev.a1.c), th2 = std::atan2(ev.a2.sn, ev.a2.c);
            return ev.a1.r * (pb.s1 > 0 ? th1 : 2.0 * pi - th1) + ev.X.dot(x) +
                   ev.a2.r * (pb.s2 > 0 ? th2 : 2.0 * pi - th2);
        }

        struct Root
        {
            bool converged{false};
            Eigen::Vector3d x{Eigen::Vector3d::UnitX()};
            double S{0.0};
            double length{std::numeric_limits<double>::infinity()};
            int iterations{0};
        };

        struct NewtonLimits
        {
            double tol, minStraight;
            int maxIterations, lineSearchSteps;
            /** Give up a run that has stopped closing in: after kStagnantFrom iterations, |H|
                still above kStagnantResidual |q| and above kStagnantRatio of what it was two
                iterations back. */
            bool giveUpStagnant;
            /** Give up a run that is leaving the roots behind: from leaving.from iterations on,
                its closure |H| / |q| above leaving.closure and grown kLeavingRises iterations
                running (the straight segment shrinks faster than the run closes). */
            struct Leaving
            {
                int from;
                double closure;
            } leaving;
            /** Give up a run whose whole Newton step would land within this angle (radians) of a
                root found (kLanding, or kWellSeparatedLanding). */
            double landing;
        };
        constexpr int kStagnantFrom = 6;
        constexpr double kStagnantResidual = 2.0;
        constexpr double kStagnantRatio = 0.8;
        constexpr int kLeavingRises = 3;
        /** Two local minima of |H| whose directions agree to this (radians) are one: a run that
            reaches it again after leaving it has entered a cycle. */
        constexpr double kSameMinimumAngle = 3e-2;
        /** When a run leaving the roots behind is given up. A screened start or a seed: after 4
            iterations, at a closure above 30 (runs that turn back and converge were seen to
            reach 25). The first start, which finds most roots and some slowly: after 10, above 1. */
        constexpr NewtonLimits::Leaving kLeavingExtra{4, 30.0};
        constexpr NewtonLimits::Leaving kLeavingPrimary{10, 1.0};
        /** A whole Newton step that lands this close to a root found (radians) heads for it. Twice
            as wide already loses a close pair's shortest root now and then (docs/method.md
            section 5). */
        constexpr double kLanding = 1e-2;
        /** The same for the screened starts, seeds and second search of a pair more than 4 rmax
            apart, whose roots lie in the cone of what the chords reach and whose runs nearly all
            head for the root the first start found: five times as wide kept every length and
            every tail of a path found, ten times lost some (docs/method.md section 5). */
        constexpr double kWellSeparatedLanding = 5e-2;

        /** Directions on the sphere, at most \e Capacity (those beyond are not kept), and
            whether one lies within an angle of a given direction. */
        template <int Capacity>
        struct DirectionSet
        {
            static constexpr int capacity = Capacity;
            std::array<Eigen::Vector3d, Capacity> x;
            int n{0};

            void add(const Eigen::Vector3d &r)
            {
                if (n < capacity)
                    x[n++] = r;
            }
            bool near(const Eigen::Vector3d &r, double radius) const
            {
                for (int i = 0; i < n; ++i)
                    if ((x[i] - r).squaredNorm() < radius * radius)
                        return true;
                return false;
            }
        };

        /** Roots of one variant found so far: a start whose iterate comes within kSameRoot
            (radians) of one of them is converging to it, and is given up. */
        struct KnownRoots : DirectionSet<24>
        {
            bool near(const Eigen::Vector3d &r, double radius = kSameRoot) const
            {
                return DirectionSet<24>::near(r, radius);
            }
            static constexpr double kSameRoot = 1e-4;
            /** An iterate this close to a root found (radians), with |H| below kConvergingResidual
                |q|, is in that root's basin of quadratic convergence: it is given up too. */
            static constexpr double kBasin = 1e-2;
            static constexpr double kConvergingResidual = 1e-2;
        };

        /** Newton's method on H(q) = q - X(q / |q|) = 0, q = S x, from the direction x0, with
            a trust region and a backtracking line search on |H|; a damped fixed-point step
            where no step descends. A run that converges to a root in \e known, stagnates or
            leaves the roots behind is given up (docs/method.md section 5). */
        Root newton(const Problem &pb, const Eigen::Vector3d &x0, bool fixedPointStart, const NewtonLimits &lim,
                    const KnownRoots &known, const Evaluation *atStart = nullptr)
        {
            Root root;
            Evaluation ev;
            // the primary start takes one fixed-point step, q = X(x0); the other starts keep
            // their direction, so that each explores its own basin, with S = X(x0) . x0
            if (atStart != nullptr)
                ev = *atStart;
            else
                evaluate(pb, x0, ev);
            Eigen::Vector3d q = x0 * std::max(pb.D.norm(), 1.0);
            if (fixedPointStart && ev.X.norm() > lim.minStraight && finite(ev.X))
                q = ev.X;
            else if (!fixedPointStart && std::isfinite(ev.X.dot(x0)))
                q = x0 * std::max(ev.X.dot(x0), 0.05 * std::max(pb.D.norm(), 1.0));
            double qn = q.norm();
            // another start keeps its direction as it is when that is a unit vector; a start left
            // where it was (off the half turns already) is evaluated already
            const bool keep = !fixedPointStart && std::abs(x0.squaredNorm() - 1.0) <= 4.0 * std::numeric_limits<double>::epsilon();
            Eigen::Vector3d x = offSingular(keep ? x0 : Eigen::Vector3d(q / qn), pb.v1, pb.v2);
            q = x * qn;
            if (x != x0)
                evaluate(pb, x, ev);
            Eigen::Vector3d H = q - ev.X;
            double hn = H.norm();
            int it = 0;
            Evaluation trial;
            int stalled = 0;  // consecutive iterations in which no Newton step descended
            std::array<double, 2> earlier{hn, hn};  // |H| two iterations and one iteration back
            double closure = hn / qn;  // |H| / |q|, and for how many iterations running it grew
            int rises = 0;
            DirectionSet<8> minima;  // the local minima of |H| the run has left by a fixed-point step
            for (; it < lim.maxIterations && hn > lim.tol && std::isfinite(hn); ++it)
            {
                // a start whose Newton steps keep failing sits in a local minimum of |H| (next to
                // a half turn, typically): give it up rather than creep with fixed-point steps
                if (stalled >= 4)
                    break;
                Eigen::Vector3d delta = -H;  // a fixed-point step, where J is singular
                Eigen::Vector3d nd;
                const bool newtonStep = newtonStepOf(pb, x, ev, qn, H, nd) && finite(nd);
                if (newtonStep)
                    delta = nd;
                // a trust region: steps of more than a fraction of |q| leap between the basins
                // of different roots
                const double maxStep = 0.3 * qn;
                const double dn = delta.norm();
                // a whole Newton step that lands next to a root found already, inside the trust
                // region or beyond it: the run is heading for that root (docs/method.md section 5)
                if (newtonStep && known.n > 0 && !nextToHalfTurn(ev))
                {
                    const Eigen::Vector3d landing = q + delta;
                    const double ln = landing.norm();
                    if (ln > lim.minStraight && known.near(landing / ln, lim.landing))
                    {
                        ++it;
                        break;
                    }
                }
                if (dn > maxStep)
                    delta *= maxStep / dn;
                double alpha = 1.0;
                bool accepted = false;
                Eigen::Vector3d qt, Ht;
                double qtn = 0.0, htn = 0.0;
                for (int ls = 0; ls < lim.lineSearchSteps; ++ls, alpha *= 0.5)
                {
                    qt = q + alpha * delta;
                    qtn = qt.norm();
                    if (!(qtn > lim.minStraight) || !std::isfinite(qtn))
                        continue;
                    // an exact half turn (x = -v) evaluates to infinity and is refused here
                    const Eigen::Vector3d xt = qt / qtn;
                    evaluate(pb, xt, trial);
                    Ht = qt - trial.X;
                    htn = Ht.norm();
                    if (std::isfinite(htn) && htn < (1.0 - 1e-4 * alpha) * hn)
                    {
                        accepted = true;
                        break;
                    }
                }
                stalled = accepted ? 0 : stalled + 1;
                if (!accepted)
                {
                    // no descent: the run sits in a local minimum of |H|. One it has left by a
                    // fixed-point step before (the same direction, to kSameMinimumAngle) is a
                    // cycle: the run comes back to it again and again, and is given up.
                    if (stalled == 1)
                    {
                        if (minima.near(x, kSameMinimumAngle))
                        {
                            ++it;
                            break;
                        }
                        minima.add(x);
                    }
                    // a damped fixed-point step x <- unit(x + unit(X)) keeps the iteration moving
                    // (docs/method.md section 4), Newton resumes from there
                    const double Xn = ev.X.norm();
                    if (!(Xn > lim.minStraight) || !finite(ev.X))
                        break;
                    Eigen::Vector3d xt = (x + ev.X / Xn).normalized();
                    if (!finite(xt))
                        break;
                    xt = offSingular(xt, pb.v1, pb.v2);
                    evaluate(pb, xt, trial);
                    qtn = trial.X.norm();
                    if (!(qtn > lim.minStraight) || !std::isfinite(qtn))
                        break;
                    qt = qtn * xt;
                    Ht = qt - trial.X;
                    htn = Ht.norm();
                }
                q = qt;
                qn = qtn;
                x = q / qn;
                ev = trial;
                H = Ht;
                hn = htn;
                if (known.near(x) || (hn < KnownRoots::kConvergingResidual * qn && known.near(x, KnownRoots::kBasin)))
                {
                    ++it;
                    break;
                }
                if (lim.giveUpStagnant && it + 1 >= kStagnantFrom && hn > kStagnantResidual * qn && hn > kStagnantRatio * earlier[0])
                {
                    ++it;
                    break;
                }
                earlier = {earlier[1], hn};
                const double nextClosure = hn / qn;
                rises = nextClosure > closure ? rises + 1 : 0;
                closure = nextClosure;
                if (it + 1 >= lim.leaving.from && closure > lim.leaving.closure && rises >= kLeavingRises &&
                    !nextToHalfTurn(ev))
                {
                    ++it;
                    break;
                }
            }
            root.x = x;
            root.iterations = it;
            // closure residual (docs/method.md section 4): |X(x) - S x| with S = X . x
            root.S = ev.X.dot(x);
            const double residual = (ev.X - root.S * x).norm();
            root.converged = hn <= lim.tol && residual <= lim.tol && root.S > lim.minStraight && finite(x) &&
                             !known.near(x);
            if (root.converged)
                root.length = lengthOf(pb, ev, x);
            return root;
        }
    }  // namespace
}  // namespace csc3d

#endif
