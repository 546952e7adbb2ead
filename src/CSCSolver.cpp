#include "csc3d/CSCSolver.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

namespace csc3d
{
    namespace
    {
        constexpr double kPi = 3.14159265358979323846;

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

        /** Geometry of one arc for a given straight direction x: everything X(x) needs. */
        struct ArcTerm
        {
            double c;            // cos theta = v . x
            double sn;           // sin theta = |x x v|
            double t;            // tan(theta / 2)
            double r;            // radius of the arc's plane
            Eigen::Vector3d e;   // unit (x - c v) / sn: in-plane perpendicular to v, toward x
            Eigen::Vector3d gt;  // gradient of t on the sphere (tangential)
            Eigen::Vector3d gr;  // gradient of r on the sphere (tangential)
        };

        /** Evaluates arc \e arc (0 or 1) whose fixed tangent is \e v. */
        void evaluateArc(const RadiusModel &model, int arc, const Eigen::Vector3d &v, const Eigen::Vector3d &x,
                         bool gradients, ArcTerm &a)
        {
            a.c = std::max(-1.0, std::min(1.0, v.dot(x)));
            const Eigen::Vector3d n = x.cross(v);
            a.sn = n.norm();
            const bool planeDefined = a.sn > 1e-300;
            if (planeDefined)
                a.e = (x - a.c * v) / a.sn;
            else
                a.e = leastTiltPerpendicular(v);
            // tan(theta/2) in the form that is accurate on each side of a quarter turn
            if (a.c >= 0.0)
                a.t = a.sn / (1.0 + a.c);
            else
                a.t = planeDefined ? (1.0 - a.c) / a.sn : std::numeric_limits<double>::infinity();

            double sigma;
            if (planeDefined)
                sigma = std::min(1.0, std::hypot(n.x(), n.y()) / a.sn);
            else
                sigma = std::min(1.0, std::abs(v.z()));
            double drds = 0.0;
            a.r = model.radius(arc, sigma, gradients ? &drds : nullptr);

            if (!gradients)
                return;
            if (!planeDefined)
            {
                a.gt.setZero();
                a.gr.setZero();
                return;
            }
            // grad theta = (c x - v) / sn on the sphere, and d tan(theta/2)/d theta = (1 + t^2) / 2
            a.gt = (0.5 * (1.0 + a.t * a.t) / a.sn) * (a.c * x - v);
            if (drds != 0.0 && sigma > 1e-12 && sigma < 1.0)
            {
                // sigma = sqrt(1 - uz^2), uz = nz / sn; grad nz = v x ez, grad sn = (x - c v) / sn = e
                const double uz = n.z() / a.sn;
                const Eigen::Vector3d gnz(v.y(), -v.x(), 0.0);
                const Eigen::Vector3d guz = (gnz - uz * a.e) / a.sn;
                a.gr = (-drds * uz / sigma) * guz;
            }
            else
                a.gr.setZero();
        }

        /** X(x) of SPEC section 3 and, optionally, its derivative M = dX/dx (tangential part). */
        struct Evaluation
        {
            ArcTerm a1, a2;
            Eigen::Vector3d X;
            Eigen::Matrix3d M;
        };

        void evaluate(const RadiusModel &model, const Eigen::Vector3d &D, const Eigen::Vector3d &v1,
                      const Eigen::Vector3d &v2, double s1, double s2, const Eigen::Vector3d &x, bool jacobian,
                      Evaluation &ev)
        {
            evaluateArc(model, 0, v1, x, jacobian, ev.a1);
            evaluateArc(model, 1, v2, x, jacobian, ev.a2);
            // chord of an arc from v to x: r tan(theta/2) (v + x) = r (sn v + (1 - c) e)
            const Eigen::Vector3d ch1 = ev.a1.sn * v1 + (1.0 - ev.a1.c) * ev.a1.e;
            const Eigen::Vector3d ch2 = ev.a2.sn * v2 + (1.0 - ev.a2.c) * ev.a2.e;
            ev.X = D - s1 * ev.a1.r * ch1 - s2 * ev.a2.r * ch2;
            if (!jacobian)
                return;
            // d/dx [r t (v + x)] = r t I + (v + x) (r grad t + t grad r)^T
            const Eigen::Vector3d g1 = ev.a1.r * ev.a1.gt + ev.a1.t * ev.a1.gr;
            const Eigen::Vector3d g2 = ev.a2.r * ev.a2.gt + ev.a2.t * ev.a2.gr;
            ev.M = -(s1 * ev.a1.r * ev.a1.t + s2 * ev.a2.r * ev.a2.t) * Eigen::Matrix3d::Identity();
            ev.M.noalias() -= s1 * (v1 + x) * g1.transpose();
            ev.M.noalias() -= s2 * (x + v2) * g2.transpose();
        }

