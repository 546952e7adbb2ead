// Speed of the exact path check in a city of 500 (and 2000) buildings. Prints the time per CSC
// path; asserts only a loose bound (the machine may be shared), in optimised builds.
#include "TestSeed.h"
#include "WorldTestUtil.h"
#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/Units.h"
#include "csc3d/world/World.h"

#include <gtest/gtest.h>
#include <chrono>
#include <random>

using namespace csc3d;
using namespace csc3d_world_test;

namespace
{
    World city(int buildings, double extent, std::mt19937_64 &rng)
    {
        std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
        World w;
        w.setMinAltitude(20);
        w.setBounds({-extent - 1000, -extent - 1000, 0}, {extent + 1000, extent + 1000, 1500});
        for (int i = 0; i < buildings; ++i)
            w.addBuilding("b" + std::to_string(i), {extent * u(rng), extent * u(rng)}, 15 + 35 * unit(rng),
                          20 + 230 * unit(rng), 5);
        return w;
    }

    std::vector<CSCPath> paths(int n, double extent, std::mt19937_64 &rng)
    {
        const CSCSolver solver(RadiusModel::planeDependent(Vehicle()));
        std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
        std::vector<CSCPath> out;
        while (static_cast<int>(out.size()) < n)
        {
            const Eigen::Vector3d p0(extent * u(rng), extent * u(rng), 100 + 200 * unit(rng));
            const Eigen::Vector3d pf = p0 + (500 + 1000 * unit(rng)) * direction(csc3d::pi * u(rng), 0.15 * u(rng));
            const Configuration a(p0, direction(csc3d::pi * u(rng), 0.2 * u(rng)));
            const Configuration b(pf, direction(csc3d::pi * u(rng), 0.2 * u(rng)));
            for (const CSCPath &p : solver.solve(a, b).variants)
                if (p.ok())
                    out.push_back(p);
        }
        return out;
    }

    double microsecondsPerPath(const World &w, const std::vector<CSCPath> &ps, int &valid)
    {
        valid = 0;
        for (const CSCPath &p : ps)  // warm up
            valid += w.checkPath(p).valid ? 1 : 0;
        int rounds = 0;
        const auto t0 = std::chrono::steady_clock::now();
        double elapsed = 0.0;
        volatile int sink = 0;
        do
        {
            for (const CSCPath &p : ps)
                sink += w.checkPath(p).valid ? 1 : 0;
            ++rounds;
            elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        } while (elapsed < 0.5);
        (void)sink;
        return 1e6 * elapsed / (static_cast<double>(rounds) * static_cast<double>(ps.size()));
    }
    /** A city of \e buildings and 2000 CSC paths through it, both drawn with \e seed in the
        square of half side \e extent, and the time per path of checking them all. */
    struct TimedCity
    {
        World world;
        std::vector<CSCPath> paths;
        double us{0.0};
    };

    /** Builds and times the TimedCity, prints the time per path, and records it as the test
        property us_per_path_<buildings>. */
    TimedCity timeCity(int buildings, double extent, std::uint64_t seed)
    {
        std::mt19937_64 rng(csc3d_test::seedFor(seed));
        TimedCity t;
        t.world = city(buildings, extent, rng);
        t.paths = paths(2000, extent, rng);
        int valid = 0;
        t.us = microsecondsPerPath(t.world, t.paths, valid);
        std::printf("%d buildings: %.2f us per CSC path (%zu paths, %d valid)\n", buildings, t.us, t.paths.size(),
                    valid);
        ::testing::Test::RecordProperty("us_per_path_" + std::to_string(buildings), std::to_string(t.us));
        return t;
    }
}  // namespace

TEST(Speed, FiveHundredBuildings)
{
    const TimedCity t = timeCity(500, 1000, 1);
    const World &w = t.world;
    const std::vector<CSCPath> &ps = t.paths;
    const double us = t.us;
    // the valid paths alone: every piece is checked to the end
    std::vector<CSCPath> free;
    for (const CSCPath &p : ps)
        if (w.checkPath(p).valid)
            free.push_back(p);
    int dummy = 0;
    const double usFree = microsecondsPerPath(w, free, dummy);
    std::printf("500 buildings: %.2f us per collision-free CSC path (%zu paths)\n", usFree, free.size());
#ifdef NDEBUG
    EXPECT_LT(usFree, 200.0);
#endif
#ifdef NDEBUG
    EXPECT_LT(us, 200.0);
#endif
}

TEST(Speed, TwoThousandBuildings)
{
    const double us = timeCity(2000, 2000, 2).us;
#ifdef NDEBUG
    EXPECT_LT(us, 400.0);
#endif
}

TEST(Speed, PointQueries)
{
    std::mt19937_64 rng(csc3d_test::seedFor(3));
    const World w = city(500, 1000, rng);
    std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
    std::vector<Eigen::Vector3d> pts;
    for (int i = 0; i < 10000; ++i)
        pts.emplace_back(1000 * u(rng), 1000 * u(rng), 300 * unit(rng));
    const auto t0 = std::chrono::steady_clock::now();
    int valid = 0;
    double sum = 0;
    for (const auto &p : pts)
    {
        valid += w.isStateValid(p) ? 1 : 0;
        sum += w.clearance(p);
    }
    const double us = 1e6 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / pts.size();
    std::printf("500 buildings: %.2f us per isStateValid + clearance (%d valid, mean clearance %.1f)\n", us, valid,
                sum / pts.size());
}
