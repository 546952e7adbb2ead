// Stock OMPL planners in the CSC state space, with ompl::tools::Benchmark: every problem x
// space x planner is run a number of times within a time limit, and OMPL's .log files are
// written (one per problem and space), which ompl_benchmark_statistics turns into an SQLite
// database that Planner Arena (plannerarena.org) loads. scripts/ompl-benchmark.sh runs this,
// makes the database and prints a summary table.
//
//   bench_ompl_planners [--runs N] [--time SECONDS] [--memory MB] [--planners LIST|all]
//                       [--problems empty-box,city] [--spaces variable,fixed]
//                       [--mission FILE.yaml] [--segment K] [--seed N] [--out DIR]
//                       [--no-simplify] [--progress]
//
// Defaults: 10 runs of at most 1 s (and 4096 MB) per planner, space and problem; OMPL's path
// simplification after each run; seed 20180108; log files in the current directory.
//
// Problems:
//   empty-box  a 2 km x 2 km x 1 km box with nothing in it but the ground: from (300, 300, 100)
//              heading east to (500, 450, 700) heading west, both level (600 m up, 250 m away: no
//              single CSC path within the +-60 degree bound on the flight-path angle joins them)
//   city       segment K (default 0) of a mission file, default demos/missions/e_city.yaml (the
//              city (e), 210 buildings; city.yaml when there is none): its world (buildings as
//              FCL cylinders, floor, bounds), its two waypoints
// Spaces: variable (r(psi) of each arc's plane, the paper's method) and fixed (rv in every
// plane, the conventional baseline). Default planners: RRT, RRTstar, PRMstar, BITstar, KPIECE1,
// EST and csc3d's BoundedRRTstar; "all" adds the others the plugin's tests validate in this
// space: RRTConnect, LazyPRMstar, BiEST. Every motion is checked exactly (CSCMotionValidator with the world's
// FCLValidityChecker); roadmap planners get motions checked in both directions.
#include "BenchProblems.h"

#include "csc3d/mission/Mission.h"
#include "csc3d/core/RadiusModel.h"
#include "csc3d/core/Units.h"
#include "csc3d/core/Vehicle.h"
#include "csc3d/world/World.h"
#include "csc3d/ompl/BoundedRRTstar.h"
#include "csc3d/ompl/CSCStateSpace.h"
#include "csc3d/ompl/Compat.h"
#include "csc3d/world_ompl/FCLValidityChecker.h"
#include "csc3d/ompl/Setup.h"

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#ifndef CSC3D_MISSIONS_DIR
#define CSC3D_MISSIONS_DIR "demos/missions"
#endif

namespace ob = ompl::base;
namespace og = ompl::geometric;
using csc3d::ompl::CSCStateSpace;

using csc3d_bench::cityProblem;
using csc3d_bench::defaultMission;
using csc3d_bench::emptyBox;
using csc3d_bench::Problem;

