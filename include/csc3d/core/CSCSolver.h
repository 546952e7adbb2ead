#ifndef CSC3D_CORE_CSC_SOLVER_H
#define CSC3D_CORE_CSC_SOLVER_H

#include "csc3d/core/CSCPath.h"
#include "csc3d/core/Configuration.h"
#include "csc3d/core/RadiusModel.h"

#include <array>
#include <functional>
#include <limits>
#include <memory>

namespace csc3d
{
    /** \brief Tuning of the CSC solver. The defaults reach a closure residual near machine
        precision on all pairs tested. */
    struct SolverOptions
    {
        /** \brief Closure tolerance, relative to max(1 m, |pf - p0|, the largest radius): a
            close pair's arcs, not its separation, set the size of its path and of the rounding
            in its closure. */
        double relativeTolerance{1e-13};
        /** \brief Newton iterations per start before giving up on it. */
        int maxIterations{40};
        /** \brief When |pf - p0| is below this many times the largest radius, the solver also
            starts from directions screened over the whole sphere and keeps the shortest valid
            root: several roots far apart are common for close pairs and still occur just beyond
            4 rv, next to a half turn. Beyond 4 rv a pair with neither half turn in the cone of
            its roots is solved as a farther one. Farther pairs get seeds next to the half turns
            only (and the screening when those fail). 0 disables the screening. */
        double multiStartSeparation{5.0};
        /** \brief True (the default): each variant's shortest root among every start the pair
            calls for (the screen of a close pair, the seeds next to the half turns, the cone of
            the roots where they fail or the caller's filter refuses the shortest). False, the
            fast mode: each variant's root from the usual start toward the goal, accepted or
            refused by the caller's filter; the half-turn seeds only where that start finds
            none, and the cone of the roots of a pair beyond the close range only where those
            find none either (so that a path beyond 4 rmax is found); no close pair screened. A root of the fast mode is exact, closed and flyable as any
            other, but a shorter root can be missed, and so can a pair's only root the filter
            accepts (mostly a close pair's): docs/method.md section 12 measures both. A bounded
            solveShortest() of the fast mode searches no further than the unbounded one: with a
            bound at or beyond the unbounded one's length it finds that path where it is shorter
            than the bound and none otherwise. */
        bool exactShortest{true};
    };

    /** \brief Whether docs/method.md section 7 assures a path of some variant from \e start to
        \e goal: their separation is above 4 times the model's largest radius and within
        PathBounds::maxSeparation (the range the solver serves). */
    bool pathExistenceAssured(const RadiusModel &model, const Configuration &start, const Configuration &goal);

    /** \brief The four CSC variants between two configurations. */
    struct CSCSolution
    {
        /** \brief Indexed by static_cast<int>(CSCVariant). */
        std::array<CSCPath, 4> variants;
        /** \brief Index of the shortest ok variant, or -1 when none is ok. */
        int shortestIndex{-1};

        /** \brief True when at least one variant is ok. */
        bool ok() const { return shortestIndex >= 0; }
        /** \brief The shortest ok variant; when none is ok, variant 0 (whose status says why). */
        const CSCPath &shortest() const { return variants[shortestIndex >= 0 ? shortestIndex : 0]; }
    };

    /** \brief Solves the variable-radius 3D CSC problem of docs/method.md section 3: finds the direction x
        of the straight segment with X(x) = S x, S > 0, by Newton's method on q = S x with an
        analytic Jacobian and a backtracking line search (falling back to a damped fixed-point
        iteration). Thread-safe: solve() does not change the solver. */
    class CSCSolver
    {
    public:
        /** \brief A solver whose arc radii come from \e model. */
        explicit CSCSolver(const RadiusModel &model, const SolverOptions &options = SolverOptions());

        /** \brief The angular radius (radians) of a cell of the screening lattice (docs/method.md
            section 5): every direction of the sphere lies within it of one of the lattice's 64
            directions, with a margin. It is 1.25 times the largest angle from 20,000 directions
            spread over the sphere to their nearest lattice direction; the lattice's true
            covering radius is 0.3407 rad. */
        static constexpr double screeningCellRadius = 0.4185563562563468;

        /** \brief The radius model. */
        const RadiusModel &radiusModel() const { return model_; }
        /** \brief The options. */
        const SolverOptions &options() const { return options_; }

        /** \brief All four variants from \e start to \e goal. Never throws for valid
            configurations within range; no NaN in any field.
            \throws std::invalid_argument for a pair beyond PathBounds::maxSeparation or a
            coordinate beyond PathBounds::maxCoordinate (checkPairInRange(), csc3d/core/Bounds.h), as
            every solve of this class and ScaledPairSolver do. */
        CSCSolution solve(const Configuration &start, const Configuration &goal) const;

