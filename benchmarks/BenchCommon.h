// What the benchmark binaries share: the random poses, the vehicle, synthetic worlds, and the
// reporter that prints, after the usual Google Benchmark table, each row's ratio to a baseline
// row measured in the same run, the targets of the benchmark issue (read, never asserted) and
// the growth of the scaling families as a fitted exponent.
//
// These machines are shared and noisy: a single time means little, a ratio to a baseline
// measured minutes apart in the same process means more, and the median of several
// repetitions (--benchmark_repetitions=5) more still. The reporter keeps the median aggregate
// of a row when there is one, its single measurement otherwise, and uses CPU time per
// iteration (the time the benchmark thread actually ran: less sensitive to the other
// processes on the machine than wall time).
#ifndef CSC3D_BENCH_COMMON_H
#define CSC3D_BENCH_COMMON_H

#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/Configuration.h"
#include "csc3d/core/Units.h"
#include "csc3d/core/Vehicle.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <random>
#include <string>
#include <unistd.h>
#include <utility>
#include <vector>

namespace csc3d_bench
{
    /** Number of pairs a benchmark cycles through (more than any cache holds). */
    constexpr int kPairs = 4096;

    /** A pose as OMPL writes it: position, heading and flight-path angle. */
    struct Pose
    {
        double x, y, z, heading, pitch;
    };

    /** The paper's Table 1 vehicle (rh = 34.6 m, rv = 114.6 m). */
    inline const csc3d::Vehicle &vehicle()
    {
        static const csc3d::Vehicle v;
        return v;
    }

    /** The plane-dependent radius model of vehicle(): the variable radius of every row. */
    inline csc3d::RadiusModel variableRadius() { return csc3d::RadiusModel::planeDependent(vehicle()); }

    /** The conventional model: vehicle()'s rv in every plane. */
    inline csc3d::RadiusModel fixedRadius() { return csc3d::RadiusModel::fixed(vehicle().rv()); }

    /** The CSC solver's fast mode (SolverOptions::exactShortest false, docs/method.md section 12). */
    inline csc3d::SolverOptions fastMode()
    {
        csc3d::SolverOptions o;
        o.exactShortest = false;
        return o;
    }

    /** \e n random pairs (2 n poses, consecutive poses form a pair): starts uniform in
        the cube [-1000, 1000]^3, goals at a separation uniform in [minSep, maxSep] in a
        direction uniform on the sphere, headings uniform, pitch uniform in +-maxPitch. The
        poses of bench_solver since its first figures (the same seed gives the same pairs). */
    inline std::vector<Pose> poses(std::uint64_t seed, double maxPitch, double minSep, double maxSep, int n = kPairs)
    {
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> u(-1000, 1000), h(-csc3d::pi, csc3d::pi), g(-maxPitch, maxPitch),
            s(minSep, maxSep), z(-1, 1);
        std::vector<Pose> out;
        for (int i = 0; i < n; ++i)
        {
            const Pose a{u(rng), u(rng), u(rng), h(rng), g(rng)};
            // the goal at a chosen separation, in a random direction
            const double zz = z(rng), phi = h(rng), r = std::sqrt(1 - zz * zz), d = s(rng);
            out.push_back(a);
            out.push_back({a.x + d * r * std::cos(phi), a.y + d * r * std::sin(phi), a.z + d * zz, h(rng), g(rng)});
        }
        return out;
    }

