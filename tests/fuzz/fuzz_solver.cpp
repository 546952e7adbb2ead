// Fuzz target: the CSC solver on hostile doubles.
//
// The bytes decode into two configurations (positions and directions), a vehicle, a radius
// model (plane-dependent, fixed or given) and sometimes solver options. Values include NaN,
// infinities, huge, tiny and subnormal numbers and zeros; directions are built to be zero,
// vertical, parallel or antiparallel to each other, along the separation, or a hair apart;
// goals coincide with the start, sit a hair away, or straight ahead. Construction goes through
// the public API (std::invalid_argument is the documented refusal). Occasionally the
// configuration's public fields are set directly, bypassing the checks of its constructor
// (with directions that are not unit vectors only crashes and sanitizer reports count: the
// solver takes a configuration's invariant as given).
//
// Every variant is solved. Checked, with abort() on a violation:
//  - no field of any path is NaN, whatever its status;
//  - every ok path closes: its end is within 1e-6 of the goal relative to the size of the
//    problem (max of 1 m, the separation, the coordinates and the radii), its end tangent
//    within 1e-6 of the goal direction, and it starts at the start along the start direction;
//  - every ok path has a finite length, S >= 0, arcs that are circles (unit radial vector
//    perpendicular to the start tangent) and radii that the model prescribes for the planes of
//    its arcs (within 1e-6 relative), inside [minRadius, maxRadius];
//  - shortestIndex names the shortest ok variant;
//  - solveShortest with a filter and a bound returns an accepted path below the bound, no longer
//    than the shortest accepted variant, or none; lengthLowerBound is a number in [0, shortest];
//  - for the plane-dependent model: the Dubins-airplane path has no NaN, and a solved one starts
//    at the start, closes on the goal and keeps its pitch bound; the shortest-flyable path is
//    no longer than it.
#include "FuzzCommon.h"
#include "PathProperties.h"

#include "csc3d/core/Bounds.h"
#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/DubinsAirplaneSolver.h"
#include "csc3d/core/PathFamily.h"

