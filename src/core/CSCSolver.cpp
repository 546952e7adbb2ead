// The CSC solver (docs/method.md): its public calls, and the search of one variant's roots
// (VariantSearch). Newton's method is in CSCNewton.h, the starts in CSCStarts.h, the pair's
// screen of the lattice that the four variants share in CSCPairScreen.h, the length bounds in
// CSCLengthBounds.h.
#include "csc3d/core/CSCSolver.h"

#include "CSCLengthBounds.h"
#include "CSCNewton.h"
#include "CSCPairScreen.h"
#include "CSCStarts.h"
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
        /** Out, in the fast mode: the usual start found no root, and the half-turn seeds are
            left to the second search, which is asked only where no variant has a root at all,
            below the cutoff or beyond it, accepted or refused (docs/method.md section 12). */
        bool seedsDeferred{false};
        /** Out: the search found a root, below the cutoff or beyond it. */
        bool rootFound{false};
        /** Whether the first search asks for a second. */
        bool wantsSecondSearch() const { return shortestRefused || unsolved || seedsDeferred; }
        /** The roots found by the first search, which the second (secondSearch) does not
            repeat: it screens the sphere only, abandoning Newton runs that near these. */
        KnownRoots known;
    };

    namespace
    {
        /** Relative to the pair's length scale (max(1 m, |D|, rmax)): the least straight segment
            of an ok path, and how much shorter a root must be to replace the best one. */
        constexpr double kMinStraightRelative = 1e-9;
        constexpr double kShorterRelative = 1e-9;
        /** A root's path is ok when its closure residual is within this many times the solver's
            tolerance (the path is rebuilt from the root's direction, which adds rounding). */
        constexpr double kClosureFactor = 10.0;
        /** Identical configurations: positions within this much of each other, relative to
            max(1 m, |start|), and directions whose dot product is within kSameDirection of 1. */
        constexpr double kSamePosition = 1e-12;
        constexpr double kSameDirection = 1e-15;
        /** The half-turn seeds (docs/method.md section 5): a root next to a half turn of arc i
            has x within kHalfTurnAngle (radians) of -v_i, so arc i turns at least
            pi - kHalfTurnAngle; for a well-separated pair, -v_i is seeded only within
            kHalfTurnConeMargin of the cone of the roots. */
        constexpr double kHalfTurnAngle = 0.6;
        constexpr double kHalfTurnConeMargin = 0.15;
        /** A root whose straight direction x has |x . v_i| below this for both tangents has both
            arcs' planes defined well beyond rounding (sin theta_i above 1e-3). */
        constexpr double kDefinedPlaneCos = 1.0 - 5e-7;
    }  // namespace

    /** The search for the roots of one variant of one pair (docs/method.md section 5): the first
        start, the screened starts, the half-turn seeds and, when asked, the second search; each
        root found is kept when it is the shortest so far (and accepted by the caller's filter). */
    class CSCSolver::VariantSearch
    {
    public:
        VariantSearch(const CSCSolver &solver, const Configuration &start, const Configuration &goal,
                      CSCVariant variant, PairScreen &screen, double cutoff, FilteredSearch *filtered)
          : solver_(solver),
            model_(solver.model_),
            start_(start),
            goal_(goal),
            variant_(variant),
            screen_(screen),
            cutoff_(cutoff),
            filtered_(filtered),
            accept_(filtered != nullptr && filtered->accept != nullptr && *filtered->accept ? filtered->accept
                                                                                            : nullptr),
            s1_(static_cast<double>(firstArcSense(variant))),
            s2_(static_cast<double>(secondArcSense(variant))),
            D_(goal.position - start.position),
            d_(D_.norm()),
            scale_(lengthScale(model_, d_)),
            tol_(solver.options_.relativeTolerance * scale_),
            minStraight_(kMinStraightRelative * scale_)
        {
        }

        /** The shortest root's path, or a failure whose status says why. */
        CSCPath run();

    private:
        CSCPath fail(CSCStatus status) const;
        CSCPath emptyPath();
        CSCPath pathOf(const Root &r) const;
        void tryStart(const Eigen::Vector3d &x0, bool isPrimary, const Evaluation *atStart = nullptr);
        void tryScreened(double minCosToD);
        void seedHalfTurns();
        CSCPath finish(CSCStatus none);

        const CSCSolver &solver_;
        const RadiusModel &model_;
        const Configuration &start_, &goal_;
        const CSCVariant variant_;
        PairScreen &screen_;
        const double cutoff_;
        FilteredSearch *const filtered_;
        /** The caller's filter, or null when every path is accepted. */
        const PathFilter *const accept_;
        const double s1_, s2_;
        const Eigen::Vector3d D_;
        const double d_, scale_, tol_, minStraight_;

        // set by run() before any start
        const PairBounds *pair_{nullptr};
        Problem pb_{};
        /** Whether a half turn of either arc lies in the cone of the roots; whether the pair is
            close (screened over the whole sphere); the cosine of the screens' cone. */
        bool halfTurnInRootCone_{false}, close_{false};
        double cosScreenCone_{-2.0};
        NewtonLimits primary_{}, extra_{};

        Root best_;           // the shortest root (accepted by the caller's filter, when there is one)
        CSCPath bestPath_;    // its path, built for the filter
        Root shortestFound_;  // the shortest root found, accepted or not
        bool anyReversed_{false}, anyRefused_{false};
        int totalIterations_{0};
        KnownRoots known_;
        std::array<ScreenedStart, kMaxScreenedStarts> starts_;
    };

    CSCPath CSCSolver::VariantSearch::fail(CSCStatus status) const
    {
        CSCPath p;
        p.variant = variant_;
        p.start = start_;
        p.goal = goal_;
        p.status = status;
        p.straight = 0.0;
        p.residual = std::numeric_limits<double>::infinity();
        return p;
    }

    /** Identical configurations: the empty path (all three pieces of zero length). */
    CSCPath CSCSolver::VariantSearch::emptyPath()
    {
        if (variant_ != CSCVariant::ShortShort)
            return fail(CSCStatus::Degenerate);
        CSCPath p = solver_.pathForDirection(start_, goal_, variant_, start_.direction);
        p.straight = 0.0;
        p.residual = d_;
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
            a.centre = start_.position - a.radius * a.radial;
        }
        p.status = CSCStatus::Ok;
        if (accept_ != nullptr && !(*accept_)(p))
        {
            filtered_->refused = true;  // the empty path is the only root, and it is refused
            return fail(CSCStatus::NotConverged);
        }
        return p;
    }

    /** The path of a root, its status from its closure and its straight segment. */
    CSCPath CSCSolver::VariantSearch::pathOf(const Root &r) const
    {
        CSCPath p = solver_.pathForDirection(start_, goal_, variant_, r.x);
        const bool allFinite = p.arc1.centre.allFinite() && p.arc2.centre.allFinite() && p.arc1.radial.allFinite() &&
                               p.arc2.radial.allFinite() && std::isfinite(p.straight) &&
                               std::isfinite(p.arc1.radius) && std::isfinite(p.arc2.radius);
        p.status = allFinite && p.residual <= kClosureFactor * tol_ && p.straight > minStraight_ ? CSCStatus::Ok
                                                                                                 : CSCStatus::NotConverged;
        return p;
    }

    void CSCSolver::VariantSearch::tryStart(const Eigen::Vector3d &x0, bool isPrimary, const Evaluation *atStart)
    {
        const Root r = newton(pb_, x0, isPrimary, isPrimary ? primary_ : extra_, known_, atStart);
        totalIterations_ += r.iterations;
        anyReversed_ = anyReversed_ || (!r.converged && !(r.S > minStraight_) && !known_.near(r.x));
        if (r.converged)
            known_.add(r.x);
        if (r.converged && r.length < shortestFound_.length)
            shortestFound_ = r;
        if (!r.converged || !(r.length < best_.length - kShorterRelative * scale_))
            return;
        if (accept_ != nullptr)
        {
            // a root that cannot beat the caller's best is not built, where its arcs' planes are
            // well defined: there the path's length and Newton's agree to within 1e-13 of the
            // scale (measured, docs/method.md section 12); next to a tangent the plane, and so
            // the radius of a whole loop, is rounding
            const bool planesDefined = std::abs(r.x.dot(start_.direction)) < kDefinedPlaneCos &&
                                       std::abs(r.x.dot(goal_.direction)) < kDefinedPlaneCos;
            if (planesDefined && !(r.length < cutoff_ + kShorterRelative * scale_))
                return;
            // the path's own length, not Newton's: where x is along the tangent (goal along
            // the separation, or straight behind) the two can differ by a loop's rounding
            CSCPath p = pathOf(r);
            if (!p.ok() || !(p.length() < cutoff_))
                return;  // it cannot beat the caller's best: not asked
            // a refused root does not end the search: a longer root of the variant may be
            // accepted (the rest of a pitch-limited path from a point on its first arc is
            // one), so it is no bound on the starts still to try
            if (!(*accept_)(p))
            {
                anyRefused_ = true;
                return;
            }
            bestPath_ = std::move(p);
        }
        best_ = r;
    }

    /** Screened starts, in increasing order of the lower bound on a root in their lattice cell:
        a start whose bound cannot beat the best root found (or the caller's cutoff) is not
        tried, for every root it could lead to is no shorter. */
    void CSCSolver::VariantSearch::tryScreened(double minCosToD)
    {
        screen_.prepare(model_, start_.direction, goal_.direction, D_, minCosToD);
        const std::size_t n = screenedStarts(pb_, screen_, starts_.data(), minCosToD);
        for (std::size_t i = 0; i < n; ++i)
        {
            if (starts_[i].bound >= std::min(best_.length, cutoff_))
                break;
            const Evaluation atStart = screen_.evaluationAt(starts_[i].lattice, pb_);
            tryStart(starts_[i].x, false, &atStart);
        }
    }

    /** Roots next to a half turn of either arc sit in narrow basins. For a well-separated pair x
        lies within asin(4 rmax / d) of unit(D), so only a -v_i in that cone needs seeds (cos(asin
        a + kHalfTurnConeMargin) in closed form). Such a root turns arc i through pi +-
        kHalfTurnAngle, which bounds its length from below (boundFromTurns): a root already
        shorter than that, or a caller's cutoff below it, needs no seeds. */
    void CSCSolver::VariantSearch::seedHalfTurns()
    {
        const PairBounds &pair = *pair_;
        const double rmax = model_.maxRadius();
        const TurnBounds turns = turnBounds(pair, variant_);
        const double a = pair.chordSine;
        const double cosCone = close_ ? -1.0
                                      : std::sqrt(1.0 - a * a) * std::cos(kHalfTurnConeMargin) -
                                            a * std::sin(kHalfTurnConeMargin);
        for (int i = 0; i < 2; ++i)
        {
            const Eigen::Vector3d &vi = i == 0 ? start_.direction : goal_.direction;
            if (!(d_ > 0.0) || (-vi).dot(D_) / d_ < cosCone)
                continue;
            const double halfTurn = pi - kHalfTurnAngle;
            // the same from the root's length, x within kHalfTurnAngle of -v_i: arc i turns
            // pi - kHalfTurnAngle or more, the other arc within kHalfTurnAngle of the angle
            // between its tangent and -v_i
            const double alphaI = i == 0 ? pair.alpha1 : pair.alpha2;
            const double thetaOther = pi - pair.between;
            const double hI = leastRootTurnTerm(i == 0 ? s1_ : s2_, halfTurn, pi);
            const double hOther = leastRootTurnTerm(i == 0 ? s2_ : s1_, thetaOther - kHalfTurnAngle,
                                                    thetaOther + kHalfTurnAngle);
            double bound =
                std::max(boundFromTurns(d_, pair.r1, pair.r2, i == 0 ? std::max(turns.phi1, halfTurn) : turns.phi1,
                                        i == 1 ? std::max(turns.phi2, halfTurn) : turns.phi2, 0.0),
                         boundFromProjection(d_, pi - alphaI, kHalfTurnAngle, pair.r1, pair.r2, i == 0 ? hI : hOther,
                                             i == 0 ? hOther : hI));
            // and from what the arcs must reach across x there
            if (variant_ == CSCVariant::ShortShort)
                bound = std::max(bound, boundFromReach(d_, pi - alphaI, kHalfTurnAngle, rmax));
            if ((best_.converged && best_.length <= bound) || cutoff_ <= bound)
                continue;
            std::array<Eigen::Vector3d, 3> seeds;
            const int n = halfTurnSeeds(pb_, i, !close_, seeds.data());
            for (int k = 0; k < n; ++k)
                tryStart(seeds[k], false);
        }
    }

    /** The answer: the best root's path (built already for the filter, where there is one), or
        a failure with \e none when no root qualifies. */
    CSCPath CSCSolver::VariantSearch::finish(CSCStatus none)
    {
        if (!best_.converged)
            return fail(none);
        CSCPath p = accept_ != nullptr ? std::move(bestPath_) : pathOf(best_);
        if (!p.ok())
            return fail(CSCStatus::NotConverged);
        p.iterations = totalIterations_;
        return p;
    }

    CSCPath CSCSolver::VariantSearch::run()
    {
        const Eigen::Vector3d &v1 = start_.direction, &v2 = goal_.direction;
        if (!D_.allFinite() || !v1.allFinite() || !v2.allFinite() || !std::isfinite(d_) ||
            !std::isfinite(start_.position.norm()))
            return fail(CSCStatus::Degenerate);
        if (d_ <= kSamePosition * std::max(1.0, start_.position.norm()) && v1.dot(v2) >= 1.0 - kSameDirection)
            return emptyPath();

        pb_ = Problem{&model_, D_, v1, v2, s1_, s2_};
        // The cone where a well-separated pair's roots lie, within asin(4 rmax / d) of unit(D)
        // (docs/method.md section 11), grown by a lattice cell: the cosine of its half-angle;
        // and whether a half turn of either arc (x = -v_i) lies in it, next to which alone such
        // a pair's variant can have a second root (docs/method.md section 5).
        const double rmax = model_.maxRadius();
        pair_ = &screen_.boundsFor(model_, D_, v1, v2);
        const double rootCone = std::asin(pair_->chordSine) + screeningCellRadius;  // chordSine: of asin(4 rmax / d)
        const double cosRootCone = rootCone < pi ? std::cos(rootCone) : -2.0;
        halfTurnInRootCone_ = (-v1).dot(D_) >= cosRootCone * d_ || (-v2).dot(D_) >= cosRootCone * d_;
        // The cone the screens search: within the pair's beta of unit(D), which bounds each chord
        // by its arc's turn as well (pairBounds), grown by a lattice cell; the whole sphere up to
        // 4 rmax, where beta is pi. (Which pairs are close and which half turns lie in the cone
        // above are measured rules, docs/method.md section 5, and keep asin(4 rmax / d).)
        const double screenCone = pair_->beta + screeningCellRadius;
        cosScreenCone_ = screenCone < pi ? std::cos(screenCone) : -2.0;
        // A close pair's roots can lie anywhere on the sphere: it is screened whole. Beyond
        // 4 rmax, where the cone is narrower than a hemisphere grown by a cell, a pair with
        // neither half turn in it has one root a variant and is solved as a well-separated one.
        // A close pair's screen follows its first start, which then backtracks no further than
        // the screened starts do: 12 halvings cost up to 12 evaluations an iteration where the
        // first start is lost (measured on 8 x 3000 close pairs: the same shortest roots).
        const SolverOptions &o = solver_.options_;
        close_ = d_ < o.multiStartSeparation * rmax && (d_ <= 4.0 * rmax || halfTurnInRootCone_);
        primary_ = NewtonLimits{tol_, minStraight_, o.maxIterations, close_ ? 3 : 12, false, kLeavingPrimary, kLanding};
        extra_ = NewtonLimits{tol_, minStraight_, std::min(o.maxIterations, 12), 3, true, kLeavingExtra,
                              d_ > 4.0 * rmax ? kWellSeparatedLanding : kLanding};

        if (filtered_ != nullptr && filtered_->secondSearch)
        {
            // The second search of a variant whose shortest root was refused, or whose usual
            // starts found no root. The usual starts were tried; now the lattice's directions in
            // the cone where a well-separated pair's roots lie (within asin(4 rmax / d) of
            // unit(D), see below), grown by a cell. A close pair's first search screened the
            // whole sphere already.
            known_ = filtered_->known;
            if (filtered_->seedsDeferred)
                seedHalfTurns();
            const bool screen = filtered_->shortestRefused || filtered_->unsolved;
            if (screen && (!close_ || !o.exactShortest) && !(filtered_->seedsDeferred && shortestFound_.converged))
                tryScreened(cosScreenCone_);
            return finish(CSCStatus::NotConverged);
        }
        tryStart(d_ > 0.0 ? Eigen::Vector3d(D_ / d_) : v1, true);
        // several roots exist only for close pairs: there, Newton also starts from screened
        // directions over the whole sphere (beyond 4 rmax, over the cone of the roots). The fast
        // mode keeps the usual start's root, accepted or refused by the filter, seeds the half
        // turns only when that start finds none, and screens a close pair only beyond 4 rmax
        // where no start found a root (below): the close pair's screen, which costs the most,
        // rescued almost no pair (docs/method.md section 12)
        const bool fast = !o.exactShortest;
        if (close_ && !fast)
            tryScreened(cosScreenCone_);
        // (in the fast mode, a filtered search leaves them to its second search, which is asked
        // only where no variant has a root: their roots rarely beat another variant's)
        if (fast && filtered_ != nullptr && !shortestFound_.converged)
            filtered_->seedsDeferred = true;
        else if (!(fast && shortestFound_.converged))
            seedHalfTurns();
        // With a filter and no accepted root: is the shortest root found refused? (Below the
        // cutoff it was asked, and refused; beyond it, it is asked now.) Then the caller may
        // screen the cone of the roots for another (a second search, with the cutoff of every
        // variant's first), so that a bounded search finds what an unbounded one finds below
        // its bound. Every longer root of a well-separated pair that search found lay within
        // 0.62 rad of a half turn (x next to -v_i, where the chord of arc i swings), with that
        // half turn in the cone (docs/method.md section 5): where neither is, neither the
        // search nor the question is asked; nor in the fast mode, which keeps one root.
        bool shortestRefused = false;
        if (filtered_ != nullptr && o.exactShortest && !close_ && halfTurnInRootCone_ && accept_ != nullptr &&
            !best_.converged && shortestFound_.converged)
        {
            const CSCPath p = pathOf(shortestFound_);
            shortestRefused = p.ok() && (p.length() < cutoff_ || !(*accept_)(p));
        }
        // beyond 4 rmax a path must be found (docs/method.md section 7): the fast mode screens
        // such a pair where no start found a root, close by the rule above or not
        if ((!close_ || (fast && d_ > 4.0 * rmax)) && !shortestFound_.converged)
        {
            // the usual starts failed (a local minimum of |H| can trap them next to a half
            // turn, or the variant has no root): screen the cone where the roots lie, in either
            // mode (beyond 4 rmax a path must be found, section 7 of docs/method.md); in a
            // filtered search, only once the other variants have had their usual starts, and
            // only if this one can still beat them
            if (filtered_ != nullptr)
                filtered_->unsolved = true;
            else
                tryScreened(cosScreenCone_);
        }
        if (filtered_ != nullptr)
        {
            filtered_->refused = anyRefused_ && !best_.converged;
            filtered_->rootFound = shortestFound_.converged;
            filtered_->shortestRefused = shortestRefused;
            filtered_->known = known_;
        }
        return finish(anyReversed_ ? CSCStatus::StraightReversed : CSCStatus::NotConverged);
    }

    CSCPath CSCSolver::solveVariant(const Configuration &start, const Configuration &goal, CSCVariant variant,
                                    PairScreen &screen, double cutoff, FilteredSearch *filtered) const
    {
        return VariantSearch(*this, start, goal, variant, screen, cutoff, filtered).run();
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
        // the fast mode leaves a variant's half-turn seeds, and a well-separated pair's screen, to
        // a second pass taken only where no variant has a path, as solveShortest() does
        const bool fast = !options_.exactShortest;
        std::array<FilteredSearch, 4> searches;
        const double unbounded = std::numeric_limits<double>::infinity();
        bool found = false;
        for (int pass = 0; pass < (fast ? 2 : 1); ++pass)
            for (int i = 0; i < 4; ++i)
            {
                FilteredSearch &search = searches[i];
                if (pass == 1 && (found || !search.wantsSecondSearch()))
                    continue;
                search.secondSearch = pass == 1;
                const CSCPath p = solveVariant(start, goal, allVariants[i], screen, unbounded, fast ? &search : nullptr);
                const int k = static_cast<int>(allVariants[i]);
                if (pass == 0 || p.ok())
                    sol.variants[k] = p;
                found = found || (pass == 0 && p.ok());
            }
        double best = std::numeric_limits<double>::infinity();
        for (int k = 0; k < 4; ++k)
            if (sol.variants[k].ok() && sol.variants[k].length() < best)
            {
                best = sol.variants[k].length();
                sol.shortestIndex = k;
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
        // (the fast mode's second search is asked only where the first found no root at all:
        // neither a path nor a root the filter refused nor one beyond the cutoff, so that a
        // bounded solve searches no further than the unbounded one; docs/method.md section 12)
        const bool anyRoot = found || refused ||
                             std::any_of(searches.begin(), searches.begin() + static_cast<std::ptrdiff_t>(next),
                                         [](const FilteredSearch &f) { return f.rootFound; });
        for (std::size_t i = 0; i < next && (options_.exactShortest || !anyRoot); ++i)
        {
            if (!searches[i].wantsSecondSearch() || !(order[i].first < bestLength))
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
