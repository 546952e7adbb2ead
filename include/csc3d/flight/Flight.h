#ifndef CSC3D_FLIGHT_FLIGHT_H
#define CSC3D_FLIGHT_FLIGHT_H

/** \file
    \brief Flying a path or a planned mission with the point-mass model and the guidance law
    (docs/fly.md section 3): the flown trajectory, and per segment and in total the cross-track
    error, the load factor used, the time spent saturated and whether the aircraft stayed clear
    of the world. Part of csc3d::flight. */

#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/Configuration.h"
#include "csc3d/core/PathCheck.h"
#include "csc3d/core/RadiusModel.h"
#include "csc3d/flight/Aircraft.h"
#include "csc3d/flight/Guidance.h"
#include "csc3d/flight/PointMass.h"
#include "csc3d/mission/MissionPlanner.h"
#include "csc3d/world/World.h"

#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <vector>

namespace csc3d
{
    /** \brief The bounds of a flight, checked before it is flown (docs/guarantees.md lists
        them). */
    struct FlightBounds
    {
        /** \brief The lowest integration rate, Hz. */
        static constexpr double minRate = 1.0;
        /** \brief The highest integration rate, Hz. */
        static constexpr double maxRate = 1000.0;
        /** \brief The most integration steps of one flight (its time limit times its rate):
            each step keeps one FlightSample (about 120 bytes), so a flight takes at most about
            120 MB. */
        static constexpr std::size_t maxSteps = 1000000;
        /** \brief The strongest wind, as a fraction of the airspeed: beyond it the aircraft
            cannot hold a ground track against it in every direction. */
        static constexpr double maxWindFraction = 0.8;
    };

    /** \brief The margins a plan that is to be flown keeps by default ("csc3d fly", demo 10;
        docs/wind.md section 7 measures them): room for the tracking error and authority for
        the guidance, which a path planned at the load limit leaves none of. */
    struct FlightPlanMargins
    {
        /** \brief The tracking clearance kept beyond every safety margin, metres
            (MissionPlannerOptions::trackingClearance): above the largest tracking error of the
            shipped missions flown in the wind planned for, up to 0.6 of the airspeed. */
        static constexpr double clearance = 1.0;
        /** \brief The planning load factor is eta less this (MissionPlannerOptions::loadMargin):
            with the default roll-rate limit, the least margin with which every shipped mission
            flown in its wind stays within 1 m of its plan. */
        static constexpr double loadMargin = 0.03;
    };

    /** \brief Settings of a flight. */
    struct FlightOptions
    {
        /** \brief Integration (and guidance) rate, Hz: the RK4 step is 1 / rate and the
            command is held over each step. Within [FlightBounds::minRate, FlightBounds::maxRate]. */
        double rate{50.0};
        /** \brief Constant wind, m/s (its norm below FlightBounds::maxWindFraction times the
            airspeed). */
        Eigen::Vector3d wind{Eigen::Vector3d::Zero()};
        /** \brief The wind the path was planned for, m/s (docs/wind.md; below the airspeed).
            When not zero, the path is an air-relative path in the air frame that coincides with
            the ground at the start and moves with this wind: the guidance follows it in that
            frame, where the aircraft meets only the wind it was not planned for (wind minus
            planWind), and the cross-track error is measured on the ground against the path's
            ground image at the same arc length (the point the plan is at then). */
        Eigen::Vector3d planWind{Eigen::Vector3d::Zero()};
        /** \brief The limits (the load factor limit is the vehicle's eta unless set otherwise
            with explicitLimits). */
        FlightLimits limits{};
        /** \brief Use limits as given; when false (the default) the load factor limit is
            replaced by the vehicle's eta. */
        bool explicitLimits{false};
        /** \brief The guidance law. */
        GuidanceOptions guidance{};
        /** \brief The flight stops, unfinished, after timeFactor times the planned length over
            the slowest ground speed (airspeed minus wind speed), plus timeMargin seconds. */
        double timeFactor{2.0};
        /** \brief See timeFactor, seconds. */
        double timeMargin{60.0};

