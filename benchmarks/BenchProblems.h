// The planning problems of the OMPL benchmarks (bench_ompl_planners, bench_planning,
// bench_workloads): an empty box, and a segment of a mission file in its world; the random pairs
// of the box that the distance rows ask; and the RRT* runs of bench_planning.
#ifndef CSC3D_BENCH_PROBLEMS_H
#define CSC3D_BENCH_PROBLEMS_H

#include "BenchCommon.h"

#include "csc3d/core/Units.h"

#include "csc3d/core/Configuration.h"
#include "csc3d/mission/Mission.h"
#include "csc3d/core/Vehicle.h"
#include "csc3d/world/World.h"
#include "csc3d/ompl/BoundedRRTstar.h"
#include "csc3d/ompl/CSCStateSpace.h"
#include "csc3d/ompl/Setup.h"
#include "csc3d/world_ompl/FCLValidityChecker.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/SORRTstar.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace csc3d_bench
{
    using csc3d::ompl::CSCStateSpace;

    /** A planning problem: the world, the search box and the two configurations. */
    struct Problem
    {
        std::string name;
        std::string description;
        std::shared_ptr<csc3d::World> world;
        Eigen::Vector3d lo, hi;
        csc3d::Configuration start, goal;
        double maxPitch{CSCStateSpace::defaultMaxPitch};
    };

    /** The box of the empty-box problems and of the distance rows: 2 km x 2 km x 1 km. */
    inline Eigen::Vector3d boxLow() { return {0.0, 0.0, 0.0}; }
    inline Eigen::Vector3d boxHigh() { return {2000.0, 2000.0, 1000.0}; }

    inline Problem emptyBox()
    {
        Problem p;
        p.name = "empty-box";
        p.description = "empty 2 km x 2 km x 1 km box, (300, 300, 100) east to (500, 450, 700) west";
        p.world = std::make_shared<csc3d::World>();
        p.lo = boxLow();
        p.hi = boxHigh();
        p.world->setBounds(p.lo, p.hi);
        p.start = csc3d::Configuration::fromHeadingPitch({300.0, 300.0, 100.0}, 0.0, 0.0);
        p.goal = csc3d::Configuration::fromHeadingPitch({500.0, 450.0, 700.0}, csc3d::pi, 0.0);
        return p;
    }

    inline Problem cityProblem(const std::string &file, std::size_t segment, csc3d::Vehicle &vehicle)
    {
        const csc3d::Mission m = csc3d::Mission::load(file);
        if (segment + 1 >= m.waypoints.size())
            throw std::invalid_argument(file + " has no segment " + std::to_string(segment) + " (it has " +
                                        std::to_string(m.waypoints.size() - 1) + ")");
        vehicle = m.vehicle;
        Problem p;
        p.name = "city";
        const csc3d::Waypoint &a = m.waypoints[segment], &b = m.waypoints[segment + 1];
        std::string base = file.substr(file.find_last_of('/') + 1);
        p.description = base + " segment " + std::to_string(segment) + ", " + a.name + " -> " + b.name + ", " +
                        std::to_string(m.world.size()) + " obstacles";
        p.world = std::make_shared<csc3d::World>(m.world);
        p.start = a.configuration;
        p.goal = b.configuration;
        // The search box as the mission planner's fallback uses it: the world's bounds, or 6 rv
        // around the two waypoints; never below the floor.
        if (m.world.hasBounds())
        {
            p.lo = m.world.boundsMin();
            p.hi = m.world.boundsMax();
        }
        else
        {
            const double margin = 6.0 * vehicle.rv();
            p.lo = p.start.position.cwiseMin(p.goal.position) - Eigen::Vector3d::Constant(margin);
            p.hi = p.start.position.cwiseMax(p.goal.position) + Eigen::Vector3d::Constant(margin);
        }
        p.lo.z() = std::max(p.lo.z(), m.world.floor());
        const double steepest = std::max(std::abs(p.start.pitch()), std::abs(p.goal.pitch()));
        p.maxPitch = std::min(csc3d::halfPi, std::max(p.maxPitch, steepest + 1e-9));
        return p;
    }

    inline std::string defaultMission()
    {
        const std::string dir = CSC3D_MISSIONS_DIR;
        for (const char *name : {"e_city.yaml", "city.yaml"})
            if (std::ifstream(dir + "/" + name))
                return dir + "/" + name;
        return dir + "/city.yaml";
    }

    /** The poses as states of \e space (allocated by it, within its bounds): free them with
        space.freeState(). */
    inline std::vector<ompl::base::State *> statesOf(const CSCStateSpace &space, const std::vector<Pose> &poses)
    {
        std::vector<ompl::base::State *> out;
        for (const Pose &q : poses)
        {
            auto *st = space.allocState()->as<CSCStateSpace::StateType>();
            st->setXYZ(q.x, q.y, q.z);
            st->setHeading(q.heading);
            st->setPitch(q.pitch);
            space.enforceBounds(st);
            out.push_back(st);
        }
        return out;
    }

    /** A CSCStateSpace of \e model bounded to the box. */
    inline std::shared_ptr<CSCStateSpace> boxSpace(const csc3d::RadiusModel &model)
    {
        auto space = std::make_shared<CSCStateSpace>(model);
        space->setBounds(boxLow(), boxHigh());
        space->setup();
        return space;
    }

    /** \e n pairs of poses, each pose uniform in the box (heading uniform, pitch within
        +-30 degrees), kept when their separation lies in [minSep, maxSep]: the uniform
        distribution, conditioned on the separation. The pairs of BM_Distance_Box (seed 23,
        separation 0 to 1e9) and of its bands; the first n pairs of a seed are the same
        whatever n. */
    inline std::vector<Pose> uniformPairs(std::uint64_t seed, int n, double minSep, double maxSep)
    {
        const Eigen::Vector3d lo = boxLow(), hi = boxHigh();
        const double pitch = csc3d::degToRad(30.0);
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y()), uz(lo.z(), hi.z()),
            h(-csc3d::pi, csc3d::pi), g(-pitch, pitch);
        std::vector<Pose> out;
        while (static_cast<int>(out.size()) < 2 * n)
        {
            const Pose a{ux(rng), uy(rng), uz(rng), h(rng), g(rng)}, b{ux(rng), uy(rng), uz(rng), h(rng), g(rng)};
            const double d = std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
            if (d < minSep || d > maxSep)
            {
                // close pairs are rare among uniform ones: move b to a random point at a
                // separation in the band, which keeps a uniform and the direction uniform
                if (maxSep > 1000.0)
                    continue;
                std::uniform_real_distribution<double> s(minSep, maxSep), z(-1.0, 1.0);
                const double zz = z(rng), phi = h(rng), r = std::sqrt(1.0 - zz * zz), dd = s(rng);
                const Pose c{a.x + dd * r * std::cos(phi), a.y + dd * r * std::sin(phi), a.z + dd * zz, b.heading,
                             b.pitch};
                if (c.x < lo.x() || c.x > hi.x() || c.y < lo.y() || c.y > hi.y() || c.z < lo.z() || c.z > hi.z())
                    continue;
                out.push_back(a);
                out.push_back(c);
                continue;
            }
            out.push_back(a);
            out.push_back(b);
        }
        return out;
    }

    /** The empty box of bench_planning's RRT* runs: (200, 200, 100) heading 0 to
        (1600, 1500, 400) heading pi/2. */
    inline Problem rrtBox()
    {
        Problem p = emptyBox();
        p.description = "empty 2 km x 2 km x 1 km box, (200, 200, 100) heading 0 to (1600, 1500, 400) heading pi/2";
        p.start = csc3d::Configuration::fromHeadingPitch({200.0, 200.0, 100.0}, 0.0, 0.0);
        p.goal = csc3d::Configuration::fromHeadingPitch({1600.0, 1500.0, 400.0}, csc3d::halfPi, 0.0);
        return p;
    }

    /** The spaces bench_planning runs RRT* in, and the planner. */
    enum class SpaceKind
    {
        VariableExactNN,
        VariableDefaultNN,
        FixedExactNN,
        Dubins2D,
        VariableBounded,
        FixedBounded,
        /** VariableExactNN with the solver's fast mode (SolverOptions::exactShortest false). */
        VariableFastExactNN
    };

    inline const char *kindName(SpaceKind k)
    {
        switch (k)
        {
            case SpaceKind::VariableExactNN:
                return "CSC variable radius, NearestNeighborsCSC";
            case SpaceKind::VariableDefaultNN:
                return "CSC variable radius, OMPL default NN";
            case SpaceKind::FixedExactNN:
                return "CSC fixed rv, NearestNeighborsCSC";
            case SpaceKind::Dubins2D:
                return "OMPL DubinsStateSpace(rh), 2D";
            case SpaceKind::VariableBounded:
                return "CSC variable radius, BoundedRRTstar";
            case SpaceKind::FixedBounded:
                return "CSC fixed rv, BoundedRRTstar";
            case SpaceKind::VariableFastExactNN:
                return "CSC variable radius, fast mode, NearestNeighborsCSC";
        }
        return "";
    }

    /** A SimpleSetup for \e problem in csc3d's space of radius model \e model: the problem's
        bounds and pitch bound, its world's FCLValidityChecker, its start and goal (brought within
        the bounds). What every CSC planner of the benchmarks plans in; the caller configures it
        (csc3d::ompl::configure(), with its planner or without). */
    inline std::unique_ptr<ompl::geometric::SimpleSetup> cscSetup(const Problem &problem,
                                                                  const csc3d::RadiusModel &model)
    {
        auto space = std::make_shared<CSCStateSpace>(model);
        space->setBounds(problem.lo, problem.hi);
        space->setMaxPitch(problem.maxPitch);
        auto ss = std::make_unique<ompl::geometric::SimpleSetup>(space);
        ss->setStateValidityChecker(
            std::make_shared<csc3d::ompl::FCLValidityChecker>(ss->getSpaceInformation(), problem.world));
        ompl::base::ScopedState<CSCStateSpace> start(space), goal(space);
        start->setConfiguration(problem.start);
        goal->setConfiguration(problem.goal);
        space->enforceBounds(start.get());
        space->enforceBounds(goal.get());
        ss->setStartAndGoalStates(start, goal);
        return ss;
    }

    /** RRT* on \e problem in a space of \e kind, set up and ready to solve. */
    struct RrtStarRun
    {
        std::unique_ptr<ompl::geometric::SimpleSetup> setup;
        /** OMPL's RRT*, or csc3d's BoundedRRTstar for the kinds that name it. */
        ompl::base::PlannerPtr planner;

        /** The planner's iterations so far: OMPL's progress property "iterations INTEGER",
            which the tree planners of TreePlanner have (and csc3d's BoundedRRTstar its own). */
        unsigned int iterations() const
        {
            if (const auto *b = dynamic_cast<const csc3d::ompl::BoundedRRTstar *>(planner.get()))
                return b->numIterations();
            const auto &properties = planner->getPlannerProgressProperties();
            const auto it = properties.find("iterations INTEGER");
            return it == properties.end() ? 0u : static_cast<unsigned int>(std::stoul(it->second()));
        }
        /** The cost of its best path (infinite before the first). */
        double bestCost() const
        {
            if (const auto *b = dynamic_cast<const csc3d::ompl::BoundedRRTstar *>(planner.get()))
                return b->bestCost().value();
            if (const auto *r = dynamic_cast<const ompl::geometric::RRTstar *>(planner.get()))
                return r->bestCost().value();
            // the other tree planners: the cost of the path they return
            const ompl::base::PathPtr path = setup->getProblemDefinition()->getSolutionPath();
            return path ? path->cost(setup->getOptimizationObjective()).value() : std::numeric_limits<double>::infinity();
        }
    };

    /** OMPL's tree planners that run for the whole time and count their iterations, for
        bench_planning's measure beside RRT*. (BIT* is not among them: with OMPL 1.5.2's
        DubinsStateSpace it counts one iteration in a whole second, so no ratio to it means
        anything.) */
    enum class TreePlanner
    {
        RRTstar,
        InformedRRTstar,
        SORRTstar,
        AITstar
    };

    constexpr TreePlanner allTreePlanners[] = {TreePlanner::RRTstar, TreePlanner::InformedRRTstar,
                                               TreePlanner::SORRTstar, TreePlanner::AITstar};

    inline const char *treePlannerName(TreePlanner p)
    {
        switch (p)
        {
            case TreePlanner::RRTstar:
                return "RRT*";
            case TreePlanner::InformedRRTstar:
                return "Informed RRT*";
            case TreePlanner::SORRTstar:
                return "SORRT*";
            case TreePlanner::AITstar:
                return "AIT*";
        }
        return "?";
    }

    inline ompl::base::PlannerPtr makeTreePlanner(TreePlanner p, const ompl::base::SpaceInformationPtr &si)
    {
        namespace og = ompl::geometric;
        switch (p)
        {
            case TreePlanner::InformedRRTstar:
                return std::make_shared<og::InformedRRTstar>(si);
            case TreePlanner::SORRTstar:
                return std::make_shared<og::SORRTstar>(si);
            case TreePlanner::AITstar:
                return std::make_shared<og::AITstar>(si);
            case TreePlanner::RRTstar:
                break;
        }
        return std::make_shared<og::RRTstar>(si);
    }

    /** RRT* (or another of TreePlanner, \e tree) on \e problem: in csc3d's space with its validity checker and csc3d::ompl::configure()
        (with the planner, which installs NearestNeighborsCSC, or without it for OMPL's default
        nearest neighbours; OMPL's RRT* or csc3d's BoundedRRTstar), or in OMPL's
        DubinsStateSpace(rh) in 2D (the world at the mean
        altitude of the two waypoints, OMPL's path-length objective). */
    inline RrtStarRun rrtStarRun(const Problem &problem, SpaceKind kind, TreePlanner tree = TreePlanner::RRTstar)
    {
        namespace ob = ompl::base;
        namespace og = ompl::geometric;
        RrtStarRun run;
        if (kind == SpaceKind::Dubins2D)
        {
            auto space = std::make_shared<ob::DubinsStateSpace>(vehicle().rh());
            ob::RealVectorBounds b(2);
            b.setLow(0, problem.lo.x());
            b.setLow(1, problem.lo.y());
            b.setHigh(0, problem.hi.x());
            b.setHigh(1, problem.hi.y());
            space->setBounds(b);
            run.setup = std::make_unique<og::SimpleSetup>(space);
            const auto world = problem.world;
            const double z = 0.5 * (problem.start.position.z() + problem.goal.position.z());
            // the world at the mean altitude of the two waypoints: the same obstacles in 2D
            run.setup->setStateValidityChecker([world, z](const ob::State *s) {
                const auto *st = s->as<ob::SE2StateSpace::StateType>();
                return world->isStateValid(Eigen::Vector3d(st->getX(), st->getY(), z));
            });
            run.setup->getSpaceInformation()->setStateValidityCheckingResolution(0.005);
            ob::ScopedState<ob::DubinsStateSpace> start(space), goal(space);
            start->setXY(problem.start.position.x(), problem.start.position.y());
            start->setYaw(problem.start.heading());
            goal->setXY(problem.goal.position.x(), problem.goal.position.y());
            goal->setYaw(problem.goal.heading());
            run.setup->setStartAndGoalStates(start, goal);
            run.setup->setOptimizationObjective(
                std::make_shared<ob::PathLengthOptimizationObjective>(run.setup->getSpaceInformation()));
            run.planner = makeTreePlanner(tree, run.setup->getSpaceInformation());
            run.setup->setPlanner(run.planner);
            return run;
        }
        const bool fixed = kind == SpaceKind::FixedExactNN || kind == SpaceKind::FixedBounded;
        run.setup = cscSetup(problem, fixed ? fixedRadius() : variableRadius());
        if (kind == SpaceKind::VariableFastExactNN)
        {
            auto &space = static_cast<csc3d::ompl::CSCStateSpace &>(*run.setup->getStateSpace());
            csc3d::SolverOptions o = space.solver().options();
            o.exactShortest = false;
            space.setSolverOptions(o);
        }
        if (kind == SpaceKind::VariableBounded || kind == SpaceKind::FixedBounded)
            run.planner = std::make_shared<csc3d::ompl::BoundedRRTstar>(run.setup->getSpaceInformation());
        else
            run.planner = makeTreePlanner(tree, run.setup->getSpaceInformation());
        if (kind == SpaceKind::VariableDefaultNN)
        {
            run.setup->setPlanner(run.planner);
            csc3d::ompl::configure(*run.setup);
        }
        else
            csc3d::ompl::configure(*run.setup, run.planner);
        return run;
    }

    /** Makes every pair new to \e space's per-thread cache again: setting its own solver
        options invalidates the cache (CSCStateSpace, "Caching"). What a cold row does each time
        it starts its pairs over, since the cache holds thousands of pairs. */
    inline void forgetSolvedPairs(csc3d::ompl::CSCStateSpace &space) { space.setSolverOptions(space.solver().options()); }

    /** Pairs of states of an OMPL space, held and freed with it: states 2 i and 2 i + 1 are the
        pair i (from, to). What every distance benchmark walks through, for csc3d's space and
        for OMPL's own (a Space with allocState() and freeState()). Movable, not copyable. */
    template <class Space>
    class StatePairs
    {
    public:
        /** \e space and \e states, allocated from it, in pairs; frees them on destruction. */
        StatePairs(std::shared_ptr<Space> space, std::vector<ompl::base::State *> states)
          : space_(std::move(space)), states_(std::move(states))
        {
        }
        /** \e poses as states of \e space (statesOf()), for csc3d's space. */
        StatePairs(std::shared_ptr<Space> space, const std::vector<Pose> &poses)
          : StatePairs(space, statesOf(*space, poses))
        {
        }
        ~StatePairs()
        {
            for (ompl::base::State *s : states_)
                space_->freeState(s);
        }
        StatePairs(StatePairs &&other) noexcept
          : space_(std::move(other.space_)), states_(std::exchange(other.states_, {}))
        {
        }
        StatePairs &operator=(StatePairs &&) = delete;
        StatePairs(const StatePairs &) = delete;
        StatePairs &operator=(const StatePairs &) = delete;

        /** The space. */
        const Space &space() const { return *space_; }
        /** Number of pairs. */
        std::size_t size() const { return states_.size() / 2; }
        /** The first state of pair \e i. */
        const ompl::base::State *from(std::size_t i) const { return states_[2 * i]; }
        /** The second state of pair \e i. */
        const ompl::base::State *to(std::size_t i) const { return states_[2 * i + 1]; }
        /** The pair after pair \e i, in turn. When the turn starts over, csc3d's space forgets
            the pairs it has solved (forgetSolvedPairs()): a cold row's every pair is new to the
            space's cache, whatever the cache holds. */
        std::size_t next(std::size_t i) const
        {
            if (i + 1 < size())
                return i + 1;
            if constexpr (std::is_same<Space, csc3d::ompl::CSCStateSpace>::value)
                forgetSolvedPairs(*space_);
            return 0;
        }

    private:
        std::shared_ptr<Space> space_;
        std::vector<ompl::base::State *> states_;
    };
}  // namespace csc3d_bench

#endif
