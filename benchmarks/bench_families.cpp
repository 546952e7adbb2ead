// The path families against OMPL's OwenStateSpace (issue #15), on demo 07's random set of level
// pairs (demos/FamilyComparison.h: 2000 x 2000 x 600 m box, |dz| <= 300 m, headings uniform,
// fixed seed), every row within the 60 degree pitch bound:
//
//  1. Google Benchmark rows, the time per pair of each row cycling through the set:
//     solveFlyable() of the fixed-rv CSC path, the paper's CSC path (r(psi)), the
//     Dubins-airplane path and shortest-flyable; OwenStateSpace(rh, 60 degrees)::distance on the
//     same pairs where OMPL has it (1.7 and later, CSC3D_OMPL_HAS_AIRPLANE_SPACES); the
//     baseline, OMPL's 2D DubinsStateSpace(rh)::distance (BenchDubins.h), measured in the same run;
//     the CSC path and shortest-flyable again in the CSC solver's fast mode (the _Fast rows).
//  2. After them, the table: per row the no-path share, the median length, the per-pair ratio
//     row / Owen (median, 5th, 95th percentile) and the ratio of the median lengths, the saving
//     over the fixed-rv CSC path, the flyable share (every path of csc3d sampled every 0.5 m and
//     checked with checkFlyability(); Owen's path sampled the same way through OMPL's
//     interpolate(), see owenRow()) and the time per pair as a ratio to the baseline.
//  3. The targets of issue #15 for shortest-flyable, read and printed as met or missed, never
//     asserted: no pair without a path, the median length within 1 % of Owen's (both readings),
//     every path flyable.
//  4. What a bound on the CSC path must see for shortest-flyable to leave its solve out
//     (FamilyBounds.h), and what 5x Owen's time leaves for that solve.
//
//   bench_families [--pairs N] [--seed S] [Google Benchmark flags, e.g. --benchmark_repetitions=5]
//
// N (default 2000, 1 to 100000) pairs from seed S (default 2014, demo 07's). Without Owen (OMPL
// older than 1.7) the table has no ratio column and says so.
#include "BenchCommon.h"
#include "BenchDubins.h"
#include "BenchProblems.h"
#include "FamilyBounds.h"
#include "FamilyComparison.h"

#include "csc3d/ompl/Compat.h"

