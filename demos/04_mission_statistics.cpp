// 04: how much the plane-dependent radius saves over the fixed radius rv, over many random pairs.
//
//   demo_04_mission_statistics [--pairs N] [--plot FILE.png] [--seed S]
//
// Two sets of N random pairs of configurations (default 10,000 each, fixed seed):
//   - well separated: separation uniform in [4 rv, 10 rv], where a CSC path is assured;
//   - close: separation uniform in [0.1 rv, 4 rv], where it is not.
// The direction of separation is uniform over the sphere; each configuration has a heading
// uniform in [-180, 180) degrees and a flight-path angle uniform in [-60, 60] degrees. For each
// pair the shortest variable-radius path (RadiusModel::planeDependent(vehicle)) is compared with
// the shortest fixed-radius one (RadiusModel::fixed(vehicle.rv())); the saving is
// 100 (L_fixed - L_variable) / L_fixed over the pairs where both exist. Printed per set: mean,
// median, 5th and 95th percentiles of the saving, the share of pairs where the variable-radius
// path is shorter, and the share where a path was found at all (each model). With --plot, a
// histogram of the savings of both sets is drawn with gnuplot.
#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/Units.h"
#include "csc3d/report/MissionOutput.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace
{
    struct SetResult
    {
        std::string name;
        std::vector<double> savings;  // pairs where both were found
        int pairs{0}, variableFound{0}, fixedFound{0}, shorter{0};
        double seconds{0.0};
    };

    Eigen::Vector3d direction(double heading, double pitch)
    {
        return {std::cos(pitch) * std::cos(heading), std::cos(pitch) * std::sin(heading), std::sin(pitch)};
    }

    double percentile(const std::vector<double> &sorted, double p)
    {
        if (sorted.empty())
            return std::nan("");
        const double x = p * static_cast<double>(sorted.size() - 1);
        const std::size_t i = static_cast<std::size_t>(std::floor(x));
        const std::size_t j = std::min(sorted.size() - 1, i + 1);
        return sorted[i] + (x - static_cast<double>(i)) * (sorted[j] - sorted[i]);
    }

    SetResult run(const char *name, int pairs, double minSep, double maxSep, std::mt19937_64 &rng)
    {
        const csc3d::Vehicle vehicle;
        const csc3d::CSCSolver variable(csc3d::RadiusModel::planeDependent(vehicle));
        const csc3d::CSCSolver fixed(csc3d::RadiusModel::fixed(vehicle.rv()));
        std::uniform_real_distribution<double> heading(-csc3d::pi, csc3d::pi), pitch(-csc3d::pi / 3.0, csc3d::pi / 3.0), unit(-1.0, 1.0),
            sep(minSep, maxSep);
        SetResult r;
        r.name = name;
        r.pairs = pairs;
        const auto t0 = std::chrono::steady_clock::now();
        for (int i = 0; i < pairs; ++i)
        {
            // separation direction uniform over the sphere
            const double z = unit(rng), phi = heading(rng);
            const Eigen::Vector3d d(std::sqrt(1.0 - z * z) * std::cos(phi), std::sqrt(1.0 - z * z) * std::sin(phi), z);
            const csc3d::Configuration a(Eigen::Vector3d::Zero(), direction(heading(rng), pitch(rng)));
            const csc3d::Configuration b(sep(rng) * d, direction(heading(rng), pitch(rng)));
            const csc3d::CSCSolution v = variable.solve(a, b), f = fixed.solve(a, b);
            r.variableFound += v.ok() ? 1 : 0;
            r.fixedFound += f.ok() ? 1 : 0;
            if (v.ok() && f.ok())
            {
                const double lv = v.shortest().length(), lf = f.shortest().length();
                r.savings.push_back(csc3d::savingPercent(lv, lf));
                r.shorter += lv < lf * (1.0 - 1e-12) ? 1 : 0;
            }
        }
        r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::sort(r.savings.begin(), r.savings.end());
        return r;
    }

    void print(const SetResult &r, double minSep, double maxSep, double rv)
    {
        double mean = 0.0;
        for (double s : r.savings)
            mean += s;
        mean /= std::max<std::size_t>(1, r.savings.size());
        std::printf("%s: %d pairs, separation %.0f to %.0f m (%.1f to %.1f rv)\n", r.name.c_str(), r.pairs, minSep,
                    maxSep, minSep / rv, maxSep / rv);
        std::printf("  saving of variable over fixed radius, over the %zu pairs where both exist:\n",
                    r.savings.size());
        std::printf("    mean %.2f %%, median %.2f %%, 5th percentile %.2f %%, 95th percentile %.2f %%\n", mean,
                    percentile(r.savings, 0.5), percentile(r.savings, 0.05), percentile(r.savings, 0.95));
        std::printf("    min %.2f %%, max %.2f %%\n", r.savings.empty() ? std::nan("") : r.savings.front(),
                    r.savings.empty() ? std::nan("") : r.savings.back());
        std::printf("  variable-radius path shorter: %.2f %% of those pairs\n",
                    100.0 * r.shorter / std::max<std::size_t>(1, r.savings.size()));
        std::printf("  a path found: variable radius %.2f %%, fixed radius %.2f %% of all pairs\n",
                    100.0 * r.variableFound / r.pairs, 100.0 * r.fixedFound / r.pairs);
        std::printf("  time: %.2f s for both models (%.1f us per pair)\n\n", r.seconds, 1e6 * r.seconds / r.pairs);
    }

    std::string histogram(const std::vector<double> &savings, double lo, double width, int bins)
    {
        std::vector<int> count(bins, 0);
        for (double s : savings)
        {
            const int b = static_cast<int>(std::floor((s - lo) / width));
            count[std::max(0, std::min(bins - 1, b))]++;
        }
        std::ostringstream o;
        for (int b = 0; b < bins; ++b)
            o << lo + (b + 0.5) * width << ' ' << 100.0 * count[b] / std::max<std::size_t>(1, savings.size()) << '\n';
        return o.str();
    }
}  // namespace

