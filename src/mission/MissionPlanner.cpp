#include "csc3d/mission/MissionPlanner.h"

#include "PlannerFallback.h"

#include "csc3d/Units.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace csc3d
{
    namespace
    {
        /** A plain number with up to \e digits significant digits. */
        std::string number(double v, int digits = 4)
        {
            std::ostringstream o;
            o << std::setprecision(digits) << v;
            return o.str();
        }

        /** A remark of kind \e kind with its details. */
        SegmentFlag flag(SegmentFlag::Kind kind, CSCVariant variant = CSCVariant::ShortShort,
                         const PathProblem &problem = {}, std::size_t pieces = 0)
        {
            SegmentFlag f;
            f.kind = kind;
            f.variant = variant;
            f.problem = problem;
            f.pieces = pieces;
            return f;
        }
    }  // namespace

    const char *methodName(SegmentMethod method)
    {
        switch (method)
        {
            case SegmentMethod::Variant:
                return "variant";
            case SegmentMethod::WiderTurn:
                return "wider-turn";
            case SegmentMethod::Planner:
                return "planner";
            case SegmentMethod::Failed:
                break;
        }
        return "failed";
    }

    double SegmentReport::minRadius() const
    {
        if (pieces.empty())
            return 0.0;
        double r = std::numeric_limits<double>::infinity();
        for (const CSCPath &p : pieces)
            r = std::min({r, p.r1(), p.r2()});
        return r;
    }

    double SegmentReport::maxRadius() const
    {
        double r = 0.0;
        for (const CSCPath &p : pieces)
            r = std::max({r, p.r1(), p.r2()});
        return r;
    }

    PathPoint SegmentReport::sample(double s, std::size_t *piece) const
    {
        if (pieces.empty())
            throw std::logic_error("SegmentReport::sample: the segment " + from + " -> " + to + " has no path");
        double offset = 0.0;
        for (std::size_t i = 0; i < pieces.size(); ++i)
        {
            const double l = pieces[i].length();
            if (s <= offset + l || i + 1 == pieces.size())
            {
                if (piece)
                    *piece = i;
                return pieces[i].sample(s - offset);
            }
            offset += l;
        }
        return pieces.back().sample(pieces.back().length());  // not reached
    }

    bool MissionReport::ok() const { return failures() == 0; }

    std::size_t MissionReport::failures() const { return count(SegmentMethod::Failed); }

    std::size_t MissionReport::count(SegmentMethod method) const
    {
        return static_cast<std::size_t>(std::count_if(segments.begin(), segments.end(),
                                                      [&](const SegmentReport &s) { return s.method == method; }));
    }

    bool hasPlannerFallback()
    {
#ifdef CSC3D_MISSION_HAS_OMPL
        return true;
#else
        return false;
#endif
    }

    bool setPlannerSeed(unsigned long seed)
    {
#ifdef CSC3D_MISSION_HAS_OMPL
        return mission_detail::setSeed(seed);
#else
        (void)seed;
        return false;
#endif
    }

    std::vector<std::string> availablePlanners()
    {
#ifdef CSC3D_MISSION_HAS_OMPL
        return mission_detail::plannerNames();
#else
        return {};
#endif
    }

    /** The private steps of MissionPlanner::planSegment(): the fallback stages, each adding
        what it tried to the report and returning true when it joined the segment. */
    struct MissionPlanner::Impl
    {
        /** Why \e path is not acceptable (none when it is): not ok, too steep, or what it hits. */
        static PathProblem problem(const MissionPlanner &mp, const CSCPath &path)
        {
            PathProblem p;
            if (!path.ok())
            {
                p.kind = PathProblem::Kind::Unsolved;
                p.status = path.status;
                return p;
            }
            if (!withinPitch(path, mp.options_.maxPitch))
            {
                p.kind = PathProblem::Kind::TooSteep;
                p.pitch = maxAbsPitch(path);
                return p;
            }
            const PathCheckResult r = mp.world_->checkPath(path);
            if (!r.valid)
            {
                p.kind = PathProblem::Kind::Hits;
                p.hit = r.hit;
                p.obstacle = r.obstacle;
                p.at = r.firstInvalidLength;
            }
            return p;
        }

        static void finish(SegmentReport &r, SegmentMethod method, std::vector<CSCPath> pieces)
        {
            r.method = method;
            r.pieces = std::move(pieces);
            r.length = 0.0;
            r.maxPitch = 0.0;
            for (const CSCPath &p : r.pieces)
            {
                r.length += p.length();
                r.maxPitch = std::max(r.maxPitch, maxAbsPitch(p));
            }
            if (!r.pieces.empty())
                r.variant = r.pieces.front().variant;
        }

        /** A report of the segment from \e from to \e to with nothing tried yet. */
        static SegmentReport start(const MissionPlanner &mp, const Waypoint &from, const Waypoint &to,
                                   std::size_t index)
        {
            SegmentReport r;
            r.index = index;
            r.from = from.name;
            r.to = to.name;
            r.start = from.configuration;
            r.goal = to.configuration;
            r.world = mp.world_;
            r.separation = (r.goal.position - r.start.position).norm();
            r.closerThan4rv = !(r.separation > 4.0 * mp.vehicle_.rv());
            if (r.closerThan4rv)
                r.flags.push_back(flag(SegmentFlag::Kind::CloserThan4rv));
            return r;
        }

        /** Waypoints that are themselves invalid cannot be joined at all: true (and the
            failure) when one is. */
        static bool invalidWaypoint(const MissionPlanner &mp, SegmentReport &r)
        {
            for (const bool goal : {false, true})
            {
                const Hit hit = mp.world_->collidingWith((goal ? r.goal : r.start).position);
                if (hit)
                {
                    r.failure = {SegmentFailure::Kind::InvalidWaypoint, goal, hit};
                    return true;
                }
            }
            return false;
        }

        /** 1. The CSC variants at the vehicle's radii, in order of length. */
        static bool variants(const MissionPlanner &mp, SegmentReport &r)
        {
            const CSCSolver solver(mp.radiusModel(1.0), mp.options_.solver);
            const CSCSolution solution = solver.solve(r.start, r.goal);
            std::array<int, 4> order{0, 1, 2, 3};
            std::stable_sort(order.begin(), order.end(), [&](int i, int j) {
                const bool oi = solution.variants[i].ok(), oj = solution.variants[j].ok();
                if (oi != oj)
                    return oi;
                return oi && solution.variants[i].length() < solution.variants[j].length();
            });
            PathProblem shortestProblem;
            for (std::size_t n = 0; n < order.size(); ++n)
            {
                const CSCPath &p = solution.variants[order[n]];
                const bool isShortest = order[n] == solution.shortestIndex;
                if (!p.ok())
                {
                    r.attempts.push_back(variantAttempt(p, problem(mp, p)));
                    continue;
                }
                if (!isShortest && !mp.options_.tryOtherVariants)
                    continue;
                const PathProblem why = problem(mp, p);
                if (!why)
                {
                    finish(r, SegmentMethod::Variant, {p});
                    r.shortestVariant = isShortest;
                    if (!isShortest)
                        r.flags.push_back(
                            flag(SegmentFlag::Kind::ShortestRejected, solution.shortest().variant, shortestProblem));
                    return true;
                }
                if (isShortest)
                    shortestProblem = why;
                r.attempts.push_back(variantAttempt(p, why));
            }
            if (solution.ok())
                r.flags.push_back(flag(SegmentFlag::Kind::ShortestRejected, solution.shortest().variant, shortestProblem));
            else
                r.flags.push_back(flag(SegmentFlag::Kind::NoVariantAtUnitScale));
            return false;
        }

        static Attempt variantAttempt(const CSCPath &p, const PathProblem &why)
        {
            Attempt a;
            a.stage = FallbackStage::Variant;
            a.variant = p.variant;
            a.length = p.ok() ? p.length() : 0.0;
            a.problem = why;
            return a;
        }

        /** 2. A wider turn: the smallest k whose shortest variant clears. */
        static bool widerTurn(const MissionPlanner &mp, SegmentReport &r)
        {
            const MissionPlannerOptions &o = mp.options_;
            auto shortestAt = [&](double k) {
                const CSCSolver s(mp.radiusModel(k), o.solver);
                return s.solveShortest(r.start, r.goal);
            };
            double lo = 1.0, hi = 1.0;
            PathProblem lastProblem;
            CSCPath best;
            for (int i = 1;; ++i)
            {
                hi = std::min(o.maxScale, 1.0 + i * o.scaleStep);
                const CSCPath p = shortestAt(hi);
                lastProblem = problem(mp, p);
                if (!lastProblem)
                {
                    best = p;
                    break;
                }
                if (hi >= o.maxScale)
                {
                    Attempt a;
                    a.stage = FallbackStage::WiderTurn;
                    a.scale = hi;
                    a.problem = lastProblem;
                    r.attempts.push_back(a);
                    return false;
                }
                lo = hi;
            }
            while (hi - lo > o.scaleTolerance)
            {
                const double mid = 0.5 * (lo + hi);
                const CSCPath p = shortestAt(mid);
                if (!problem(mp, p))
                {
                    hi = mid;
                    best = p;
                }
                else
                    lo = mid;
            }
            finish(r, SegmentMethod::WiderTurn, {best});
            r.scale = hi;
            r.shortestVariant = true;
            return true;
        }

        /** 3. A sampling planner in the CSC state space. */
        static bool planner(const MissionPlanner &mp, SegmentReport &r)
        {
            Attempt a;
            a.stage = FallbackStage::Planner;
#ifdef CSC3D_MISSION_HAS_OMPL
            const MissionPlannerOptions &o = mp.options_;
            const mission_detail::FallbackRequest q{
                mp.world_, mp.radiusModel(1.0), o, mp.vehicle_.rv(), r.start, r.goal, r.from + " -> " + r.to};
            r.planner = o.planner;
            mission_detail::FallbackResult f = mission_detail::runPlanner(q);
            r.plannerStates = f.states;
            if (f.ok)
            {
                finish(r, SegmentMethod::Planner, std::move(f.pieces));
                r.flags.push_back(flag(SegmentFlag::Kind::Pieces, CSCVariant::ShortShort, {}, r.pieces.size()));
                return true;
            }
            a.plannerFailure = f.failure;
            a.rejected = f.rejected;
            a.seconds = f.seconds;
#else
            (void)mp;
            a.plannerFailure = PlannerFailure::NotBuilt;
#endif
            r.attempts.push_back(a);
            return false;
        }
    };

    MissionPlanner::MissionPlanner(const Vehicle &vehicle, World world, MissionPlannerOptions options)
      : vehicle_(vehicle), world_(std::make_shared<const World>(std::move(world))), options_(std::move(options))
    {
        const MissionPlannerOptions &o = options_;
        if (!(o.maxScale >= 1.0) || !std::isfinite(o.maxScale))
            throw std::invalid_argument("MissionPlanner: maxScale must be finite and at least 1, got " +
                                        number(o.maxScale));
        if (!(o.scaleStep > 0.0) || !std::isfinite(o.scaleStep))
            throw std::invalid_argument("MissionPlanner: scaleStep must be positive, got " + number(o.scaleStep));
        if (!(o.scaleTolerance > 0.0) || !std::isfinite(o.scaleTolerance))
            throw std::invalid_argument("MissionPlanner: scaleTolerance must be positive, got " +
                                        number(o.scaleTolerance));
        if (!(o.plannerTimeLimit > 0.0) || !std::isfinite(o.plannerTimeLimit))
            throw std::invalid_argument("MissionPlanner: plannerTimeLimit must be positive, got " +
                                        number(o.plannerTimeLimit));
        if (o.plannerSolutions < 1)
            throw std::invalid_argument("MissionPlanner: plannerSolutions must be at least 1");
        if (!(o.plannerMaxPitch > 0.0 && o.plannerMaxPitch <= halfPi))
            throw std::invalid_argument("MissionPlanner: plannerMaxPitch must lie in (0, pi/2]");
        if (!(o.maxPitch > 0.0 && o.maxPitch <= halfPi))
            throw std::invalid_argument("MissionPlanner: maxPitch must lie in (0, pi/2]");
        if (!(o.refineStepRv >= 0.0) || !std::isfinite(o.refineStepRv))
            throw std::invalid_argument("MissionPlanner: refineStepRv must be finite and >= 0");
        if (!(o.plannerMarginRv > 0.0) || !std::isfinite(o.plannerMarginRv))
            throw std::invalid_argument("MissionPlanner: plannerMarginRv must be positive");
        if (o.radii == RadiusModel::Kind::Given)
            throw std::invalid_argument("MissionPlanner: radii must be plane-dependent or fixed");
        if (o.tryPlanner && hasPlannerFallback())
        {
            const std::vector<std::string> names = availablePlanners();
            if (std::find(names.begin(), names.end(), o.planner) == names.end())
            {
                std::string list;
                for (const std::string &n : names)
                    list += (list.empty() ? "" : ", ") + n;
                throw std::invalid_argument("MissionPlanner: unknown planner '" + o.planner + "' (available: " + list +
                                            ")");
            }
        }
    }

    MissionPlanner::MissionPlanner(const Mission &mission, MissionPlannerOptions options)
      : MissionPlanner(mission.vehicle, mission.world, std::move(options))
    {
    }

    MissionPlanner::~MissionPlanner() = default;
    MissionPlanner::MissionPlanner(MissionPlanner &&) noexcept = default;
    MissionPlanner &MissionPlanner::operator=(MissionPlanner &&) noexcept = default;

    RadiusModel MissionPlanner::radiusModel(double k) const
    {
        if (options_.radii == RadiusModel::Kind::Fixed)
            return RadiusModel::fixed(k * vehicle_.rv());
        return RadiusModel::planeDependent(vehicle_, k);
    }

    SegmentReport MissionPlanner::planSegment(const Waypoint &from, const Waypoint &to, std::size_t index) const
    {
        using Clock = std::chrono::steady_clock;
        const auto t0 = Clock::now();
        SegmentReport r = Impl::start(*this, from, to, index);
        const bool invalid = Impl::invalidWaypoint(*this, r);
        const bool joined = !invalid && (Impl::variants(*this, r) ||
                                         (options_.tryWiderTurn && options_.maxScale > 1.0 && Impl::widerTurn(*this, r)) ||
                                         (options_.tryPlanner && Impl::planner(*this, r)));
        if (!joined)
        {
            r.method = SegmentMethod::Failed;
            if (!invalid)
                r.failure.kind = SegmentFailure::Kind::NoPath;
        }
        r.timeMs = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        return r;
    }

    MissionReport MissionPlanner::plan(const std::vector<Waypoint> &waypoints) const
    {
        if (waypoints.size() < 2)
            throw std::invalid_argument("MissionPlanner::plan: a mission needs at least two waypoints, got " +
                                        std::to_string(waypoints.size()));
        using Clock = std::chrono::steady_clock;
        const auto t0 = Clock::now();
        MissionReport report;
        report.vehicle = vehicle_;
        report.radii = options_.radii;
        for (std::size_t i = 0; i + 1 < waypoints.size(); ++i)
        {
            report.segments.push_back(planSegment(waypoints[i], waypoints[i + 1], i));
            if (report.segments.back().ok())
                report.totalLength += report.segments.back().length;
        }
        report.totalTimeMs = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        return report;
    }
}  // namespace csc3d
