// 10: planning for the wind (docs/wind.md). The load factor acts on the motion relative to the
// air, so a mission is planned as air-relative paths that the wind carries over the ground.
//
//   demo_10_fly_in_wind [--directions N] [--markdown]
//
// (a) Every shipped mission planned for a steady horizontal wind of 0.2, 0.4 and 0.6 of the
//     airspeed from N directions (8 by default) and flown in it, with the margins a plan to be
//     flown keeps (FlightPlanMargins: a tracking clearance of 1 m and a load margin of 0.03) and
//     the model's roll-rate limit, beside the still-air plan flown in the same wind: how many
//     flights complete clear of every building, never above eta and within 1 m of their plan,
//     and the largest cross-track error.
// (b) Each mission planned for still air at the vehicle's limits, and with the clearance and a
//     load margin of 0.06 (planned at eta - 0.06), flown in an unknown wind of 2 m/s from N
//     directions: flights within 1 m, the largest error, whether every flight stays clear, and
//     what the margins cost in path length.
// (c) What the margins of (a) cost in flight time, each mission in each wind of (a).
#include "csc3d/core/Units.h"
#include "csc3d/flight/Flight.h"
#include "csc3d/mission/Mission.h"
#include "csc3d/mission/MissionPlanner.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#ifndef CSC3D_MISSIONS_DIR
#define CSC3D_MISSIONS_DIR "demos/missions"
#endif

using namespace csc3d;

namespace
{
    /** The clearance the plans keep for tracking, metres ("csc3d fly"'s default). */
    constexpr double kClearance = FlightPlanMargins::clearance;
    /** A flight within this of its plan, metres, is on it. */
    constexpr double kOnPlan = 1.0;
    /** The load margin of (b): planned at eta - 0.06, every flight in an unknown 2 m/s stays
        within 1 m (docs/wind.md section 7 measures 0.03, 0.06 and 0.1). */
    constexpr double kLoadMargin = 0.06;
    /** A flight in a wind its plan did not know is on it within this, metres. */
    constexpr double kUnknownOnPlan = 5.0;

    /** What the flights of one mission in one wind speed came to. */
    struct Tally
    {
        int flights = 0, good = 0, unplanned = 0, touched = 0;
        double worst = 0.0;
    };

    MissionReport plan(const Mission &m, const Eigen::Vector3d &wind, double clearance, double loadMargin = 0.0)
    {
        MissionPlannerOptions o;
        o.wind = wind;
        o.trackingClearance = clearance;
        o.loadMargin = loadMargin;
        // within the flight-path angle the aircraft can hold: in a headwind an air path climbs
        // more steeply than its ground track
        o.maxPitch = FlightLimits().maxPitch;
        return MissionPlanner(m, o).plan(m);
    }

    /** Flies \e report in \e wind; adds it to \e t, counting it good within \e onPlan metres. */
    void fly(const Mission &m, const MissionReport &report, const Eigen::Vector3d &wind, Tally &t,
             double onPlan = kOnPlan)
    {
        ++t.flights;
        if (!report.ok())
        {
            ++t.unplanned;
            for (const SegmentReport &s : report.segments)
                if (!s.ok())
                    std::fprintf(stderr, "%s in wind (%.3g, %.3g, %.3g): %s -> %s not planned\n", m.file.c_str(),
                                 report.wind.x(), report.wind.y(), report.wind.z(), s.from.c_str(), s.to.c_str());
            return;
        }
        FlightOptions o;
        o.wind = wind;
        const FlightReport f = flyMission(report, m.world, o);
        const bool clear = f.total.clear && f.end == FlightEnd::Completed;
        if (!clear)
            ++t.touched;
        t.worst = std::max(t.worst, f.total.maxCrossTrack);
        if (clear && f.total.maxLoadFactor <= m.vehicle.loadFactor() && f.total.maxCrossTrack <= onPlan)
            ++t.good;
    }

    Eigen::Vector3d windFrom(double speed, int k, int directions)
    {
        const double a = 2.0 * pi * k / directions;
        return speed * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
    }

    std::string cell(const Tally &t)
    {
        char b[96];
        std::snprintf(b, sizeof b, "%d/%d, %.2f m%s", t.good, t.flights, t.worst,
                      t.unplanned ? (" (" + std::to_string(t.unplanned) + " unplanned)").c_str() : "");
        std::string s = b;
        if (t.touched)
            s += ", " + std::to_string(t.touched) + " touched";
        return s;
    }
}  // namespace

/** (c) What the margins of (a) cost: each mission planned for each wind of (a) with and without
    them, the flight time with them over the time without, median and extremes over the winds.
    (After (a) and (b), whose planner runs it would otherwise change: OMPL's random numbers run
    on from one planner run to the next.) */
