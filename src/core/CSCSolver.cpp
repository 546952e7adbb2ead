#include "csc3d/core/CSCSolver.h"

#include "csc3d/core/Bounds.h"
#include "csc3d/core/Units.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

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

    namespace
    {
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

    CSCSolver::CSCSolver(const RadiusModel &model, const SolverOptions &options) : model_(model), options_(options)
    {
    }

    CSCPath CSCSolver::pathForDirection(const Configuration &start, const Configuration &goal, CSCVariant variant,
                                        const Eigen::Vector3d &xIn) const
    {
        CSCPath path;
        path.variant = variant;
        path.start = start;
        path.goal = goal;
        const double s1 = static_cast<double>(firstArcSense(variant));
        const double s2 = static_cast<double>(secondArcSense(variant));
        const Eigen::Vector3d &v1 = start.direction, &v2 = goal.direction;
        const Eigen::Vector3d x = xIn.normalized();
        const Problem pb{&model_, goal.position - start.position, v1, v2, s1, s2};
        Evaluation ev;
        evaluate(pb, x, ev);
        ArcTerm a1 = ev.a1, a2 = ev.a2;
        // e = (x - c v) / sn loses accuracy as theta -> 0; the path's frames are made unit again
        a1.e.normalize();
        a2.e.normalize();

        path.direction = x;
        path.theta1 = std::atan2(a1.sn, a1.c);
        path.theta2 = std::atan2(a2.sn, a2.c);
        path.straight = ev.X.dot(x);
        path.residual = (ev.X - path.straight * x).norm();

        // first arc: centre p0 + s1 r1 e1, starting radial -s1 e1, tangent v1
        path.arc1.radius = a1.r;
        path.arc1.centre = start.position + s1 * a1.r * a1.e;
        path.arc1.radial = -s1 * a1.e;
        path.arc1.startTangent = v1;
        path.arc1.angle = s1 > 0 ? path.theta1 : 2.0 * pi - path.theta1;
        // second arc: centre pf - s2 r2 e2, starting radial s2 (c2 e2 - sn2 v2), tangent x
        path.arc2.radius = a2.r;
        path.arc2.centre = goal.position - s2 * a2.r * a2.e;
        path.arc2.radial = s2 * (a2.c * a2.e - a2.sn * v2);
        path.arc2.startTangent = x;
        path.arc2.angle = s2 > 0 ? path.theta2 : 2.0 * pi - path.theta2;
        // a short arc of zero angle has an undefined plane; a long one is a full loop in the
        // least-tilted plane through the tangent (see leastTiltPerpendicular)
        const double scale = lengthScale(model_, pb.D.norm());
        const bool closes = path.residual <= 10.0 * options_.relativeTolerance * scale && path.straight > 1e-9 * scale &&
                            path.arc1.centre.allFinite() && path.arc2.centre.allFinite();
        path.status = closes ? CSCStatus::Ok : CSCStatus::NotConverged;
        return path;
    }

    CSCPath CSCSolver::solve(const Configuration &start, const Configuration &goal, CSCVariant variant) const
    {
        checkPairInRange(start, goal, "CSCSolver::solve");
        PairScreen screen;
        return solveVariant(start, goal, variant, screen, std::numeric_limits<double>::infinity(), nullptr);
    }

    /** A variant's search with a caller's filter: the filter, whether this is the second search
        (the cone of the roots only, for a variant whose shortest root was refused or whose usual
        starts found none), and what the search found. */
    struct CSCSolver::FilteredSearch
    {
        const PathFilter *accept{nullptr};
        bool secondSearch{false};
        /** Out: some root below the cutoff was refused and none accepted. */
        bool refused{false};
        /** Out: no root was accepted, the shortest found is refused (asked even beyond the
            cutoff), and a half turn of either arc lies in the cone of the roots: a longer root
            may be accepted. (A well-separated pair's longer roots lie next to a half turn,
            docs/method.md section 5.) */
        bool shortestRefused{false};
        /** Out: a well-separated pair whose usual starts found no root at all: the caller
            screens the cone where its roots lie in a second search, if the variant can still
            win then (solve() screens it at once). */
        bool unsolved{false};
        /** The roots found by the first search, which the second (secondSearch) does not
            repeat: it screens the sphere only, abandoning Newton runs that near these. */
        KnownRoots known;
    };

    CSCPath CSCSolver::solveVariant(const Configuration &start, const Configuration &goal, CSCVariant variant,
                                    PairScreen &screen, double cutoff, FilteredSearch *filtered) const
    {
        const PathFilter *accept = filtered != nullptr && filtered->accept != nullptr && *filtered->accept
                                       ? filtered->accept
                                       : nullptr;
        const double s1 = static_cast<double>(firstArcSense(variant));
        const double s2 = static_cast<double>(secondArcSense(variant));
        const Eigen::Vector3d &v1 = start.direction, &v2 = goal.direction;
        const Eigen::Vector3d D = goal.position - start.position;
        const double d = D.norm();
        const double scale = lengthScale(model_, d);
        const double tol = options_.relativeTolerance * scale;
        const double minStraight = 1e-9 * scale;

        auto fail = [&](CSCStatus status) {
            CSCPath p;
            p.variant = variant;
            p.start = start;
            p.goal = goal;
            p.status = status;
            p.straight = 0.0;
            p.residual = std::numeric_limits<double>::infinity();
            return p;
        };
        if (!D.allFinite() || !v1.allFinite() || !v2.allFinite() || !std::isfinite(d) ||
            !std::isfinite(start.position.norm()))
            return fail(CSCStatus::Degenerate);

        // identical configurations: the empty path (all three pieces of zero length)
        if (d <= 1e-12 * std::max(1.0, start.position.norm()) && v1.dot(v2) >= 1.0 - 1e-15)
        {
            if (variant != CSCVariant::ShortShort)
                return fail(CSCStatus::Degenerate);
            CSCPath p = pathForDirection(start, goal, variant, v1);
            p.straight = 0.0;
            p.residual = d;
            p.arc1.angle = p.arc2.angle = 0.0;
            p.theta1 = p.theta2 = 0.0;
            // Arcs of angle 0 lie in whichever plane was picked through the tangent; their radii
            // are taken from the planes as stored, so that radius and plane agree however steep
            // the model's r(psi) (a load factor a hair above 1) amplifies the rounding of a plane
            // picked through nearly equal directions. Both arcs start at the start.
            for (int k = 0; k < 2; ++k)
            {
                CircularArc &a = k == 0 ? p.arc1 : p.arc2;
                a.radius = model_.radius(k, a.normal());
                a.centre = start.position - a.radius * a.radial;
            }
            p.status = CSCStatus::Ok;
            if (accept != nullptr && !(*accept)(p))
            {
                filtered->refused = true;  // the empty path is the only root, and it is refused
                return fail(CSCStatus::NotConverged);
            }
            return p;
        }

        const Problem pb{&model_, D, v1, v2, s1, s2};
        // The cone where a well-separated pair's roots lie, within asin(4 rmax / d) of unit(D)
        // (docs/method.md section 11), grown by a lattice cell: the cosine of its half-angle;
        // and whether a half turn of either arc (x = -v_i) lies in it, next to which alone such
        // a pair's variant can have a second root (docs/method.md section 5).
        const double rmax = model_.maxRadius();
        const PairBounds &pair = screen.boundsFor(model_, D, v1, v2);
        const double rootConeSine = pair.chordSine;  // of asin(4 rmax / d)
        const double rootCone = std::asin(rootConeSine) + screeningCellRadius;
        const double cosRootCone = rootCone < pi ? std::cos(rootCone) : -2.0;
        const bool halfTurnInRootCone = (-v1).dot(D) >= cosRootCone * d || (-v2).dot(D) >= cosRootCone * d;
        // The cone the screens search: within the pair's beta of unit(D), which bounds each chord
        // by its arc's turn as well (pairBounds), grown by a lattice cell; the whole sphere up to
        // 4 rmax, where beta is pi. (Which pairs are close and which half turns lie in the cone
        // above are measured rules, docs/method.md section 5, and keep asin(4 rmax / d).)
        const double screenCone = pair.beta + screeningCellRadius;
        const double cosScreenCone = screenCone < pi ? std::cos(screenCone) : -2.0;
        // A close pair's roots can lie anywhere on the sphere: it is screened whole. Beyond
        // 4 rmax, where the cone is narrower than a hemisphere grown by a cell, a pair with
        // neither half turn in it has one root a variant and is solved as a well-separated one.
        // A close pair's screen follows its first start, which then backtracks no further than
        // the screened starts do: 12 halvings cost up to 12 evaluations an iteration where the
        // first start is lost (measured on 8 x 3000 close pairs: the same shortest roots).
        const bool close = d < options_.multiStartSeparation * rmax && (d <= 4.0 * rmax || halfTurnInRootCone);
        const bool secondSearch = filtered != nullptr && filtered->secondSearch;
        const NewtonLimits primary{tol, minStraight, options_.maxIterations, close ? 3 : 12, false, kLeavingPrimary,
                                   kLanding};
        const NewtonLimits extra{tol, minStraight, std::min(options_.maxIterations, 12), 3, true, kLeavingExtra,
                                 d > 4.0 * rmax ? kWellSeparatedLanding : kLanding};
        // The path of a root, its status from its closure and its straight segment.
        auto pathOf = [&](const Root &r) {
            CSCPath p = pathForDirection(start, goal, variant, r.x);
            const bool allFinite = p.arc1.centre.allFinite() && p.arc2.centre.allFinite() &&
                                   p.arc1.radial.allFinite() && p.arc2.radial.allFinite() &&
                                   std::isfinite(p.straight) && std::isfinite(p.arc1.radius) &&
                                   std::isfinite(p.arc2.radius);
            p.status = allFinite && p.residual <= 10.0 * tol && p.straight > minStraight ? CSCStatus::Ok
                                                                                           : CSCStatus::NotConverged;
            return p;
        };
        Root best;  // the shortest root (accepted by the caller's filter, when there is one)
        CSCPath bestPath;
        Root shortestFound;  // the shortest root found, accepted or not
        bool anyReversed = false, anyRefused = false;
        int totalIterations = 0;
        KnownRoots known;
        auto tryStart = [&](const Eigen::Vector3d &x0, bool isPrimary, const Evaluation *atStart = nullptr) {
            const Root r = newton(pb, x0, isPrimary, isPrimary ? primary : extra, known, atStart);
            totalIterations += r.iterations;
            anyReversed = anyReversed || (!r.converged && !(r.S > minStraight) && !known.near(r.x));
            if (r.converged)
                known.add(r.x);
            if (r.converged && r.length < shortestFound.length)
                shortestFound = r;
            if (!r.converged || !(r.length < best.length - 1e-9 * scale))
                return;
            if (accept != nullptr)
            {
                // the path's own length, not Newton's: where x is along the tangent (goal along
                // the separation, or straight behind) the two can differ by a loop's rounding
                CSCPath p = pathOf(r);
                if (!p.ok() || !(p.length() < cutoff))
                    return;  // it cannot beat the caller's best: not asked
                // a refused root does not end the search: a longer root of the variant may be
                // accepted (the rest of a pitch-limited path from a point on its first arc is
                // one), so it is no bound on the starts still to try
                if (!(*accept)(p))
                {
                    anyRefused = true;
                    return;
                }
                bestPath = std::move(p);
            }
            best = r;
        };
        // The answer: the best root's path (built already for the filter, where there is one),
        // or a failure with \e none when no root qualifies.
        auto finish = [&](CSCStatus none) {
            if (!best.converged)
                return fail(none);
            CSCPath p = accept != nullptr ? std::move(bestPath) : pathOf(best);
            if (!p.ok())
                return fail(CSCStatus::NotConverged);
            p.iterations = totalIterations;
            return p;
        };
        std::array<ScreenedStart, kMaxScreenedStarts> starts;
        // Screened starts, in increasing order of the lower bound on a root in their lattice
        // cell: a start whose bound cannot beat the best root found (or the caller's cutoff)
        // is not tried, for every root it could lead to is no shorter.
        auto tryScreened = [&](double minCosToD) {
            screen.prepare(model_, v1, v2, D, minCosToD);
            const std::size_t n = screenedStarts(pb, screen, starts.data(), minCosToD);
            for (std::size_t i = 0; i < n; ++i)
            {
                if (starts[i].bound >= std::min(best.length, cutoff))
                    break;
                const Evaluation atStart = screen.evaluationAt(starts[i].lattice, pb);
                tryStart(starts[i].x, false, &atStart);
            }
        };

        if (secondSearch)
        {
            // The second search of a variant whose shortest root was refused, or whose usual
            // starts found no root. The usual starts were tried; now the lattice's directions in
            // the cone where a well-separated pair's roots lie (within asin(4 rmax / d) of
            // unit(D), see below), grown by a cell. A close pair's first search screened the
            // whole sphere already.
            known = filtered->known;
            if (!close)
                tryScreened(cosScreenCone);
            return finish(CSCStatus::NotConverged);
        }
        tryStart(d > 0.0 ? Eigen::Vector3d(D / d) : v1, true);
        // several roots exist only for close pairs: there, Newton also starts from screened
        // directions over the whole sphere (beyond 4 rmax, over the cone of the roots)
        if (close)
            tryScreened(cosScreenCone);
        // Roots next to a half turn of either arc sit in narrow basins. For a well-separated pair
        // x lies within asin(4 rmax / d) of unit(D), so only a -v_i in that cone needs seeds
        // (cos(asin a + 0.15) in closed form). Such a root turns arc i through pi +- 0.6, which
        // bounds its length from below (boundFromTurns): a root already shorter than that, or a
        // caller's cutoff below it, needs no seeds.
        const TurnBounds turns = turnBounds(pair, variant);
        const double a = rootConeSine;
        const double cosCone = close ? -1.0 : std::sqrt(1.0 - a * a) * std::cos(0.15) - a * std::sin(0.15);
        for (int i = 0; i < 2; ++i)
        {
            const Eigen::Vector3d &vi = i == 0 ? v1 : v2;
            if (!(d > 0.0) || (-vi).dot(D) / d < cosCone)
                continue;
            const double halfTurn = pi - 0.6;
            // the same from the root's length, x within 0.6 of -v_i: arc i turns pi - 0.6 or
            // more, the other arc within 0.6 of the angle between its tangent and -v_i
            const double alphaI = i == 0 ? pair.alpha1 : pair.alpha2;
            const double thetaOther = pi - pair.between;
            const double hI = leastRootTurnTerm(i == 0 ? s1 : s2, halfTurn, pi);
            const double hOther = leastRootTurnTerm(i == 0 ? s2 : s1, thetaOther - 0.6, thetaOther + 0.6);
            double bound =
                std::max(boundFromTurns(d, pair.r1, pair.r2, i == 0 ? std::max(turns.phi1, halfTurn) : turns.phi1,
                                        i == 1 ? std::max(turns.phi2, halfTurn) : turns.phi2, 0.0),
                         boundFromProjection(d, pi - alphaI, 0.6, pair.r1, pair.r2, i == 0 ? hI : hOther,
                                             i == 0 ? hOther : hI));
            // and from what the arcs must reach across x there
            if (variant == CSCVariant::ShortShort)
                bound = std::max(bound, boundFromReach(d, pi - alphaI, 0.6, rmax));
            if ((best.converged && best.length <= bound) || cutoff <= bound)
                continue;
            std::array<Eigen::Vector3d, 3> seeds;
            const int n = halfTurnSeeds(pb, i, !close, seeds.data());
            for (int k = 0; k < n; ++k)
                tryStart(seeds[k], false);
        }
        // With a filter and no accepted root: is the shortest root found refused? (Below the
        // cutoff it was asked, and refused; beyond it, it is asked now.) Then another root is
        // sought, whatever the cutoff, so that a bounded search finds what an unbounded one
        // finds below its bound.
        bool shortestRefused = false;
        if (accept != nullptr && !best.converged && shortestFound.converged)
        {
            const CSCPath p = pathOf(shortestFound);
            shortestRefused = p.ok() && (p.length() < cutoff || !(*accept)(p));
        }
        if (!close && !shortestFound.converged)
        {
            // the usual starts failed (a local minimum of |H| can trap them next to a half
            // turn, or the variant has no root): screen the cone where the roots lie; in a
            // filtered search, only once the other variants have had their usual starts, and
            // only if this one can still beat them
            if (filtered != nullptr)
                filtered->unsolved = true;
            else
                tryScreened(cosScreenCone);
        }
        if (filtered != nullptr)
        {
            filtered->refused = anyRefused && !best.converged;
            // the filter refused the shortest root: the caller may screen the cone of the roots
            // for another (a second search, with the cutoff of every variant's first). Every
            // longer root of a well-separated pair that search found lay within 0.62 rad of a
            // half turn (x next to -v_i, where the chord of arc i swings), with that half turn in
            // the cone (docs/method.md section 5): where neither is, the search is not asked.
            filtered->shortestRefused = shortestRefused && !best.converged && !close && halfTurnInRootCone;
            filtered->known = known;
        }
        return finish(anyReversed ? CSCStatus::StraightReversed : CSCStatus::NotConverged);
    }

    bool pathExistenceAssured(const RadiusModel &model, const Configuration &start, const Configuration &goal)
    {
        const double separation = (goal.position - start.position).norm();
        return separation > 4.0 * model.maxRadius() && separation <= PathBounds::maxSeparation;
    }

    CSCSolution CSCSolver::solve(const Configuration &start, const Configuration &goal) const
    {
        checkPairInRange(start, goal, "CSCSolver::solve");
        CSCSolution sol;
        PairScreen screen;
        double best = std::numeric_limits<double>::infinity();
        for (CSCVariant v : allVariants)
        {
            CSCPath &p = sol.variants[static_cast<int>(v)];
            p = solveVariant(start, goal, v, screen, std::numeric_limits<double>::infinity(), nullptr);
            if (p.ok() && p.length() < best)
            {
                best = p.length();
                sol.shortestIndex = static_cast<int>(v);
            }
        }
        return sol;
    }

    double CSCSolver::lengthLowerBound(const Configuration &start, const Configuration &goal, CSCVariant variant) const
    {
        const Eigen::Vector3d D = goal.position - start.position;
        if (!D.allFinite() || !start.direction.allFinite() || !goal.direction.allFinite())
            return 0.0;
        return variantBounds(pairBounds(model_, D, start.direction, goal.direction))[static_cast<int>(variant)];
    }

    double CSCSolver::lengthLowerBound(const Configuration &start, const Configuration &goal) const
    {
        const Eigen::Vector3d D = goal.position - start.position;
        if (!D.allFinite() || !start.direction.allFinite() || !goal.direction.allFinite())
            return 0.0;
        const std::array<double, 4> b = variantBounds(pairBounds(model_, D, start.direction, goal.direction));
        return *std::min_element(b.begin(), b.end());
    }

    CSCPath CSCSolver::solveShortest(const Configuration &start, const Configuration &goal) const
    {
        return solveShortest(start, goal, PathFilter());
    }

    CSCPath CSCSolver::solveShortest(const Configuration &start, const Configuration &goal, const PathFilter &accept,
                                     double bound) const
    {
        checkPairInRange(start, goal, "CSCSolver::solveShortest");
        PairScreen screen;
        return solveShortestWith(start, goal, accept, bound, screen);
    }

    CSCPath CSCSolver::solveShortestWith(const Configuration &start, const Configuration &goal,
                                         const PathFilter &accept, double bound, PairScreen &screen) const
    {
        // the variants in increasing order of their lower bounds
        std::array<std::pair<double, CSCVariant>, 4> order;
        const Eigen::Vector3d D = goal.position - start.position;
        const bool finiteInput = D.allFinite() && start.direction.allFinite() && goal.direction.allFinite();
        const std::array<double, 4> bounds =
            finiteInput ? variantBounds(screen.boundsFor(model_, D, start.direction, goal.direction))
                        : std::array<double, 4>{};
        for (int i = 0; i < 4; ++i)
            order[i] = {bounds[static_cast<int>(allVariants[i])], allVariants[i]};
        std::sort(order.begin(), order.end(),
                  [](const auto &a, const auto &b) { return a.first < b.first || (a.first == b.first && a.second < b.second); });

        CSCPath best;  // the shortest accepted so far
        double bestLength = bound;
        bool found = false, refused = false, longerThanBound = false, cutoffUsed = false;
        std::size_t next = 0;
        CSCPath shortShort;
        shortShort.status = CSCStatus::Unsolved;
        // Two passes: the usual starts for every variant that can win, then, with the best
        // accepted length of the first pass as their cutoff, the cone where a well-separated
        // pair's roots lie for the variants whose shortest root the filter refused (a longer
        // root may pass) or whose usual starts found no root (a close pair's first pass
        // screened the whole sphere already).
        std::array<FilteredSearch, 4> searches;
        auto consider = [&](const CSCPath &p) {
            if (!p.ok())
                return;
            if (!(p.length() < bestLength))
            {
                longerThanBound = longerThanBound || !(p.length() < bound);
                return;
            }
            best = p;
            bestLength = p.length();
            found = true;
        };
        for (; next < order.size() && order[next].first < bestLength; ++next)
        {
            // the best accepted length is the cutoff: roots that cannot beat it are not sought
            const CSCVariant v = order[next].second;
            // with a finite cutoff a variant that fails may still have roots beyond it
            cutoffUsed = cutoffUsed || std::isfinite(bestLength);
            FilteredSearch &search = searches[next];
            search.accept = &accept;
            const CSCPath p = solveVariant(start, goal, v, screen, bestLength, &search);
            refused = refused || search.refused;
            if (v == CSCVariant::ShortShort)
                shortShort = p;
            consider(p);
        }
        for (std::size_t i = 0; i < next; ++i)
        {
            if (!(searches[i].shortestRefused || searches[i].unsolved) || !(order[i].first < bestLength))
                continue;
            searches[i].secondSearch = true;
            consider(solveVariant(start, goal, order[i].second, screen, bestLength, &searches[i]));
        }
        if (found)
            return best;
        // nothing qualifies: say why
        const bool unsolvedLeft = next < order.size();
        if (refused || unsolvedLeft || longerThanBound || cutoffUsed)
        {
            CSCPath none = shortShort.status == CSCStatus::Unsolved ? CSCPath() : shortShort;
            none.variant = CSCVariant::ShortShort;
            none.start = start;
            none.goal = goal;
            none.status = refused ? CSCStatus::Refused : CSCStatus::BeyondBound;
            return none;
        }
        return shortShort;  // every variant solved and none ok: its status says why
    }

    ScaledPairSolver::ScaledPairSolver(const CSCSolver &solver, const Configuration &start, const Configuration &goal)
      : solver_(solver), start_(start), goal_(goal), screen_(new CSCSolver::PairScreen)
    {
        checkPairInRange(start, goal, "ScaledPairSolver");
    }

    ScaledPairSolver::~ScaledPairSolver() = default;
    ScaledPairSolver::ScaledPairSolver(ScaledPairSolver &&) noexcept = default;
    ScaledPairSolver &ScaledPairSolver::operator=(ScaledPairSolver &&) noexcept = default;

    CSCPath ScaledPairSolver::solveShortest(double k)
    {
        if (!(k > 0.0) || !std::isfinite(k))
            throw std::invalid_argument("ScaledPairSolver::solveShortest: the scale must be finite and positive, got " +
                                        std::to_string(k));
        const Eigen::Vector3d &p0 = start_.position;
        Configuration goal = goal_;
        goal.position = p0 + (goal_.position - p0) / k;
        screen_->forgetSeparation();
        CSCPath p = magnified(solver_.solveShortestWith(start_, goal, CSCSolver::PathFilter(),
                                                        std::numeric_limits<double>::infinity(), *screen_),
                              p0, k);
        p.start = start_;
        p.goal = goal_;
        return p;
    }
}  // namespace csc3d
