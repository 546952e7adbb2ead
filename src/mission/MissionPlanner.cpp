#include "csc3d/MissionPlanner.h"

#include "PlannerFallback.h"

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
        constexpr double kHalfPi = 1.5707963267948966;

        /** A length in metres with one decimal. */
        std::string metres(double v)
        {
            std::ostringstream o;
            o << std::fixed << std::setprecision(1) << v << " m";
            return o.str();
        }

        /** A plain number with up to \e digits significant digits. */
        std::string number(double v, int digits = 4)
        {
            std::ostringstream o;
            o << std::setprecision(digits) << v;
            return o.str();
        }

        /** Largest |z| of the unit tangent of \e arc over its angle (exact). */
        double arcMaxAbsTangentZ(const CircularArc &arc)
        {
            // tangent(phi) = cos(phi) T - sin(phi) R, so tz(phi) = T.z cos(phi) - R.z sin(phi).
            const double a = arc.startTangent.z(), b = -arc.radial.z();
            auto tz = [&](double phi) { return std::abs(a * std::cos(phi) + b * std::sin(phi)); };
            double m = std::max(tz(0.0), tz(arc.angle));
            const double critical = std::atan2(b, a);  // where |tz| is largest on the circle
            for (int k = -2; k <= 3; ++k)
            {
                const double phi = critical + k * 3.14159265358979323846;
                if (phi > 0.0 && phi < arc.angle)
                    m = std::max(m, tz(phi));
            }
            return m;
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

    const char *radiusModeName(RadiusMode mode)
    {
        return mode == RadiusMode::Fixed ? "fixed" : "plane-dependent";
    }

    double maxAbsPitch(const CSCPath &path)
    {
        double m = std::abs(path.direction.z());
        if (path.straight <= 0.0)
            m = 0.0;
        if (path.arc1.radius > 0.0)
            m = std::max(m, arcMaxAbsTangentZ(path.arc1));
        if (path.arc2.radius > 0.0)
            m = std::max(m, arcMaxAbsTangentZ(path.arc2));
        m = std::max({m, std::abs(path.start.direction.z()), std::abs(path.goal.direction.z())});
        return std::asin(std::min(1.0, m));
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

    /** The private steps of MissionPlanner::planSegment(). */
    struct MissionPlanner::Impl
    {
        /** Why \e path is not acceptable (empty when it is): not ok, too steep, or what it hits. */
        static std::string problem(const MissionPlanner &mp, const CSCPath &path)
        {
            if (!path.ok())
                return std::string("no path (") + statusName(path.status) + ")";
            if (mp.options_.maxPitch < kHalfPi && maxAbsPitch(path) > mp.options_.maxPitch + 1e-12)
                return "climbs or dives at " + number(maxAbsPitch(path) * 180.0 / 3.14159265358979323846, 3) +
                       " degrees, beyond the bound";
            const PathCheckResult r = mp.world_->checkPath(path);
            if (r.valid)
                return std::string();
            return "hits " + mp.world_->hitName(r.hit, r.obstacle) + " at s = " + metres(r.firstInvalidLength);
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
        if (!(o.plannerMaxPitch > 0.0 && o.plannerMaxPitch <= kHalfPi))
            throw std::invalid_argument("MissionPlanner: plannerMaxPitch must lie in (0, pi/2]");
        if (!(o.maxPitch > 0.0 && o.maxPitch <= kHalfPi))
            throw std::invalid_argument("MissionPlanner: maxPitch must lie in (0, pi/2]");
        if (!(o.refineStepRv >= 0.0) || !std::isfinite(o.refineStepRv))
            throw std::invalid_argument("MissionPlanner: refineStepRv must be finite and >= 0");
        if (!(o.plannerMarginRv > 0.0) || !std::isfinite(o.plannerMarginRv))
            throw std::invalid_argument("MissionPlanner: plannerMarginRv must be positive");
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
        if (options_.radii == RadiusMode::Fixed)
            return RadiusModel::fixed(k * vehicle_.rv());
        return RadiusModel::planeDependent(vehicle_, k);
    }

    SegmentReport MissionPlanner::planSegment(const Waypoint &from, const Waypoint &to, std::size_t index) const
    {
        using Clock = std::chrono::steady_clock;
        const auto t0 = Clock::now();
        SegmentReport r;
        r.index = index;
        r.from = from.name;
        r.to = to.name;
        r.start = from.configuration;
        r.goal = to.configuration;
        r.separation = (r.goal.position - r.start.position).norm();
        r.closerThan4rv = !(r.separation > 4.0 * vehicle_.rv());
        if (r.closerThan4rv)
            r.flags.push_back("closer than 4 rv");
        const std::string label = r.from + " -> " + r.to;
        auto done = [&]() {
            r.timeMs = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
            return r;
        };

        // Waypoints that are themselves invalid cannot be joined at all.
        for (const Waypoint *w : {&from, &to})
        {
            const Hit what = world_->collidingWith(w->configuration.position);
            if (what)
            {
                r.failure = label + ": waypoint " + w->name + " is not a valid position (" +
                            (what.kind == HitKind::Obstacle      ? "inside " + world_->hitName(what)
                             : what.kind == HitKind::Ground      ? std::string("below the ground")
                             : what.kind == HitKind::MinAltitude ? std::string("below the minimum altitude")
                                                                 : std::string("outside the bounds")) +
                            ")";
                return done();
            }
        }

        // 1. The CSC variants at the vehicle's radii, in order of length.
        const CSCSolver solver(radiusModel(1.0), options_.solver);
        const CSCSolution solution = solver.solve(r.start, r.goal);
        std::array<int, 4> order{0, 1, 2, 3};
        std::stable_sort(order.begin(), order.end(), [&](int i, int j) {
            const bool oi = solution.variants[i].ok(), oj = solution.variants[j].ok();
            if (oi != oj)
                return oi;
            return oi && solution.variants[i].length() < solution.variants[j].length();
        });
        std::string shortestProblem;
        for (std::size_t n = 0; n < order.size(); ++n)
        {
            const CSCPath &p = solution.variants[order[n]];
            const bool isShortest = order[n] == solution.shortestIndex;
            if (!p.ok())
            {
                r.attempts.push_back(std::string(variantName(p.variant)) + ": " + Impl::problem(*this, p));
                continue;
            }
            if (!isShortest && !options_.tryOtherVariants)
                continue;
            const std::string why = Impl::problem(*this, p);
            if (why.empty())
            {
                Impl::finish(r, SegmentMethod::Variant, {p});
                r.shortestVariant = isShortest;
                if (!isShortest)
                    r.flags.push_back("shortest " + std::string(variantName(solution.shortest().variant)) + " " +
                                      shortestProblem);
                return done();
            }
            if (isShortest)
                shortestProblem = why;
            r.attempts.push_back(std::string(variantName(p.variant)) + " (" + metres(p.length()) + "): " + why);
        }
        if (solution.ok())
            r.flags.push_back("shortest " + std::string(variantName(solution.shortest().variant)) + " " +
                              shortestProblem);
        else
            r.flags.push_back("no CSC variant at k = 1");
        std::string summary = solution.ok() ? "no CSC variant clears (the shortest, " +
                                                  std::string(variantName(solution.shortest().variant)) + ", " +
                                                  shortestProblem + ")"
                                            : "no CSC variant exists between them";

        // 2. A wider turn: the smallest k whose shortest variant clears.
        if (options_.tryWiderTurn && options_.maxScale > 1.0)
        {
            auto shortestAt = [&](double k) {
                const CSCSolver s(radiusModel(k), options_.solver);
                return s.solve(r.start, r.goal).shortest();
            };
            double lo = 1.0;
            std::string lastProblem;
            bool cleared = false;
            CSCPath best;
            double hi = 1.0;
            for (int i = 1; !cleared; ++i)
            {
                hi = std::min(options_.maxScale, 1.0 + i * options_.scaleStep);
                const CSCPath p = shortestAt(hi);
                lastProblem = Impl::problem(*this, p);
                if (lastProblem.empty())
                {
                    cleared = true;
                    best = p;
                    break;
                }
                if (hi >= options_.maxScale)
                    break;
                lo = hi;
            }
            if (cleared)
            {
                while (hi - lo > options_.scaleTolerance)
                {
                    const double mid = 0.5 * (lo + hi);
                    const CSCPath p = shortestAt(mid);
                    if (Impl::problem(*this, p).empty())
                    {
                        hi = mid;
                        best = p;
                    }
                    else
                        lo = mid;
                }
                Impl::finish(r, SegmentMethod::WiderTurn, {best});
                r.scale = hi;
                r.shortestVariant = true;
                return done();
            }
            const std::string attempt = "no wider turn with k up to " + number(options_.maxScale) +
                                        " clears (at k = " + number(options_.maxScale) + " the shortest variant " +
                                        lastProblem + ")";
            r.attempts.push_back(attempt);
            summary += "; " + attempt;
        }

        // 3. A sampling planner in the CSC state space.
        if (options_.tryPlanner)
        {
#ifdef CSC3D_MISSION_HAS_OMPL
            mission_detail::FallbackRequest q;
            q.world = world_;
            q.model = radiusModel(1.0);
            q.solverOptions = options_.solver;
            q.start = r.start;
            q.goal = r.goal;
            q.label = label;
            q.planner = options_.planner;
            q.timeLimit = options_.plannerTimeLimit;
            q.solutions = options_.plannerSolutions;
            q.maxPitch = std::min(options_.plannerMaxPitch, options_.maxPitch);
            q.margin = options_.plannerMarginRv * vehicle_.rv();
            q.shortcut = options_.shortcut;
            q.refineStep = options_.refineStepRv * vehicle_.rv();
            q.progress = options_.progress;
            q.quiet = options_.quietPlanner;
            r.planner = options_.planner;
            mission_detail::FallbackResult f = mission_detail::runPlanner(q);
            r.plannerStates = f.states;
            if (f.ok)
            {
                Impl::finish(r, SegmentMethod::Planner, std::move(f.pieces));
                r.flags.push_back(std::to_string(r.pieces.size()) + (r.pieces.size() == 1 ? " piece" : " pieces"));
                return done();
            }
            r.attempts.push_back("planner " + f.message);
            summary += "; " + f.message;
#else
            const std::string attempt = "the planner fallback is not available (built without OMPL)";
            r.attempts.push_back(attempt);
            summary += "; " + attempt;
#endif
        }

        r.method = SegmentMethod::Failed;
        r.failure = label + ": no collision-free path: " + summary;
        return done();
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
