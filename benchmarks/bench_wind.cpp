// Paths in wind against OMPL 2.0's TrochoidStateSpace (Techy and Woolsey 2009), on random level
// pairs in a 2000 x 2000 m square, each in its own horizontal wind of 0.2, 0.4 or 0.6 of the
// airspeed from a random direction; the directions are air headings (the Trochoid space's yaw):
//
//  1. Google Benchmark rows, the time per pair cycling through the set: solveFlyableInWind() of
//     the Dubins-airplane family (whose level paths are the planar Dubins words at rh) and of the
//     paper's CSC family; TrochoidStateSpace::distance(s1, s2, rh, |W| / va, wind direction)
//     where OMPL has it (2.0 and later, CSC3D_OMPL_HAS_TROCHOID_SPACE); the baseline, OMPL's
//     2D DubinsStateSpace(rh)::distance (BenchDubins.h), in the same run.
//  2. The table: per row the pairs with a path, the median flight time, the per-pair ratio of
//     flight times to the Trochoid space's (its length over va: median, extremes, 1st and 99th
//     percentile) and how many pairs each finds faster by more than 0.1 %, each csc3d path checked
//     for closure on the ground goal; and the time per pair over the baseline's.
//  3. The target of the wind issue, read and printed as met or missed, never asserted: the
//     Dubins-airplane flight times within 0.1 % of the Trochoid space's in the median.
//
//   bench_wind [--pairs N] [--seed S] [Google Benchmark flags]
//
// N (default 1000, 1 to 100000) pairs from seed S (default 2009).
#include "BenchCommon.h"
#include "BenchDubins.h"
#include "BenchProblems.h"
#include "FamilyComparison.h"

#include "csc3d/core/Units.h"
#include "csc3d/core/Wind.h"
#include "csc3d/ompl/Compat.h"

#if CSC3D_OMPL_HAS_TROCHOID_SPACE
#include <ompl/base/spaces/TrochoidStateSpace.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

namespace
{
    using namespace csc3d_bench;
    using csc3d_families::percentile;

    int gPairs = 1000;
    unsigned long gSeed = 2009;
    /** The square the pairs lie in, metres, and the wind ratios cycled through. */
    constexpr double kSquare = 2000.0;
    constexpr double kRatios[] = {0.2, 0.4, 0.6};
    /** Flight times closer than this, relative, are the same. */
    constexpr double kSame = 1e-3;
    /** A path closes on its ground goal within this times max(1 m, |D|, rh) (the solver's own
        closure is 1e-9 of it). */
    constexpr double kClosure = 1e-8;

    /** A level pair and its horizontal wind. */
    struct WindPair
    {
        csc3d::Configuration start, goal;
        Eigen::Vector3d wind;
        double h0, h1, windDirection;
    };

    const std::vector<WindPair> &pairSet()
    {
        static const std::vector<WindPair> set = [] {
            std::mt19937_64 rng(gSeed);
            std::uniform_real_distribution<double> xy(0.0, kSquare), angle(-csc3d::pi, csc3d::pi);
            std::vector<WindPair> out;
            for (int i = 0; i < gPairs; ++i)
            {
                WindPair p;
                const Eigen::Vector3d a(xy(rng), xy(rng), 0.0), b(xy(rng), xy(rng), 0.0);
                p.h0 = angle(rng);
                p.h1 = angle(rng);
                p.windDirection = angle(rng);
                const double speed = kRatios[i % 3] * vehicle().airspeed();
                p.wind = speed * Eigen::Vector3d(std::cos(p.windDirection), std::sin(p.windDirection), 0.0);
                p.start = csc3d::Configuration::fromHeadingPitch(a, p.h0, 0.0);
                p.goal = csc3d::Configuration::fromHeadingPitch(b, p.h1, 0.0);
                out.push_back(p);
            }
            return out;
        }();
        return set;
    }

    csc3d::WindPath solve(const WindPair &p, csc3d::PathFamily family)
    {
        static const csc3d::RadiusModel model = variableRadius();
        csc3d::WindOptions o;
        o.directions = csc3d::DirectionKind::AirHeading;
        return csc3d::solveFlyableInWind(vehicle(), model, p.start, p.goal, family, p.wind, o);
    }

