// Internal to MissionPlanner.cpp, which includes it once: the planning of one segment, its
// fallback stages (other variants, a wider turn, the planner), in still air or in wind
// (docs/mission.md, docs/wind.md section 7). Its helpers keep internal linkage.
#ifndef CSC3D_SRC_MISSION_SEGMENT_PLANNING_H
#define CSC3D_SRC_MISSION_SEGMENT_PLANNING_H

#include "PlannerFallback.h"

#include "csc3d/core/DubinsAirplaneSolver.h"
#include "csc3d/core/Units.h"
#include "csc3d/core/Wind.h"
#include "csc3d/mission/MissionPlanner.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace csc3d
{
    namespace
    {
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

        /** The problem a path check reports: none when valid, else what is hit and where. */
        PathProblem hitProblem(const PathCheckResult &r)
        {
            PathProblem p;
            if (!r.valid)
            {
                p.kind = PathProblem::Kind::Hits;
                p.hit = r.hit;
                p.obstacle = r.obstacle;
                p.at = r.firstInvalidLength;
            }
            return p;
        }

        /** The segment joined by \e pieces with \e method: its length, pitch and variant. */
        void finish(SegmentReport &r, SegmentMethod method,
                           std::vector<FlyablePath> pieces)
        {
            r.method = method;
            r.pieces = std::move(pieces);
            r.length = 0.0;
            r.maxPitch = 0.0;
            for (const FlyablePath &p : r.pieces)
            {
                r.length += p.length();
                r.maxPitch = std::max(r.maxPitch, maxAbsPitch(p));
            }
            if (!r.pieces.empty() && r.pieces.front().family == PathFamily::CSC)
                r.variant = r.pieces.front().csc.variant;
        }

        /** What a remark names about the path \e p: its family, variant or Dubins-airplane path. */
        SegmentFlag pathFlag(SegmentFlag::Kind kind, const FlyablePath &p, const PathProblem &why)
        {
            SegmentFlag f = flag(kind, p.csc.variant, why);
            f.family = p.family;
            if (p.family == PathFamily::DubinsAirplane)
            {
                f.variant = CSCVariant::ShortShort;
                f.airplaneWord = p.dubinsAirplane.flownWord();
            }
            return f;
        }

        /** An attempt of \e stage at the path \e p that was not taken for \e why. */
        Attempt pathAttempt(FallbackStage stage, const FlyablePath &p, const PathProblem &why)
        {
            Attempt a;
            a.stage = stage;
            a.family = p.family;
            a.problem = why;
            if (p.family == PathFamily::DubinsAirplane)
                a.airplaneWord = p.dubinsAirplane.flownWord();
            if (stage == FallbackStage::Variant)
            {
                if (p.family == PathFamily::CSC)
                    a.variant = p.csc.variant;
                a.length = p.ok() ? p.length() : 0.0;
            }
            return a;
        }
    }  // namespace

    /** The planning of one segment by MissionPlanner::planSegment(): the fallback stages, each
        adding what it tried to the report and returning true when it joined the segment. Every
        stage works on FlyablePath candidates of the mission's family. */
    class MissionPlanner::SegmentPlanning
    {
    public:
        /** The segment from \e from to \e to with nothing tried yet. */
        SegmentPlanning(const MissionPlanner &mp, const Waypoint &from, const Waypoint &to, std::size_t index)
          : mp_(mp)
        {
            r_.index = index;
            r_.from = from.name;
            r_.to = to.name;
            r_.start = from.configuration;
            r_.goal = to.configuration;
            r_.family = mp_.options_.family;
            r_.world = mp_.world_;
            r_.wind = mp_.wind_;
            r_.airspeed = mp_.planningVehicle_.airspeed();
            r_.separation = (r_.goal.position - r_.start.position).norm();
            r_.closerThan4rv = !(r_.separation > 4.0 * mp_.planningVehicle_.rv());
            if (r_.closerThan4rv)
                r_.flags.push_back(flag(SegmentFlag::Kind::CloserThan4rv));
        }

        /** The report: what each stage tried, and the path of the one that joined. */
        SegmentReport &report() { return r_; }

        /** Why \e path is not acceptable (none when it is): not ok, too steep, or what it hits. */
        PathProblem problem(const FlyablePath &path) const
        {
            PathProblem p;
            if (!path.ok())
            {
                if (path.family == PathFamily::DubinsAirplane)
                {
                    p.kind = PathProblem::Kind::AirplaneUnsolved;
                    p.airplaneStatus = path.dubinsAirplane.status;
                }
                else
                {
                    p.kind = PathProblem::Kind::Unsolved;
                    p.status = path.csc.status;
                }
                return p;
            }
            if (!withinPitch(path, mp_.pitchLimits()))
            {
                p.kind = PathProblem::Kind::TooSteep;
                p.pitch = maxAbsPitch(path);
                return p;
            }
            return hitProblem(mp_.planningWorld_->checkPath(path));
        }

        /** True when the segment is planned in wind. */
        bool windy() const { return !mp_.wind_.isZero(0.0); }

        /** problem() of a candidate in wind: no flight time meets the goal, or the air path's
            problem with the ground path checked against the world. In calm air, problem(). */
        PathProblem problem(const WindPath &path) const
        {
            if (!windy())
                return problem(path.air);
            PathProblem p;
            if (path.status == WindStatus::NoTimeRoot)
            {
                p.kind = PathProblem::Kind::NoTimeInWind;
                return p;
            }
            if (!path.air.ok() || !withinPitch(path.air, mp_.pitchLimits()))
                return problem(path.air);
            return hitProblem(mp_.planningWorld_->checkPath(path));
        }

        /** A candidate as a path in the segment's wind (calm or not): solved when \e path is ok. */
        WindPath inWind(const FlyablePath &path) const
        {
            WindPath w;
            w.air = path;
            w.wind = mp_.wind_;
            w.airspeed = mp_.planningVehicle_.airspeed();
            w.status = path.ok() ? WindStatus::Solved : WindStatus::AirPathUnsolved;
            return w;
        }

        /** The options of the wind solver: the mission's directions, pitch bound and CSC solver
            options, as in still air. */
        WindOptions windOptions() const
        {
            WindOptions o;
            o.directions = mp_.directions_;
            o.flyable.maxPitch = mp_.pitchBound();
            o.flyable.solver = mp_.options_.solver;
            return o;
        }

        /** Waypoints that are themselves invalid cannot be joined at all: true (and the
            failure) when one is. */
        bool invalidWaypoint()
        {
            for (const bool goal : {false, true})
            {
                const Hit hit = mp_.world_->collidingWith((goal ? r_.goal : r_.start).position);
                if (hit)
                {
                    r_.failure = {SegmentFailure::Kind::InvalidWaypoint, goal, hit};
                    return true;
                }
            }
            return false;
        }

        /** The Dubins-airplane path of the vehicle with its radii scaled by \e k, within the
            mission's pitch bound. */
        FlyablePath airplanePath(double k) const
        {
            return solveDubinsAirplane(RadiusModel::planeDependent(mp_.planningVehicle_, k).turningVehicle(), r_.start,
                                       r_.goal, mp_.pitchLimits());
        }

        /** 1. The paths at the vehicle's radii, in order of length: the four CSC variants, the
            Dubins-airplane path, or both (PathFamily::ShortestFlyable). */
        bool variants()
        {
            const PathFamily family = mp_.options_.family;
            std::vector<WindPath> candidates;
            if (windy())
                candidates = windCandidates(mp_.planningVehicle_, mp_.radiusModel(1.0), r_.start, r_.goal, family, mp_.wind_,
                                            windOptions());
            else
            {
                if (family != PathFamily::DubinsAirplane)
                {
                    const CSCSolver solver(mp_.radiusModel(1.0), mp_.options_.solver);
                    for (const CSCPath &p : solver.solve(r_.start, r_.goal).variants)
                        candidates.push_back(inWind(p));
                }
                if (family != PathFamily::CSC)
                    candidates.push_back(inWind(airplanePath(1.0)));
            }
            std::vector<std::size_t> order(candidates.size());
            for (std::size_t i = 0; i < order.size(); ++i)
                order[i] = i;
            std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) {
                const bool oi = candidates[i].ok(), oj = candidates[j].ok();
                if (oi != oj)
                    return oi;
                return oi && candidates[i].air.length() < candidates[j].air.length();
            });
            // The shortest is the first in order when it is ok (the strict argmin of the lengths).
            const bool anyOk = !order.empty() && candidates[order.front()].ok();
            PathProblem shortestProblem;
            PathProblem unsolvedAirplane;
            for (std::size_t n = 0; n < order.size(); ++n)
            {
                const WindPath &p = candidates[order[n]];
                const bool isShortest = anyOk && n == 0;
                if (!p.ok())
                {
                    const PathProblem why = problem(p);
                    if (p.air.family == PathFamily::DubinsAirplane)
                        unsolvedAirplane = why;
                    r_.attempts.push_back(pathAttempt(FallbackStage::Variant, p.air, why));
                    continue;
                }
                if (!isShortest && !mp_.options_.tryOtherVariants)
                    continue;
                const PathProblem why = problem(p);
                if (!why)
                {
                    finish(r_, SegmentMethod::Variant, {p.air});
                    r_.shortestVariant = isShortest;
                    if (!isShortest)
                        r_.flags.push_back(
                            pathFlag(SegmentFlag::Kind::ShortestRejected, candidates[order.front()].air, shortestProblem));
                    return true;
                }
                if (isShortest)
                    shortestProblem = why;
                r_.attempts.push_back(pathAttempt(FallbackStage::Variant, p.air, why));
            }
            if (anyOk)
                r_.flags.push_back(
                    pathFlag(SegmentFlag::Kind::ShortestRejected, candidates[order.front()].air, shortestProblem));
            else
            {
                SegmentFlag f = flag(SegmentFlag::Kind::NoVariantAtUnitScale, CSCVariant::ShortShort, unsolvedAirplane);
                f.family = family;
                r_.flags.push_back(f);
            }
            return false;
        }

        /** The candidates of the family at turn-radius scale \e k, shortest first: the
            shortest CSC variant (whatever its pitch, as in the paper), the Dubins-airplane path
            of RadiusModel::planeDependent(vehicle, k).turningVehicle(), or (PathFamily::ShortestFlyable) the shortest CSC
            variant within the pitch bound and the Dubins-airplane path in order of length. The
            CSC family's path comes from \e scaled, the segment's pair at every k. */
        std::vector<WindPath> candidatesAt(double k, ScaledPairSolver &scaled) const
        {
            const MissionPlannerOptions &o = mp_.options_;
            if (windy())
                return candidatesInWindAt(k);
            if (o.family == PathFamily::CSC)
                return {inWind(scaled.solveShortest(k))};
            const CSCSolver solver(mp_.radiusModel(k), o.solver);
            const FlyablePath airplane = airplanePath(k);
            if (o.family == PathFamily::DubinsAirplane)
                return {inWind(airplane)};
            const PitchLimits limits = mp_.pitchLimits();
            const FlyablePath csc(
                solver.solveShortest(r_.start, r_.goal, [limits](const CSCPath &p) { return withinPitch(p, limits); }));
            if (&shorterFlyable(csc, airplane) == &airplane)
                return {inWind(airplane), inWind(csc)};
            return {inWind(csc), inWind(airplane)};
        }

        /** candidatesAt() in wind: the least-time paths at scale \e k, the fastest first (the
            CSC family's whatever its pitch, as in still air). */
        std::vector<WindPath> candidatesInWindAt(double k) const
        {
            const PathFamily family = mp_.options_.family;
            WindOptions wo = windOptions();
            wo.radiusScale = k;
            auto fastest = [&](PathFamily f, double maxPitch) {
                WindOptions o = wo;
                o.flyable.maxPitch = maxPitch;
                return solveFlyableInWind(mp_.planningVehicle_, mp_.radiusModel(k), r_.start, r_.goal, f, mp_.wind_, o);
            };
            if (family != PathFamily::ShortestFlyable)
                return {fastest(family, family == PathFamily::CSC ? halfPi : mp_.pitchBound())};
            WindPath csc = fastest(PathFamily::CSC, mp_.pitchBound()), airplane = fastest(PathFamily::DubinsAirplane, mp_.pitchBound());
            if (&fasterInWind(csc, airplane) == &airplane)
                return {airplane, csc};
            return {csc, airplane};
        }

        /** problem(), or a hit of obstacle \e hint when the path hits it (checked alone, without
            the broad phase): a path that hits it does not clear, whatever it hits first. For the
            wider turn's scan and bisection, whose neighbouring paths mostly hit the same
            building; the hit reported is then that one, not necessarily the first. */
        PathProblem problemHinted(const WindPath &candidate, int hint) const
        {
            if (windy())
                return problem(candidate);
            const FlyablePath &path = candidate.air;
            if (hint >= 0 && path.ok() && withinPitch(path, mp_.pitchLimits()))
            {
                const PathProblem p = hitProblem(mp_.planningWorld_->checkPathAgainst(path, hint));
                if (p)
                    return p;
            }
            return problem(path);
        }

        /** The first of \e candidates that clears (true), or false and \e why of the first.
            With \e hint (an obstacle index, -1 for none) each candidate is first checked
            against that obstacle alone (problemHinted()): the answer is the same, and \e why
            may name that obstacle rather than the first hit. */
        bool firstClear(const std::vector<WindPath> &candidates, FlyablePath &path, PathProblem &why,
                        int hint = -1) const
        {
            for (std::size_t i = 0; i < candidates.size(); ++i)
            {
                const PathProblem p = problemHinted(candidates[i], hint);
                if (!p)
                {
                    path = candidates[i].air;
                    return true;
                }
                if (i == 0)
                    why = p;
            }
            return false;
        }

        /** 2. A wider turn: the smallest k whose shortest path (of the family) clears. */
        bool widerTurn()
        {
            const MissionPlannerOptions &o = mp_.options_;
            double lo = 1.0, hi = 1.0;
            PathProblem lastProblem;
            FlyablePath best;
            // the obstacle the last path hit: the next is checked against it first. Not at the
            // scan's last step, whose problem is reported and must be the first hit.
            int hint = -1;
            auto hintFrom = [&hint](const PathProblem &p) {
                if (p.kind == PathProblem::Kind::Hits && p.hit == HitKind::Obstacle)
                    hint = p.obstacle;
            };
            if (!r_.attempts.empty())
                hintFrom(r_.attempts.front().problem);  // the shortest path at k = 1
            ScaledPairSolver scaled(CSCSolver(mp_.radiusModel(1.0), o.solver), r_.start, r_.goal);
            for (int i = 1;; ++i)
            {
                hi = std::min(o.maxScale, 1.0 + i * o.scaleStep);
                const std::vector<WindPath> candidates = candidatesAt(hi, scaled);
                if (firstClear(candidates, best, lastProblem, hi >= o.maxScale ? -1 : hint))
                    break;
                hintFrom(lastProblem);
                if (hi >= o.maxScale)
                {
                    Attempt a = pathAttempt(FallbackStage::WiderTurn, candidates.front().air, lastProblem);
                    a.scale = hi;
                    r_.attempts.push_back(a);
                    return false;
                }
                lo = hi;
            }
            while (hi - lo > o.scaleTolerance)
            {
                const double mid = 0.5 * (lo + hi);
                PathProblem why;
                if (firstClear(candidatesAt(mid, scaled), best, why, hint))
                    hi = mid;
                else
                {
                    lo = mid;
                    hintFrom(why);
                }
            }
            finish(r_, SegmentMethod::WiderTurn, {best});
            r_.scale = hi;
            r_.shortestVariant = true;
            return true;
        }

        /** 3. A sampling planner in the CSC state space, with the paths of the family. */
        bool planner()
        {
            Attempt a;
            a.stage = FallbackStage::Planner;
            a.family = mp_.options_.family;
#ifdef CSC3D_MISSION_HAS_OMPL
            const MissionPlannerOptions &o = mp_.options_;
            const mission_detail::FallbackRequest q{
                mp_.planningWorld_, mp_.radiusModel(1.0), mp_.planningVehicle_, o, mp_.pitchBound(), mp_.planningVehicle_.rv(),
                r_.start,   r_.goal,              r_.from + " -> " + r_.to, mp_.wind_, mp_.directions_};
            r_.planner = o.planner;
            mission_detail::FallbackResult f = mission_detail::runPlanner(q);
            r_.plannerStates = f.states;
            if (f.ok)
            {
                finish(r_, SegmentMethod::Planner, std::move(f.pieces));
                r_.flags.push_back(flag(SegmentFlag::Kind::Pieces, CSCVariant::ShortShort, {}, r_.pieces.size()));
                return true;
            }
            a.plannerFailure = f.failure;
            a.rejected = f.rejected;
            a.seconds = f.seconds;
#else
            a.plannerFailure = PlannerFailure::NotBuilt;
#endif
            r_.attempts.push_back(a);
            return false;
        }

    private:
        const MissionPlanner &mp_;
        SegmentReport r_;
    };
}  // namespace csc3d

#endif
