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
    }  // namespace

    /** Types of the solver's internals that CSCSolver::PairScreen holds, which has external
        linkage: named, so that they are not in the unnamed namespace (-Wsubobject-linkage). */
    namespace internal
    {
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
    }  // namespace internal

    namespace
    {
        using internal::ArcTerm;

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

        /** One run of Newton's method on H(q) = q - X(q / |q|) = 0, q = S x, with a trust region
            and a backtracking line search on |H|; a damped fixed-point step where no step
            descends. A run that converges to a root in \e known, stagnates or leaves the roots
            behind is given up (docs/method.md section 5). Each step of the method is a member. */
        class NewtonRun
        {
        public:
            NewtonRun(const Problem &pb, const NewtonLimits &lim, const KnownRoots &known)
              : pb_(pb), lim_(lim), known_(known)
            {
            }

            /** The run from the direction \e x0 (the primary start takes one fixed-point step
                first), with \e atStart the evaluation at x0 when it is known already. */
            Root run(const Eigen::Vector3d &x0, bool fixedPointStart, const Evaluation *atStart)
            {
                start(x0, fixedPointStart, atStart);
                for (; it_ < lim_.maxIterations && hn_ > lim_.tol && std::isfinite(hn_); ++it_)
                {
                    // a start whose Newton steps keep failing sits in a local minimum of |H| (next
                    // to a half turn, typically): give it up rather than creep with fixed-point steps
                    if (stalled_ >= kStalledSteps)
                        break;
                    if (!step())
                        break;
                }
                return result();
            }

        private:
            /** Newton steps that fail to descend in a row before the start is given up. */
            static constexpr int kStalledSteps = 4;
            /** The trust region: a step of more than this fraction of |q| would leap between the
                basins of different roots. */
            static constexpr double kTrustRegion = 0.3;
            /** The line search's sufficient decrease: |H| must fall by this times the step. */
            static constexpr double kSufficientDecrease = 1e-4;

            /** The first iterate: the primary start takes one fixed-point step, q = X(x0); the
                other starts keep their direction, so that each explores its own basin, with
                S = X(x0) . x0. */
            void start(const Eigen::Vector3d &x0, bool fixedPointStart, const Evaluation *atStart)
            {
                if (atStart != nullptr)
                    ev_ = *atStart;
                else
                    evaluate(pb_, x0, ev_);
                q_ = x0 * std::max(pb_.D.norm(), 1.0);
                if (fixedPointStart && ev_.X.norm() > lim_.minStraight && finite(ev_.X))
                    q_ = ev_.X;
                else if (!fixedPointStart && std::isfinite(ev_.X.dot(x0)))
                    q_ = x0 * std::max(ev_.X.dot(x0), 0.05 * std::max(pb_.D.norm(), 1.0));
                qn_ = q_.norm();
                // another start keeps its direction as it is when that is a unit vector; a start
                // left where it was (off the half turns already) is evaluated already
                const bool keep =
                    !fixedPointStart && std::abs(x0.squaredNorm() - 1.0) <= 4.0 * std::numeric_limits<double>::epsilon();
                x_ = offSingular(keep ? x0 : Eigen::Vector3d(q_ / qn_), pb_.v1, pb_.v2);
                q_ = x_ * qn_;
                if (x_ != x0)
                    evaluate(pb_, x_, ev_);
                H_ = q_ - ev_.X;
                hn_ = H_.norm();
                earlier_ = {hn_, hn_};
                closure_ = hn_ / qn_;
            }

            /** One iteration; false when the run ends (given up, or no step can be taken). */
            bool step()
            {
                Eigen::Vector3d delta = -H_;  // a fixed-point step, where J is singular
                Eigen::Vector3d nd;
                const bool newtonStep = newtonStepOf(pb_, x_, ev_, qn_, H_, nd) && finite(nd);
                if (newtonStep)
                    delta = nd;
                const double maxStep = kTrustRegion * qn_;
                const double dn = delta.norm();
                if (newtonStep && landsNextToKnownRoot(delta))
                    return givenUp();
                if (dn > maxStep)
                    delta *= maxStep / dn;
                const bool accepted = lineSearch(delta);
                stalled_ = accepted ? 0 : stalled_ + 1;
                if (!accepted)
                {
                    if (stalled_ == 1 && cycles())
                        return givenUp();
                    if (!fixedPointStep())
                        return false;
                }
                q_ = qt_;
                qn_ = qtn_;
                x_ = q_ / qn_;
                ev_ = trial_;
                H_ = Ht_;
                hn_ = htn_;
                return !headingForKnownRoot() && !stagnates() && !leavesTheRoots();
            }

            /** A whole Newton step that lands next to a root found already, inside the trust
                region or beyond it: the run is heading for that root (docs/method.md section 5). */
            bool landsNextToKnownRoot(const Eigen::Vector3d &delta) const
            {
                if (known_.n == 0 || nextToHalfTurn(ev_))
                    return false;
                const Eigen::Vector3d landing = q_ + delta;
                const double ln = landing.norm();
                return ln > lim_.minStraight && known_.near(landing / ln, lim_.landing);
            }

            /** Backtracks along \e delta from q until |H| descends enough; the trial iterate is
                left in qt_, Ht_, trial_. */
            bool lineSearch(const Eigen::Vector3d &delta)
            {
                double alpha = 1.0;
                for (int ls = 0; ls < lim_.lineSearchSteps; ++ls, alpha *= 0.5)
                {
                    qt_ = q_ + alpha * delta;
                    qtn_ = qt_.norm();
                    if (!(qtn_ > lim_.minStraight) || !std::isfinite(qtn_))
                        continue;
                    // an exact half turn (x = -v) evaluates to infinity and is refused here
                    const Eigen::Vector3d xt = qt_ / qtn_;
                    evaluate(pb_, xt, trial_);
                    Ht_ = qt_ - trial_.X;
                    htn_ = Ht_.norm();
                    if (std::isfinite(htn_) && htn_ < (1.0 - kSufficientDecrease * alpha) * hn_)
                        return true;
                }
                return false;
            }

            /** No descent: the run sits in a local minimum of |H|. One it has left by a
                fixed-point step before (the same direction, to kSameMinimumAngle) is a cycle:
                the run comes back to it again and again. */
            bool cycles()
            {
                if (minima_.near(x_, kSameMinimumAngle))
                    return true;
                minima_.add(x_);
                return false;
            }

            /** A damped fixed-point step x <- unit(x + unit(X)) keeps the iteration moving
                (docs/method.md section 4); Newton resumes from there. False where it cannot. */
            bool fixedPointStep()
            {
                const double Xn = ev_.X.norm();
                if (!(Xn > lim_.minStraight) || !finite(ev_.X))
                    return false;
                Eigen::Vector3d xt = (x_ + ev_.X / Xn).normalized();
                if (!finite(xt))
                    return false;
                xt = offSingular(xt, pb_.v1, pb_.v2);
                evaluate(pb_, xt, trial_);
                qtn_ = trial_.X.norm();
                if (!(qtn_ > lim_.minStraight) || !std::isfinite(qtn_))
                    return false;
                qt_ = qtn_ * xt;
                Ht_ = qt_ - trial_.X;
                htn_ = Ht_.norm();
                return true;
            }

            /** The iterate is at a root found already, or in its basin of quadratic convergence. */
            bool headingForKnownRoot()
            {
                if (known_.near(x_) || (hn_ < KnownRoots::kConvergingResidual * qn_ && known_.near(x_, KnownRoots::kBasin)))
                    return !givenUp();
                return false;
            }

            /** |H| has not fallen enough over two iterations (docs/method.md section 5). */
            bool stagnates()
            {
                if (lim_.giveUpStagnant && it_ + 1 >= kStagnantFrom && hn_ > kStagnantResidual * qn_ &&
                    hn_ > kStagnantRatio * earlier_[0])
                    return !givenUp();
                earlier_ = {earlier_[1], hn_};
                return false;
            }

            /** The closure |H| / |q| has grown for kLeavingRises iterations running, far from any
                root: the run is leaving the roots behind (docs/method.md section 5). */
            bool leavesTheRoots()
            {
                const double nextClosure = hn_ / qn_;
                rises_ = nextClosure > closure_ ? rises_ + 1 : 0;
                closure_ = nextClosure;
                if (it_ + 1 >= lim_.leaving.from && closure_ > lim_.leaving.closure && rises_ >= kLeavingRises &&
                    !nextToHalfTurn(ev_))
                    return !givenUp();
                return false;
            }

            /** Ends the run in this iteration, which counts. */
            bool givenUp()
            {
                ++it_;
                return false;
            }

            /** The root the run ends at, with its closure residual |X(x) - S x|, S = X . x
                (docs/method.md section 4). */
            Root result() const
            {
                Root root;
                root.x = x_;
                root.iterations = it_;
                root.S = ev_.X.dot(x_);
                const double residual = (ev_.X - root.S * x_).norm();
                root.converged = hn_ <= lim_.tol && residual <= lim_.tol && root.S > lim_.minStraight && finite(x_) &&
                                 !known_.near(x_);
                if (root.converged)
                    root.length = lengthOf(pb_, ev_, x_);
                return root;
            }

            const Problem &pb_;
            const NewtonLimits &lim_;
            const KnownRoots &known_;
            Evaluation ev_, trial_;      // at the iterate, and at the trial iterate
            Eigen::Vector3d q_, x_, H_;  // q = S x, its direction, and H(q)
            double qn_ = 0.0, hn_ = 0.0;
            Eigen::Vector3d qt_, Ht_;  // the trial iterate and its H
            double qtn_ = 0.0, htn_ = 0.0;
            int it_ = 0;
            int stalled_ = 0;                 // consecutive iterations in which no Newton step descended
            std::array<double, 2> earlier_{};  // |H| two iterations and one iteration back
            double closure_ = 0.0;            // |H| / |q|, and for how many iterations running it grew
            int rises_ = 0;
            DirectionSet<8> minima_;  // the local minima of |H| the run has left by a fixed-point step
        };

        /** Newton's method from the direction \e x0: NewtonRun(pb, lim, known).run(...). */
        Root newton(const Problem &pb, const Eigen::Vector3d &x0, bool fixedPointStart, const NewtonLimits &lim,
                    const KnownRoots &known, const Evaluation *atStart = nullptr)
        {
            return NewtonRun(pb, lim, known).run(x0, fixedPointStart, atStart);
        }
    }  // namespace
}  // namespace csc3d

#endif