        /** \brief The shortest ok variant from \e start to \e goal (what a planner's distance
            needs), or, when none is ok, the short-short variant whose status says why. Same
            answer as solve(start, goal).shortest(), faster: variants are solved in the order of
            lengthLowerBound(), and one whose bound cannot beat the best found is not solved. */
        CSCPath solveShortest(const Configuration &start, const Configuration &goal) const;

        /** \brief A caller's test of a path (a pitch bound, a collision check): true to accept. */
        using PathFilter = std::function<bool(const CSCPath &)>;

        /** \brief The shortest ok variant that \e accept accepts and that is shorter than
            \e bound: what every "shortest acceptable variant" of the library is (the state space's
            pitch-limited paths, the mission's collision-free paths, a nearest-neighbour query
            that only needs paths beating a bound). Variants are solved in the order of
            lengthLowerBound(), each only while its bound beats the shortest accepted path so
            far (or \e bound), and that length is the solver's cutoff for the variant's roots;
            \e accept is asked of each root shorter than that, and when it refuses a variant's
            shortest root the search goes on for the variant's longer roots (over the whole
            sphere of directions, as for a close pair), so that the answer is the shortest
            accepted root found, not only the shortest root if accepted. An empty \e accept
            accepts every path.
            When no variant qualifies the result is not ok and its status says why:
            CSCStatus::BeyondBound when no variant can be shorter than \e bound (no ok variant
            shorter than it was found), CSCStatus::Refused when ok variants shorter than \e bound
            exist and \e accept refused them all, else the short-short variant's status. */
        CSCPath solveShortest(const Configuration &start, const Configuration &goal, const PathFilter &accept,
                              double bound = std::numeric_limits<double>::infinity()) const;

        /** \brief A lower bound on the length of every path of \e variant from \e start to
            \e goal, in closed form (docs/method.md section 11): from the
            distance, the turn each arc must make and the smallest radius of the model. */
        double lengthLowerBound(const Configuration &start, const Configuration &goal, CSCVariant variant) const;

        /** \brief A lower bound on the length of every CSC path from \e start to \e goal, any
            variant, and of the single arc between them where one exists (the smallest of the
            four variants' bounds). */
        double lengthLowerBound(const Configuration &start, const Configuration &goal) const;

        /** \brief One variant from \e start to \e goal. */
        CSCPath solve(const Configuration &start, const Configuration &goal, CSCVariant variant) const;

        /** \brief Builds the path of \e variant whose straight segment has direction \e x,
            whatever the closure: its residual field tells how far it misses the goal, and its
            status is Ok only when that is within the solver's tolerance with S > 0
            (NotConverged otherwise). For rebuilding a reported path and for independent checks. */
        CSCPath pathForDirection(const Configuration &start, const Configuration &goal, CSCVariant variant,
                                 const Eigen::Vector3d &x) const;

    private:
        friend class ScaledPairSolver;
        struct PairScreen;
        struct FilteredSearch;
        class VariantSearch;
        CSCPath solveShortestWith(const Configuration &start, const Configuration &goal, const PathFilter &accept,
                                  double bound, PairScreen &screen) const;
        CSCPath solveVariant(const Configuration &start, const Configuration &goal, CSCVariant variant,
                             PairScreen &screen, double cutoff, FilteredSearch *filtered) const;

        RadiusModel model_;
        SolverOptions options_;
    };

    /** \brief The shortest CSC path between one pair at many turn-radius scales k, every radius
        k r(psi): the wider turn's scan (docs/method.md section 10). The path at radii k r(psi)
        from p0 to pf is the path at r(psi) from p0 to p0 + (pf - p0) / k, magnified k times
        about p0 (the planes' radii depend on their tilt alone, and the solver's tolerances are
        relative). So the screen of a close pair (docs/method.md section 5), which depends on
        the directions alone, is computed once for every k. Not thread-safe: it keeps that
        screen. */
    class ScaledPairSolver
    {
    public:
        /** \brief For the pair \e start, \e goal, at the radii of \e solver scaled. */
        ScaledPairSolver(const CSCSolver &solver, const Configuration &start, const Configuration &goal);
        ~ScaledPairSolver();
        ScaledPairSolver(ScaledPairSolver &&) noexcept;
        ScaledPairSolver &operator=(ScaledPairSolver &&) noexcept;

        /** \brief The shortest ok variant at radii k r(psi) from the start to the goal:
            exactly magnified(solveShortest(start, goal at p0 + (pf - p0) / k), p0, k) of the
            solver, with the start and goal as given; so, to rounding, what
            CSCSolver(model.scaled(k), options).solveShortest(start, goal) gives. (At a
            degenerate pair, such as exactly opposite directions with the goal straight ahead,
            rounding can lead either solve to a different root, as it can a solve of the pair
            moved by a picometre.)
            \throws std::invalid_argument unless \e k is finite and positive. */
        CSCPath solveShortest(double k);

    private:
        CSCSolver solver_;
        Configuration start_, goal_;
        std::unique_ptr<CSCSolver::PairScreen> screen_;
    };
}  // namespace csc3d

#endif
