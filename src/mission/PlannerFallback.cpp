// The planner fallback: a stock OMPL planner in csc3d::ompl::CSCStateSpace with the world's
// FCLValidityChecker and the exact CSCMotionValidator, within a time limit; its solution is
// rebuilt (and shortcut) as a chain of CSC pieces, each checked again exactly.
#include "PlannerFallback.h"

#include "csc3d/Units.h"
#include "csc3d/ompl/CSCStateSpace.h"
#include "csc3d/ompl/FCLValidityChecker.h"
#include "csc3d/ompl/Setup.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>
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

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <mutex>
#include <sstream>
#include <utility>

namespace ob = ::ompl::base;
namespace og = ::ompl::geometric;

namespace csc3d
{
    namespace mission_detail
    {
        namespace
        {
            using Factory = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr &)>;

            template <class P>
            std::pair<const char *, Factory> entry(const char *name)
            {
                return {name, [](const ob::SpaceInformationPtr &si) { return std::make_shared<P>(si); }};
            }

            /** The planners offered: those the OMPL plugin's tests validate in the CSC space. */
            const std::vector<std::pair<const char *, Factory>> &factories()
            {
                static const std::vector<std::pair<const char *, Factory>> table = {
                    entry<og::RRTConnect>("RRTConnect"), entry<og::RRT>("RRT"),
                    entry<og::RRTstar>("RRTstar"),       entry<og::BITstar>("BITstar"),
                    entry<og::KPIECE1>("KPIECE1"),       entry<og::EST>("EST"),
                    entry<og::BiEST>("BiEST"),           entry<og::PRMstar>("PRMstar"),
                    entry<og::LazyPRMstar>("LazyPRMstar")};
                return table;
            }

            std::string seconds(double s)
            {
                std::ostringstream o;
                o.precision(s < 10 ? 2 : 3);
                o << s << " s";
                return o.str();
            }

            double chainLength(const std::vector<CSCPath> &chain)
            {
                double l = 0.0;
                for (const CSCPath &p : chain)
                    l += p.length();
                return l;
            }
        }  // namespace

        namespace
        {
            std::atomic<bool> plannerStarted{false};
            std::mutex seedMutex;
        }  // namespace

