// A city from a map: a GeoJSON of N building footprints loaded into a mission (Mission::load:
// the streamed GeoJSON, each footprint covered by cylinders, the waypoints checked), and the
// mission planned over it (MissionPlanner::plan, as `csc3d plan` does); the time and the memory
// it takes, per building, against the target of 10 s and 1 GB for 500,000 footprints; beside
// OMPL's DubinsStateSpace::distance in the same run.
//
//   bench_city [--benchmark_filter=...] [--benchmark_repetitions=N]
//
// The city (written once per N to a temporary folder, fixed seed): footprints on a 40 m grid
// (500,000 cover 28 km x 28 km) jittered by up to 5 m, rectangles 8 m to 30 m by 6 m to 15 m
// at any angle, in WGS84 with 9 decimals (about 250 bytes a footprint); heights 5 m to 40 m,
// and one building in 500 a tower of 80 m to 250 m. The mission: four waypoints 60 m to 100 m
// up across the city, the covering tolerance 3 m and a safety margin of 5 m (the defaults), so
// that a footprint takes two cylinders on average and the legs pass among the towers.
//
// Rows:
//   BM_OMPL_Dubins_Distance        the baseline
//   BM_City_Load/N                 Mission::load of the city of N footprints, N = 10,000 to 500,000
//   BM_City_LoadAndPlan/N          the same, then plan() with the default options
// Counters: cylinders, peak_MB (the process's peak resident memory while the row ran, from
// /proc/self/status after resetting it), B_per_building (that peak less the memory before
// the row, over N), segments planned.
#include "BenchCommon.h"
#include "BenchDubins.h"

#include "csc3d/core/Units.h"
#include "csc3d/mission/Mission.h"
#include "csc3d/mission/MissionPlanner.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <malloc.h>
#include <map>
#include <random>
#include <string>

using namespace csc3d_bench;

namespace
{
    constexpr double kPitch = 40.0;                 // metres between footprints
    constexpr double kLat0 = 47.3769, kLon0 = 8.5417;  // the origin

    /** The folder the cities are written to, made once. */
    const std::string &folder()
    {
        static const std::string dir = [] {
            char name[] = "/tmp/csc3d_bench_city_XXXXXX";
            const char *made = mkdtemp(name);
            return std::string(made ? made : "");
        }();
        return dir;
    }

    /** Writes the GeoJSON city of \e n footprints and its mission; returns the mission's path. */
    std::string writeCity(int n)
    {
        if (folder().empty())
            return {};
        const std::string stem = folder() + "/city" + std::to_string(n);
        std::mt19937_64 rng(7);
        std::uniform_real_distribution<double> jitter(-5, 5), length(8, 30), width(6, 15), angle(0, csc3d::pi),
            low(5, 40), tower(80, 250), unit(0, 1);
        const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
        const double metresPerLat = csc3d::pi / 180.0 * 6378137.0;
        const double metresPerLon = metresPerLat * std::cos(kLat0 * csc3d::pi / 180.0);
        FILE *f = std::fopen((stem + ".geojson").c_str(), "w");
        if (!f)
            return {};
        std::fprintf(f, "{\"type\": \"FeatureCollection\", \"features\": [\n");
        for (int i = 0; i < n; ++i)
        {
            const double cx = (i % side) * kPitch + jitter(rng), cy = (i / side) * kPitch + jitter(rng);
            const double L = length(rng), W = width(rng), th = angle(rng), c = std::cos(th), s = std::sin(th);
            const double height = unit(rng) < 0.002 ? tower(rng) : low(rng);
            std::fprintf(f, "{\"type\":\"Feature\",\"id\":\"b%d\",\"properties\":{\"height\":%.1f},"
                            "\"geometry\":{\"type\":\"Polygon\",\"coordinates\":[[",
                         i, height);
            const double corners[5][2] = {{-L / 2, -W / 2}, {L / 2, -W / 2}, {L / 2, W / 2}, {-L / 2, W / 2}, {-L / 2, -W / 2}};
            for (int k = 0; k < 5; ++k)
            {
                const double x = cx + c * corners[k][0] - s * corners[k][1], y = cy + s * corners[k][0] + c * corners[k][1];
                std::fprintf(f, "%s[%.9f,%.9f]", k ? "," : "", kLon0 + x / metresPerLon, kLat0 + y / metresPerLat);
            }
            std::fprintf(f, "]]}}%s\n", i + 1 < n ? "," : "");
        }
        std::fprintf(f, "]}\n");
        std::fclose(f);
        const double span = side * kPitch;  // the waypoints across the city
        std::ofstream m(stem + ".yaml");
        m << "vehicle: {airspeed: 15, load_factor: 1.2002, gravity: 9.81}\n"
          << "origin: {lat: " << kLat0 << ", lon: " << kLon0 << ", alt: 408.0, altitude: ellipsoid}\n"
          << "world:\n  min_altitude: 20\n  safety_margin: 5\n  footprints:\n"
          << "    - {file: city" << n << ".geojson, coordinates: wgs84, height_property: height, tolerance: 3}\n"
          << "waypoints:\n"
          << "  - {name: W1, position: [" << 0.02 * span << ", " << 0.02 * span << ", 60], heading: 0}\n"
          << "  - {name: W2, position: [" << 0.3 * span << ", " << 0.25 * span << ", 80], heading: 90}\n"
          << "  - {name: W3, position: [" << 0.55 * span << ", " << 0.8 * span << ", 100], heading: 180}\n"
          << "  - {name: W4, position: [" << 0.97 * span << ", " << 0.4 * span << ", 70], heading: 270}\n";
        return m ? stem + ".yaml" : std::string();
    }

