// Flying a path: the guidance law and the point-mass model stepped together, with the figures.
#include "csc3d/flight/Flight.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace csc3d
{
    FlightLimits FlightOptions::limitsFor(const Vehicle &vehicle) const
    {
        FlightLimits l = limits;
        if (!explicitLimits)
            l.maxLoadFactor = vehicle.loadFactor();
        return l;
    }

    double FlightOptions::timeLimit(double length, const Vehicle &vehicle) const
    {
        const double slowest = vehicle.airspeed() - wind.norm();
        return timeFactor * length / slowest + timeMargin;
    }

    double FlightOptions::steps(double length, const Vehicle &vehicle) const
    {
        return std::ceil(timeLimit(length, vehicle) * rate);
    }

    void FlightOptions::validate(double length, const Vehicle &vehicle) const
    {
        std::ostringstream o;
        if (!std::isfinite(rate) || rate < FlightBounds::minRate || rate > FlightBounds::maxRate)
        {
            o << "rate = " << rate << " Hz: it must be from " << FlightBounds::minRate << " to "
              << FlightBounds::maxRate << " Hz";
            throw std::invalid_argument(o.str());
        }
        if (!wind.allFinite())
            throw std::invalid_argument("wind: a component is not finite");
        checkWind(planWind, vehicle.airspeed(), "the wind planned for");
        const double most = FlightBounds::maxWindFraction * vehicle.airspeed();
        if (!(wind.norm() <= most))
        {
            o << "wind speed = " << wind.norm() << " m/s: it must be at most " << FlightBounds::maxWindFraction
              << " times the airspeed (" << most << " m/s)";
            throw std::invalid_argument(o.str());
        }
        if (!std::isfinite(timeFactor) || timeFactor < 1.0 || !std::isfinite(timeMargin) || timeMargin < 0.0)
            throw std::invalid_argument("flight time limit: the time factor must be finite and >= 1, the margin "
                                        "finite and >= 0");
        limitsFor(vehicle).validate();
        guidance.validate();
        if (!std::isfinite(length) || length < 0.0)
            throw std::invalid_argument("flight: the path length is not a finite length");
        const double n = steps(length, vehicle);
        if (!(n <= static_cast<double>(FlightBounds::maxSteps)))
        {
            o << "rate = " << rate << " Hz: a flight of " << length << " m would take up to " << n
              << " steps, more than " << FlightBounds::maxSteps << "; the highest rate for it is "
              << std::floor(static_cast<double>(FlightBounds::maxSteps) / timeLimit(length, vehicle)) << " Hz";
            throw std::invalid_argument(o.str());
        }
    }

    const char *flightEndName(FlightEnd end)
    {
        switch (end)
        {
            case FlightEnd::Completed:
                return "completed";
            case FlightEnd::TimeLimit:
                return "time limit";
            case FlightEnd::Stopped:
                return "stopped";
        }
        return "completed";
    }

    namespace
    {
        void addStep(FlightFigures &f, const FlightSample &s, double dt)
        {
            f.time += dt;
            f.samples += 1;
            f.squaredErrorTime += s.crossTrack * s.crossTrack * dt;
            f.maxCrossTrack = std::max(f.maxCrossTrack, s.crossTrack);
            f.maxLoadFactor = std::max(f.maxLoadFactor, std::abs(s.control.loadFactor));
            f.maxDemandedLoadFactor = std::max(f.maxDemandedLoadFactor, std::abs(s.demandedLoadFactor));
            if (s.saturated)
                f.saturatedTime += dt;
            f.maxAirframeLoadFactor = std::max(f.maxAirframeLoadFactor, std::abs(s.airframe.loadFactor));
            f.maxRollRate = std::max(f.maxRollRate, std::abs(s.airframe.rollRate));
            f.maxAngleOfAttack = std::max(f.maxAngleOfAttack, s.airframe.angleOfAttack);
            f.minAirspeed = std::min(f.minAirspeed, s.airframe.airspeed);
            f.maxAirspeed = std::max(f.maxAirspeed, s.airframe.airspeed);
        }

        /** The distance from the ground position \e p to the ground image of the air path's
            point \e ref at arc length \e s (reached at s / va in wind \e wp), normal to the
            ground velocity there. */
        double groundCrossTrack(const Eigen::Vector3d &p, const PathSample &ref, double s, const Eigen::Vector3d &wp,
                                double va)
        {
            const Eigen::Vector3d g = ref.position + wp * (s / va);
            const Eigen::Vector3d course = (va * ref.tangent + wp).normalized();
            const Eigen::Vector3d offset = p - g;
            return (offset - offset.dot(course) * course).norm();
        }

        void finish(FlightFigures &f)
        {
            f.rmsCrossTrack = f.time > 0.0 ? std::sqrt(f.squaredErrorTime / f.time) : 0.0;
            if (f.samples == 0)
                f.minAirspeed = 0.0;
        }
    }  // namespace

    FlightReport flyPath(const ReferencePath &path, const Vehicle &vehicle, const FlightOptions &options,
                         const World *world)
    {
        if (path.empty())
            throw std::invalid_argument("flyPath: the path is empty");
        options.validate(path.length(), vehicle);
        PointMassAircraft aircraft(PointMassModel(vehicle, options.limitsFor(vehicle)));
        return flyPath(path, vehicle, options, world, aircraft);
    }

    FlightReport flyPath(const ReferencePath &path, const Vehicle &vehicle, const FlightOptions &options,
                         const World *world, AircraftModel &aircraft)
    {
        if (path.empty())
            throw std::invalid_argument("flyPath: the path is empty");
        options.validate(path.length(), vehicle);
        FlightReport report;
        report.vehicle = vehicle;
        report.options = options;
        report.limits = options.limitsFor(vehicle);
        report.pathLength = path.length();
        const PointMassModel model(vehicle, report.limits);
        const PathFollower follower(model, options.guidance);
        const Eigen::Vector3d &w = options.wind, &wp = options.planWind;
        // the path is followed in the air frame that moves with the wind planned for, where the
        // aircraft meets only the wind the plan did not know; in still air that is the ground
        const bool airFrame = !wp.isZero(0.0);
        const Eigen::Vector3d unknown = airFrame ? Eigen::Vector3d(w - wp) : w;
        const double va = vehicle.airspeed(), dt = 1.0 / options.rate, L = path.length();
        const double tMax = options.timeLimit(L, vehicle);

        // Start on the path, the ground track along its tangent: d = (beta T - w) / va, |d| = 1.
        const PathSample first = path.at(0.0);
        const double tw = first.tangent.dot(unknown);
        const double beta = tw + std::sqrt(std::max(tw * tw - unknown.squaredNorm() + va * va, 0.0));
        const Eigen::Vector3d d = (beta * first.tangent - unknown).normalized();
        FlightState state;
        state.position = first.position;
        state.heading = std::atan2(d.y(), d.x());
        const PitchLimits pitch = vehicle.pitchLimits(report.limits.maxPitch);
        state.pitch = std::clamp(std::asin(std::clamp(d.z(), -1.0, 1.0)), -pitch.descent, pitch.climb);
        aircraft.start(state, w);

        report.segments.resize(path.segmentAt(L) + 1);
        for (std::size_t i = 0; i < report.segments.size(); ++i)
            report.segments[i].index = i;
        report.samples.reserve(static_cast<std::size_t>(std::min(options.steps(L, vehicle), 1e6)) + 1);

        // the arc length flown while the bank rolls into a turn (PathFollower::anticipationTime())
        const double lead = va * follower.anticipationTime();
        double s = 0.0, t = 0.0;
        double bank = std::numeric_limits<double>::quiet_NaN();  // the first step banks as asked
        while (true)
        {
            state = aircraft.state();
            const double speed = (va * state.direction() + unknown).norm();
            FlightState followed = state;  // in the frame the path is followed in
            if (airFrame)
                followed.position = state.position - wp * t;
            s = path.nearest(followed.position, s - speed * dt - 1.0, s + 2.0 * speed * dt + 1.0);
            PathSample ref = path.at(s);
            if (lead > 0.0)
                ref.curvature = path.meanCurvature(s - 0.5 * lead, s + 0.5 * lead);
            FlightSample sample;
            sample.time = t;
            sample.state = state;
            sample.s = s;
            const Eigen::Vector3d offset = followed.position - ref.position;
            sample.crossTrack = airFrame ? groundCrossTrack(state.position, ref, s, wp, va)
                                         : (offset - offset.dot(ref.tangent) * ref.tangent).norm();  // normal to the path
            sample.segment = path.segmentAt(s);
            const bool done = s >= L - 1e-9 && offset.dot(ref.tangent) >= 0.0;
            const GuidanceCommand command = follower.command(followed, unknown, ref, bank, dt);
            bank = command.control.bank;
            sample.control = command.control;
            sample.demandedLoadFactor = command.demandedLoadFactor;
            sample.saturated = command.saturated;
            sample.airframe = aircraft.airframe();
            report.samples.push_back(sample);
            if (done)
            {
                report.end = FlightEnd::Completed;
                break;
            }
            if (t >= tMax)
            {
                report.end = FlightEnd::TimeLimit;
                break;
            }
            aircraft.step(command.control, dt);
            const FlightState next = aircraft.state();
            FlightFigures &figures = report.segments[sample.segment];
            addStep(figures, sample, dt);
            addStep(report.total, sample, dt);
            report.chordDeviation = std::max(report.chordDeviation, aircraft.lastAcceleration() * dt * dt / 8.0);
            if (world)
            {
                const double c0 = world->clearance(state.position);
                figures.minClearance = std::min(figures.minClearance, c0);
                report.total.minClearance = std::min(report.total.minClearance, c0);
                const PathCheckResult c = world->checkSegment(state.position, next.position);
                if (!c.valid)
                {
                    for (FlightFigures *f : {&figures, &report.total})
                        if (f->clear)
                        {
                            f->clear = false;
                            f->hit.kind = c.hit;
                            f->hit.obstacle = c.obstacle;
                            f->hitTime = t;
                        }
                }
            }
            t += dt;
            if (aircraft.stopped())
            {
                report.end = FlightEnd::Stopped;
                break;
            }
        }
        for (FlightFigures &f : report.segments)
            finish(f);
        finish(report.total);
        return report;
    }

    ReferencePath missionPath(const MissionReport &report)
    {
        if (!report.ok())
            throw std::invalid_argument("missionPath: the mission has segments that were not planned");
        ReferencePath path;
        double before = 0.0;  // the flight time before the piece
        for (std::size_t i = 0; i < report.segments.size(); ++i)
        {
            const SegmentReport &segment = report.segments[i];
            for (const FlyablePath &piece : segment.pieces)
                if (piece.family != PathFamily::CSC)
                    throw std::invalid_argument("missionPath: segment " + std::to_string(i + 1) + " (" + segment.from +
                                                " -> " + segment.to + ") has a " + pathFamilyName(piece.family) +
                                                " piece; the flight layer follows CSC pieces only (arcs and lines): "
                                                "plan the mission with the csc family to fly it");
                else
                {
                    // each piece's air path starts where the piece starts on the ground
                    path.append(piece.csc, i, -segment.wind * before);
                    if (segment.airspeed > 0.0)
                        before += piece.length() / segment.airspeed;
                }
        }
        return path;
    }

    bool shortestPathsBetween(const std::vector<Configuration> &waypoints, const RadiusModel &model, ReferencePath &out)
    {
        out = ReferencePath();
        const CSCSolver solver(model);
        for (std::size_t i = 0; i + 1 < waypoints.size(); ++i)
        {
            const CSCSolution all = solver.solve(waypoints[i], waypoints[i + 1]);
            if (!all.ok())
                return false;
            out.append(all.shortest(), i);
        }
        return !out.empty();
    }

    FlightReport flyMission(const MissionReport &report, const World &world, const FlightOptions &options)
    {
        FlightOptions o = options;
        o.planWind = report.wind;
        return flyPath(missionPath(report), report.vehicle, o, &world);
    }

    FlightReport flyMission(const MissionReport &report, const World &world, const FlightOptions &options,
                            AircraftModel &aircraft)
    {
        FlightOptions o = options;
        o.planWind = report.wind;
        return flyPath(missionPath(report), report.vehicle, o, &world, aircraft);
    }
}  // namespace csc3d
