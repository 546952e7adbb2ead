// Synthetic worlds and paths for the world and mission benchmarks.
#ifndef CSC3D_BENCH_WORLDS_H
#define CSC3D_BENCH_WORLDS_H

#include "BenchCommon.h"

#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/Units.h"
#include "csc3d/world/World.h"

#include <random>
#include <string>
#include <vector>

namespace csc3d_bench
{
    /** The box the benchmark paths and waypoints fly in: 2 km x 2 km, 100 m to 500 m up. */
    inline Eigen::Vector3d flightBoxMin() { return {-1000.0, -1000.0, 100.0}; }
    inline Eigen::Vector3d flightBoxMax() { return {1000.0, 1000.0, 500.0}; }

    /** \e n buildings placed uniformly at random (they may overlap) in the square of side
        \e extent centred on the origin: square bases of side 20 m to 40 m, heights 20 m to
        250 m, a 5 m safety margin (enclosing cylinders of radius 19 m to 33 m). With
        extent = 2 km, 500 buildings cover about a quarter of the ground. Ground at z = 0, no
        minimum altitude, no bounds. */
    inline csc3d::World randomCity(int n, double extent, std::uint64_t seed = 11)
    {
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> u(-0.5 * extent, 0.5 * extent), side(20.0, 40.0), height(20.0, 250.0);
        csc3d::World w;
        for (int i = 0; i < n; ++i)
        {
            const Eigen::Vector2d c(u(rng), u(rng));
            const double a = side(rng), h = height(rng);
            w.addBuilding("b" + std::to_string(i), c, a, h, 5.0);
        }
        return w;
    }

    /** The side of the square holding \e n buildings at the density of 500 in the 2 km box
        (one per 8,000 m^2): a city that grows with its number of buildings. */
    inline double cityExtentAtFixedDensity(int n) { return std::sqrt(8000.0 * n); }

    /** The shortest plane-dependent CSC paths of kPairs random pairs in the flight box
        (separation 4 rv to 2 km, pitch within +-30 degrees); pairs without a path are left out. */
    inline const std::vector<csc3d::CSCPath> &flightPaths()
    {
        static const std::vector<csc3d::CSCPath> paths = [] {
            const csc3d::CSCSolver solver(variableRadius());
            const std::vector<csc3d::Configuration> c =
                configs(posesInBox(13, kPairs, flightBoxMin(), flightBoxMax(), csc3d::degToRad(30.0),
                                   4.0 * vehicle().rv(), 2000.0));
            std::vector<csc3d::CSCPath> out;
            for (std::size_t i = 0; i + 1 < c.size(); i += 2)
            {
                csc3d::CSCPath p = solver.solveShortest(c[i], c[i + 1]);
                if (p.ok())
                    out.push_back(p);
            }
            return out;
        }();
        return paths;
    }

    /** The paths of \e all that are valid in \e world (every point clear). */
    inline std::vector<csc3d::CSCPath> freePaths(const csc3d::World &world, const std::vector<csc3d::CSCPath> &all)
    {
        std::vector<csc3d::CSCPath> out;
        for (const csc3d::CSCPath &p : all)
            if (world.checkPath(p).valid)
                out.push_back(p);
        return out;
    }
}  // namespace csc3d_bench

#endif
