// The checks of the soak on the CSC solver, for one pair and for each ok variant of it.
#include "SoakChecks.h"

#include "PathProperties.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace csc3d_soak
{
    using csc3d::CSCPath;
    using csc3d::CSCSolution;
    using csc3d::CSCSolver;
    using csc3d::Configuration;
    using csc3d::RadiusModel;
    using Eigen::Vector3d;

    bool onlyArcPlaneNoise(const CSCPath &p, const std::string &why)
    {
        const bool noisy[2] = {std::sin(p.theta1) < 1e-6, std::sin(p.theta2) < 1e-6};
        std::istringstream in(why);
        std::string item;
        bool any = false;
        while (std::getline(in, item, ';'))
        {
            if (item.find_first_not_of(' ') == std::string::npos)
                continue;
            any = true;
            const bool arc1 = item.find("arc 1:") != std::string::npos || item.find("arc 1 (") != std::string::npos;
            const bool arc2 = item.find("arc 2:") != std::string::npos || item.find("arc 2 (") != std::string::npos;
            const bool sampled = item.find("sampled length") != std::string::npos;
            if (!((arc1 && noisy[0]) || (arc2 && noisy[1]) || (sampled && (noisy[0] || noisy[1]))))
                return false;
        }
        return any;
    }

    namespace
    {
        /** \e p moved by -\e offset (every position field; the rest is free of the position). */
        CSCPath relocated(CSCPath p, const Vector3d &offset)
        {
            p.start.position -= offset;
            p.goal.position -= offset;
            p.arc1.centre -= offset;
            p.arc2.centre -= offset;
            return p;
        }
    }  // namespace

    std::string checkVariant(const CSCPath &p, const RadiusModel &model)
    {
        const double coord = std::max(p.start.position.cwiseAbs().maxCoeff(), p.goal.position.cwiseAbs().maxCoeff());
        if (coord <= 1e4)
            return csc3d_test::checkPath(p, model, 1e-6, 64);
        const std::string all = csc3d_test::checkPath(relocated(p, p.start.position), model, 1e-6, 64);
        const double L = p.length();
        const auto b = p.pieceBoundaries();
        std::string why;
        std::istringstream in(all);
        std::string item;
        while (std::getline(in, item, ';'))
        {
            if (item.find_first_not_of(' ') == std::string::npos)
                continue;
            const std::size_t at = item.find("position jumps at tangent point ");
            if (at != std::string::npos)
            {
                const int j = item[at + 32] - '0';
                const double eps = 1e-6;
                const csc3d::PathPoint l = p.sample(b[j] - eps), r = p.sample(b[j] + eps);
                if ((l.position - r.position).norm() <= 2 * eps + 8 * std::numeric_limits<double>::epsilon() * coord)
                    continue;  // within the rounding of the coordinates
            }
            why += item.substr(item.find_first_not_of(' ')) + "; ";
        }
        const csc3d::PathPoint e = p.sample(L);
        const double scale = std::max({1.0, (p.goal.position - p.start.position).norm(), coord});
        if ((e.position - p.goal.position).norm() > 1e-6 * scale)
            why += "ends " + std::to_string((e.position - p.goal.position).norm()) + " m from the goal; ";
        return why;
    }

    std::string arcPlaneNoiseShape(const CSCPath &p)
    {
        double longest = 0.0;
        if (std::sin(p.theta1) < 1e-6)
            longest = std::max(longest, p.arc1.angle);
        if (std::sin(p.theta2) < 1e-6)
            longest = std::max(longest, p.arc2.angle);
        if (longest > 4.0)
            return " (on a full loop)";
        if (longest > 1.0)
            return " (on a half turn)";
        return " (on arcs of length ~0)";
    }

    std::string SoakedPair::describe() const
    {
        return describePair(index, kind, a, b, model.name);
    }

    namespace
    {
        /** Every variant of \e sol free of NaN and, when ok, valid; returns the shortest ok
            variant's length (infinity if none). */
        double checkVariants(const SoakedPair &pair, const CSCSolution &sol, Report &report)
        {
            double best = std::numeric_limits<double>::infinity();
            for (const CSCPath &p : sol.variants)
            {
                ++report.variants;
                if (!csc3d_test::noNaN(p))
                {
                    report.fail("a field is NaN", pair.describe() + "\n  " + csc3d::variantName(p.variant) + ", " +
                                                      csc3d::statusName(p.status));
                    continue;
                }
                if (!p.ok())
                {
                    report.refusedVariants[csc3d::statusName(p.status)]++;
                    continue;
                }
                ++report.okVariants;
                best = std::min(best, p.length());
                const std::string why = checkVariant(p, pair.model.model);
                if (!why.empty())
                {
                    const bool noise = onlyArcPlaneNoise(p, why);
                    report.fail(std::string("ok variant fails its checks") + (noise ? arcPlaneNoiseShape(p) : ""),
                                pair.describe() + "\n  " + csc3d::variantName(p.variant) + ": " + why,
                                noise ? "arc-plane-noise" : "");
                }
            }
            return best;
        }

        /** The lower bounds, and the bounded solve, against the four variants of \e sol, whose
            shortest ok one is \e best long. */
        void checkBounds(const SoakedPair &pair, const CSCSolver &solver, const CSCSolution &sol, double best,
                         Report &report)
        {
            for (const CSCPath &p : sol.variants)
                if (p.ok() && solver.lengthLowerBound(pair.a, pair.b, p.variant) > p.length())
                    report.fail("lower bound above a variant's length",
                                pair.describe() + "\n  " + csc3d::variantName(p.variant));
            if (sol.ok())
            {
                const double bound = (pair.index % 2 ? 1.01 : 0.99) * best;
                const CSCPath bounded = solver.solveShortest(pair.a, pair.b, CSCSolver::PathFilter(), bound);
                ++report.boundedSolves;
                // (the fast mode promises no such thing: a bound can cut off the usual start's root
                // and leave a variant to starts that find another, or none)
                if (solver.options().exactShortest && best < bound &&
                    (!bounded.ok() || bounded.length() > best * (1.0 + 1e-9) + 1e-9))
                    report.fail("bounded solve misses the shortest variant below its bound", pair.describe());
                if (!(best < bound) && bounded.ok() && !(bounded.length() < bound))
                    report.fail("bounded solve returns a path beyond its bound", pair.describe());
            }
        }

        /** The pair at two turn-radius scales k in [1, 3]: ScaledPairSolver, whose screen is kept
            from one k to the next, must give exactly what a new solve of the pair with the goal at
            p0 + D / k gives, magnified k times, and a valid path of the radii k r. */
        void checkScaled(const SoakedPair &pair, const CSCSolver &solver, PairSource &source, Report &report)
        {
            const Configuration &a = pair.a, &b = pair.b;
            const double k0 = source.uniform(1.0, 3.0), k1 = source.uniform(1.0, 3.0);
            csc3d::ScaledPairSolver scaled(solver, a, b);
            for (double k : {k0, k1})
            {
                Configuration near = b;
                near.position = a.position + (b.position - a.position) / k;
                const CSCPath fresh = csc3d::magnified(solver.solveShortest(a, near), a.position, k);
                const CSCPath p = scaled.solveShortest(k);
                ++report.scaledSolves;
                const std::string where = pair.describe() + "\n  k " + std::to_string(k);
                if (!csc3d_test::noNaN(p))
                    report.fail("scaled pair solve: a field is NaN", where);
                else if (p.ok() != fresh.ok() ||
                         (p.ok() && (p.length() != fresh.length() || p.variant != fresh.variant)))
                    report.fail("scaled pair solve differs from a new solve of the pair scaled", where);
                else if (p.ok())
                {
                    const std::string why = checkVariant(p, pair.model.model.scaled(k));
                    if (!why.empty())
                        report.fail("scaled pair solve's path fails its checks", where + ": " + why,
                                    onlyArcPlaneNoise(p, why) ? "arc-plane-noise" : "");
                }
            }
        }

        /** The shortest index of \e sol, or, where it has no ok variant, that the pair is within
            4 rmax (docs/method.md section 7). */
        void checkShortestOrNone(const SoakedPair &pair, const CSCSolution &sol, double best, Report &report)
        {
            if (sol.ok())
            {
                ++report.pairsWithPath;
                if (sol.shortest().length() != best)
                    report.fail("shortestIndex is not the shortest ok variant", pair.describe());
            }
            else
            {
                ++report.pairsWithoutPath[pair.kind];
                const double sep = (pair.b.position - pair.a.position).norm();
                if (sep > 4.0 * pair.model.model.maxRadius() * (1.0 + 1e-9))
                    report.fail("no ok variant beyond 4 rmax (docs/method.md section 7)",
                                pair.describe() + "\n  separation " + std::to_string(sep));
            }
        }
    }  // namespace

    void soakSolver(const SoakedPair &pair, const CSCSolver &solver, PairSource &source, Report &report)
    {
        const CSCSolution sol = solver.solve(pair.a, pair.b);
        const double best = checkVariants(pair, sol, report);
        checkBounds(pair, solver, sol, best, report);
        if (pair.index % 4 == 0)
            checkScaled(pair, solver, source, report);
        checkShortestOrNone(pair, sol, best, report);
    }
}  // namespace csc3d_soak