namespace
{
    using Factory = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr &)>;

    template <class P>
    Factory factory()
    {
        return [](const ob::SpaceInformationPtr &si) { return std::make_shared<P>(si); };
    }

    const std::map<std::string, Factory> &planners()
    {
        static const std::map<std::string, Factory> table = {
            {"RRT", factory<og::RRT>()},           {"RRTstar", factory<og::RRTstar>()},
            {"PRMstar", factory<og::PRMstar>()},   {"BITstar", factory<og::BITstar>()},
            {"KPIECE1", factory<og::KPIECE1>()},   {"EST", factory<og::EST>()},
            {"RRTConnect", factory<og::RRTConnect>()}, {"LazyPRMstar", factory<og::LazyPRMstar>()},
            {"BiEST", factory<og::BiEST>()},       {"BoundedRRTstar", factory<csc3d::ompl::BoundedRRTstar>()}};
        return table;
    }

    const std::vector<std::string> defaultPlanners{"RRT",     "RRTstar", "PRMstar",
                                                   "BITstar", "KPIECE1", "EST", "BoundedRRTstar"};
    const std::vector<std::string> allPlanners{"RRT",     "RRTstar",    "PRMstar",     "BITstar", "KPIECE1",
                                               "EST",     "RRTConnect", "LazyPRMstar", "BiEST",   "BoundedRRTstar"};

    std::vector<std::string> split(const std::string &s)
    {
        std::vector<std::string> out;
        std::stringstream in(s);
        std::string item;
        while (std::getline(in, item, ','))
            if (!item.empty())
                out.push_back(item);
        return out;
    }

    struct Options
    {
        unsigned runs{10};
        double time{1.0};
        double memory{4096.0};
        std::vector<std::string> planners{defaultPlanners};
        std::vector<std::string> problems{"empty-box", "city"};
        std::vector<std::string> spaces{"variable", "fixed"};
        std::string mission;
        std::size_t segment{0};
        unsigned long seed{20180108};
        std::string out{"."};
        bool simplify{true};
        bool progress{false};
    };

    int usage(const char *argv0, const std::string &error)
    {
        if (!error.empty())
            std::cerr << argv0 << ": " << error << "\n";
        std::cerr << "usage: " << argv0
                  << " [--runs N] [--time SECONDS] [--memory MB] [--planners LIST|all]\n"
                     "       [--problems empty-box,city] [--spaces variable,fixed] [--mission FILE.yaml]\n"
                     "       [--segment K] [--seed N] [--out DIR] [--no-simplify] [--progress]\n"
                     "planners: RRT RRTstar PRMstar BITstar KPIECE1 EST BoundedRRTstar (default), RRTConnect\n"
                     "          LazyPRMstar BiEST\n";
        return 2;
    }

    /** Runs every planner on \e problem in one space and writes the log file; returns its path. */
    std::string run(const Problem &problem, const std::string &spaceName, const csc3d::Vehicle &vehicle,
                    const Options &o)
    {
        const csc3d::RadiusModel model = spaceName == "fixed" ? csc3d::RadiusModel::fixed(vehicle.rv())
                                                              : csc3d::RadiusModel::planeDependent(vehicle);
        const std::unique_ptr<og::SimpleSetup> setup = csc3d_bench::cscSetup(problem, model);
        og::SimpleSetup &ss = *setup;
        const ob::SpaceInformationPtr si = ss.getSpaceInformation();
        const std::shared_ptr<csc3d::ompl::CSCMotionValidator> validator = csc3d::ompl::configure(ss);

        // One word: ompl_benchmark_statistics keeps the last word of the experiment's name.
        const std::string experiment = problem.name + ":" + spaceName + "-radius";
        ompl::tools::Benchmark b(ss, experiment);
        b.addExperimentParameter("fixed_radius", "BOOLEAN", spaceName == "fixed" ? "1" : "0");
        b.addExperimentParameter("rh", "REAL", std::to_string(vehicle.rh()));
        b.addExperimentParameter("rv", "REAL", std::to_string(vehicle.rv()));
        b.addExperimentParameter("max_pitch_deg", "REAL", std::to_string(csc3d::radToDeg(problem.maxPitch)));
        b.addExperimentParameter("obstacles", "INTEGER", std::to_string(problem.world->size()));
        for (const std::string &name : o.planners)
            b.addPlanner(planners().at(name)(si));
        // (else SimpleSetup::setup() would make a default planner and print it in the log)
        ss.setPlanner(planners().at(o.planners.front())(si));
        // Roadmap planners use an edge in both directions after checking it once: check both.
        b.setPlannerSwitchEvent([validator, experiment, &o](const ob::PlannerPtr &planner) {
            validator->setDirections(csc3d::ompl::requiredMotionDirections(planner->getName()));
            csc3d::ompl::installNearestNeighbors(planner);
            std::cout << "  " << experiment << ": " << planner->getName() << " x " << o.runs << " runs of "
                      << o.time << " s" << std::endl;
        });

        ompl::tools::Benchmark::Request req(o.time, o.memory, o.runs);
        req.displayProgress = o.progress;
        req.saveConsoleOutput = false;
        req.simplify = o.simplify;
        b.benchmark(req);

        // Debian's OMPL 1.5 leaves its version string empty ("OMPL version "): write the
        // numeric version there, for Planner Arena.
        std::ostringstream log;
        b.saveResultsToStream(log);
        std::string text = log.str();
        const std::string emptyVersion = "OMPL version \n";
        if (text.compare(0, emptyVersion.size(), emptyVersion) == 0)
            text = "OMPL version " + std::string(csc3d::ompl::compat::omplVersionString()) + "\n" +
                   text.substr(emptyVersion.size());
        const std::string file = o.out + "/" + problem.name + "_" + spaceName + ".log";
        std::ofstream out(file);
        out << text;
        if (!out)
            throw std::runtime_error("cannot write " + file);
        return file;
    }
}  // namespace