#if CSC3D_OMPL_HAS_AIRPLANE_SPACES
#include <ompl/base/spaces/OwenStateSpace.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace
{
    using namespace csc3d_bench;
    namespace fam = csc3d_families;

    int gPairs = 2000;
    unsigned long gSeed = fam::kSeed;

    const std::vector<fam::LevelPair> &pairSet()
    {
        static const std::vector<fam::LevelPair> p = fam::levelPairs(gPairs, gSeed);
        return p;
    }

    /** The Google Benchmark row of each of fam::familySpecs(), in its order. */
    const char *const kFamilyRows[] = {"BM_Family_CSC_FixedRv", "BM_Family_CSC", "BM_Family_DubinsAirplane",
                                       "BM_Family_ShortestFlyable"};
    const char *const kOwenRow = "BM_OMPL_Owen_Distance_Level";
    const char *const kBaseline = "BM_OMPL_Dubins_Distance";

    /** solveFlyable() of row \e row on the pairs in turn, the CSC solver's options \e solver. */
    void familyTime(benchmark::State &state, std::size_t row, const csc3d::SolverOptions &solver = {})
    {
        const fam::FamilySpec spec = fam::familySpecs()[row];
        const csc3d::RadiusModel model = fam::radiusModel(vehicle(), spec);
        const std::vector<fam::LevelPair> &pairs = pairSet();
        std::size_t i = 0;
        for (auto _ : state)
        {
            benchmark::DoNotOptimize(fam::solveRow(vehicle(), model, spec, pairs[i], solver).length());
            i = (i + 1) % pairs.size();
        }
    }

    void BM_Family_CSC_FixedRv(benchmark::State &state) { familyTime(state, 0); }
    void BM_Family_CSC(benchmark::State &state) { familyTime(state, 1); }
    void BM_Family_DubinsAirplane(benchmark::State &state) { familyTime(state, 2); }
    void BM_Family_ShortestFlyable(benchmark::State &state) { familyTime(state, 3); }
    void BM_Family_CSC_Fast(benchmark::State &state) { familyTime(state, 1, fastMode()); }
    void BM_Family_ShortestFlyable_Fast(benchmark::State &state) { familyTime(state, 3, fastMode()); }

#if CSC3D_OMPL_HAS_AIRPLANE_SPACES
    namespace ob = ompl::base;

    /** The pairs as states of OwenStateSpace(rh, kMaxPitch) (one radius, rh, in every plane;
        no pitch in the state: the pairs are level). */
    csc3d_bench::StatePairs<ob::OwenStateSpace> owenPairs()
    {
        auto space = std::make_shared<ob::OwenStateSpace>(vehicle().rh(), fam::kMaxPitch);
        ob::RealVectorBounds b(3);
        b.setLow(0.0);
        b.setHigh(0, fam::kBoxXY);
        b.setHigh(1, fam::kBoxXY);
        b.setHigh(2, fam::kBoxZ);
        space->setBounds(b);
        space->setup();
        std::vector<ob::State *> states;
        for (const fam::LevelPair &p : pairSet())
            for (const csc3d::Configuration *c : {&p.start, &p.goal})
            {
                ob::State *st = space->allocState();
                auto *s = st->as<ob::OwenStateSpace::StateType>();
                for (unsigned j = 0; j < 3; ++j)
                    (*s)[j] = c->position[j];
                s->yaw() = std::atan2(c->direction.y(), c->direction.x());
                states.push_back(st);
            }
        return csc3d_bench::StatePairs<ob::OwenStateSpace>(space, std::move(states));
    }

    void BM_OMPL_Owen_Distance_Level(benchmark::State &state)
    {
        const auto p = owenPairs();
        std::size_t i = 0;
        for (auto _ : state)
        {
            benchmark::DoNotOptimize(p.space().distance(p.from(i), p.to(i)));
            i = (i + 1) % p.size();
        }
    }

    /** Owen's row: the length of getPath() per pair, and the path sampled as a curve every
        kSpacing through interpolate(from, to, t, path, state) at t = s / length. The position
        is OMPL's; the tangent is the unit of (cos yaw, sin yaw, dz / horizontal length) (Owen's
        climb is uniform along the path: z is linear in t). The flyable share is that of the
        paths from the level start to the level goal: the first and last tangents are the level
        configurations' directions, as for every csc3d row. \e curveFlyable counts the paths
        that pass with the curve's own tangent at the ends too (the pitch jump at the ends left
        out); \e violations counts the first violation of each path with the level ends, by kind. */
    fam::FamilyRow owenRow(int &curveFlyable, std::map<csc3d::FlyabilityViolation, int> &violations)
    {
        const auto p = owenPairs();
        const csc3d::FlyabilityOptions check = fam::flyabilityOptions();
        const std::vector<fam::LevelPair> &pairs = pairSet();
        fam::FamilyRow row{"OwenStateSpace (OMPL)", {}, 0, 0, "(flyable: sampled through interpolate())"};
        curveFlyable = 0;
        ob::State *st = p.space().allocState();
        std::vector<csc3d::PathPoint> points;
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            auto path = p.space().getPath(p.from(i), p.to(i));
            if (!path)
            {
                row.length.push_back(std::numeric_limits<double>::infinity());
                continue;
            }
            const double length = path->length();
            row.length.push_back(length);
            const double horizontal = std::sqrt(std::max(0.0, length * length - path->deltaZ_ * path->deltaZ_));
            const double slope = horizontal > 0.0 ? path->deltaZ_ / horizontal : 0.0;
            const std::size_t n = static_cast<std::size_t>(std::ceil(length / fam::kSpacing)) + 1;
            points.clear();
            for (std::size_t k = 0; k < n; ++k)
            {
                const double s = std::min(length, static_cast<double>(k) * fam::kSpacing);
                p.space().interpolate(p.from(i), p.to(i), s / length, *path, st);
                const auto *o = st->as<ob::OwenStateSpace::StateType>();
                points.push_back({Eigen::Vector3d((*o)[0], (*o)[1], (*o)[2]),
                                  Eigen::Vector3d(std::cos(o->yaw()), std::sin(o->yaw()), slope).normalized()});
            }
            curveFlyable += csc3d::checkFlyabilityUniform(vehicle(), points, fam::kSpacing, length, check).flyable();
            points.front().tangent = pairs[i].start.direction;
            points.back().tangent = pairs[i].goal.direction;
            ++row.checked;
            const csc3d::FlyabilityReport r = csc3d::checkFlyabilityUniform(vehicle(), points, fam::kSpacing, length, check);
            row.flyable += r.flyable();
            ++violations[r.violation];
        }
        p.space().freeState(st);
        return row;
    }
