// The planner fallback: a stock OMPL planner in csc3d::ompl::CSCStateSpace with the world's
// FCLValidityChecker and the exact CSCMotionValidator, within a time limit; its solution is
// rebuilt (and shortcut) as a chain of CSC pieces, each checked again exactly.
#include "PlannerFallback.h"

#include "csc3d/core/Units.h"
#include "csc3d/ompl/BoundedRRTstar.h"
#include "csc3d/ompl/CSCStateSpace.h"
#include "csc3d/world_ompl/FCLValidityChecker.h"
#include "csc3d/ompl/Setup.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/sst/SST.h>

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

            /** The planners offered: those the OMPL plugin's tests validate in the CSC space, and
                the plugin's own BoundedRRTstar; ompl::configure() gives FMT, BFMT and SST the
                settings measured for the space (ompl::applyMeasuredSettings()). */
            const std::vector<std::pair<const char *, Factory>> &factories()
            {
                static const std::vector<std::pair<const char *, Factory>> table = {
                    entry<og::RRTConnect>("RRTConnect"), entry<og::RRT>("RRT"),
                    entry<og::RRTstar>("RRTstar"),       entry<og::BITstar>("BITstar"),
                    entry<og::KPIECE1>("KPIECE1"),       entry<og::EST>("EST"),
                    entry<og::BiEST>("BiEST"),           entry<og::PRMstar>("PRMstar"),
                    entry<og::LazyPRMstar>("LazyPRMstar"), entry<og::FMT>("FMT"),
                    entry<og::BFMT>("BFMT"),             entry<og::SST>("SST"),
                    entry<csc3d::ompl::BoundedRRTstar>("BoundedRRTstar")};
                return table;
            }

            std::string seconds(double s)
            {
                std::ostringstream o;
                o.precision(s < 10 ? 2 : 3);
                o << s << " s";
                return o.str();
            }

            double chainLength(const std::vector<FlyablePath> &chain)
            {
                double l = 0.0;
                for (const FlyablePath &p : chain)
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

        namespace
        {
            /** The factory of the planner called \e name, or nullptr. */
            const Factory *findFactory(const std::string &name)
            {
                for (const auto &f : factories())
                    if (name == f.first)
                        return &f.second;
                return nullptr;
            }

            /** Raises OMPL's log level to errors while it lives (when \e quiet), then restores it. */
            class QuietOmpl
            {
            public:
                explicit QuietOmpl(bool quiet)
                {
                    if (quiet && saved_ < ::ompl::msg::LOG_ERROR)
                    {
                        ::ompl::msg::setLogLevel(::ompl::msg::LOG_ERROR);
                        changed_ = true;
                    }
                }
                ~QuietOmpl()
                {
                    if (changed_)
                        ::ompl::msg::setLogLevel(saved_);
                }
                QuietOmpl(const QuietOmpl &) = delete;
                QuietOmpl &operator=(const QuietOmpl &) = delete;

            private:
                ::ompl::msg::LogLevel saved_{::ompl::msg::getLogLevel()};
                bool changed_{false};
            };

            /** The search box: the world's bounds, or a box of \e margin around the two
                waypoints; never below the floor. */
            void searchBox(const World &world, const Configuration &a, const Configuration &b, double margin,
                           Eigen::Vector3d &lo, Eigen::Vector3d &hi)
            {
                if (world.hasBounds())
                {
                    lo = world.boundsMin();
                    hi = world.boundsMax();
                }
                else
                {
                    lo = a.position.cwiseMin(b.position) - Eigen::Vector3d::Constant(margin);
                    hi = a.position.cwiseMax(b.position) + Eigen::Vector3d::Constant(margin);
                }
                lo.z() = std::max(lo.z(), world.floor());
                if (!(hi.z() > lo.z()))
                    hi.z() = lo.z() + margin;
            }

            /** The pitch bound of states and pieces: the smaller of the planner's and the
                mission's, raised to the waypoints' own pitch when steeper; below pi/2 for the
                families other than PathFamily::CSC (their paths need one). */
            double pitchBound(const FallbackRequest &request)
            {
                const MissionPlannerOptions &o = request.options;
                const double steepest = std::max(std::abs(request.start.pitch()), std::abs(request.goal.pitch()));
                const double top = o.family == PathFamily::CSC ? halfPi : halfPi - 1e-9;
                return std::min(top, std::max(std::min(o.plannerMaxPitch, request.missionPitch), steepest + 1e-9));
            }

            /** The states of the planner's solution, the ends exactly the waypoints and with
                repeated states dropped. */
            std::vector<Configuration> solutionStates(const og::PathGeometric &path, const Configuration &a,
                                                      const Configuration &b)
            {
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
                return unique;
            }

            /** The termination condition of the runs: the time limit from now, with a progress
                message once a second after the first. */
            class Deadline
            {
            public:
                explicit Deadline(const FallbackRequest &request) : request_(request) {}

                double elapsed() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }

                ob::PlannerTerminationCondition condition()
                {
                    return ob::PlannerTerminationCondition([this]() { return reached(); });
                }

            private:
                using Clock = std::chrono::steady_clock;

                bool reached()
                {
                    const MissionPlannerOptions &o = request_.options;
                    const double t = elapsed();
                    if (t >= o.plannerTimeLimit)
                        return true;
                    if (o.progress && t >= nextReport_)
                    {
                        o.progress(request_.label + ": " + o.planner + " still searching (" + seconds(t) + " of " +
                                   seconds(o.plannerTimeLimit) + ")");
                        nextReport_ = std::floor(t) + 1.0;
                    }
                    return false;
                }

                const FallbackRequest &request_;
                Clock::time_point t0_{Clock::now()};
                double nextReport_{1.0};
            };

            /** Runs the planner up to plannerSolutions times within the deadline and keeps the
                shortest chain of pieces that clears; counts the solutions whose pieces did not. */
            std::vector<FlyablePath> bestChain(og::SimpleSetup &ss, const FallbackRequest &request,
                                           const PieceFinder &finder, const ob::PlannerTerminationCondition &ptc,
                                           FallbackResult &result)
            {
                const MissionPlannerOptions &o = request.options;
                // the refinement samples nodes along air paths: in still air only
                const double refineStep = request.wind.isZero(0.0) ? o.refineStepRv * request.rv : 0.0;
                std::vector<FlyablePath> best;
                for (int run = 0; run < o.plannerSolutions && !ptc(); ++run)
                {
                    if (run > 0)
                        ss.clear();
                    const ob::PlannerStatus status = ss.solve(ptc);
                    if (status != ob::PlannerStatus::EXACT_SOLUTION || !ss.haveExactSolutionPath())
                        break;
                    const std::vector<Configuration> unique =
                        solutionStates(ss.getSolutionPath(), request.start, request.goal);
                    result.states = std::max(result.states, unique.size());
                    std::vector<FlyablePath> chain = shortestChain(unique, finder, o.shortcut);
                    if (chain.empty())
                    {
                        ++result.rejected;
                        continue;
                    }
                    if (refineStep > 0.0)
                        chain = refineChain(std::move(chain), finder, refineStep, 3);
                    if (best.empty() || chainLength(chain) < chainLength(best))
                    {
                        best = std::move(chain);
                        result.states = unique.size();
                    }
                }
                return best;
            }
        }  // namespace

        FallbackResult runPlanner(const FallbackRequest &request)
        {
            FallbackResult result;
            const MissionPlannerOptions &o = request.options;
            const Factory *factory = findFactory(o.planner);
            if (!factory)
            {
                result.failure = PlannerFailure::UnknownPlanner;
                return result;
            }
            plannerStarted = true;
            const QuietOmpl quiet(o.quietPlanner);
            const World &world = *request.world;

            Eigen::Vector3d lo, hi;
            searchBox(world, request.start, request.goal, o.plannerMarginRv * request.rv, lo, hi);
            const double maxPitch = pitchBound(request);
            auto space = std::make_shared<ompl::CSCStateSpace>(request.model, o.solver);
            space->setBounds(lo, hi);
            space->setMaxPitch(maxPitch);
            space->setPathFamily(o.family);
            og::SimpleSetup ss(space);
            const ob::SpaceInformationPtr si = ss.getSpaceInformation();
            ss.setStateValidityChecker(std::make_shared<ompl::FCLValidityChecker>(si, request.world));
            ompl::configure(ss, (*factory)(si));

            ob::ScopedState<ompl::CSCStateSpace> start(space), goal(space);
            start->setConfiguration(request.start);
            goal->setConfiguration(request.goal);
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
            const CSCSolver solver(request.model, o.solver);
            const PieceFinder finder{&world, &solver, &request.vehicle, o.family, maxPitch, request.wind, request.directions};
            Deadline deadline(request);
            const ob::PlannerTerminationCondition ptc = deadline.condition();
            std::vector<FlyablePath> best = bestChain(ss, request, finder, ptc, result);
            if (!best.empty())
            {
                result.ok = true;
                result.pieces = std::move(best);
            }
            else if (result.rejected > 0)
                result.failure = PlannerFailure::PiecesDoNotClear;
            else if (deadline.elapsed() >= o.plannerTimeLimit)
            {
                result.failure = PlannerFailure::TimeLimit;
                result.seconds = o.plannerTimeLimit;
            }
            else
            {
                result.failure = PlannerFailure::GaveUp;
                result.seconds = deadline.elapsed();
            }
            return result;
        }
    }  // namespace mission_detail
}  // namespace csc3d
