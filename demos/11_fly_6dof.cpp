// 11: the planned paths flown in six degrees of freedom (docs/fly6dof.md). JSBSim flies the
// Aerosonde (Beard and McLain 2012, appendix E) under csc3d's inner loops and the same guidance
// as the point mass; the missions are planned with the airframe's own vehicle (25 m/s, load
// factor 1.5) in place of their 15 m/s one, which the Aerosonde cannot fly.
//
//   demo_11_fly_6dof [--markdown]
//
// (a) Every shipped mission planned with the margins of a plan that is flown (FlightPlanMargins),
//     flown by the point mass and by the 6-DOF aircraft, in still air and in a steady wind of 0.4
//     of the airspeed from the west that the plan knows: completed and clear, the largest and RMS
//     cross-track error, the load factor the airframe flew, its roll rate, angle of attack and
//     airspeed.
// (b) The load margin against the 6-DOF aircraft's tracking error: each mission planned at
//     eta - 0.03, - 0.1 and - 0.2 and flown in still air; the largest error and what the margin
//     costs in length.
// Needs JSBSim (scripts/install-deps.sh); about seven minutes.
#include "csc3d/core/Units.h"
#include "csc3d/flight/Flight.h"
#include "csc3d/flight_jsbsim/JSBSimAircraft.h"
#include "csc3d/mission/Mission.h"
#include "csc3d/mission/MissionPlanner.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#ifndef CSC3D_MISSIONS_DIR
#define CSC3D_MISSIONS_DIR "demos/missions"
#endif

using namespace csc3d;

namespace
{
    /** The wind of (a), a fraction of the airspeed (the paper's 20 to 60 %). */
    constexpr double kWindFraction = 0.4;
    /** The load margins of (b). */
    const double kMargins[] = {FlightPlanMargins::loadMargin, 0.1, 0.2};

    MissionReport plan(const Mission &m, const Eigen::Vector3d &wind, double loadMargin)
    {
        MissionPlannerOptions o;
        o.wind = wind;
        o.trackingClearance = FlightPlanMargins::clearance;
        o.loadMargin = loadMargin;
        o.maxPitch = FlightLimits().maxPitch;
        return MissionPlanner(m, o).plan(m);
    }

    struct Row
    {
        bool planned = false, completed = false, clear = false;
        FlightFigures total;
    };

    Row fly(const Mission &m, const MissionReport &report, const Eigen::Vector3d &wind, bool sixDof)
    {
        Row r;
        r.planned = report.ok();
        if (!r.planned)
            return r;
        FlightOptions o;
        o.wind = wind;
        if (sixDof)
            o.guidance.lookahead = JSBSimAircraftOptions().lookahead;
        FlightReport f;
        if (sixDof)
        {
            JSBSimAircraft aircraft(m.vehicle);
            f = flyMission(report, m.world, o, aircraft);
        }
        else
            f = flyMission(report, m.world, o);
        r.completed = f.end == FlightEnd::Completed;
        r.clear = f.total.clear;
        r.total = f.total;
        return r;
    }

    void printRow(bool markdown, const std::string &mission, const char *wind, const char *model, const Row &r)
    {
        const FlightFigures &f = r.total;
        const char *verdict = !r.planned ? "not planned" : !r.completed ? "time limit" : r.clear ? "clear" : "HIT";
        if (!r.planned)
        {
            std::printf(markdown ? "| %s | %s | %s | %s | | | | | | |\n" : "%-16s %-6s %-10s %s\n", mission.c_str(), wind,
                        model, verdict);
            return;
        }
        if (markdown)
            std::printf("| %s | %s | %s | %s | %.2f | %.2f | %.3f | %.0f | %.1f | %.1f to %.1f |\n", mission.c_str(), wind,
                        model, verdict, f.maxCrossTrack, f.rmsCrossTrack, f.maxAirframeLoadFactor, radToDeg(f.maxRollRate),
                        radToDeg(f.maxAngleOfAttack), f.minAirspeed, f.maxAirspeed);
        else
            std::printf("%-16s %-6s %-10s %-11s %8.2f %8.2f %7.3f %7.0f %6.1f %6.1f-%.1f\n", mission.c_str(), wind, model,
                        verdict, f.maxCrossTrack, f.rmsCrossTrack, f.maxAirframeLoadFactor, radToDeg(f.maxRollRate),
                        radToDeg(f.maxAngleOfAttack), f.minAirspeed, f.maxAirspeed);
    }
}  // namespace