int main(int argc, char **argv)
{
    int pairs = 10000;
    std::string plot;
    unsigned long seed = 2018;
    for (int i = 1; i < argc; ++i)
    {
        const std::string a = argv[i];
        if (a == "--pairs" && i + 1 < argc)
            pairs = std::max(1, std::atoi(argv[++i]));
        else if (a == "--plot" && i + 1 < argc)
            plot = argv[++i];
        else if (a == "--seed" && i + 1 < argc)
            seed = std::strtoul(argv[++i], nullptr, 10);
        else
        {
            std::printf("usage: demo_04_mission_statistics [--pairs N] [--plot FILE.png] [--seed S]\n");
            return a == "--help" || a == "-h" ? 0 : 2;
        }
    }
    const csc3d::Vehicle vehicle;
    const double rv = vehicle.rv();
    std::printf("Vehicle: va = %.1f m/s, eta = %.4f: rh = %.3f m, rv = %.3f m. Flight-path angles up to +-60 deg.\n\n",
                vehicle.airspeed(), vehicle.loadFactor(), vehicle.rh(), rv);
    std::mt19937_64 rng(seed);
    const SetResult far = run("well separated (> 4 rv)", pairs, 4.0 * rv, 10.0 * rv, rng);
    print(far, 4.0 * rv, 10.0 * rv, rv);
    const SetResult close = run("close (< 4 rv)", pairs, 0.1 * rv, 4.0 * rv, rng);
    print(close, 0.1 * rv, 4.0 * rv, rv);

    if (!plot.empty())
    {
        // Histogram of the savings, 2 % bins from -10 % to 90 % (outliers in the end bins).
        const double lo = -10.0, width = 2.0;
        const int bins = 50;
        std::ostringstream s;
        s << "if (strstrt(GPVAL_TERMINALS, \"pngcairo\") > 0) {\n"
          << "  set terminal pngcairo size 1000,520 font \"Sans,10\" noenhanced\n"
          << "} else {\n  set terminal png size 1000,520 noenhanced\n}\n"
          << "set output \"" << plot << "\"\n"
          << "$FAR << EOD\n"
          << histogram(far.savings, lo, width, bins) << "EOD\n"
          << "$CLOSE << EOD\n"
          << histogram(close.savings, lo, width, bins) << "EOD\n"
          << "set title \"Saving of the variable-radius over the fixed-radius (rv) shortest CSC path, "
          << pairs << " random pairs per set\"\n"
          << "set xlabel \"saving (%), 2 % bins; the end bins hold everything beyond\"\n"
          << "set ylabel \"share of pairs (%)\"\n"
          << "set grid\nset key top right box opaque\n"
          << "set style fill transparent solid 0.45 border\n"
          << "set boxwidth " << width << "\n"
          << "set xrange [" << lo << ":" << lo + bins * width << "]\n"
          << "plot $FAR using 1:2 with boxes lc rgb \"#1f77b4\" title \"separation > 4 rv\", "
          << "$CLOSE using 1:2 with boxes lc rgb \"#ff7f0e\" title \"separation < 4 rv\"\n"
          << "set output\n";
        try
        {
            csc3d::runGnuplot(s.str());
            std::printf("histogram: %s\n", plot.c_str());
        }
        catch (const csc3d::PlotError &e)
        {
            std::fprintf(stderr, "%s\n", e.what());
            return 1;
        }
    }
    return 0;
}
