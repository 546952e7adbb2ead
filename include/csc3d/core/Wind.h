#ifndef CSC3D_CORE_WIND_H
#define CSC3D_CORE_WIND_H

/** \file
    \brief A steady uniform wind, and the path of a family flown in it (docs/wind.md). The load
    factor acts on the motion relative to the air: the aircraft flies a path of its family in
    the air frame at its airspeed, and the wind carries that path over the ground. Waypoints are
    on the ground, so the air path's goal moves against the wind while the aircraft flies: the
    flight time T solves L(T) = va T, L the length of the family's path to g - W T. Part of
    csc3d::core. */

#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/Configuration.h"
#include "csc3d/core/PathFamily.h"
#include "csc3d/core/RadiusModel.h"
#include "csc3d/core/Vehicle.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace csc3d
{
    /** \brief What the direction of a configuration means in wind. */
    enum class DirectionKind : int
    {
        /** \brief The direction of the motion over the ground (the course): what a waypoint
            means by default. */
        GroundCourse = 0,
        /** \brief The direction the aircraft points through the air (the heading; OMPL's
            TrochoidStateSpace's yaw). */
        AirHeading = 1
    };

    /** \brief "course" or "heading": the names the command line and mission files take. */
    const char *directionKindName(DirectionKind kind);

    /** \brief The kind whose directionKindName() is \e name.
        \throws std::invalid_argument "directions: 'x' is not 'course' or 'heading'". */
    DirectionKind directionKindFromName(const std::string &name);

    /** \brief Refuses a wind the aircraft cannot fly in: \e wind must be finite and slower than
        \e airspeed (at or above it, some course cannot be held at all).
        \throws std::invalid_argument "<what>: the wind of 15 m/s is not below the airspeed of
        15 m/s" (no "<what>: " when \e what is empty). */
    void checkWind(const Eigen::Vector3d &wind, double airspeed, const std::string &what = std::string());

    /** \brief The unit air heading u that flies the ground course \e course (any non-zero
        vector) in \e wind at \e airspeed: va u + W is along the course, forward. Exists for
        every course when |W| < va. \throws std::invalid_argument for a zero or non-finite
        course, or a wind checkWind() refuses. */
    Eigen::Vector3d airHeadingForCourse(const Eigen::Vector3d &course, const Eigen::Vector3d &wind, double airspeed);

    /** \brief The unit ground course of the air heading \e heading (unit) in \e wind at
        \e airspeed: the direction of va u + W. \throws as airHeadingForCourse(). */
    Eigen::Vector3d courseForAirHeading(const Eigen::Vector3d &heading, const Eigen::Vector3d &wind, double airspeed);

    /** \brief The crab angle: the signed horizontal angle from the ground course \e course to
        the air heading \e heading, radians in (-pi, pi], positive counter-clockwise seen from
        above (0 where either is vertical). */
    double crabAngle(const Eigen::Vector3d &heading, const Eigen::Vector3d &course);

    /** \brief Outcome of solving a pair in wind. */
    enum class WindStatus : int
    {
        /** \brief A path: the air path is ok and its ground image closes on the ground goal. */
        Solved = 0,
        /** \brief The family found no air path (the air path's status says why). */
        AirPathUnsolved,
        /** \brief Air paths exist, but none whose flight time meets the moving goal: the root
            of L(T) = va T was not found within the iteration budget. */
        NoTimeRoot,
        /** \brief Not solved yet (a default-constructed path). */
        Unsolved
    };

    /** \brief "solved", "no air path", "no flight time meets the goal", "unsolved". */
    const char *windStatusName(WindStatus status);

    /** \brief A path of a family flown in a steady wind: the air-relative path \e air, which
        starts where the ground path starts, at the air heading, and the wind that carries it.
        The ground position at air arc length s is air(s) + W s / va. A small value type;
        sampling is a pure function of it. With a calm wind it is the air path itself. */
    struct WindPath
    {
        /** \brief The air-relative path (its goal is the ground goal moved by -W time()). */
        FlyablePath air;
        /** \brief The wind, m/s. */
        Eigen::Vector3d wind{Eigen::Vector3d::Zero()};
        /** \brief The airspeed the path is flown at, m/s. */
        double airspeed{1.0};
        /** \brief How the pair was solved. */
        WindStatus status{WindStatus::Unsolved};
        /** \brief The root iterations the flight time took (0 in calm air). */
        int iterations{0};

        /** \brief True when status is WindStatus::Solved. */
        bool ok() const { return status == WindStatus::Solved; }
        /** \brief The flight time, s: the air path's length over the airspeed (infinity unless
            ok()). The cost of a path in wind. */
        double time() const;
        /** \brief The length of the air-relative path, m (airspeed times time()). */
        double airLength() const { return air.length(); }
        /** \brief The length of the ground track, m: the integral of the ground speed over the
            flight, by composite Simpson's rule (relative error below 1e-6, docs/wind.md). Equal
            to airLength() in calm air. */
        double groundLength() const;
        /** \brief The ground position at air arc length \e s (clamped to [0, airLength()]), and
            the unit direction of the ground velocity there (the course). */
        PathPoint sample(double s) const;
        /** \brief The air-relative point at air arc length \e s: position in the air frame and
            unit air heading. */
        PathPoint airSample(double s) const { return air.sample(s); }
        /** \brief The ground velocity at air arc length \e s, m/s: va t(s) + W. */
        Eigen::Vector3d groundVelocity(double s) const;
        /** \brief The ground configuration at the start (position and course). */
        Configuration groundStart() const;
        /** \brief The ground configuration at the end (position and course). */
        Configuration groundGoal() const;
    };

    /** \brief The ground point of an air path's point \e air at air arc length \e s from where
        the air frame and the ground were together: position air + W s / va, and the unit
        ground velocity va t + W. What WindPath::sample() and a mission segment's samples give. */
    PathPoint groundPoint(const PathPoint &air, double s, const Eigen::Vector3d &wind, double airspeed);

    /** \brief The ground point of the air path \e air at air arc length \e s, clamped to
        [0, air.length()] (0 for a path of no finite length): groundPoint() of air.sample(s). What
        WindPath::sample() and CSCStateSpace's connections in wind give. */
    PathPoint groundSample(const FlyablePath &air, double s, const Eigen::Vector3d &wind, double airspeed);

    /** \brief Options of solveFlyableInWind(). */
    struct WindOptions
    {
        /** \brief What the configurations' directions mean: ground courses (the default) or air
            headings. */
        DirectionKind directions{DirectionKind::GroundCourse};
        /** \brief The family's options (the pitch bound applies to the air-relative path) and
            the CSC solver's. */
        FlyableOptions flyable;
        /** \brief The Dubins-airplane path turns this many times wider than the vehicle
            (RadiusModel::turningVehicle() of the scale), still flown at the vehicle's airspeed;
            a wider turn's CSC paths come from the model given. At least 1. */
        double radiusScale{1.0};
    };

    /** \brief The least flight time, s, of any path from a point to the point \e displacement
        away over the ground, flown at \e airspeed in \e wind (which checkWind() accepts): the
        straight line, the least T with va T = |D - W T|. A lower bound on WindPath::time() of
        every family; 0 for a zero displacement. */
    double leastFlightTime(const Eigen::Vector3d &displacement, const Eigen::Vector3d &wind, double airspeed);

    /** \brief The longest flight time, s, solveFlyableInWind() looks for a path at, between
        points \e separation metres apart, for a path family whose radii are at most
        \e maxRadius: kMaxTimeFactor (separation + kMaxTimeRadii maxRadius) / (va - |W|)
        (docs/wind.md, section 2). Every WindPath it finds is at most this long in time. */
    double windTimeBound(double separation, double maxRadius, double airspeed, double windSpeed);

    /** \brief The air arc length of the first ground point of \e path outside the box [lo, hi],
        or +infinity when its whole ground path is inside. Conservative by at most 2
        kWindChordTolerance (csc3d/core/WindPieces.h): each chord of the ground path is tested
        exactly against the box shrunk by its own bound, so a path reported inside is inside, and
        the point reported is within 2 kWindChordTolerance of leaving. With a calm wind (exactly
        zero) it is firstBoxExit(path.air, lo, hi), exact. 0 for a path that is not ok() or whose
        check would take more than PathBounds::maxCheckedSamples chords. */
    double firstBoxExit(const WindPath &path, const Eigen::Vector3d &lo, const Eigen::Vector3d &hi);

    /** \brief PathFamily::ShortestFlyable's choice in wind: \e airplane when it is solved and
        \e csc is not or is slower, else \e csc. The shorter air path is the faster, since both
        are flown at va, so this is shorterFlyable() of the solved air paths (the CSC path wins a
        tie). */
    const WindPath &fasterInWind(const WindPath &csc, const WindPath &airplane);

    /** \brief Every path of \e family's candidates in wind, each at its own least flight time
        (docs/wind.md section 2): for the CSC family the four variants, in CSCVariant order,
        each within the pitch bound (a CSC path beyond it has the status CSCStatus::Refused);
        for the Dubins-airplane family its one path; for PathFamily::ShortestFlyable the four
        then the one. In calm air, each is its still-air path. What the mission planner tries in
        turn; solveFlyableInWind() keeps the fastest.
        \throws as solveFlyableInWind(). */
    std::vector<WindPath> windCandidates(const Vehicle &vehicle, const RadiusModel &model, const Configuration &start,
                                         const Configuration &goal, PathFamily family, const Eigen::Vector3d &wind,
                                         const WindOptions &options = WindOptions());

    /** \brief The minimum-time path of \e family from \e start to \e goal (ground
        configurations) in the steady wind \e wind at \e vehicle's airspeed: the air path is
        solveFlyable() of the family to the moving goal g - W T, with T the least root of
        L(T) = va T (docs/wind.md). With a calm wind (exactly zero), the result's air path is
        solveFlyable(vehicle, model, start, goal, family, options.flyable), bit for bit. When
        no path closes, the result is not ok and its air path says why.
        \throws std::invalid_argument for a wind checkWind() refuses, a zero or non-finite
        direction, or a pair out of range (checkPairInRange()). */
    WindPath solveFlyableInWind(const Vehicle &vehicle, const RadiusModel &model, const Configuration &start,
                                const Configuration &goal, PathFamily family, const Eigen::Vector3d &wind,
                                const WindOptions &options = WindOptions());
}  // namespace csc3d

#endif