        /** \brief The limits flown with for \e vehicle (see explicitLimits). */
        FlightLimits limitsFor(const Vehicle &vehicle) const;
        /** \brief The time limit of a flight over \e length metres of path, seconds. */
        double timeLimit(double length, const Vehicle &vehicle) const;
        /** \brief The number of steps of that time limit at the rate. */
        double steps(double length, const Vehicle &vehicle) const;
        /** \brief Checks the options for a flight over \e length metres with \e vehicle.
            \throws std::invalid_argument naming the value: a rate outside its bounds or not
            finite, a wind not finite or too strong, a time factor below 1 or margin below 0,
            more than FlightBounds::maxSteps steps, invalid limits or guidance options. */
        void validate(double length, const Vehicle &vehicle) const;
    };

    /** \brief One instant of a flight (one per integration step, and the start). */
    struct FlightSample
    {
        /** \brief Time, seconds. */
        double time{0.0};
        /** \brief The state. */
        FlightState state;
        /** \brief The control flown from this instant to the next (within the limits). */
        FlightControl control;
        /** \brief The load factor the guidance asked for (before saturation). */
        double demandedLoadFactor{1.0};
        /** \brief True when the command was saturated. */
        bool saturated{false};
        /** \brief Arc length of the nearest point of the path. */
        double s{0.0};
        /** \brief The cross-track error, metres: the distance to that point normal to the
            path's tangent there (the whole distance inside the path; past its end, the
            along-track overshoot is left out). */
        double crossTrack{0.0};
        /** \brief Index of the mission segment of that point. */
        std::size_t segment{0};
        /** \brief What the airframe flies at this instant (AircraftModel::airframe()). */
        AirframeState airframe;
    };

    /** \brief The figures of one segment of a flight, or of all of it. */
    struct FlightFigures
    {
        /** \brief Index of the segment (0-based; meaningless for the total). */
        std::size_t index{0};
        /** \brief Time flown, seconds. */
        double time{0.0};
        /** \brief Largest cross-track error, metres. */
        double maxCrossTrack{0.0};
        /** \brief Root mean square cross-track error over time, metres. */
        double rmsCrossTrack{0.0};
        /** \brief Largest |load factor| flown. */
        double maxLoadFactor{0.0};
        /** \brief Largest |load factor| the guidance asked for. */
        double maxDemandedLoadFactor{0.0};
        /** \brief Time with the command saturated, seconds. */
        double saturatedTime{0.0};
        /** \brief Largest |load factor| the airframe flew (AirframeState::loadFactor): the
            command's for the point mass, the lift's over the weight for a six-degree-of-freedom
            aircraft. */
        double maxAirframeLoadFactor{0.0};
        /** \brief Largest |roll rate| flown, radians a second (AirframeState::rollRate). */
        double maxRollRate{0.0};
        /** \brief Largest angle of attack flown, radians (0 for the point mass). */
        double maxAngleOfAttack{0.0};
        /** \brief Lowest and highest airspeed flown, m/s (the vehicle's for the point mass). */
        double minAirspeed{std::numeric_limits<double>::infinity()};
        /** \brief See minAirspeed. */
        double maxAirspeed{0.0};
        /** \brief True when every chord between consecutive states is clear of the world
            (World::checkSegment, exact on the chords). */
        bool clear{true};
        /** \brief What the first chord that is not clear hits (HitKind::None when clear). */
        Hit hit;
        /** \brief Time of that chord's start, seconds. */
        double hitTime{0.0};
        /** \brief The smallest World::clearance() of the states flown, metres (negative: the
            depth inside an obstacle as grown by its safety margin, below the floor or outside
            the bounds; +infinity without a world or in an empty one). */
        double minClearance{std::numeric_limits<double>::infinity()};
        /** \brief Number of samples (for the RMS). */
        std::size_t samples{0};
        /** \brief Sum of squared cross-track errors times their time steps (for the RMS). */
        double squaredErrorTime{0.0};
    };