#include <algorithm>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace
{
    using csc3d_fuzz::Decoder;

    /** The start position. */
    Eigen::Vector3d startPosition(Decoder &in)
    {
        switch (in.choice(4))
        {
            case 0:
                return in.vector();
            case 1:
                return Eigen::Vector3d::Zero();
            case 2:
                return in.moderateVector() * in.powerOfTen(0, 12);
            default:
                return in.moderateVector();
        }
    }

    /** A direction, possibly related to \e other (the other direction, or none yet) and to
        the separation \e D. */
    Eigen::Vector3d direction(Decoder &in, const Eigen::Vector3d *other, const Eigen::Vector3d &D)
    {
        switch (in.choice(10))
        {
            case 0:
                return in.vector();
            case 1:
            {
                Eigen::Vector3d e = Eigen::Vector3d::Zero();
                e[in.choice(3)] = in.rarely(128) ? 1.0 : -1.0;
                return e;
            }
            case 2:
                return other ? *other : in.unitFromAngles();
            case 3:
                return other ? Eigen::Vector3d(-*other) : in.unitFromAngles();
            case 4:
                return in.rarely(128) ? D : Eigen::Vector3d(-D);
            case 5:
            {
                // a hair away from the other direction (or from the separation)
                const Eigen::Vector3d base = other ? *other : D;
                return base + in.powerOfTen(-16, -2) * in.unitFromAngles();
            }
            case 6:
                return Eigen::Vector3d::Zero();
            case 7:
                return in.unitFromAngles() * in.powerOfTen(-300, 300);
            case 8:
            {
                // nearly vertical
                Eigen::Vector3d e = in.unitFromAngles() * in.powerOfTen(-16, -1);
                e.z() += in.rarely(128) ? 1.0 : -1.0;
                return e;
            }
            default:
                return in.unitFromAngles();
        }
    }

    /** The goal position, often related to the start \e p0 and its direction \e v1. */
    Eigen::Vector3d goalPosition(Decoder &in, const Eigen::Vector3d &p0, const Eigen::Vector3d &v1)
    {
        switch (in.choice(8))
        {
            case 0:
                return in.vector();
            case 1:
                return p0;  // coincident
            case 2:
                return p0 + in.powerOfTen(-300, -6) * in.unitFromAngles();  // a hair away
            case 3:
                return p0 + in.inRange(0.0, 2000.0) * v1;  // straight ahead (or behind, v1 < 0)
            case 4:
                return p0 + in.inRange(0.0, 1000.0) * in.unitFromAngles();  // close
            case 5:
                return p0 + in.powerOfTen(-3, 15) * in.unitFromAngles();  // any scale
            default:
                return p0 + in.moderateVector();
        }
    }

    /** A vehicle, or none when the decoded values are refused. */
    std::optional<csc3d::Vehicle> vehicle(Decoder &in)
    {
        try
        {
            switch (in.choice(4))
            {
                case 0:
                    return csc3d::Vehicle();
                case 1:
                    return csc3d::Vehicle(in.number(), in.number(), in.number());
                case 2:
                    // a load factor a hair above 1 (rv huge) or very large (rh tiny)
                    return csc3d::Vehicle(in.inRange(0.1, 100.0), 1.0 + in.powerOfTen(-15, 3), in.inRange(0.1, 30.0));
                default:
                    return csc3d::Vehicle(in.inRange(0.5, 60.0), in.inRange(1.001, 5.0), in.inRange(1.0, 25.0));
            }
        }
        catch (const std::invalid_argument &)
        {
            return std::nullopt;
        }
    }

    /** A radius model, or none when the decoded values are refused. */
    std::optional<csc3d::RadiusModel> model(Decoder &in, const csc3d::Vehicle &v)
    {
        try
        {
            switch (in.choice(6))
            {
                case 0:
                    return csc3d::RadiusModel::planeDependent(v, in.number());
                case 1:
                    return csc3d::RadiusModel::planeDependent(v, in.inRange(1.0, 4.0));
                case 2:
                    return csc3d::RadiusModel::fixed(in.rarely(128) ? in.number() : v.rv());
                case 3:
                    return csc3d::RadiusModel::given(in.number(), in.number());
                case 4:
                    return csc3d::RadiusModel::given(in.inRange(1.0, 300.0), in.inRange(1.0, 300.0));
                default:
                    return csc3d::RadiusModel::planeDependent(v);
            }
        }
        catch (const std::invalid_argument &)
        {
            return std::nullopt;
        }
    }

    /** Solver options: the defaults, or tighter or cheaper ones (never a looser tolerance
        than 1e-10, which the closure check below could not hold the solver to). */
    csc3d::SolverOptions options(Decoder &in)
    {
        csc3d::SolverOptions o;
        if (in.rarely(200))
            return o;
        o.relativeTolerance = in.rarely(128) ? 1e-10 : 1e-15;
        o.maxIterations = static_cast<int>(in.choice(61)) - 5;  // including 0 and negative counts
        o.multiStartSeparation = in.rarely(64) ? in.number() : in.inRange(0.0, 8.0);
        return o;
    }

    std::string vec(const Eigen::Vector3d &v)
    {
        std::ostringstream s;
        s.precision(17);
        s << v.x() << "," << v.y() << "," << v.z();
        return s.str();
    }

    /** The problem, as the failure message shows it. */
    std::string describe(const csc3d::Configuration &a, const csc3d::Configuration &b, const csc3d::RadiusModel &m,
                         const csc3d::SolverOptions &o, bool rawFields)
    {
        std::ostringstream s;
        s.precision(17);
        s << "  start " << vec(a.position) << " dir " << vec(a.direction) << "\n  goal  " << vec(b.position)
          << " dir " << vec(b.direction) << (rawFields ? " (fields set directly)" : "") << "\n  model "
          << m.name() << ": vehicle va " << m.vehicle().airspeed() << " eta " << m.vehicle().loadFactor() << " g "
          << m.vehicle().gravity() << " scale " << m.scale() << " radii [" << m.minRadius() << ", "
          << m.maxRadius() << "]\n  options tol " << o.relativeTolerance << " maxIterations " << o.maxIterations
          << " multiStartSeparation " << o.multiStartSeparation;
        return s.str();
    }

    /** The radius the model prescribes in the plane with normal \e n: r(psi) of docs/method.md section 1 in the form
        va^2 / (g (eta^2 - 1)) (sin psi + sqrt(eta^2 - 1 + sin^2 psi)), which is free of the
        cancellation that the form written there suffers for a load factor near 1 (tests/PathProperties.h
        writes out that form and is off by 1e-5 relative at eta = 1 + 1e-11). */
    double prescribedRadius(const csc3d::RadiusModel &m, int arc, const Eigen::Vector3d &n)
    {
        if (m.kind() != csc3d::RadiusModel::Kind::PlaneDependent)
            return m.radius(arc, n);
        const csc3d::Vehicle &v = m.vehicle();
        const double sigma = std::min(1.0, std::hypot(n.x(), n.y()) / n.norm());
        const double e2m1 = (v.loadFactor() - 1.0) * (v.loadFactor() + 1.0);
        return m.scale() * v.airspeed() * v.airspeed() / (v.gravity() * e2m1) * (sigma + std::sqrt(e2m1 + sigma * sigma));
    }

    double maxAbs(const Eigen::Vector3d &v) { return v.cwiseAbs().maxCoeff(); }

    /** \e contract: the configurations meet the solver's precondition (finite or not, their
        directions are unit vectors); \e unitDirections: finite and unit. */
    void checkPath(const csc3d::CSCPath &p, const csc3d::RadiusModel &m, bool contract, bool unitDirections,
                   const char *what)
    {
        const char *name = csc3d::variantName(p.variant);
        if (contract)
            FUZZ_EXPECT(csc3d_test::noNaN(p), "%s %s: a field is NaN (status %s)", what, name,
                        csc3d::statusName(p.status));
        if (!p.ok() || !unitDirections)
            return;
        const double L = p.length();
        FUZZ_EXPECT(std::isfinite(L) && L >= 0.0, "%s %s: ok with length %g", what, name, L);
        FUZZ_EXPECT(std::isfinite(p.straight) && p.straight >= 0.0, "%s %s: ok with S = %g", what, name, p.straight);
        const Eigen::Vector3d D = p.goal.position - p.start.position;
        const double scale = std::max({1.0, D.stableNorm(), maxAbs(p.start.position), maxAbs(p.goal.position), p.r1(),
                                       p.r2()});
        // stableNorm: coordinates and radii may be far beyond 1e154, where norm() overflows
        const csc3d::PathPoint s = p.sample(0.0), e = p.sample(L);
        const double startErr = (s.position - p.start.position).stableNorm();
        const double endErr = (e.position - p.goal.position).stableNorm();
        const double endDirErr = (e.tangent - p.goal.direction).norm();
        const double startDirErr = (s.tangent - p.start.direction).norm();
        FUZZ_EXPECT(startErr <= 1e-6 * scale, "%s %s: starts %.17g m from the start (scale %.17g)", what, name,
                    startErr, scale);
        FUZZ_EXPECT(startDirErr <= 1e-6, "%s %s: start tangent off by %.17g", what, name, startDirErr);
        FUZZ_EXPECT(endErr <= 1e-6 * scale, "%s %s: ends %.17g m from the goal (scale %.17g, residual %.17g)",
                    what, name, endErr, scale, p.residual);
        FUZZ_EXPECT(endDirErr <= 1e-6, "%s %s: end tangent off the goal direction by %.17g", what, name, endDirErr);
        const csc3d::CircularArc *arcs[2] = {&p.arc1, &p.arc2};
        for (int i = 0; i < 2; ++i)
        {
            const double r = arcs[i]->radius;
            FUZZ_EXPECT(std::isfinite(r) && r > 0.0, "%s %s: arc %d radius %g", what, name, i + 1, r);
            FUZZ_EXPECT(r >= m.minRadius() * (1.0 - 1e-12) && r <= m.maxRadius() * (1.0 + 1e-12),
                        "%s %s: arc %d radius %.17g outside [%.17g, %.17g]", what, name, i + 1, r, m.minRadius(),
                        m.maxRadius());
            const double expected = prescribedRadius(m, i, arcs[i]->normal());
            // known bug "arc-plane-noise" (tests/fuzz/regressions/solver/): where x is within
            // rounding of +-v (sin theta tiny), the arc's plane and its radius come from two
            // different rounding-dominated vectors
            const double theta = i == 0 ? p.theta1 : p.theta2;
            if (std::sin(theta) < 1e-6 && csc3d_fuzz::tolerated("arc-plane-noise"))
                continue;
            // a circle: the radial vector is a unit vector perpendicular to the start tangent
            const double skew = std::abs(arcs[i]->radial.dot(arcs[i]->startTangent));
            const double radialNorm = arcs[i]->radial.norm(), tangentNorm = arcs[i]->startTangent.norm();
            FUZZ_EXPECT(skew <= 1e-9 && std::abs(radialNorm - 1.0) <= 1e-9 && std::abs(tangentNorm - 1.0) <= 1e-9,
                        "%s %s: arc %d (turning %.17g rad, theta %.3g) is not a circle: radial . tangent = %.3g, "
                        "|radial| = %.17g, |tangent| = %.17g",
                        what, name, i + 1, arcs[i]->angle, theta, skew, radialNorm, tangentNorm);
            FUZZ_EXPECT(std::abs(r - expected) <= 1e-6 * expected,
                        "%s %s: arc %d (turning %.17g rad, theta %.3g) has radius %.17g but its plane needs %.17g",
                        what, name, i + 1, arcs[i]->angle, theta, r, expected);
        }
    }

    /** The two configurations of an input, and what the solver's contract promises of them. */
    struct Ends
    {
        csc3d::Configuration start, goal;
        /** The fields set directly, bypassing the Configuration constructor. */
        bool rawFields{false};
        /** Finite, with directions that are unit vectors to rounding: the promises of an ok
            path hold. */
        bool unitDirections{false};
        /** The directions meet the solver's precondition (non-finite, or unit vectors). */
        bool contract{false};
    };

    /** The start and goal configurations, or none when the Configuration constructor refuses
        them; a constructed configuration has a unit direction. */
    std::optional<Ends> decodeEnds(Decoder &in)
    {
        Ends e;
        e.rawFields = in.rarely(24);  // bypass the Configuration constructor

        const Eigen::Vector3d p0 = startPosition(in);
        const Eigen::Vector3d v1 = direction(in, nullptr, Eigen::Vector3d::UnitX());
        const Eigen::Vector3d pf = goalPosition(in, p0, v1);
        const Eigen::Vector3d D = pf - p0;
        const Eigen::Vector3d v2 = direction(in, &v1, D);

        csc3d::Configuration &start = e.start, &goal = e.goal;
        if (e.rawFields)
        {
            start.position = p0;
            start.direction = v1;
            goal.position = pf;
            goal.direction = v2;
        }
        else
        {
            try
            {
                start = csc3d::Configuration(p0, v1);
                goal = csc3d::Configuration(pf, v2);
            }
            catch (const std::invalid_argument &)
            {
                return std::nullopt;
            }
            FUZZ_CHECK(std::abs(start.direction.norm() - 1.0) < 1e-14 && std::abs(goal.direction.norm() - 1.0) < 1e-14,
                       "Configuration: direction not unit after normalisation (%.17g, %.17g)", start.direction.norm(),
                       goal.direction.norm());
        }
        // with fields set directly, the promises of an ok path hold only for directions that are
        // unit vectors to rounding (the solver takes the direction as given)
        e.unitDirections = start.position.allFinite() && goal.position.allFinite() && start.direction.allFinite() &&
                           goal.direction.allFinite() && std::abs(start.direction.norm() - 1.0) < 1e-15 &&
                           std::abs(goal.direction.norm() - 1.0) < 1e-15;
        // Configuration's fields set directly may break its invariant (a unit direction), which the
        // solver takes as given: a finite direction that is not a unit vector is outside the
        // contract, and only crashes, hangs and sanitizer reports count there. Non-finite values
        // are inside it (the solver reports them as degenerate).
        auto withinContract = [](const Eigen::Vector3d &v) {
            return !v.allFinite() || std::abs(v.norm() - 1.0) < 1e-15;
        };
        e.contract = withinContract(start.direction) && withinContract(goal.direction);
        return e;
    }

    /** An accepted vehicle has finite radii, 0 < rh <= rv. */
    void checkVehicle(const csc3d::Vehicle &vh)
    {
        FUZZ_CHECK(std::isfinite(vh.rh()) && std::isfinite(vh.rv()) && vh.rh() > 0.0 && vh.rh() <= vh.rv(),
                   "Vehicle(%.17g, %.17g, %.17g) accepted with rh %.17g, rv %.17g", vh.airspeed(), vh.loadFactor(),
                   vh.gravity(), vh.rh(), vh.rv());
    }

    /** Whether \e m shows a known bug that the run steps over. */
    bool knownModelBug(const csc3d::RadiusModel &m)
    {
        // known bug "radius-overflow" (tests/fuzz/regressions/solver/): a finite scale k whose
        // k r(psi) overflows is accepted, and the empty path then has infinite radii and NaN
        if (!std::isfinite(m.maxRadius()) && csc3d_fuzz::tolerated("radius-overflow"))
            return true;
        // known bug "subnormal-radius" (same place): radii so small that r * angle is a subnormal
        // number are accepted, and sampling by arc length then misses the end of an arc
        return m.minRadius() < 1e-290 && csc3d_fuzz::tolerated("subnormal-radius");
    }

    /** Whether the pair is out of the solvers' range: a finite coordinate beyond
        PathBounds::maxCoordinate, or a finite separation beyond PathBounds::maxSeparation. */
    bool outOfRange(const csc3d::Configuration &start, const csc3d::Configuration &goal)
    {
        bool out = false;
        for (const csc3d::Configuration *c : {&start, &goal})
            for (int i = 0; i < 3; ++i)
                out |= std::isfinite(c->position[i]) && std::abs(c->position[i]) > csc3d::PathBounds::maxCoordinate;
        const double separation = (goal.position - start.position).norm();
        out |= std::isfinite(separation) && separation > csc3d::PathBounds::maxSeparation;
        return out;
    }

    /** A pair out of range is refused by every solver with std::invalid_argument. */
    void checkRefusedOutOfRange(const csc3d::Vehicle &vh, const csc3d::RadiusModel &m, const csc3d::SolverOptions &opts,
                                const csc3d::Configuration &start, const csc3d::Configuration &goal)
    {
        const csc3d::CSCSolver refusing(m, opts);
        auto refuses = [](const auto &call) {
            try
            {
                call();
            }
            catch (const std::invalid_argument &)
            {
                return true;
            }
            return false;
        };
        FUZZ_CHECK(refuses([&] { refusing.solve(start, goal); }), "solve took a pair out of range");
        FUZZ_CHECK(refuses([&] { refusing.solveShortest(start, goal); }), "solveShortest took a pair out of range");
        FUZZ_CHECK(refuses([&] { csc3d::solveDubinsAirplane(vh, start, goal); }),
                   "solveDubinsAirplane took a pair out of range");
    }

    /** Every variant of \e sol a valid path or none, and shortestIndex the shortest ok one;
        returns that one's length (infinity when there is none). */
    double checkSolution(const csc3d::CSCSolution &sol, const csc3d::RadiusModel &m, const Ends &e)
    {
        double best = std::numeric_limits<double>::infinity();
        for (const csc3d::CSCPath &p : sol.variants)
        {
            checkPath(p, m, e.contract, e.unitDirections, "solve");
            if (p.ok())
                best = std::min(best, p.length());
        }
        if (sol.shortestIndex >= 0 && e.contract)
        {
            FUZZ_CHECK(sol.variants[sol.shortestIndex].ok() && sol.variants[sol.shortestIndex].length() == best,
                       "shortestIndex %d is not the shortest ok variant", sol.shortestIndex);
            for (const csc3d::PathPoint &q : sol.shortest().samples(7))
                FUZZ_CHECK(!q.position.hasNaN() && !q.tangent.hasNaN(), "a sample of the shortest path is NaN");
        }
        else if (sol.shortestIndex < 0)
        {
            FUZZ_CHECK(!std::isfinite(best), "an ok variant exists but shortestIndex is -1");
        }
        return best;
    }

    /** The filtered, bounded search: an ok answer is accepted, below the bound, a valid path,
        and never longer than the shortest variant of \e sol the filter accepts; no NaN in any
        answer. And lengthLowerBound is a number in [0, \e best], \e best the shortest ok variant. */
    void checkFilteredSearch(Decoder &in, const csc3d::CSCSolver &solver, const csc3d::CSCSolution &sol, double best,
                             const csc3d::RadiusModel &m, const Ends &e)
    {
        const csc3d::Configuration &start = e.start, &goal = e.goal;
        double bound = std::numeric_limits<double>::infinity();
        switch (in.choice(4))
        {
            case 0:
                break;
            case 1:
                bound = 1.1 * best;
                break;
            case 2:
                bound = 0.9 * best;
                break;
            default:
                bound = in.number();
        }
        const bool climbing = in.rarely(2);
        const auto accept = [climbing](const csc3d::CSCPath &q) { return (q.direction.z() > 0.0) == climbing; };
        const csc3d::CSCPath got = solver.solveShortest(start, goal, accept, bound);
        checkPath(got, m, e.contract, e.unitDirections, "solveShortest");
        double wanted = std::numeric_limits<double>::infinity();
        for (const csc3d::CSCPath &p : sol.variants)
            if (p.ok() && accept(p) && p.length() < bound)
                wanted = std::min(wanted, p.length());
        if (got.ok())
        {
            FUZZ_CHECK(accept(got), "solveShortest returned a path its filter refuses");
            FUZZ_CHECK(got.length() < bound, "solveShortest returned %.17g, not below the bound %.17g", got.length(),
                       bound);
            FUZZ_CHECK(got.length() <= wanted * (1.0 + 1e-9),
                       "solveShortest returned %.17g, longer than an accepted variant's %.17g", got.length(), wanted);
        }
        const double lb = solver.lengthLowerBound(start, goal);
        FUZZ_CHECK(!std::isnan(lb) && lb >= 0.0, "lengthLowerBound is %.17g", lb);
        // relative to the size of the problem, as the closure above; and not for the empty path
        // of configurations the solver takes for identical (positions within 1e-12 of the
        // coordinates, directions within about 4e-8 rad), whose bound may be a few ulps above 0
        const double size = std::max({1.0, (goal.position - start.position).stableNorm(), maxAbs(start.position),
                                      maxAbs(goal.position)});
        if (e.unitDirections && std::isfinite(best) && best > 0.0)
            FUZZ_CHECK(lb <= best * (1.0 + 1e-9) + 1e-9 * size,
                       "lengthLowerBound %.17g above the shortest variant %.17g", lb, best);
    }

    /** A Dubins-airplane path \e da of the pair, solved with \e dao, has no NaN whatever its
        status; a solved one starts at the start, closes on the goal and keeps its pitch bound. */
    void checkDubinsAirplane(const csc3d::DubinsAirplanePath &da, const csc3d::DubinsAirplaneOptions &dao,
                             const csc3d::Vehicle &vh, const csc3d::Configuration &start,
                             const csc3d::Configuration &goal)
    {
        for (const csc3d::DubinsAirplanePiece &q : da.pieces)
            FUZZ_CHECK(!q.start.hasNaN() && !std::isnan(q.heading) && !std::isnan(q.startPitch) &&
                           !std::isnan(q.endPitch) && !std::isnan(q.radius) && !std::isnan(q.turn) &&
                           !std::isnan(q.length),
                       "a Dubins-airplane piece has a NaN field (status %s)", csc3d::dubinsStatusName(da.status));
        if (!da.ok())
            return;
        const double L = da.length();
        // the construction's own closure is 1e-6 of the length (docs/dubins-airplane.md)
        const double size = std::max({1.0, L, (goal.position - start.position).stableNorm(), maxAbs(start.position),
                                      maxAbs(goal.position), vh.rv()});
        FUZZ_CHECK(std::isfinite(L) && L >= 0.0, "a solved Dubins-airplane path has length %.17g", L);
        const csc3d::PathPoint a = da.sample(0.0), b = da.sample(L);
        FUZZ_CHECK((a.position - start.position).norm() <= 1e-6 * size, "a Dubins-airplane path starts %.3g away",
                   (a.position - start.position).norm());
        FUZZ_CHECK((b.position - goal.position).norm() <= 1e-6 * size && (b.tangent - goal.direction).norm() <= 1e-6,
                   "a Dubins-airplane path ends %.3g from the goal, its tangent %.3g off",
                   (b.position - goal.position).norm(), (b.tangent - goal.direction).norm());
        for (const csc3d::DubinsAirplanePiece &q : da.pieces)
            FUZZ_CHECK(std::abs(q.startPitch) <= dao.maxPitch + 1e-9 && std::abs(q.endPitch) <= dao.maxPitch + 1e-9,
                       "a Dubins-airplane piece flies at %.17g rad, beyond the bound %.17g",
                       std::max(std::abs(q.startPitch), std::abs(q.endPitch)), dao.maxPitch);
    }

    /** The other path families, for the plane-dependent model at scale 1: the Dubins-airplane
        path (checkDubinsAirplane()), and the shortest-flyable path, the shorter of the two
        families'. */
    void checkOtherFamilies(Decoder &in, const csc3d::Vehicle &vh, const csc3d::RadiusModel &m, const Ends &e)
    {
        csc3d::FlyableOptions fo;
        fo.maxPitch = in.rarely(3) ? in.number() : csc3d::defaultMaxPitch;
        csc3d::DubinsAirplaneOptions dao;
        dao.maxPitch = fo.maxPitch;
        const csc3d::DubinsAirplanePath da = csc3d::solveDubinsAirplane(vh, e.start, e.goal, dao);
        checkDubinsAirplane(da, dao, vh, e.start, e.goal);
        const csc3d::FlyablePath sf =
            csc3d::solveFlyable(vh, m, e.start, e.goal, csc3d::PathFamily::ShortestFlyable, fo);
        FUZZ_CHECK(!std::isnan(sf.length()), "the shortest-flyable length is NaN");
        if (da.ok())
            FUZZ_CHECK(sf.ok() && sf.length() <= da.length() * (1.0 + 1e-12),
                       "shortest-flyable %.17g is longer than the Dubins-airplane path %.17g", sf.length(), da.length());
    }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    Decoder in(data, size);
    const std::optional<Ends> e = decodeEnds(in);
    if (!e)
        return 0;
    const csc3d::Configuration &start = e->start, &goal = e->goal;

    const std::optional<csc3d::Vehicle> vh = vehicle(in);
    if (!vh)
        return 0;
    checkVehicle(*vh);
    const std::optional<csc3d::RadiusModel> m = model(in, *vh);
    if (!m || knownModelBug(*m))
        return 0;
    const csc3d::SolverOptions opts = options(in);

    if (outOfRange(start, goal))
    {
        checkRefusedOutOfRange(*vh, *m, opts, start, goal);
        return 0;
    }
    // known bug "norm-overflow" (same place): beyond about 1e154 m the solver's norms overflow,
    // and a pair so far apart is taken for identical configurations
    const double coordinates = std::max(maxAbs(start.position), maxAbs(goal.position));
    if (!(coordinates < 1e150) && csc3d_fuzz::tolerated("norm-overflow"))
        return 0;
    csc3d_fuzz::context() = describe(start, goal, *m, opts, e->rawFields);
    const csc3d::CSCSolver solver(*m, opts);
    const csc3d::CSCSolution sol = solver.solve(start, goal);
    const double best = checkSolution(sol, *m, *e);
    if (e->contract)
        checkFilteredSearch(in, solver, sol, best, *m, *e);
    if (e->contract && e->unitDirections && m->kind() == csc3d::RadiusModel::Kind::PlaneDependent && m->scale() == 1.0)
        checkOtherFamilies(in, *vh, *m, *e);
    csc3d_fuzz::finishInput();
    return 0;
}