        bool setSeed(unsigned long seed)
        {
            std::lock_guard<std::mutex> lock(seedMutex);
            static bool seeded = false;
            if (seeded || plannerStarted || seed == 0)
                return false;
            ::ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed));
            seeded = true;
            return true;
        }

        std::vector<std::string> plannerNames()
        {
            std::vector<std::string> names;
            for (const auto &f : factories())
                names.emplace_back(f.first);
            return names;
        }

        FallbackResult runPlanner(const FallbackRequest &request)
        {
            FallbackResult result;
            const Factory *factory = nullptr;
            for (const auto &f : factories())
                if (request.planner == f.first)
                    factory = &f.second;
            if (!factory)
            {
                result.failure = PlannerFailure::UnknownPlanner;
                return result;
            }
            plannerStarted = true;
            // Quiet OMPL for the run (restored on return).
            struct LogLevel
            {
                ::ompl::msg::LogLevel saved{::ompl::msg::getLogLevel()};
                bool changed{false};
                ~LogLevel()
                {
                    if (changed)
                        ::ompl::msg::setLogLevel(saved);
                }
            } logLevel;
            if (request.quiet && logLevel.saved < ::ompl::msg::LOG_ERROR)
            {
                ::ompl::msg::setLogLevel(::ompl::msg::LOG_ERROR);
                logLevel.changed = true;
            }
            const World &world = *request.world;
            const Configuration &a = request.start, &b = request.goal;

            // The search box: the world's bounds, or a box around the two waypoints.
            Eigen::Vector3d lo, hi;
            if (world.hasBounds())
            {
                lo = world.boundsMin();
                hi = world.boundsMax();
            }
            else
            {
                lo = a.position.cwiseMin(b.position) - Eigen::Vector3d::Constant(request.margin);
                hi = a.position.cwiseMax(b.position) + Eigen::Vector3d::Constant(request.margin);
            }
            lo.z() = std::max(lo.z(), world.floor());
            if (!(hi.z() > lo.z()))
                hi.z() = lo.z() + request.margin;

            // Pitch bound: the requested one, raised to the waypoints' own pitch when steeper.
            const double steepest = std::max(std::abs(a.pitch()), std::abs(b.pitch()));
            const double maxPitch = std::min(csc3d::halfPi, std::max(request.maxPitch, steepest + 1e-9));

            auto space = std::make_shared<ompl::CSCStateSpace>(request.model, request.solverOptions);
            space->setBounds(lo, hi);
            space->setMaxPitch(maxPitch);
            og::SimpleSetup ss(space);
            const ob::SpaceInformationPtr si = ss.getSpaceInformation();
            ss.setStateValidityChecker(std::make_shared<ompl::FCLValidityChecker>(si, request.world));
            const ob::PlannerPtr planner = (*factory)(si);
            ompl::configure(ss, planner);

            ob::ScopedState<ompl::CSCStateSpace> start(space), goal(space);
            start->setConfiguration(a);
            goal->setConfiguration(b);
            space->enforceBounds(start.get());
            space->enforceBounds(goal.get());
            if (!space->satisfiesBounds(start.get()) || !space->satisfiesBounds(goal.get()))
            {
                result.failure = PlannerFailure::OutsideSearchBox;
                return result;
            }
            ss.setStartAndGoalStates(start, goal);
            ss.setup();

            // Every point of a piece within the same pitch bound, and clear of the world.
            const CSCSolver solver(request.model, request.solverOptions);
            PieceFinder finder{&world, &solver, std::sin(maxPitch)};

            using Clock = std::chrono::steady_clock;
            const auto t0 = Clock::now();
            double nextReport = 1.0;
            auto elapsed = [&]() { return std::chrono::duration<double>(Clock::now() - t0).count(); };
            const ob::PlannerTerminationCondition ptc([&]() {
                const double t = elapsed();
                if (t >= request.timeLimit)
                    return true;
                if (request.progress && t >= nextReport)
                {
                    request.progress(request.label + ": " + request.planner + " still searching (" + seconds(t) +
                                     " of " + seconds(request.timeLimit) + ")");
                    nextReport = std::floor(t) + 1.0;
                }
                return false;
            });

            std::vector<CSCPath> best;
            int rejected = 0;
            for (int run = 0; run < request.solutions && !ptc(); ++run)
            {
                if (run > 0)
                    ss.clear();
                const ob::PlannerStatus status = ss.solve(ptc);
                if (status != ob::PlannerStatus::EXACT_SOLUTION || !ss.haveExactSolutionPath())
                    break;
                const og::PathGeometric &path = ss.getSolutionPath();
                std::vector<Configuration> states;
                states.reserve(path.getStateCount());
                for (std::size_t i = 0; i < path.getStateCount(); ++i)
                    states.push_back(path.getState(i)->as<ompl::CSCStateSpace::StateType>()->configuration());
                if (states.size() < 2)
                    states.push_back(b);
                // The ends exactly the waypoints (the states hold heading and pitch, which
                // round the direction).
                states.front() = a;
                states.back() = b;
                // Drop repeated states (a planner may add a copy of a state).
                std::vector<Configuration> unique;
                for (const Configuration &c : states)
                    if (unique.empty() || (c.position - unique.back().position).norm() > 1e-9 ||
                        (c.direction - unique.back().direction).norm() > 1e-12)
                        unique.push_back(c);
                if (unique.size() < 2)
                    unique = {a, b};
                result.states = std::max(result.states, unique.size());
                std::vector<CSCPath> chain = shortestChain(unique, finder, request.shortcut);
                if (chain.empty())
                {
                    ++rejected;
                    continue;
                }
                if (request.refineStep > 0.0)
                    chain = refineChain(std::move(chain), finder, request.refineStep, 3);
                if (best.empty() || chainLength(chain) < chainLength(best))
                {
                    best = std::move(chain);
                    result.states = unique.size();
                }
            }
            if (!best.empty())
            {
                result.ok = true;
                result.pieces = std::move(best);
                return result;
            }
            result.rejected = rejected;
            if (rejected > 0)
                result.failure = PlannerFailure::PiecesDoNotClear;
            else if (elapsed() >= request.timeLimit)
            {
                result.failure = PlannerFailure::TimeLimit;
                result.seconds = request.timeLimit;
            }
            else
            {
                result.failure = PlannerFailure::GaveUp;
                result.seconds = elapsed();
            }
            return result;
        }
    }  // namespace mission_detail
}  // namespace csc3d