static void marginCosts(const std::vector<std::string> &files, int directions, bool markdown)
{
    const char *sep = markdown ? " | " : "  ";
    std::printf("\n(c) what the margins of (a) cost in flight time, over the %d winds of (a): median, least, most\n",
                3 * directions);
    if (markdown)
        std::printf("| mission | median | least | most |\n|---|---:|---:|---:|\n");
    for (const std::string &file : files)
    {
        const Mission m = Mission::load(file);
        std::vector<double> costs;
        for (double ratio : {0.2, 0.4, 0.6})
            for (int k = 0; k < directions; ++k)
            {
                const Eigen::Vector3d w = windFrom(ratio * m.vehicle.airspeed(), k, directions);
                const MissionReport kept = plan(m, w, kClearance, FlightPlanMargins::loadMargin), bare = plan(m, w, 0.0);
                if (kept.ok() && bare.ok())
                    costs.push_back(100.0 * (kept.flightTime() / bare.flightTime() - 1.0));
            }
        std::sort(costs.begin(), costs.end());
        if (costs.empty())
            continue;
        std::printf("%s%s%s%+.2f %%%s%+.2f %%%s%+.2f %%%s\n", markdown ? "| " : "  ",
                    std::filesystem::path(file).stem().string().c_str(), sep, costs[costs.size() / 2], sep, costs.front(),
                    sep, costs.back(), markdown ? " |" : "");
    }
}

int main(int argc, char **argv)
{
    int directions = 8;
    bool markdown = false;
    for (int i = 1; i < argc; ++i)
    {
        const std::string a = argv[i];
        if (a == "--directions" && i + 1 < argc)
            directions = std::atoi(argv[++i]);
        else if (a == "--markdown")
            markdown = true;
        else
        {
            std::fprintf(stderr, "usage: demo_10_fly_in_wind [--directions N] [--markdown]\n");
            return 2;
        }
    }
    if (directions < 1 || directions > 64)
    {
        std::fprintf(stderr, "demo_10_fly_in_wind: --directions must be from 1 to 64\n");
        return 2;
    }
    setPlannerSeed(1);  // OMPL takes a seed before its first run only
    std::vector<std::string> files;
    for (const auto &e : std::filesystem::directory_iterator(CSC3D_MISSIONS_DIR))
        if (e.path().extension() == ".yaml")
            files.push_back(e.path().string());
    std::sort(files.begin(), files.end());

    const char *sep = markdown ? " | " : "  ";
    std::printf("(a) planned for the wind and flown in it, beside the still-air plan in the same wind:\n"
                "    flights clear, never above eta and within %.0f m of the plan / flights, largest error\n",
                kOnPlan);
    if (markdown)
        std::printf("| mission | wind / va | planned for the wind | still-air plan |\n|---|---:|---|---|\n");
    Tally all, allStill;
    for (const std::string &file : files)
    {
        const Mission m = Mission::load(file);
        const std::string name = std::filesystem::path(file).stem().string();
        const MissionReport still = plan(m, Eigen::Vector3d::Zero(), 0.0);
        for (double ratio : {0.2, 0.4, 0.6})
        {
            Tally planned, stillTally;
            for (int k = 0; k < directions; ++k)
            {
                const Eigen::Vector3d w = windFrom(ratio * m.vehicle.airspeed(), k, directions);
                fly(m, plan(m, w, kClearance, FlightPlanMargins::loadMargin), w, planned);
                fly(m, still, w, stillTally);
            }
            for (Tally *t : {&all, &allStill})
            {
                const Tally &s = t == &all ? planned : stillTally;
                t->flights += s.flights;
                t->good += s.good;
                t->unplanned += s.unplanned;
                t->touched += s.touched;
                t->worst = std::max(t->worst, s.worst);
            }
            std::printf("%s%s%s%.1f%s%s%s%s%s\n", markdown ? "| " : "  ", name.c_str(), sep, ratio, sep,
                        cell(planned).c_str(), sep, cell(stillTally).c_str(), markdown ? " |" : "");
        }
    }
    std::printf("all: planned for the wind %s; still-air plan %s\n\n", cell(all).c_str(), cell(allStill).c_str());

    std::printf("(b) planned for still air, flown in an unknown wind of 2 m/s from %d directions:\n"
                "    flights clear, never above eta and within %.0f m of the plan / flights, largest error\n",
                directions, kUnknownOnPlan);
    if (markdown)
        std::printf("| mission | at the limits | clearance %.0f m, load margin %.2f | length cost |\n|---|---|---|---:|\n",
                    kClearance, kLoadMargin);
    for (const std::string &file : files)
    {
        const Mission m = Mission::load(file);
        const std::string name = std::filesystem::path(file).stem().string();
        const MissionReport bare = plan(m, Eigen::Vector3d::Zero(), 0.0);
        const MissionReport kept = plan(m, Eigen::Vector3d::Zero(), kClearance, kLoadMargin);
        Tally tb, tk;
        for (int k = 0; k < directions; ++k)
        {
            const Eigen::Vector3d w = windFrom(2.0, k, directions);
            fly(m, bare, w, tb, kUnknownOnPlan);
            fly(m, kept, w, tk, kUnknownOnPlan);
        }
        const double cost = bare.ok() && kept.ok() ? 100.0 * (kept.totalLength / bare.totalLength - 1.0) : 0.0;
        std::printf("%s%s%s%s%s%s%s%+.2f %%%s\n", markdown ? "| " : "  ", name.c_str(), sep, cell(tb).c_str(), sep,
                    cell(tk).c_str(), sep, cost, markdown ? " |" : "");
    }
    marginCosts(files, directions, markdown);
    return 0;
}