        bool finite(const Eigen::Vector3d &v)
        {
            return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
        }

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

        struct Root
        {
            bool converged{false};
            Eigen::Vector3d x{Eigen::Vector3d::UnitX()};
            double S{0.0};
            double residual{std::numeric_limits<double>::infinity()};
            int iterations{0};
        };

        /** Newton's method on H(q) = q - X(q / |q|) = 0, q = S x, from the direction x0. */
        Root newton(const RadiusModel &model, const Eigen::Vector3d &D, const Eigen::Vector3d &v1,
                    const Eigen::Vector3d &v2, double s1, double s2, const Eigen::Vector3d &x0, double tol,
                    double minStraight, int maxIterations)
        {
            Root root;
            Evaluation ev;
            evaluate(model, D, v1, v2, s1, s2, x0, false, ev);
            Eigen::Vector3d q = ev.X;  // one fixed-point step from x0
            double qn = q.norm();
            if (!(qn > minStraight) || !finite(q))
            {
                q = x0 * std::max(D.norm(), 1.0);
                qn = q.norm();
            }
            Eigen::Vector3d x = q / qn;
            evaluate(model, D, v1, v2, s1, s2, x, true, ev);
            Eigen::Vector3d H = q - ev.X;
            double hn = H.norm();
            int it = 0;
            for (; it < maxIterations && hn > tol; ++it)
            {
                // J = I - M (I - x x^T) / |q|
                const Eigen::Matrix3d P = (Eigen::Matrix3d::Identity() - x * x.transpose()) / qn;
                const Eigen::Matrix3d J = Eigen::Matrix3d::Identity() - ev.M * P;
                bool invertible = false;
                Eigen::Matrix3d Jinv;
                double det;
                J.computeInverseAndDetWithCheck(Jinv, det, invertible, 1e-14);
                Eigen::Vector3d delta;
                if (invertible && finite(Jinv.col(0)) && finite(Jinv.col(1)) && finite(Jinv.col(2)))
                    delta = -Jinv * H;
                else
                    delta = -H;  // a fixed-point step
                // backtracking line search on |H|
                double alpha = 1.0;
                bool accepted = false;
                Evaluation trial;
                Eigen::Vector3d qt, Ht;
                double qtn = 0.0, htn = 0.0;
                for (int ls = 0; ls < 12; ++ls, alpha *= 0.5)
                {
                    qt = q + alpha * delta;
                    qtn = qt.norm();
                    if (!(qtn > minStraight) || !std::isfinite(qtn))
                        continue;
                    const Eigen::Vector3d xt = offSingular(qt / qtn, v1, v2);
                    qt = xt * qtn;
                    evaluate(model, D, v1, v2, s1, s2, xt, true, trial);
                    Ht = qt - trial.X;
                    htn = Ht.norm();
                    if (std::isfinite(htn) && htn < (1.0 - 1e-4 * alpha) * hn)
                    {
                        accepted = true;
                        break;
                    }
                }
                if (!accepted)
                {
                    // no descent: a damped fixed-point step x <- unit(x + unit(X)) keeps the
                    // iteration moving (SPEC's method), Newton resumes from there
                    const double Xn = ev.X.norm();
                    if (!(Xn > minStraight) || !finite(ev.X))
                        break;
                    Eigen::Vector3d xt = (x + ev.X / Xn).normalized();
                    if (!finite(xt))
                        break;
                    xt = offSingular(xt, v1, v2);
                    evaluate(model, D, v1, v2, s1, s2, xt, true, trial);
                    qt = trial.X.norm() * xt;
                    qtn = qt.norm();
                    if (!(qtn > minStraight))
                        break;
                    Ht = qt - trial.X;
                    htn = Ht.norm();
                }
                q = qt;
                qn = qtn;
                x = q / qn;
                ev = trial;
                H = Ht;
                hn = htn;
            }
            root.x = x;
            root.iterations = it;
            // closure residual of SPEC: |X(x) - S x| with S = X . x
            root.S = ev.X.dot(x);
            root.residual = (ev.X - root.S * x).norm();
            root.converged = hn <= tol && root.residual <= tol && root.S > minStraight && finite(x);
            return root;
        }