int main(int argc, char **argv)
{
    const bool markdown = argc > 1 && std::strcmp(argv[1], "--markdown") == 0;
    std::vector<std::string> files;
    for (const auto &e : std::filesystem::directory_iterator(CSC3D_MISSIONS_DIR))
        if (e.path().extension() == ".yaml")
            files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    const Vehicle own = JSBSimAircraftOptions().vehicle;
    const Eigen::Vector3d wind(kWindFraction * own.airspeed(), 0.0, 0.0);
    std::printf("(a) the shipped missions, planned for the Aerosonde's vehicle (%.0f m/s, load factor %.2f) with a "
                "load margin of %.2f and a clearance of %.0f m, flown by the point mass and in 6-DOF\n",
                own.airspeed(), own.loadFactor(), FlightPlanMargins::loadMargin, FlightPlanMargins::clearance);
    if (markdown)
        std::printf("| mission | wind (m/s) | model | flight | max cross-track (m) | RMS (m) | max n flown | roll rate "
                    "(deg/s) | max alpha (deg) | airspeed (m/s) |\n|---|---|---|---|---:|---:|---:|---:|---:|---|\n");
    else
        std::printf("%-16s %-6s %-10s %-11s %8s %8s %7s %7s %6s %s\n", "mission", "wind", "model", "flight", "max xt",
                    "rms xt", "max n", "p deg/s", "alpha", "airspeed");
    try
    {
        for (const std::string &file : files)
        {
            Mission m = Mission::load(file);
            m.vehicle = own;
            const std::string name = std::filesystem::path(file).stem().string();
            for (const bool windy : {false, true})
            {
                const Eigen::Vector3d w = windy ? wind : Eigen::Vector3d::Zero();
                const MissionReport p = plan(m, w, FlightPlanMargins::loadMargin);
                const char *label = windy ? "10 W" : "calm";
                printRow(markdown, name, label, "point mass", fly(m, p, w, false));
                printRow(markdown, name, label, "6-DOF", fly(m, p, w, true));
            }
        }
        std::printf("\n(b) the load margin against the 6-DOF tracking error, still air: max cross-track (m) and the "
                    "length against the plan at eta - %.2f\n",
                    FlightPlanMargins::loadMargin);
        if (markdown)
            std::printf("| mission | margin 0.03 | margin 0.1 | margin 0.2 |\n|---|---:|---:|---:|\n");
        for (const std::string &file : files)
        {
            Mission m = Mission::load(file);
            m.vehicle = own;
            const std::string name = std::filesystem::path(file).stem().string();
            std::printf(markdown ? "| %s |" : "%-16s", name.c_str());
            double base = 0.0;
            for (const double margin : kMargins)
            {
                const MissionReport p = plan(m, Eigen::Vector3d::Zero(), margin);
                if (base == 0.0)
                    base = p.totalLength;
                const Row r = fly(m, p, Eigen::Vector3d::Zero(), true);
                const char *flag = !r.planned ? " (not planned)" : !r.completed ? " (time limit)" : !r.clear ? " (HIT)" : "";
                std::printf(markdown ? " %.2f m, %+.1f %%%s |" : "  %7.2f m %+6.1f %%%s", r.total.maxCrossTrack,
                            100.0 * (p.totalLength / base - 1.0), flag);
            }
            std::printf("\n");
        }
    }
    catch (const JSBSimError &e)
    {
        std::fprintf(stderr, "demo_11_fly_6dof: %s\n", e.what());
        return 1;
    }
    return 0;
}
