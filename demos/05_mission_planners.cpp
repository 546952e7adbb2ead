// 05: which OMPL planner the mission planner's last fallback should use, by measurement.
//
//   demo_05_mission_planners [RUNS] [MISSIONS_DIR]
//
// The segments of the shipped missions that only a planner gets through (tour W4 -> W5, mission
// (d), three segments of the city (e) and one of city.yaml) are planned RUNS times (default 5)
// with each candidate: stock planners that stop at their first solution, the same collecting
// several solutions, and the asymptotically optimal ones (with csc3d's BoundedRRTstar), which use
// their whole time limit.
// Every result is rebuilt as CSC pieces and checked exactly. Printed per candidate: the share of
// runs that found a path, the mean length relative to the shortest path any candidate found for
// that segment, and the mean and largest compute time of the segment.
#include "csc3d/mission/Mission.h"
#include "csc3d/mission/MissionPlanner.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <string>
#include <vector>

#ifndef CSC3D_MISSIONS_DIR
#define CSC3D_MISSIONS_DIR "demos/missions"
#endif

namespace
{
    struct Case
    {
        const char *mission;
        std::size_t segment;  // 0-based
    };

    struct Candidate
    {
        std::string label;
        std::string planner;
        int solutions;
        double timeLimit;
        double refineStepRv;
    };

    struct Tally
    {
        int runs{0}, found{0};
        std::vector<double> lengths;  // per run, NaN when not found
        std::vector<std::size_t> cases;
        double timeSum{0.0}, timeMax{0.0};
    };
}  // namespace

int main(int argc, char **argv)
{
    const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
    const std::string dir = argc > 2 ? argv[2] : CSC3D_MISSIONS_DIR;
    const std::vector<Case> cases = {{"tour.yaml", 3},   {"d_planner.yaml", 0}, {"e_city.yaml", 0},
                                     {"e_city.yaml", 4}, {"e_city.yaml", 8},    {"city.yaml", 0}};
    const std::vector<Candidate> candidates = {
        {"RRTConnect, first solution, no refinement", "RRTConnect", 1, 5.0, 0.0},
        {"RRTConnect, first solution", "RRTConnect", 1, 5.0, 0.5},
        {"RRTConnect, best of 4 solutions", "RRTConnect", 4, 5.0, 0.5},
        {"RRTConnect, best of 16 solutions", "RRTConnect", 16, 5.0, 0.5},
        {"RRT, first solution", "RRT", 1, 5.0, 0.5},
        {"BiEST, first solution", "BiEST", 1, 5.0, 0.5},
        {"KPIECE1, first solution", "KPIECE1", 1, 5.0, 0.5},
        {"EST, first solution", "EST", 1, 5.0, 0.5},
        {"RRTstar, 1 s", "RRTstar", 1, 1.0, 0.5},
        {"BITstar, 1 s", "BITstar", 1, 1.0, 0.5},
        {"PRMstar, 1 s", "PRMstar", 1, 1.0, 0.5},
        {"LazyPRMstar, 1 s", "LazyPRMstar", 1, 1.0, 0.5},
        {"BoundedRRTstar (csc3d), 1 s", "BoundedRRTstar", 1, 1.0, 0.5},
    };
    if (!csc3d::hasPlannerFallback())
    {
        std::printf("this build has no planner fallback (built without OMPL)\n");
        return 0;
    }

    std::map<std::string, csc3d::Mission> missions;
    for (const Case &c : cases)
        if (!missions.count(c.mission))
        {
            try
            {
                missions[c.mission] = csc3d::Mission::load(dir + "/" + c.mission);
            }
            catch (const std::exception &e)
            {
                std::fprintf(stderr, "%s\n", e.what());
                return 2;
            }
        }

    std::vector<double> best(cases.size(), std::numeric_limits<double>::infinity());
    std::vector<Tally> tallies(candidates.size());
    for (std::size_t k = 0; k < candidates.size(); ++k)
    {
        const Candidate &cand = candidates[k];
        std::fprintf(stderr, "%s ...\n", cand.label.c_str());
        for (std::size_t c = 0; c < cases.size(); ++c)
        {
            const csc3d::Mission &m = missions[cases[c].mission];
            csc3d::MissionPlannerOptions o;
            o.planner = cand.planner;
            o.plannerSolutions = cand.solutions;
            o.plannerTimeLimit = cand.timeLimit;
            o.refineStepRv = cand.refineStepRv;
            const csc3d::MissionPlanner planner(m, o);
            const std::size_t s = cases[c].segment;
            for (int r = 0; r < runs; ++r)
            {
                const csc3d::SegmentReport seg = planner.planSegment(m.waypoints[s], m.waypoints[s + 1], s);
                Tally &t = tallies[k];
                ++t.runs;
                t.timeSum += seg.timeMs;
                t.timeMax = std::max(t.timeMax, seg.timeMs);
                t.cases.push_back(c);
                if (seg.method == csc3d::SegmentMethod::Planner)
                {
                    ++t.found;
                    t.lengths.push_back(seg.length);
                    best[c] = std::min(best[c], seg.length);
                }
                else
                    t.lengths.push_back(std::numeric_limits<double>::quiet_NaN());
            }
        }
    }

    std::printf("Planner fallback on %zu segments that only a planner joins, %d runs each\n\n", cases.size(), runs);
    std::printf("%-44s %7s %14s %11s %11s\n", "candidate", "found", "length / best", "mean (ms)", "max (ms)");
    for (std::size_t k = 0; k < candidates.size(); ++k)
    {
        const Tally &t = tallies[k];
        double ratio = 0.0;
        int n = 0;
        for (std::size_t i = 0; i < t.lengths.size(); ++i)
            if (t.lengths[i] == t.lengths[i])
            {
                ratio += t.lengths[i] / best[t.cases[i]];
                ++n;
            }
        std::printf("%-44s %6.0f%% %14.4f %11.1f %11.1f\n", candidates[k].label.c_str(), 100.0 * t.found / t.runs,
                    n > 0 ? ratio / n : std::numeric_limits<double>::quiet_NaN(), t.timeSum / t.runs, t.timeMax);
    }
    std::printf("\nshortest path found per segment:");
    for (std::size_t c = 0; c < cases.size(); ++c)
        std::printf(" %s#%zu %.1f m;", cases[c].mission, cases[c].segment + 1, best[c]);
    std::printf("\n");
    return 0;
}