    /** \e n random pairs with both poses inside the box [lo, hi] (rejection sampling of the
        goal), separation uniform in [minSep, maxSep], pitch uniform in +-maxPitch. */
    inline std::vector<Pose> posesInBox(std::uint64_t seed, int n, const Eigen::Vector3d &lo, const Eigen::Vector3d &hi,
                                        double maxPitch, double minSep, double maxSep)
    {
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y()), uz(lo.z(), hi.z()),
            h(-csc3d::pi, csc3d::pi), g(-maxPitch, maxPitch), s(minSep, maxSep), z(-1, 1);
        std::vector<Pose> out;
        while (static_cast<int>(out.size()) < 2 * n)
        {
            const Pose a{ux(rng), uy(rng), uz(rng), h(rng), g(rng)};
            for (int attempt = 0; attempt < 100; ++attempt)
            {
                const double zz = z(rng), phi = h(rng), r = std::sqrt(1 - zz * zz), d = s(rng);
                const Eigen::Vector3d p(a.x + d * r * std::cos(phi), a.y + d * r * std::sin(phi), a.z + d * zz);
                if ((p.array() >= lo.array()).all() && (p.array() <= hi.array()).all())
                {
                    out.push_back(a);
                    out.push_back({p.x(), p.y(), p.z(), h(rng), g(rng)});
                    break;
                }
            }
        }
        return out;
    }

    /** The configuration of a pose. */
    inline csc3d::Configuration config(const Pose &p)
    {
        return csc3d::Configuration::fromHeadingPitch({p.x, p.y, p.z}, p.heading, p.pitch);
    }

    /** The configurations of poses. */
    inline std::vector<csc3d::Configuration> configs(const std::vector<Pose> &p)
    {
        std::vector<csc3d::Configuration> c;
        c.reserve(p.size());
        for (const Pose &q : p)
            c.push_back(config(q));
        return c;
    }

    namespace baseline
    {
        /** The core's four-variant plane-dependent solve of bench_solver's well-separated pairs
            (4 rv to 2 km, pitch within +-60 degrees): the row that the world, state space and
            mission benchmarks relate theirs to. In a namespace of its own because bench_solver
            has a row of the same name (with its counters); a binary takes this one with
            using csc3d_bench::baseline::BM_Solve_PlaneDependent. */
        inline void BM_Solve_PlaneDependent(benchmark::State &state)
        {
            const csc3d::CSCSolver solver(variableRadius());
            const std::vector<csc3d::Configuration> c =
                configs(poses(7, csc3d::degToRad(60.0), 4.0 * vehicle().rv(), 2000.0));
            std::size_t i = 0;
            for (auto _ : state)
            {
                benchmark::DoNotOptimize(solver.solve(c[2 * i], c[2 * i + 1]).shortestIndex);
                i = (i + 1) % kPairs;
            }
        }
    }  // namespace baseline

    /** One row of the ratio table: \e row's time divided by \e base's. */
    struct Ratio
    {
        std::string row, base;
    };

    /** A target of the benchmark issue: \e row's time divided by \e base's time at most \e limit
        (a relative target), or, with an empty \e base, \e row's time at most \e limit
        nanoseconds (an absolute one). Printed as met or missed, and by how much; never asserted. */
    struct Target
    {
        std::string text;
        std::string row;
        std::string base;
        double limit;
    };

    /** Console output as usual; keeps each row's time (ns per iteration: the median aggregate
        when repetitions are run, else the single measurement) for the tables printed after the
        run by finish(). Rows are named "function" or "function/arg". */
    class RatioReporter : public benchmark::ConsoleReporter
    {
    public:
        std::map<std::string, double> ns;
        std::vector<std::string> order;  // first appearance

        /** Colours only on a terminal (as Google Benchmark's own default reporter). */
        RatioReporter()
          : benchmark::ConsoleReporter(isatty(fileno(stdout)) ? OO_ColorTabular : OO_Tabular)
        {
        }

        void ReportRuns(const std::vector<Run> &runs) override
        {
            for (const Run &r : runs)
            {
                if (r.error_occurred)
                    continue;
                const bool median = r.run_type == Run::RT_Aggregate && r.aggregate_name == "median";
                if (r.run_type != Run::RT_Iteration && !median)
                    continue;
                std::string name = r.run_name.function_name;
                if (!r.run_name.args.empty())
                    name += "/" + r.run_name.args;
                const double t = r.GetAdjustedCPUTime() * 1e9 / benchmark::GetTimeUnitMultiplier(r.time_unit);
                if (!ns.count(name))
                    order.push_back(name);
                if (median || !medians_.count(name))
                    ns[name] = t;
                if (median)
                    medians_[name] = true;
            }
            ConsoleReporter::ReportRuns(runs);
        }

        bool has(const std::string &row) const { return ns.count(row) != 0; }
        double at(const std::string &row) const { return ns.at(row); }

        /** Prints every row's ratio to \e base (skipped when \e base was not run). */
        void printRatiosTo(const std::string &base, const std::string &title) const
        {
            if (!has(base) || !(at(base) > 0))
                return;
            std::printf("\nratio to %s (%s ns), same run:\n", title.c_str(), format(at(base)).c_str());
            for (const std::string &row : order)
                std::printf("  %-44s %12s ns  %9.2fx\n", row.c_str(), format(at(row)).c_str(), at(row) / at(base));
        }

        /** Prints the given ratios (those whose rows were both run). */
        void printRatios(const std::vector<Ratio> &ratios, const std::string &title) const
        {
            bool any = false;
            for (const Ratio &r : ratios)
            {
                if (!has(r.row) || !has(r.base) || !(at(r.base) > 0))
                    continue;
                if (!any)
                    std::printf("\n%s:\n", title.c_str());
                any = true;
                std::printf("  %-44s / %-36s %9.3fx\n", r.row.c_str(), r.base.c_str(), at(r.row) / at(r.base));
            }
        }

        /** Prints each target (whose rows were run) as met or missed, with the factor by which it
            is missed or the headroom by which it is met. */
        void printTargets(const std::vector<Target> &targets) const
        {
            bool any = false;
            for (const Target &t : targets)
            {
                if (!has(t.row) || (!t.base.empty() && (!has(t.base) || !(at(t.base) > 0))))
                    continue;
                if (!any)
                    std::printf("\ntargets of the benchmark issue (read here, not asserted):\n");
                any = true;
                const double value = t.base.empty() ? at(t.row) : at(t.row) / at(t.base);
                const bool met = value <= t.limit;
                char measured[64], limit[64];
                if (t.base.empty())
                {
                    std::snprintf(measured, sizeof measured, "%s ns", format(value).c_str());
                    std::snprintf(limit, sizeof limit, "%s ns", format(t.limit).c_str());
                }
                else
                {
                    std::snprintf(measured, sizeof measured, "%.3fx", value);
                    std::snprintf(limit, sizeof limit, "%.3gx", t.limit);
                }
                std::printf("  %-62s %-5s measured %-14s target <= %-12s %s %.2fx\n", t.text.c_str(),
                            met ? "MET" : "MISSED", measured, limit, met ? "headroom" : "missed by",
                            met ? t.limit / value : value / t.limit);
            }
        }

        /** Prints, for the rows "family/N", time against N and the least-squares slope k of
            log(time) against log(N) (time ~ N^k), over all N and over the upper half of the
            range (where the asymptotic growth shows). */
        void printGrowth(const std::string &family, const std::string &what) const
        {
            std::vector<std::pair<double, double>> pts;
            const std::string prefix = family + "/";
            for (const std::string &row : order)
                if (row.compare(0, prefix.size(), prefix) == 0)
                {
                    const double n = std::atof(row.c_str() + prefix.size());
                    if (n > 0 && at(row) > 0)
                        pts.emplace_back(n, at(row));
                }
            if (pts.size() < 2)
                return;
            std::sort(pts.begin(), pts.end());
            std::printf("\ngrowth of %s with the number of %s:\n", family.c_str(), what.c_str());
            std::printf("  %10s %14s %14s %10s\n", "N", "ns", "ns / N", "vs first");
            for (const auto &p : pts)
                std::printf("  %10.0f %14s %14s %9.2fx\n", p.first, format(p.second).c_str(),
                            format(p.second / p.first).c_str(), p.second / pts.front().second);
            const double k = slope(pts, 0);
            const double kHigh = slope(pts, pts.size() / 2);
            std::printf("  fitted: time ~ N^%.2f over N = %.0f .. %.0f (%zu points); ~ N^%.2f over N = %.0f .. %.0f\n", k,
                        pts.front().first, pts.back().first, pts.size(), kHigh, pts[pts.size() / 2].first,
                        pts.back().first);
        }

        /** "12.3", "1,234", "12,345,678": ns with thousands separators, 3 significant digits below 1000. */
        static std::string format(double v)
        {
            char buf[64];
            if (v < 1000.0)
            {
                std::snprintf(buf, sizeof buf, v < 10.0 ? "%.2f" : "%.1f", v);
                return buf;
            }
            std::snprintf(buf, sizeof buf, "%.0f", v);
            std::string s(buf), out;
            const int n = static_cast<int>(s.size());
            for (int i = 0; i < n; ++i)
            {
                out += s[static_cast<std::size_t>(i)];
                if ((n - 1 - i) % 3 == 0 && i != n - 1)
                    out += ',';
            }
            return out;
        }

    private:
        std::map<std::string, bool> medians_;

        static double slope(const std::vector<std::pair<double, double>> &pts, std::size_t from)
        {
            if (pts.size() - from < 2)
                from = pts.size() - 2;
            double sx = 0, sy = 0, sxx = 0, sxy = 0;
            const double m = static_cast<double>(pts.size() - from);
            for (std::size_t i = from; i < pts.size(); ++i)
            {
                const double x = std::log(pts[i].first), y = std::log(pts[i].second);
                sx += x;
                sy += y;
                sxx += x * x;
                sxy += x * y;
            }
            const double den = m * sxx - sx * sx;
            return den > 0 ? (m * sxy - sx * sy) / den : 0.0;
        }
    };

    /** Takes "--pairs N" and "--seed S" out of \e argv into \e pairs and \e seed, leaving the
        other words (Google Benchmark's flags) in \e rest, program name first. Returns false, after
        saying so on stderr, when N is not within 1 to 100000. */
    inline bool pairsAndSeed(int argc, char **argv, const char *program, int &pairs, unsigned long &seed,
                             std::vector<char *> &rest)
    {
        rest.assign(1, argv[0]);
        for (int i = 1; i < argc; ++i)
        {
            if (std::strcmp(argv[i], "--pairs") == 0 && i + 1 < argc)
                pairs = std::atoi(argv[++i]);
            else if (std::strcmp(argv[i], "--seed") == 0 && i + 1 < argc)
                seed = std::strtoul(argv[++i], nullptr, 10);
            else
                rest.push_back(argv[i]);
        }
        if (pairs >= 1 && pairs <= 100000)
            return true;
        std::fprintf(stderr, "%s: --pairs must be within 1 to 100000\n", program);
        return false;
    }

    /** Initialises Google Benchmark, runs the benchmarks selected on the command line with a
        RatioReporter, then calls \e after with it (for the tables). Returns main's exit code. */
    template <class After>
    int runMain(int argc, char **argv, After after)
    {
        benchmark::Initialize(&argc, argv);
        if (benchmark::ReportUnrecognizedArguments(argc, argv))
            return 1;
        RatioReporter reporter;
        benchmark::RunSpecifiedBenchmarks(&reporter);
        after(reporter);
        std::fflush(stdout);
        benchmark::Shutdown();
        return 0;
    }
}  // namespace csc3d_bench

#endif