    void familyTime(benchmark::State &state, csc3d::PathFamily family)
    {
        const std::vector<WindPair> &pairs = pairSet();
        std::size_t i = 0;
        for (auto _ : state)
        {
            benchmark::DoNotOptimize(solve(pairs[i], family).time());
            i = (i + 1) % pairs.size();
        }
    }

    void BM_Wind_DubinsAirplane(benchmark::State &state) { familyTime(state, csc3d::PathFamily::DubinsAirplane); }
    void BM_Wind_CSC(benchmark::State &state) { familyTime(state, csc3d::PathFamily::CSC); }

    const char *const kBaseline = "BM_OMPL_Dubins_Distance";
    const char *const kTrochoidRow = "BM_OMPL_Trochoid_Distance";

#if CSC3D_OMPL_HAS_TROCHOID_SPACE
    namespace ob = ompl::base;

    /** The pairs as states of TrochoidStateSpace(rh). */
    StatePairs<ob::TrochoidStateSpace> trochoidPairs()
    {
        auto space = std::make_shared<ob::TrochoidStateSpace>(vehicle().rh());
        std::vector<ob::State *> states;
        for (const WindPair &p : pairSet())
            for (int k = 0; k < 2; ++k)
            {
                ob::State *st = space->allocState();
                auto *s = st->as<ob::SE2StateSpace::StateType>();
                const csc3d::Configuration &c = k == 0 ? p.start : p.goal;
                s->setXY(c.position.x(), c.position.y());
                s->setYaw(k == 0 ? p.h0 : p.h1);
                states.push_back(st);
            }
        return StatePairs<ob::TrochoidStateSpace>(space, std::move(states));
    }

    /** The Trochoid space's air length of pair \e i (its distance: va times the flight time). */
    double trochoidLength(const StatePairs<ob::TrochoidStateSpace> &p, std::size_t i)
    {
        const WindPair &w = pairSet()[i];
        return ob::TrochoidStateSpace::distance(p.from(i), p.to(i), vehicle().rh(), w.wind.norm() / vehicle().airspeed(),
                                                w.windDirection);
    }

    void BM_OMPL_Trochoid_Distance(benchmark::State &state)
    {
        const auto p = trochoidPairs();
        std::size_t i = 0;
        for (auto _ : state)
        {
            benchmark::DoNotOptimize(trochoidLength(p, i));
            i = (i + 1) % p.size();
        }
    }
#endif

    /** One csc3d row of the table: the flight time of each pair (NaN without a path). */
    struct WindRow
    {
        const char *name, *timeRow;
        std::vector<double> times;
        int open{0};  // paths that do not close on the ground goal
    };

    WindRow solveRow(const char *name, const char *timeRow, csc3d::PathFamily family)
    {
        WindRow r{name, timeRow, {}, 0};
        for (const WindPair &p : pairSet())
        {
            const csc3d::WindPath w = solve(p, family);
            r.times.push_back(w.ok() ? w.time() : std::nan(""));
            const double scale = std::max({1.0, (p.goal.position - p.start.position).norm(), vehicle().rh()});
            if (w.ok() && (w.groundGoal().position - p.goal.position).norm() > kClosure * scale)
                ++r.open;
        }
        return r;
    }

    void printRow(const WindRow &row, const std::vector<double> &reference, const RatioReporter &reporter)
    {
        std::vector<double> found, ratios;
        int faster = 0, slower = 0;
        for (std::size_t i = 0; i < row.times.size(); ++i)
        {
            if (std::isnan(row.times[i]))
                continue;
            found.push_back(row.times[i]);
            if (i < reference.size() && std::isfinite(reference[i]) && reference[i] > 0.0)
            {
                const double q = row.times[i] / reference[i];
                ratios.push_back(q);
                faster += q < 1.0 - kSame;
                slower += q > 1.0 + kSame;
            }
        }
        std::printf("  %-24s %5zu %9.3f", row.name, found.size(), percentile(found, 0.5));
        if (!reference.empty())
            std::printf("  %7.5f %7.5f %7.5f %7.5f %7.5f  %5d %5d", percentile(ratios, 0.5), percentile(ratios, 0.0),
                        percentile(ratios, 0.01), percentile(ratios, 0.99), percentile(ratios, 1.0), faster, slower);
        if (reporter.has(row.timeRow) && reporter.has(kBaseline))
            std::printf("  %8.1fx", reporter.at(row.timeRow) / reporter.at(kBaseline));
        std::printf("  open %d\n", row.open);
    }