    const std::string &city(int n)
    {
        static std::map<int, std::string> written;
        auto it = written.find(n);
        if (it == written.end())
            it = written.emplace(n, writeCity(n)).first;
        return it->second;
    }

    /** A field of /proc/self/status in kB ("VmHWM", "VmRSS"), or -1. */
    long statusKb(const char *field)
    {
        std::ifstream in("/proc/self/status");
        std::string key;
        long value = -1;
        while (in >> key)
        {
            if (key == std::string(field) + ":")
            {
                in >> value;
                return value;
            }
            in.ignore(1 << 12, '\n');
        }
        return -1;
    }

    /** The largest peak seen per row, MB, for the table after the run. */
    std::map<std::string, double> &peaks()
    {
        static std::map<std::string, double> p;
        return p;
    }

    void cityRow(benchmark::State &state, bool plan)
    {
        const int n = static_cast<int>(state.range(0));
        const std::string &file = city(n);
        if (file.empty())
        {
            state.SkipWithError("cannot write the city");
            return;
        }
        double cylinders = 0, planned = 0, peak = 0, perBuilding = 0;
        for (auto _ : state)
        {
            state.PauseTiming();
            malloc_trim(0);
            std::ofstream("/proc/self/clear_refs") << "5";  // resets VmHWM to the current VmRSS
            const long before = statusKb("VmRSS");
            state.ResumeTiming();
            const csc3d::Mission m = csc3d::Mission::load(file);
            cylinders = static_cast<double>(m.world.size());
            if (plan)
            {
                const csc3d::MissionReport r = csc3d::MissionPlanner(m).plan(m);
                planned = static_cast<double>(r.segments.size() - r.failures());
            }
            const long hwm = statusKb("VmHWM");
            peak = std::max(peak, hwm / 1024.0);
            perBuilding = std::max(perBuilding, 1024.0 * static_cast<double>(hwm - before) / n);
        }
        state.counters["cylinders"] = cylinders;
        state.counters["peak_MB"] = peak;
        state.counters["B_per_building"] = perBuilding;
        if (plan)
            state.counters["planned"] = planned;
        double &kept = peaks()[std::string(plan ? "BM_City_LoadAndPlan/" : "BM_City_Load/") + std::to_string(n)];
        kept = std::max(kept, peak);
    }

    void BM_City_Load(benchmark::State &state) { cityRow(state, false); }
    void BM_City_LoadAndPlan(benchmark::State &state) { cityRow(state, true); }
}  // namespace

BENCHMARK(BM_OMPL_Dubins_Distance);
BENCHMARK(BM_City_Load)->Arg(10000)->Arg(100000)->Arg(500000)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_City_LoadAndPlan)->Arg(10000)->Arg(100000)->Arg(500000)->Iterations(1)->Unit(benchmark::kMillisecond);

int main(int argc, char **argv)
{
    return runMain(argc, argv, [](const RatioReporter &r) {
        r.printRatiosTo("BM_OMPL_Dubins_Distance", "OMPL DubinsStateSpace::distance");
        r.printTargets({{"500,000 footprints loaded (< 10 s)", "BM_City_Load/500000", "", 1e10},
                        {"500,000 footprints loaded and the mission planned (< 10 s)", "BM_City_LoadAndPlan/500000", "",
                         1e10}});
        std::printf("\npeak resident memory (target: 500,000 footprints loaded and planned in < 1024 MB):\n");
        for (const auto &[row, mb] : peaks())
            std::printf("  %-32s %8.0f MB  %s\n", row.c_str(), mb,
                        row == "BM_City_LoadAndPlan/500000" ? (mb < 1024.0 ? "met" : "MISSED") : "");
        r.printGrowth("BM_City_Load", "footprints");
        r.printGrowth("BM_City_LoadAndPlan", "footprints");
        std::error_code ignored;
        std::filesystem::remove_all(folder(), ignored);  // the cities written
    });
}
