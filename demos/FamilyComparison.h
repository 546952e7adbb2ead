// The one home of the path-family comparison that demo_07_shortest_flyable and
// benchmarks/bench_families print: the random set of level pairs, the rows (a path family with
// a radius model), their outcomes on the set, the statistics of the table and the table itself.
//
// The set: pairs of level configurations (pitch 0 at both ends), positions uniform in a
// 2000 x 2000 x 600 m box, pairs with |dz| > 300 m drawn again, headings uniform; the set on which
// OMPL 2.0's OwenStateSpace was first compared (docs/dubins-airplane.md section 9). Every path a
// family finds keeps the flight-path angle within 60 degrees and is sampled every 0.5 m and
// checked with checkFlyability().
//
// Outcomes are data (FamilyRow, FamilyTable); text is made only by printFamilyTable(). Needs
// csc3d::core only (the benchmark adds OMPL's rows itself).
#ifndef CSC3D_DEMOS_FAMILY_COMPARISON_H
#define CSC3D_DEMOS_FAMILY_COMPARISON_H

#include "csc3d/core/Configuration.h"
#include "csc3d/core/Flyability.h"
#include "csc3d/core/PathFamily.h"
#include "csc3d/core/RadiusModel.h"
#include "csc3d/core/Units.h"
#include "csc3d/core/Vehicle.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace csc3d_families
{
    /** The box of the set (metres, from the origin) and the bound on the climb of a pair. */
    constexpr double kBoxXY = 2000.0, kBoxZ = 600.0, kMaxClimb = 300.0;
    /** The pitch bound every family keeps, and the sampling of the flyability check. */
    constexpr double kMaxPitch = csc3d::defaultMaxPitch;
    constexpr double kSpacing = 0.5;
    /** The seed of demo 07's figures (docs/dubins-airplane.md section 9). */
    constexpr unsigned long kSeed = 2014;

    /** A start and a goal, both level. */
    struct LevelPair
    {
        csc3d::Configuration start, goal;
    };

    /** \e n random level pairs (the set described above) from \e seed; the same seed gives the
        same pairs (the draws are those of demo 07 since its first figures). */
    inline std::vector<LevelPair> levelPairs(int n, unsigned long seed)
    {
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> xy(0.0, kBoxXY), z(0.0, kBoxZ), heading(-csc3d::pi, csc3d::pi);
        std::vector<LevelPair> out;
        out.reserve(static_cast<std::size_t>(std::max(0, n)));
        while (static_cast<int>(out.size()) < n)
        {
            const Eigen::Vector3d pa(xy(rng), xy(rng), z(rng)), pb(xy(rng), xy(rng), z(rng));
            if (std::abs(pa.z() - pb.z()) > kMaxClimb)
                continue;
            const double ha = heading(rng), hb = heading(rng);
            out.push_back({csc3d::Configuration(pa, Eigen::Vector3d(std::cos(ha), std::sin(ha), 0.0)),
                           csc3d::Configuration(pb, Eigen::Vector3d(std::cos(hb), std::sin(hb), 0.0))});
        }
        return out;
    }

    /** The \e p quantile (0 to 1) of \e v, linear between order statistics; NaN when empty. */
    inline double percentile(std::vector<double> v, double p)
    {
        if (v.empty())
            return std::nan("");
        std::sort(v.begin(), v.end());
        const double x = p * static_cast<double>(v.size() - 1);
        const std::size_t i = static_cast<std::size_t>(std::floor(x));
        const std::size_t j = std::min(v.size() - 1, i + 1);
        return v[i] + (x - static_cast<double>(i)) * (v[j] - v[i]);
    }

    /** Median and 5th and 95th percentiles of a sample, and its size. */
    struct Spread
    {
        double median{std::nan("")}, p5{std::nan("")}, p95{std::nan("")};
        std::size_t n{0};
    };

    inline Spread spread(const std::vector<double> &v)
    {
        return {percentile(v, 0.5), percentile(v, 0.05), percentile(v, 0.95), v.size()};
    }

    /** A row of csc3d: a path family with the plane-dependent radius r(psi) or the fixed rv. */
    struct FamilySpec
    {
        const char *name;
        csc3d::PathFamily family;
        bool fixedRadius;
    };

    /** The rows of the table, the conventional fixed-rv CSC path first (what the savings are
        measured against). */
    inline std::vector<FamilySpec> familySpecs()
    {
        return {{"csc, fixed rv (conventional)", csc3d::PathFamily::CSC, true},
                {"csc (the paper's, r(psi))", csc3d::PathFamily::CSC, false},
                {"dubins-airplane", csc3d::PathFamily::DubinsAirplane, false},
                {"shortest-flyable", csc3d::PathFamily::ShortestFlyable, false}};
    }

    /** The radius model of a row: rv in every plane, or the plane-dependent r(psi). */
    inline csc3d::RadiusModel radiusModel(const csc3d::Vehicle &vehicle, const FamilySpec &spec)
    {
        return spec.fixedRadius ? csc3d::RadiusModel::fixed(vehicle.rv()) : csc3d::RadiusModel::planeDependent(vehicle);
    }

    /** The path of a row on a pair: solveFlyable() within kMaxPitch, the CSC solver's options
        \e solver (the exact mode by default). */
    inline csc3d::FlyablePath solveRow(const csc3d::Vehicle &vehicle, const csc3d::RadiusModel &model,
                                       const FamilySpec &spec, const LevelPair &pair,
                                       const csc3d::SolverOptions &solver = csc3d::SolverOptions())
    {
        csc3d::FlyableOptions options;
        options.maxPitch = kMaxPitch;
        options.solver = solver;
        return csc3d::solveFlyable(vehicle, model, pair.start, pair.goal, spec.family, options);
    }

    /** The options of the flyability check of every row: kSpacing, kMaxPitch. */
    inline csc3d::FlyabilityOptions flyabilityOptions()
    {
        csc3d::FlyabilityOptions check;
        check.spacing = kSpacing;
        check.maxPitch = kMaxPitch;
        return check;
    }

    /** What a row gave on the set: a length per pair (infinity without a path) and the count
        of its paths that were checked for flyability and that passed (checked == 0: its paths
        were not checked). */
    struct FamilyRow
    {
        std::string name;
        std::vector<double> length;
        int checked{0}, flyable{0};
        /** What "flyable" means for this row, when not the check of every family. */
        std::string checkNote;
    };

    /** The rows of familySpecs() on \e pairs, every path checked with checkFlyability() at
        kSpacing; \e shortestTakesAirplane (if given) counts the pairs on which
        shortest-flyable takes the Dubins-airplane path. */
    inline std::vector<FamilyRow> solveFamilies(const csc3d::Vehicle &vehicle, const std::vector<LevelPair> &pairs,
                                                int *shortestTakesAirplane = nullptr)
    {
        const csc3d::FlyabilityOptions check = flyabilityOptions();
        const std::vector<FamilySpec> specs = familySpecs();
        std::vector<FamilyRow> rows;
        std::vector<csc3d::RadiusModel> models;
        for (const FamilySpec &s : specs)
        {
            rows.push_back({s.name, {}, 0, 0, {}});
            models.push_back(radiusModel(vehicle, s));
        }
        int airplane = 0;
        for (const LevelPair &pair : pairs)
            for (std::size_t r = 0; r < specs.size(); ++r)
            {
                const csc3d::FlyablePath p = solveRow(vehicle, models[r], specs[r], pair);
                rows[r].length.push_back(p.ok() ? p.length() : std::numeric_limits<double>::infinity());
                if (!p.ok())
                    continue;
                ++rows[r].checked;
                rows[r].flyable += csc3d::checkFlyability(vehicle, p, check).flyable();
                if (specs[r].family == csc3d::PathFamily::ShortestFlyable)
                    airplane += p.family == csc3d::PathFamily::DubinsAirplane;
            }
        if (shortestTakesAirplane)
            *shortestTakesAirplane = airplane;
        return rows;
    }

    /** A row of the table, as numbers. Shares are fractions (0 to 1); NaN where not measured. */
    struct RowSummary
    {
        std::string name;
        double noPathShare{0.0};
        /** The median length over the pairs every row joins. */
        double medianLength{std::nan("")};
        /** length / the reference row's length per pair, over the pairs both join. */
        Spread ratioToReference;
        /** The median length over the pairs this row and the reference both join, divided by
            the reference's median over the same pairs. */
        double ratioOfMedians{std::nan("")};
        /** 100 (fixed - length) / fixed per pair (percent), over the pairs both join. */
        Spread savingOverFixed;
        /** The share of its paths checked that passed (NaN: not checked). */
        double flyableShare{std::nan("")};
        std::string checkNote;
        /** Time per pair divided by the baseline's, same run (NaN: not timed). */
        double timeRatio{std::nan("")};
    };

    /** The table: a summary per row, the pairs every row joins. */
    struct FamilyTable
    {
        std::vector<RowSummary> rows;
        std::size_t pairs{0}, commonPairs{0};
        /** The index of the reference row of the ratio column (-1: none) and of the fixed-rv
            row of the saving column. */
        int reference{-1}, fixed{0};
        bool timed{false};
    };

    /** The statistics of \e rows (all of the same pairs): savings against rows[fixed], ratios
        against rows[reference] (none when reference < 0). */
    inline FamilyTable summarize(const std::vector<FamilyRow> &rows, int fixed, int reference)
    {
        FamilyTable t;
        t.reference = reference;
        t.fixed = fixed;
        t.pairs = rows.empty() ? 0 : rows.front().length.size();
        std::vector<bool> common(t.pairs, true);
        for (std::size_t k = 0; k < t.pairs; ++k)
            for (const FamilyRow &r : rows)
                common[k] = common[k] && std::isfinite(r.length[k]);
        t.commonPairs = static_cast<std::size_t>(std::count(common.begin(), common.end(), true));
        for (std::size_t i = 0; i < rows.size(); ++i)
        {
            const FamilyRow &r = rows[i];
            RowSummary s;
            s.name = r.name;
            s.checkNote = r.checkNote;
            std::vector<double> onCommon, saving, ratio, mine, ref;
            int none = 0;
            for (std::size_t k = 0; k < t.pairs; ++k)
            {
                const double l = r.length[k];
                none += !std::isfinite(l);
                if (common[k])
                    onCommon.push_back(l);
                const double f = rows[static_cast<std::size_t>(fixed)].length[k];
                if (static_cast<int>(i) != fixed && std::isfinite(l) && std::isfinite(f))
                    saving.push_back(100.0 * (f - l) / f);
                if (reference >= 0)
                {
                    const double o = rows[static_cast<std::size_t>(reference)].length[k];
                    if (std::isfinite(l) && std::isfinite(o))
                    {
                        ratio.push_back(l / o);
                        mine.push_back(l);
                        ref.push_back(o);
                    }
                }
            }
            s.noPathShare = t.pairs ? static_cast<double>(none) / static_cast<double>(t.pairs) : 0.0;
            s.medianLength = percentile(onCommon, 0.5);
            s.savingOverFixed = spread(saving);
            s.ratioToReference = spread(ratio);
            s.ratioOfMedians = percentile(mine, 0.5) / percentile(ref, 0.5);
            if (r.checked > 0)
                s.flyableShare = static_cast<double>(r.flyable) / static_cast<double>(r.checked);
            t.rows.push_back(s);
        }
        return t;
    }

    /** Prints the table: per row the no-path share, the median length, (with a reference) the
        per-pair ratio to it and the ratio of the medians, the saving over the fixed-rv row,
        the flyable share and (when timed) the time per pair against the baseline. */
    inline void printFamilyTable(const FamilyTable &t, const char *referenceName = "reference",
                                 const char *baselineName = "baseline")
    {
        const bool ref = t.reference >= 0;
        std::printf("%-30s %8s %11s", "row", "no path", "median (m)");
        if (ref)
            std::printf(" %27s %12s", ("/ " + std::string(referenceName) + " per pair [5%, 95%]").c_str(),
                        "median/median");
        std::printf(" %30s %9s", "saving over fixed rv [5%, 95%]", "flyable");
        if (t.timed)
            std::printf(" %16s", ("time / " + std::string(baselineName)).c_str());
        std::printf("\n");
        for (std::size_t i = 0; i < t.rows.size(); ++i)
        {
            const RowSummary &r = t.rows[i];
            char buf[96];
            std::printf("%-30s %7.2f%% %11.1f", r.name.c_str(), 100.0 * r.noPathShare, r.medianLength);
            if (ref)
            {
                if (static_cast<int>(i) == t.reference)
                    std::snprintf(buf, sizeof buf, "%s", "1");
                else
                    std::snprintf(buf, sizeof buf, "%.4f [%.4f, %.4f]", r.ratioToReference.median,
                                  r.ratioToReference.p5, r.ratioToReference.p95);
                std::printf(" %27s %12.4f", buf, r.ratioOfMedians);
            }
            if (static_cast<int>(i) == t.fixed)
                std::snprintf(buf, sizeof buf, "%s", "-");
            else
                std::snprintf(buf, sizeof buf, "%.1f %% [%.1f, %.1f]", r.savingOverFixed.median,
                              r.savingOverFixed.p5, r.savingOverFixed.p95);
            std::printf(" %30s", buf);
            if (std::isnan(r.flyableShare))
                std::printf(" %9s", "-");
            else
                std::printf(" %8.1f%%", 100.0 * r.flyableShare);
            if (t.timed)
            {
                if (std::isnan(r.timeRatio))
                    std::printf(" %16s", "-");
                else
                    std::printf(" %15.2fx", r.timeRatio);
            }
            std::printf("%s%s\n", r.checkNote.empty() ? "" : "  ", r.checkNote.c_str());
        }
        std::printf("\nmedian lengths over the %zu of %zu pairs every row joins; ratios and savings over the pairs "
                    "both rows join\n",
                    t.commonPairs, t.pairs);
    }
}  // namespace csc3d_families

#endif