    void printTable(const RatioReporter &reporter)
    {
        const double va = vehicle().airspeed();
        std::printf("\n%zu level pairs in a %.0f m square, each in a horizontal wind of 0.2, 0.4 or 0.6 va from a "
                    "random direction, air headings (seed %lu); va %.1f m/s, rh %.3f m; OMPL %s\n",
                    pairSet().size(), kSquare, gSeed, va, vehicle().rh(), csc3d::ompl::compat::omplVersionString());
        std::vector<double> reference;
#if CSC3D_OMPL_HAS_TROCHOID_SPACE
        const auto p = trochoidPairs();
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            const double L = trochoidLength(p, i);
            reference.push_back(std::isfinite(L) && L < 1e300 ? L / va : std::nan(""));
        }
#endif
        const WindRow rows[] = {solveRow("dubins-airplane (rh)", "BM_Wind_DubinsAirplane", csc3d::PathFamily::DubinsAirplane),
                                solveRow("csc (r(psi))", "BM_Wind_CSC", csc3d::PathFamily::CSC)};
        std::printf("  %-24s %5s %9s", "row", "paths", "median s");
        if (!reference.empty())
            std::printf("  %-39s  %-11s", "flight time / Trochoid's: median min p1 p99 max", "faster slower");
        std::printf("  %9s\n", "time/Dub.");
        for (const WindRow &r : rows)
            printRow(r, reference, reporter);
#if CSC3D_OMPL_HAS_TROCHOID_SPACE
        std::vector<double> found;  // the pairs it joins (a NaN has no place in an order)
        for (double t : reference)
            if (std::isfinite(t))
                found.push_back(t);
        std::printf("  %-24s %5zu %9.3f", "TrochoidStateSpace (OMPL)", found.size(), percentile(found, 0.5));
        if (reporter.has(kTrochoidRow) && reporter.has(kBaseline))
            std::printf("  %57s %8.1fx", "", reporter.at(kTrochoidRow) / reporter.at(kBaseline));
        std::printf("\n");
        std::vector<double> ratios;
        std::printf("\nthe pairs where the Dubins-airplane flight time is not the Trochoid space's (0.1 %%):\n");
        for (std::size_t i = 0; i < reference.size(); ++i)
        {
            const double mine = rows[0].times[i], theirs = reference[i];
            if (std::isfinite(theirs) && std::isfinite(mine))
                ratios.push_back(mine / theirs);
            if (std::isfinite(theirs) && std::isfinite(mine) && std::abs(mine / theirs - 1.0) <= kSame)
                continue;
            const WindPair &q = pairSet()[i];
            std::printf("  pair %4zu: %.4f s against %.4f s, |D| %.1f m, wind %.2f va\n", i, mine, theirs,
                        (q.goal.position - q.start.position).norm(), q.wind.norm() / va);
        }
        const double median = percentile(ratios, 0.5);
        std::printf("\ntarget of the wind issue (read here, not asserted):\n  %-60s %-6s measured %.5f\n",
                    "Dubins-airplane flight time / Trochoid's, median within 0.1 %",
                    std::abs(median - 1.0) <= kSame ? "MET" : "MISSED", median);
#else
        std::printf("\nno Trochoid rows: OMPL %s has no TrochoidStateSpace (2.0 and later, "
                    "CSC3D_OMPL_HAS_TROCHOID_SPACE)\n",
                    csc3d::ompl::compat::omplVersionString());
#endif
    }
}  // namespace

BENCHMARK(BM_OMPL_Dubins_Distance);
BENCHMARK(BM_Wind_DubinsAirplane);
BENCHMARK(BM_Wind_CSC);
#if CSC3D_OMPL_HAS_TROCHOID_SPACE
BENCHMARK(BM_OMPL_Trochoid_Distance);
#endif

int main(int argc, char **argv)
{
    std::vector<char *> rest;
    if (!pairsAndSeed(argc, argv, "bench_wind", gPairs, gSeed, rest))
        return 2;
    int restc = static_cast<int>(rest.size());
    return runMain(restc, rest.data(), [](const RatioReporter &r) {
        r.printRatiosTo(kBaseline, "OMPL DubinsStateSpace::distance");
        printTable(r);
    });
}