        /** Deterministic directions spread over the sphere (a Fibonacci lattice). */
        const std::array<Eigen::Vector3d, 24> &sphereDirections()
        {
            static const std::array<Eigen::Vector3d, 24> dirs = [] {
                std::array<Eigen::Vector3d, 24> d;
                const double golden = kPi * (3.0 - std::sqrt(5.0));
                for (int i = 0; i < 24; ++i)
                {
                    const double z = 1.0 - (2.0 * i + 1.0) / 24.0;
                    const double rr = std::sqrt(1.0 - z * z);
                    d[i] = Eigen::Vector3d(rr * std::cos(golden * i), rr * std::sin(golden * i), z);
                }
                return d;
            }();
            return dirs;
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
        const Eigen::Vector3d D = goal.position - start.position;
        Evaluation ev;
        evaluate(model_, D, v1, v2, s1, s2, x, false, ev);
        const ArcTerm &a1 = ev.a1, &a2 = ev.a2;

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
        path.arc1.angle = s1 > 0 ? path.theta1 : 2.0 * kPi - path.theta1;
        // second arc: centre pf - s2 r2 e2, starting radial s2 (c2 e2 - sn2 v2), tangent x
        path.arc2.radius = a2.r;
        path.arc2.centre = goal.position - s2 * a2.r * a2.e;
        path.arc2.radial = s2 * (a2.c * a2.e - a2.sn * v2);
        path.arc2.startTangent = x;
        path.arc2.angle = s2 > 0 ? path.theta2 : 2.0 * kPi - path.theta2;
        // a short arc of zero angle has an undefined plane; a long one is a full loop in the
        // least-tilted plane through the tangent (see leastTiltPerpendicular)
        path.status = CSCStatus::NotConverged;
        return path;
    }

    CSCPath CSCSolver::solve(const Configuration &start, const Configuration &goal, CSCVariant variant) const
    {
        const double s1 = static_cast<double>(firstArcSense(variant));
        const double s2 = static_cast<double>(secondArcSense(variant));
        const Eigen::Vector3d &v1 = start.direction, &v2 = goal.direction;
        const Eigen::Vector3d D = goal.position - start.position;
        const double d = D.norm();
        const double scale = std::max(1.0, d);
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
        if (!D.allFinite() || !v1.allFinite() || !v2.allFinite())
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
            p.status = CSCStatus::Ok;
            return p;
        }

        std::array<Eigen::Vector3d, 32> starts;
        std::size_t nStarts = 0;
        starts[nStarts++] = offSingular(d > 0.0 ? Eigen::Vector3d(D / d) : v1, v1, v2);
        const bool close = d < options_.multiStartSeparation * model_.maxRadius();
        if (close)
        {
            for (const Eigen::Vector3d &e : {v1, v2, Eigen::Vector3d((v1 + v2).normalized())})
                if (finite(e))
                    starts[nStarts++] = offSingular(e, v1, v2);
            for (const Eigen::Vector3d &e : sphereDirections())
                if (nStarts < starts.size())
                    starts[nStarts++] = offSingular(e, v1, v2);
        }

        Root best;
        double bestLength = std::numeric_limits<double>::infinity();
        bool anyReversed = false;
        int totalIterations = 0;
        for (std::size_t i = 0; i < nStarts; ++i)
        {
            const Root r = newton(model_, D, v1, v2, s1, s2, starts[i], tol, minStraight, options_.maxIterations);
            totalIterations += r.iterations;
            if (!r.converged)
            {
                if (!(r.S > minStraight))
                    anyReversed = true;
                continue;
            }
            const CSCPath p = pathForDirection(start, goal, variant, r.x);
            const double L = p.arc1.length() + p.straight + p.arc2.length();
            if (L < bestLength - 1e-9 * scale)
            {
                bestLength = L;
                best = r;
            }
        }
        if (!std::isfinite(bestLength))
            return fail(anyReversed ? CSCStatus::StraightReversed : CSCStatus::NotConverged);
        CSCPath p = pathForDirection(start, goal, variant, best.x);
        p.iterations = totalIterations;
        const bool allFinite = p.arc1.centre.allFinite() && p.arc2.centre.allFinite() && p.arc1.radial.allFinite() &&
                               p.arc2.radial.allFinite() && std::isfinite(p.straight) &&
                               std::isfinite(p.arc1.radius) && std::isfinite(p.arc2.radius);
        if (!allFinite)
            return fail(CSCStatus::NotConverged);
        p.status = p.residual <= 10.0 * tol && p.straight > minStraight ? CSCStatus::Ok : CSCStatus::NotConverged;
        return p;
    }

    CSCSolution CSCSolver::solve(const Configuration &start, const Configuration &goal) const
    {
        CSCSolution sol;
        double best = std::numeric_limits<double>::infinity();
        for (CSCVariant v : allVariants)
        {
            CSCPath &p = sol.variants[static_cast<int>(v)];
            p = solve(start, goal, v);
            if (p.ok() && p.length() < best)
            {
                best = p.length();
                sol.shortestIndex = static_cast<int>(v);
            }
        }
        return sol;
    }
}  // namespace csc3d
