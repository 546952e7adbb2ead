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
// that pass the check. The set, the rows and the table are those of benchmarks/bench_families,
// which adds OMPL's OwenStateSpace and the time per pair (demos/FamilyComparison.h).
#include "FamilyComparison.h"

#include "csc3d/core/Vehicle.h"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

int main(int argc, char **argv)
{
    int pairs = 2000;
    unsigned long seed = csc3d_families::kSeed;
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
    int shortestIsAirplane = 0;
    const std::vector<csc3d_families::FamilyRow> rows =
        csc3d_families::solveFamilies(vehicle, csc3d_families::levelPairs(pairs, seed), &shortestIsAirplane);

    std::printf("%d random pairs of level configurations, 2000 x 2000 x 600 m box, |dz| <= 300 m, pitch within "
                "60 degrees everywhere (seed %lu)\n",
                pairs, seed);
    std::printf("vehicle: rh %.3f m, rv %.3f m; every path sampled every 0.5 m and checked for flyability\n\n",
                vehicle.rh(), vehicle.rv());
    csc3d_families::printFamilyTable(csc3d_families::summarize(rows, 0, -1));
    std::printf("shortest-flyable takes the Dubins-airplane path on %.1f %% of the pairs, the CSC path on the rest\n",
                100.0 * shortestIsAirplane / pairs);
    return 0;
}
