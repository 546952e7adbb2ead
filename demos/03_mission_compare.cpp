// 03: waypoint missions (docs/method.md section 10), planned with the vehicle's plane-dependent radii and
// with the fixed radius rv, side by side.
//
//   demo_03_mission_compare [--plot DIR] [MISSION.yaml ...]
//
// Without mission files it plans the shipped missions: (a) free space, (b) a shortest variant
// collides and another clears, (c) only a wider turn clears, (d) only the planner gets through,
// (e) a city of 210 buildings, and the tour that shows every fallback. For each: the table of
// the variable-radius plan, then the lengths of both plans per segment with the saving. With
// --plot DIR, a picture of each mission (both paths) is written to DIR/<mission>.png.
#include "csc3d/mission/Mission.h"
#include "csc3d/report/MissionOutput.h"
#include "csc3d/mission/MissionPlanner.h"

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#ifndef CSC3D_MISSIONS_DIR
#define CSC3D_MISSIONS_DIR "demos/missions"
#endif

int main(int argc, char **argv)
{
    std::vector<std::string> files;
    std::string plotDir;
    for (int i = 1; i < argc; ++i)
    {
        const std::string a = argv[i];
        if (a == "--plot" && i + 1 < argc)
            plotDir = argv[++i];
        else if (a == "--help" || a == "-h")
        {
            std::cout << "usage: demo_03_mission_compare [--plot DIR] [MISSION.yaml ...]\n";
            return 0;
        }
        else
            files.push_back(a);
    }
    if (files.empty())
        for (const char *name : {"a_free_space", "b_other_variant", "c_wider_turn", "d_planner", "e_city", "tour"})
            files.push_back(std::string(CSC3D_MISSIONS_DIR) + "/" + name + ".yaml");

    csc3d::setPlannerSeed(1);
    int status = 0;
    for (const std::string &file : files)
    {
        csc3d::Mission mission;
        try
        {
            mission = csc3d::Mission::load(file);
        }
        catch (const csc3d::MissionError &e)
        {
            std::cerr << e.what() << '\n';
            status = 2;
            continue;
        }
        csc3d::MissionPlannerOptions options;
        const csc3d::MissionReport variable = csc3d::MissionPlanner(mission, options).plan(mission);
        options.radii = csc3d::RadiusModel::Kind::Fixed;
        const csc3d::MissionReport fixed = csc3d::MissionPlanner(mission, options).plan(mission);

        std::cout << "=== " << file << ": " << mission.waypoints.size() << " waypoints, " << mission.world.size()
                  << (mission.world.size() == 1 ? " obstacle" : " obstacles") << "\n\nvariable radius r(psi):\n";
        csc3d::printMissionTable(std::cout, variable);
        std::cout << "\nvariable radius r(psi) against fixed radius rv:\n";
        csc3d::printComparisonTable(std::cout, variable, fixed);
        std::cout << '\n';

        if (!plotDir.empty())
        {
            std::string name = file.substr(file.find_last_of('/') + 1);
            name = name.substr(0, name.find_last_of('.'));
            csc3d::PlotOptions p;
            p.title = name + ": variable radius against fixed radius rv (dashed)";
            p.compare = &fixed;
            try
            {
                csc3d::plotMission(mission.world, mission.waypoints, variable, plotDir + "/" + name + ".png", p);
                std::cout << "picture: " << plotDir << "/" << name << ".png\n\n";
            }
            catch (const csc3d::PlotError &e)
            {
                std::cerr << e.what() << '\n';
                status = 1;
            }
        }
    }
    return status;
}