int main(int argc, char **argv)
{
    Options o;
    o.mission = defaultMission();
    for (int i = 1; i < argc; ++i)
    {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc)
                throw std::invalid_argument(a + " needs a value");
            return argv[++i];
        };
        try
        {
            if (a == "--runs")
                o.runs = static_cast<unsigned>(std::stoul(value()));
            else if (a == "--time")
                o.time = std::stod(value());
            else if (a == "--memory")
                o.memory = std::stod(value());
            else if (a == "--planners")
            {
                const std::string v = value();
                o.planners = v == "all" ? allPlanners : split(v);
            }
            else if (a == "--problems")
                o.problems = split(value());
            else if (a == "--spaces")
                o.spaces = split(value());
            else if (a == "--mission")
                o.mission = value();
            else if (a == "--segment")
                o.segment = static_cast<std::size_t>(std::stoul(value()));
            else if (a == "--seed")
                o.seed = std::stoul(value());
            else if (a == "--out")
                o.out = value();
            else if (a == "--no-simplify")
                o.simplify = false;
            else if (a == "--progress")
                o.progress = true;
            else if (a == "--help" || a == "-h")
            {
                usage(argv[0], "");
                return 0;
            }
            else
                return usage(argv[0], "unknown argument '" + a + "'");
        }
        catch (const std::invalid_argument &e)
        {
            return usage(argv[0], e.what());
        }
        catch (const std::out_of_range &)
        {
            return usage(argv[0], a + ": value out of range");
        }
    }
    if (o.runs < 1 || !(o.time > 0.0) || !(o.memory > 0.0))
        return usage(argv[0], "--runs must be >= 1, --time and --memory > 0");
    for (const std::string &p : o.planners)
        if (!planners().count(p))
            return usage(argv[0], "unknown planner '" + p + "'");
    for (const std::string &s : o.spaces)
        if (s != "variable" && s != "fixed")
            return usage(argv[0], "unknown space '" + s + "' (variable, fixed)");

    // Before anything creates a random number generator: repeatable sampling (time-limited
    // planning still varies from run to run).
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(o.seed));
    // Planners warn that the space is asymmetric; that is handled (CSCMotionValidator, Setup.h).
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);

    std::vector<Problem> problems;
    std::vector<csc3d::Vehicle> vehicles;
    try
    {
        for (const std::string &name : o.problems)
        {
            csc3d::Vehicle v;
            if (name == "empty-box")
                problems.push_back(emptyBox());
            else if (name == "city")
                problems.push_back(cityProblem(o.mission, o.segment, v));
            else
                return usage(argv[0], "unknown problem '" + name + "' (empty-box, city)");
            vehicles.push_back(v);
        }
    }
    catch (const std::exception &e)
    {
        std::cerr << argv[0] << ": " << e.what() << "\n";
        return 1;
    }

    std::cout << "ompl::tools::Benchmark: " << o.runs << " runs x " << o.time << " s per planner, "
              << o.planners.size() << " planners x " << o.spaces.size() << " spaces x " << problems.size()
              << " problems; seed " << o.seed << "\n";
    for (std::size_t i = 0; i < problems.size(); ++i)
        std::cout << "  problem " << problems[i].name << ": " << problems[i].description << "\n";
    try
    {
        for (std::size_t i = 0; i < problems.size(); ++i)
            for (const std::string &s : o.spaces)
            {
                const std::string file = run(problems[i], s, vehicles[i], o);
                std::cout << "wrote " << file << std::endl;
            }
    }
    catch (const std::exception &e)
    {
        std::cerr << argv[0] << ": " << e.what() << "\n";
        return 1;
    }
    return 0;
}