#endif

    /** A target of issue #15, as data: the figure read and the range it must lie in. */
    struct FamilyTarget
    {
        std::string text;
        double measured, low, high;
        bool met() const { return measured >= low && measured <= high; }
    };

    /** The targets for shortest-flyable (row \e sf of \e t; the Owen ones when t has a reference). */
    std::vector<FamilyTarget> familyTargets(const fam::FamilyTable &t, std::size_t sf)
    {
        const fam::RowSummary &r = t.rows[sf];
        std::vector<FamilyTarget> out{{"no pair without a path within the pitch bound (share)", r.noPathShare, 0.0, 0.0},
                                      {"every path passes checkFlyability() (share)", r.flyableShare, 1.0, 1.0}};
        if (t.reference >= 0)
        {
            out.push_back({"length within 1 % of Owen's: per-pair ratio, median", r.ratioToReference.median, 0.99, 1.01});
            out.push_back({"length within 1 % of Owen's: median / Owen's median", r.ratioOfMedians, 0.99, 1.01});
        }
        return out;
    }

    void printTable(const RatioReporter &reporter)
    {
        int airplane = 0;
        std::vector<fam::FamilyRow> rows = fam::solveFamilies(vehicle(), pairSet(), &airplane);
        std::vector<std::string> timeRows(std::begin(kFamilyRows), std::end(kFamilyRows));
        int reference = -1;
#if CSC3D_OMPL_HAS_AIRPLANE_SPACES
        int owenCurve = 0;
        std::map<csc3d::FlyabilityViolation, int> owenViolations;
        rows.push_back(owenRow(owenCurve, owenViolations));
        timeRows.push_back(kOwenRow);
        reference = static_cast<int>(rows.size()) - 1;
#endif
        fam::FamilyTable t = fam::summarize(rows, 0, reference);
        const bool timed = reporter.has(kBaseline) && reporter.at(kBaseline) > 0;
        t.timed = timed;
        for (std::size_t i = 0; i < t.rows.size() && timed; ++i)
            if (reporter.has(timeRows[i]))
                t.rows[i].timeRatio = reporter.at(timeRows[i]) / reporter.at(kBaseline);

        std::printf("\n%zu random pairs of level configurations, 2000 x 2000 x 600 m box, |dz| <= 300 m, pitch within "
                    "60 degrees everywhere (seed %lu); OMPL %s\n",
                    t.pairs, gSeed, csc3d::ompl::compat::omplVersionString());
        std::printf("vehicle: rh %.3f m, rv %.3f m; every path of csc3d sampled every 0.5 m and checked with "
                    "checkFlyability()\n",
                    vehicle().rh(), vehicle().rv());
        if (timed)
            std::printf("time: CPU time per pair over the set, / OMPL DubinsStateSpace(rh)::distance (%s ns) in the "
                        "same run\n",
                        RatioReporter::format(reporter.at(kBaseline)).c_str());
        std::printf("\n");
        fam::printFamilyTable(t, "Owen", "Dubins");
        std::printf("shortest-flyable takes the Dubins-airplane path on %.1f %% of the pairs, the CSC path on the rest\n",
                    100.0 * airplane / static_cast<double>(t.pairs));
#if CSC3D_OMPL_HAS_AIRPLANE_SPACES
        const int owenFound = rows.back().checked;
        std::printf("OwenStateSpace(rh, 60 deg): its paths sampled every 0.5 m through interpolate(), the tangent from "
                    "the yaw and the uniform climb; flyable counts the path from the level start to the level goal "
                    "(the pitch jumps at the ends); the curve alone, ends at its own climb angle: %.1f %% of %d\n",
                    owenFound ? 100.0 * owenCurve / owenFound : 0.0, owenFound);
        std::printf("OwenStateSpace, the first violation of its paths with the level ends:");
        for (const auto &v : owenViolations)
            std::printf(" %s %d;", csc3d::flyabilityViolationName(v.first), v.second);
        std::printf("\n");
#else
        std::printf("no Owen rows: OMPL %s has no OwenStateSpace (1.7 and later, CSC3D_OMPL_HAS_AIRPLANE_SPACES)\n",
                    csc3d::ompl::compat::omplVersionString());
#endif

        std::printf("\ntargets of issue #15 for shortest-flyable (read here, not asserted):\n");
        for (const FamilyTarget &g : familyTargets(t, 3))
            std::printf("  %-56s %-6s measured %.4f, target [%.4f, %.4f]\n", g.text.c_str(), g.met() ? "MET" : "MISSED",
                        g.measured, g.low, g.high);
#if !CSC3D_OMPL_HAS_AIRPLANE_SPACES
        std::printf("  %-56s %-6s (needs OMPL 1.7 or later)\n", "length within 1 % of Owen's", "NOT RUN");
#endif
        auto timeOf = [&reporter](const char *row) { return reporter.has(row) ? reporter.at(row) : 0.0; };
        printFamilyBounds(measureFamilyBounds(pairSet(), rows[1].length, rows[2].length), timeOf(kOwenRow),
                          timeOf("BM_Family_DubinsAirplane"));
    }
}  // namespace

BENCHMARK(BM_OMPL_Dubins_Distance);
BENCHMARK(BM_Family_CSC_FixedRv);
BENCHMARK(BM_Family_CSC);
BENCHMARK(BM_Family_DubinsAirplane);
BENCHMARK(BM_Family_ShortestFlyable);
BENCHMARK(BM_Family_CSC_Fast);
BENCHMARK(BM_Family_ShortestFlyable_Fast);
#if CSC3D_OMPL_HAS_AIRPLANE_SPACES
BENCHMARK(BM_OMPL_Owen_Distance_Level);
#endif

int main(int argc, char **argv)
{
    std::vector<char *> rest;
    if (!pairsAndSeed(argc, argv, "bench_families", gPairs, gSeed, rest))
        return 2;
    int restc = static_cast<int>(rest.size());
    return runMain(restc, rest.data(), [](const RatioReporter &r) {
        r.printRatiosTo(kBaseline, "OMPL DubinsStateSpace::distance");
        printTable(r);
    });
}
