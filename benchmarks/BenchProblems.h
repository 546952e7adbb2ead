// The planning problems of the OMPL benchmarks (bench_ompl_planners, bench_planning): an empty
// box, and a segment of a mission file in its world.
#ifndef CSC3D_BENCH_PROBLEMS_H
#define CSC3D_BENCH_PROBLEMS_H

#include "BenchCommon.h"

#include "csc3d/Units.h"

#include "csc3d/Configuration.h"
#include "csc3d/world/Mission.h"
#include "csc3d/Vehicle.h"
#include "csc3d/world/World.h"
#include "csc3d/ompl/CSCStateSpace.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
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

    inline Problem emptyBox()
    {
        Problem p;
        p.name = "empty-box";
        p.description = "empty 2 km x 2 km x 1 km box, (300, 300, 100) east to (500, 450, 700) west";
        p.world = std::make_shared<csc3d::World>();
        p.lo = Eigen::Vector3d(0.0, 0.0, 0.0);
        p.hi = Eigen::Vector3d(2000.0, 2000.0, 1000.0);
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