    /** \brief How a flight ended. */
    enum class FlightEnd
    {
        /** \brief The aircraft passed the end of the path. */
        Completed,
        /** \brief The time limit (FlightOptions::timeFactor) was reached first. */
        TimeLimit,
        /** \brief The aircraft could fly no further (AircraftModel::stopped(): a six-degree-of-
            freedom aircraft on the ground). */
        Stopped
    };

    /** \brief "completed", "time limit" or "stopped". */
    const char *flightEndName(FlightEnd end);

    /** \brief A flight: what was flown and its figures. */
    struct FlightReport
    {
        /** \brief The vehicle. */
        Vehicle vehicle;
        /** \brief The limits flown with. */
        FlightLimits limits;
        /** \brief The options. */
        FlightOptions options;
        /** \brief Length of the path followed, metres. */
        double pathLength{0.0};
        /** \brief How it ended. */
        FlightEnd end{FlightEnd::Completed};
        /** \brief Every instant, in time order. */
        std::vector<FlightSample> samples;
        /** \brief The figures of each mission segment (index order; one for a single path). */
        std::vector<FlightFigures> segments;
        /** \brief The figures of the whole flight. */
        FlightFigures total;
        /** \brief Bound on the distance between the flown curve and the chords checked,
            metres: the largest acceleration times dt^2 / 8. */
        double chordDeviation{0.0};

        /** \brief True when the flight completed and stayed clear. */
        bool ok() const { return end == FlightEnd::Completed && total.clear; }
    };

    /** \brief Flies \e path with \e vehicle from its start (on the path, ground track along
        its tangent) until the aircraft passes its end or the time limit, checking the flown
        chords against \e world when it is not null. Segment figures are by the segment tags
        of \e path's pieces.
        \throws std::invalid_argument when the path is empty or the options are not valid
        (FlightOptions::validate). */
    FlightReport flyPath(const ReferencePath &path, const Vehicle &vehicle, const FlightOptions &options,
                         const World *world = nullptr);

    /** \brief flyPath() with \e aircraft in place of the point-mass model: it is placed at the
        start as the point mass would be and stepped at the options' rate under the guidance's
        commands (within the limits). The figures are the same; the chord bound is from
        AircraftModel::lastAcceleration().
        \throws std::invalid_argument as flyPath(); what \e aircraft throws. */
    FlightReport flyPath(const ReferencePath &path, const Vehicle &vehicle, const FlightOptions &options,
                         const World *world, AircraftModel &aircraft);

    /** \brief The pieces of every segment of \e report, tagged with their segment index; for a
        mission planned in wind, the air paths moved into the air frame of the flight's start
        (each segment's by minus the wind times the flight time before it), to fly with
        FlightOptions::planWind = report.wind.
        \throws std::invalid_argument unless report.ok(), or when a piece is not a CSC path
        (a Dubins-airplane piece: the guidance follows arcs and lines only; the message names
        the segment). */
    ReferencePath missionPath(const MissionReport &report);

    /** \brief The shortest CSC path of \e model between each consecutive pair of \e waypoints,
        tagged with the pair's index, ignoring any world: a path to fly whatever radius it was
        made with (e.g. RadiusModel::fixed(rh), tighter than most planes allow). Returns false,
        leaving \e out unspecified, when some pair has no ok variant. */
    bool shortestPathsBetween(const std::vector<Configuration> &waypoints, const RadiusModel &model, ReferencePath &out);

    /** \brief Flies the planned mission \e report in \e world (flyPath of missionPath(), with
        FlightOptions::planWind the wind the mission was planned for, MissionReport::wind).
        \throws std::invalid_argument unless report.ok(), as missionPath() for a piece that is
        not a CSC path, or as flyPath. */
    FlightReport flyMission(const MissionReport &report, const World &world, const FlightOptions &options);

    /** \brief flyMission() with \e aircraft in place of the point-mass model (flyPath() with an
        AircraftModel). */
    FlightReport flyMission(const MissionReport &report, const World &world, const FlightOptions &options,
                            AircraftModel &aircraft);
}  // namespace csc3d

#endif
