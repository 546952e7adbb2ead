#include "csc3d/mission/MissionPlanner.h"

#include "PlannerFallback.h"
#include "SegmentPlanning.h"

#include "csc3d/core/DubinsAirplaneSolver.h"
#include "csc3d/core/Format.h"
#include "csc3d/core/Units.h"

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
        for (const FlyablePath &p : pieces)
            for (const double q : pieceRadii(p))
                r = std::min(r, q);
        return std::isfinite(r) ? r : 0.0;
    }

    double SegmentReport::maxRadius() const
    {
        double r = 0.0;
        for (const FlyablePath &p : pieces)
            for (const double q : pieceRadii(p))
                r = std::max(r, q);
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
                if (wind.isZero(0.0))
                    return pieces[i].sample(s - offset);
                // the piece's air frame starts with it (WindPath::sample() of the piece)
                const double local = std::max(0.0, std::min(s - offset, l));
                return groundPoint(pieces[i].sample(local), local, wind, airspeed);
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

    double MissionReport::flightTime() const
    {
        double time = 0.0;
        for (const SegmentReport &s : segments)
            time += s.ok() ? s.time() : 0.0;
        return time;
    }

    std::size_t MissionReport::unflyable() const
    {
        return static_cast<std::size_t>(std::count_if(segments.begin(), segments.end(), [](const SegmentReport &s) {
            return s.ok() && !s.flyability.flyable();
        }));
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

    namespace
    {
        /** \e world with every obstacle \e c wider and taller, the floor \e c higher and the
            bounds \e c closer: what a path that keeps a clearance of \e c must clear. The
            obstacles keep their order (and so their indices). */
        World grownBy(const World &world, double c)
        {
            World g;
            if (world.hasBounds())
            {
                const Eigen::Vector3d lo = world.boundsMin() + Eigen::Vector3d::Constant(c);
                const Eigen::Vector3d hi = world.boundsMax() - Eigen::Vector3d::Constant(c);
                if (!(lo.array() < hi.array()).all())
                    throw std::invalid_argument("MissionPlanner: trackingClearance " + significantText(c, 4) +
                                                " m leaves no room inside the world bounds");
                g.setBounds(lo, hi);
            }
            g.setMinAltitude(world.floor() + c);
            for (const Obstacle &o : world.obstacles())
                g.addCylinder(o.name, o.centre, o.radius + c, o.height + c);
            return g;
        }

        /** \e options with the mission's wind and directions where they are unset. */
        MissionPlannerOptions withMissionWind(const Mission &mission, MissionPlannerOptions options)
        {
            if (!options.wind)
                options.wind = mission.wind;
            if (!options.directions)
                options.directions = mission.directions;
            return options;
        }
    }  // namespace

    MissionPlanner::MissionPlanner(const Vehicle &vehicle, World world, MissionPlannerOptions options)
      : vehicle_(vehicle), world_(std::make_shared<const World>(std::move(world))), options_(std::move(options))
    {
        const MissionPlannerOptions &o = options_;
        if (!(o.maxScale >= 1.0) || !std::isfinite(o.maxScale))
            throw std::invalid_argument("MissionPlanner: maxScale must be finite and at least 1, got " +
                                        significantText(o.maxScale, 4));
        if (!(o.scaleStep > 0.0) || !std::isfinite(o.scaleStep))
            throw std::invalid_argument("MissionPlanner: scaleStep must be positive, got " + significantText(o.scaleStep, 4));
        if (!(o.scaleTolerance > 0.0) || !std::isfinite(o.scaleTolerance))
            throw std::invalid_argument("MissionPlanner: scaleTolerance must be positive, got " +
                                        significantText(o.scaleTolerance, 4));
        if (!(o.plannerTimeLimit > 0.0) || !std::isfinite(o.plannerTimeLimit))
            throw std::invalid_argument("MissionPlanner: plannerTimeLimit must be positive, got " +
                                        significantText(o.plannerTimeLimit, 4));
        if (o.plannerSolutions < 1)
            throw std::invalid_argument("MissionPlanner: plannerSolutions must be at least 1");
        if (!(o.plannerMaxPitch > 0.0 && o.plannerMaxPitch <= halfPi))
            throw std::invalid_argument("MissionPlanner: plannerMaxPitch must lie in (0, pi/2]");
        if (!(o.maxPitch > 0.0 && o.maxPitch <= halfPi))
            throw std::invalid_argument("MissionPlanner: maxPitch must lie in (0, pi/2]");
        wind_ = o.wind.value_or(Eigen::Vector3d::Zero());
        directions_ = o.directions.value_or(DirectionKind::GroundCourse);
        checkWind(wind_, vehicle_.airspeed(), "MissionPlanner");
        if (!(o.trackingClearance >= 0.0) || !std::isfinite(o.trackingClearance))
            throw std::invalid_argument("MissionPlanner: trackingClearance must be finite and >= 0, got " +
                                        significantText(o.trackingClearance, 4));
        if (!(o.loadMargin >= 0.0) || !(vehicle_.loadFactor() - o.loadMargin > 1.0))
            throw std::invalid_argument("MissionPlanner: loadMargin must be >= 0 and leave a load factor above 1, got " +
                                        significantText(o.loadMargin, 4) + " of eta " +
                                        significantText(vehicle_.loadFactor(), 5));
        planningVehicle_ = o.loadMargin > 0.0
                               ? Vehicle(vehicle_.airspeed(), vehicle_.loadFactor() - o.loadMargin, vehicle_.gravity())
                               : vehicle_;
        planningWorld_ = o.trackingClearance > 0.0 ? std::make_shared<const World>(grownBy(*world_, o.trackingClearance))
                                                   : world_;
        if (!(o.refineStepRv >= 0.0) || !std::isfinite(o.refineStepRv))
            throw std::invalid_argument("MissionPlanner: refineStepRv must be finite and >= 0");
        if (!(o.plannerMarginRv > 0.0) || !std::isfinite(o.plannerMarginRv))
            throw std::invalid_argument("MissionPlanner: plannerMarginRv must be positive");
        if (o.radii == RadiusModel::Kind::Given)
            throw std::invalid_argument("MissionPlanner: radii must be plane-dependent or fixed");
        if (std::find(allPathFamilies.begin(), allPathFamilies.end(), o.family) == allPathFamilies.end())
            throw std::invalid_argument("MissionPlanner: unknown path family " +
                                        std::to_string(static_cast<int>(o.family)));
        if (o.family != PathFamily::CSC)
        {
            if (o.radii != RadiusModel::Kind::PlaneDependent)
                throw std::invalid_argument(std::string("MissionPlanner: the ") + pathFamilyName(o.family) +
                                            " family needs plane-dependent radii (the Dubins-airplane path is "
                                            "the vehicle's own), not fixed ones");
            if (!(pitchBound() < halfPi))
                throw std::invalid_argument(std::string("MissionPlanner: the ") + pathFamilyName(o.family) +
                                            " family needs a pitch bound below pi/2: maxPitch or plannerMaxPitch");
        }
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
      : MissionPlanner(mission.vehicle, mission.world, withMissionWind(mission, std::move(options)))
    {
    }

    MissionPlanner::~MissionPlanner() = default;
    MissionPlanner::MissionPlanner(MissionPlanner &&) noexcept = default;
    MissionPlanner &MissionPlanner::operator=(MissionPlanner &&) noexcept = default;

    RadiusModel MissionPlanner::radiusModel(double k) const
    {
        const RadiusModel base = options_.radii == RadiusModel::Kind::Fixed ? RadiusModel::fixed(planningVehicle_.rv())
                                                                            : RadiusModel::planeDependent(planningVehicle_);
        return base.scaled(k);
    }

    double MissionPlanner::pitchBound() const
    {
        if (options_.family == PathFamily::CSC || options_.maxPitch < halfPi)
            return options_.maxPitch;
        return options_.plannerMaxPitch;
    }

    SegmentReport MissionPlanner::planSegment(const Waypoint &from, const Waypoint &to, std::size_t index) const
    {
        using Clock = std::chrono::steady_clock;
        const auto t0 = Clock::now();
        SegmentPlanning planning(*this, from, to, index);
        const bool invalid = planning.invalidWaypoint();
        const bool joined = !invalid && (planning.variants() ||
                                         (options_.tryWiderTurn && options_.maxScale > 1.0 && planning.widerTurn()) ||
                                         (options_.tryPlanner && planning.planner()));
        SegmentReport &r = planning.report();
        if (!joined)
        {
            r.method = SegmentMethod::Failed;
            if (!invalid)
                r.failure.kind = SegmentFailure::Kind::NoPath;
        }
        r.timeMs = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        // The check is the report's, not the planning's: outside the time of the segment.
        if (joined)
        {
            FlyabilityOptions fo;
            fo.maxPitch = pitchBound();
            fo.wind = wind_;
            r.flyability = checkChainFlyability(vehicle_, r.pieces, fo);
        }
        return std::move(r);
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
        report.wind = wind_;
        report.directions = directions_;
        report.trackingClearance = options_.trackingClearance;
        report.planningLoadFactor = planningVehicle_.loadFactor();
        report.radii = options_.radii;
        report.family = options_.family;
        report.maxPitch = pitchBound();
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
