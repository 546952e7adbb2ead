// 06: the planned paths flown (docs/fly.md): a point-mass aircraft at constant airspeed, the
// guidance law of csc3d::flight, the load factor never above eta.
//
//   demo_06_fly_tour [--error E] [--plot FILE.png]
//
// (a) The tour (demos/missions/tour.yaml) planned with the variable radius r(psi), flown in
//     still air: the per-segment table.
// (b) Paths joined with the fixed radius rh in every plane, tighter than every inclined plane
//     allows, flown beside those joined with r(psi): the command saturates and the error grows.
// (c) For each shipped mission, planned with r(psi) and with the fixed radius rv: the strongest
//     horizontal wind (from any of 8 directions, in steps of 0.5 m/s) up to which every flight
//     completes within a cross-track error of E metres (5 by default).
#include "csc3d/flight/Flight.h"
#include "csc3d/mission/MissionPlanner.h"
#include "csc3d/report/FlightOutput.h"
#include "csc3d/mission/Mission.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#ifndef CSC3D_MISSIONS_DIR
#define CSC3D_MISSIONS_DIR "demos/missions"
#endif

using namespace csc3d;

namespace
{
    const std::string kMissions = CSC3D_MISSIONS_DIR;

    MissionReport plan(const Mission &m, RadiusModel::Kind radii)
    {
        MissionPlannerOptions o;
        o.radii = radii;
        return MissionPlanner(m, o).plan(m);
    }

    /** True when the flight of \e path in \e wind completes within \e error metres. */
    bool flyable(const ReferencePath &path, const Vehicle &v, const Eigen::Vector3d &wind, double error)
    {
        FlightOptions o;
        o.wind = wind;
        const FlightReport f = flyPath(path, v, o);
        return f.end == FlightEnd::Completed && f.total.maxCrossTrack <= error;
    }

    /** The strongest wind speed on the grid 0, 0.5, ... up to which \e path is flyable from
        every one of 8 horizontal directions (-1 when not even in still air). */
    double windLimit(const ReferencePath &path, const Vehicle &v, double error)
    {
        if (!flyable(path, v, Eigen::Vector3d::Zero(), error))
            return -1.0;
        const double top = FlightBounds::maxWindFraction * v.airspeed();
        double limit = top;
        for (int d = 0; d < 8; ++d)
        {
            const double a = 2.0 * pi * d / 8.0;
            for (double w = 0.5; w <= limit + 1e-9; w += 0.5)
                if (!flyable(path, v, w * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0), error))
                {
                    limit = w - 0.5;
                    break;
                }
        }
        return limit;
    }

    std::string windText(double w, double top)
    {
        char t[32];
        if (w < 0)
            return "not in still air";
        std::snprintf(t, sizeof t, w >= top - 1e-9 ? ">= %.1f" : "%.1f", w);
        return t;
    }
}  // namespace

int main(int argc, char **argv)
{
    double error = 5.0;
    std::string plotFile;
    for (int i = 1; i < argc; ++i)
    {
        const std::string a = argv[i];
        if (a == "--error" && i + 1 < argc)
            error = std::atof(argv[++i]);
        else if (a == "--plot" && i + 1 < argc)
            plotFile = argv[++i];
        else
        {
            std::cout << "usage: demo_06_fly_tour [--error E] [--plot FILE.png]\n";
            return a == "--help" || a == "-h" ? 0 : 2;
        }
    }
    if (!(error > 0.0))
    {
        std::cerr << "demo_06_fly_tour: --error must be a positive number of metres\n";
        return 2;
    }
    setPlannerSeed(1);

    // (a) The tour in still air.
    const Mission tour = Mission::load(kMissions + "/tour.yaml");
    const MissionReport tourPlan = plan(tour, RadiusModel::Kind::PlaneDependent);
    const FlightReport tourFlight = flyMission(tourPlan, tour.world, FlightOptions());
    std::cout << "(a) the tour, variable radius r(psi), flown in still air at 50 Hz:\n";
    printFlightTable(std::cout, tourFlight, tourPlan, tour.world);
    if (!plotFile.empty())
    {
        PlotOptions p;
        p.title = "tour.yaml flown in still air (variable radius r(psi))";
        try
        {
            plotFlight(tour.world, tourPlan, tourFlight, plotFile, p);
        }
        catch (const PlotError &e)
        {
            std::cerr << "demo_06_fly_tour: --plot: " << e.what() << '\n';
        }
    }

    // (b) Joined at rh in every plane against r(psi), no obstacles.
    std::cout << "\n(b) waypoints joined by the shortest CSC path, flown in still air (no obstacles):\n";
    std::printf("%-16s %-18s %12s %10s %10s %14s  %s\n", "mission", "radius", "length (m)", "max xt (m)",
                "rms xt (m)", "asked n / eta", "saturated (s) / end");
    for (const char *name : {"tour", "a_free_space"})
    {
        const Mission m = Mission::load(kMissions + "/" + name + ".yaml");
        const Vehicle &v = m.vehicle;
        const std::pair<const char *, RadiusModel> models[] = {{"r(psi)", RadiusModel::planeDependent(v)},
                                                               {"fixed rh", RadiusModel::fixed(v.rh())}};
        for (const auto &[label, model] : models)
        {
            ReferencePath path;
            if (!shortestPathsBetween(m.configurations(), model, path))
            {
                std::printf("%-16s %-18s no path\n", name, label);
                continue;
            }
            const FlightReport f = flyPath(path, v, FlightOptions());
            std::printf("%-16s %-18s %12.1f %10.3f %10.3f %14.3f  %.1f / %s\n", name, label, path.length(),
                        f.total.maxCrossTrack, f.total.rmsCrossTrack, f.total.maxDemandedLoadFactor / v.loadFactor(),
                        f.total.saturatedTime, flightEndName(f.end));
        }
    }

    // (c) The wind each shipped mission stands.
    std::cout << "\n(c) the strongest horizontal wind (any of 8 directions, steps of 0.5 m/s, at most 0.8 va) up to "
                 "which each mission is flown within "
              << error << " m:\n";
    std::printf("%-18s %22s %22s\n", "mission", "variable r(psi) (m/s)", "fixed rv (m/s)");
    for (const char *name :
         {"a_free_space", "b_other_variant", "c_wider_turn", "d_planner", "e_city", "city", "downtown", "tour"})
    {
        const Mission m = Mission::load(kMissions + "/" + name + ".yaml");
        const double top = FlightBounds::maxWindFraction * m.vehicle.airspeed();
        std::string cells[2];
        int k = 0;
        for (RadiusModel::Kind radii : {RadiusModel::Kind::PlaneDependent, RadiusModel::Kind::Fixed})
        {
            const MissionReport r = plan(m, radii);
            cells[k++] = r.ok() ? windText(windLimit(missionPath(r), m.vehicle, error), top) : "not planned";
        }
        std::printf("%-18s %22s %22s\n", name, cells[0].c_str(), cells[1].c_str());
        std::fflush(stdout);
    }
    return 0;
}
