// 07: the path families side by side: the paper's CSC path, the Dubins-airplane path with a
// continuous flight-path angle, and the shorter of the two, against the conventional CSC path
// at the fixed radius rv, on random pairs of level configurations.
//
//   demo_07_shortest_flyable [--pairs N] [--seed S]
//
// N pairs (default 2000, at most 100000, fixed seed) of level configurations (pitch 0 at both
// ends), positions uniform in a 2000 x 2000 x 600 m box with |dz| <= 300 m, headings uniform:
// the set on which OMPL 2.0's OwenStateSpace was measured (docs/dubins-airplane.md). Each family
// keeps the flight-path angle within 60 degrees at every point (the CSC paths: the shortest
// variant within it, CSCStateSpace's pitch-limited distance). Every path found is sampled every
// 0.5 m and checked with checkFlyability() (radius of curvature against r(psi) of the normal's
// elevation, pitch continuity, the pitch bound). Printed per family: the pairs without a path,
// the median length over the pairs every family joins, the saving over the fixed-rv CSC path
// (median and 5th and 95th percentiles, over the pairs both join) and the share of its paths
// that pass the check.
#include "csc3d/Flyability.h"
#include "csc3d/PathFamily.h"
#include "csc3d/Units.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace
{
    double percentile(std::vector<double> v, double p)
    {
        if (v.empty())
            return std::nan("");
        std::sort(v.begin(), v.end());
        const double x = p * static_cast<double>(v.size() - 1);
        const std::size_t i = static_cast<std::size_t>(std::floor(x));
        const std::size_t j = std::min(v.size() - 1, i + 1);
        return v[i] + (x - static_cast<double>(i)) * (v[j] - v[i]);
    }

    /** A row of the table: a family with a radius model. */
    struct Row
    {
        const char *name;
        csc3d::PathFamily family;
        bool fixedRadius;
        std::vector<double> length;  // per pair, infinity without a path
        int none{0}, flyable{0}, found{0};
    };
}  // namespace

int main(int argc, char **argv)
{
    int pairs = 2000;
    unsigned long seed = 2014;
    for (int i = 1; i < argc; ++i)
    {
        const std::string a = argv[i];
        if (a == "--pairs" && i + 1 < argc)
            pairs = std::atoi(argv[++i]);
        else if (a == "--seed" && i + 1 < argc)
            seed = std::strtoul(argv[++i], nullptr, 10);
        else
        {
            std::printf("usage: demo_07_shortest_flyable [--pairs N (1 to 100000)] [--seed S]\n");
            return a == "-h" || a == "--help" ? 0 : 2;
        }
    }
    if (pairs < 1 || pairs > 100000)
    {
        std::fprintf(stderr, "demo_07_shortest_flyable: --pairs must be within 1 to 100000\n");
        return 2;
    }

    const csc3d::Vehicle vehicle;
    const csc3d::RadiusModel variable = csc3d::RadiusModel::planeDependent(vehicle);
    const csc3d::RadiusModel fixed = csc3d::RadiusModel::fixed(vehicle.rv());
    std::array<Row, 4> rows{Row{"csc, fixed rv (conventional)", csc3d::PathFamily::CSC, true, {}},
                            Row{"csc (the paper's, r(psi))", csc3d::PathFamily::CSC, false, {}},
                            Row{"dubins-airplane", csc3d::PathFamily::DubinsAirplane, false, {}},
                            Row{"shortest-flyable", csc3d::PathFamily::ShortestFlyable, false, {}}};

    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> xy(0.0, 2000.0), z(0.0, 600.0), heading(-csc3d::pi, csc3d::pi);
    int shortestIsAirplane = 0;
    for (int k = 0; k < pairs;)
    {
        const Eigen::Vector3d pa(xy(rng), xy(rng), z(rng)), pb(xy(rng), xy(rng), z(rng));
        if (std::abs(pa.z() - pb.z()) > 300.0)
            continue;
        const double ha = heading(rng), hb = heading(rng);
        const csc3d::Configuration a(pa, Eigen::Vector3d(std::cos(ha), std::sin(ha), 0.0));
        const csc3d::Configuration b(pb, Eigen::Vector3d(std::cos(hb), std::sin(hb), 0.0));
        for (Row &r : rows)
        {
            const csc3d::FlyablePath p = csc3d::solveFlyable(vehicle, r.fixedRadius ? fixed : variable, a, b, r.family);
            r.length.push_back(p.length());
            if (!p.ok())
            {
                ++r.none;
                continue;
            }
            ++r.found;
            r.flyable += csc3d::checkFlyability(vehicle, p).flyable();
            if (r.family == csc3d::PathFamily::ShortestFlyable)
                shortestIsAirplane += p.family == csc3d::PathFamily::DubinsAirplane;
        }
        ++k;
    }

    std::printf("%d random pairs of level configurations, 2000 x 2000 x 600 m box, |dz| <= 300 m, pitch within "
                "60 degrees everywhere (seed %lu)\n",
                pairs, seed);
    std::printf("vehicle: rh %.3f m, rv %.3f m; every path sampled every 0.5 m and checked for flyability\n\n",
                vehicle.rh(), vehicle.rv());
    std::printf("%-30s %9s %14s %30s %10s\n", "family", "no path", "median (m)", "saving over fixed rv [5%, 95%]",
                "flyable");
    for (const Row &r : rows)
    {
        std::vector<double> common, saving;
        for (int k = 0; k < pairs; ++k)
        {
            bool all = true;
            for (const Row &o : rows)
                all = all && std::isfinite(o.length[static_cast<std::size_t>(k)]);
            const double l = r.length[static_cast<std::size_t>(k)], f = rows[0].length[static_cast<std::size_t>(k)];
            if (all)
                common.push_back(l);
            if (std::isfinite(l) && std::isfinite(f))
                saving.push_back(100.0 * (f - l) / f);
        }
        char sav[64];
        if (&r == &rows[0])
            std::snprintf(sav, sizeof sav, "%s", "-");
        else
            std::snprintf(sav, sizeof sav, "%.1f %% [%.1f, %.1f]", percentile(saving, 0.5), percentile(saving, 0.05),
                          percentile(saving, 0.95));
        std::printf("%-30s %8.2f%% %14.1f %30s %9.1f%%\n", r.name, 100.0 * r.none / pairs, percentile(common, 0.5), sav,
                    r.found ? 100.0 * r.flyable / r.found : 0.0);
    }
    int common = 0;
    for (int k = 0; k < pairs; ++k)
    {
        bool all = true;
        for (const Row &o : rows)
            all = all && std::isfinite(o.length[static_cast<std::size_t>(k)]);
        common += all;
    }
    std::printf("\nmedians over the %d pairs every family joins; savings over the pairs both join\n", common);
    std::printf("shortest-flyable takes the Dubins-airplane path on %.1f %% of the pairs, the CSC path on the rest\n",
                100.0 * shortestIsAirplane / pairs);
    return 0;
}
