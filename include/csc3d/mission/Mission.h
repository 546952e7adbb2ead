#ifndef CSC3D_MISSION_MISSION_H
#define CSC3D_MISSION_MISSION_H

#include "csc3d/core/Configuration.h"
#include "csc3d/core/Vehicle.h"
#include "csc3d/core/Wind.h"
#include "csc3d/geo/GeoFrame.h"
#include "csc3d/world/World.h"

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace csc3d
{
    /** \brief A mission file that cannot be used. what() is one line,
        "file:line:column: message", naming the field or the obstacle or waypoint at fault. */
    class MissionError : public std::runtime_error
    {
    public:
        /** \brief An error at \e line and \e column (1-based; 0 when unknown) of \e file. */
        MissionError(const std::string &file, int line, int column, const std::string &message);

        /** \brief The file (or the source name given to Mission::parse()). */
        const std::string &file() const { return file_; }
        /** \brief 1-based line of the offending node (0 when unknown). */
        int line() const { return line_; }
        /** \brief 1-based column of the offending node (0 when unknown). */
        int column() const { return column_; }
        /** \brief The message without the location prefix. */
        const std::string &message() const { return message_; }
        /** \brief The location prefix: "file:line:column", without the column or the line
            when they are unknown. */
        std::string location() const;

    private:
        std::string file_;
        int line_;
        int column_;
        std::string message_;
    };

    /** \brief The bounds of a mission file, each refused above it with the file and line
        (docs/guarantees.md lists them). Memory and planning time grow with the counts: a
        mission of maxWaypoints waypoints in free space plans in about 17 s and 0.5 GB; the world
        keeps an obstacle in about 270 B, so that a city of 500,000 GeoJSON footprints (about
        1,000,000 cylinders) loads and plans in about 3.5 s and 0.3 GB. */
    struct MissionLimits
    {
        /** \brief The largest mission file, in bytes. */
        static constexpr std::size_t maxFileBytes = std::size_t{64} << 20;
        /** \brief The most waypoints of a mission. */
        static constexpr std::size_t maxWaypoints = 100000;
        /** \brief The most obstacles of a mission: buildings, cylinders and the cylinders of its
            footprints together. */
        static constexpr std::size_t maxObstacles = 2000000;
        /** \brief The longest name of a waypoint or an obstacle, in bytes (of UTF-8). */
        static constexpr std::size_t maxNameBytes = 4096;
        /** \brief The largest GeoJSON footprint file, in bytes. */
        static constexpr std::size_t maxFootprintFileBytes = std::size_t{512} << 20;
    };

    /** \brief One named waypoint of a mission. */
    struct Waypoint
    {
        /** \brief Its name ("W1"). */
        std::string name;
        /** \brief Position and unit direction of flight. */
        Configuration configuration;
        /** \brief 1-based line of the waypoint in its file. */
        int line{0};
    };

    /** \brief A footprint of a GeoJSON file that was left out ('invalid: skip'), and why. */
    struct SkippedFootprint
    {
        /** \brief The GeoJSON file, as the mission names it. */
        std::string file;
        /** \brief The feature's index in its file's 'features', 0-based. */
        std::size_t feature{0};
        /** \brief What is wrong with it: "feature 3 ('b-7'): ring: self-intersecting". */
        std::string reason;
    };

    /** \brief A mission: a vehicle, a world and a sequence of named waypoints, loaded from
        YAML. The schema (lengths in metres, angles in degrees):

            vehicle: {airspeed: 15, load_factor: 1.2002, gravity: 9.81}   # gravity optional
            # optional in vehicle: max_climb: 20, max_descent: 35 (degrees; the steepest climb and
            # descent of every path, docs/autopilot.md section 5; none by default)
            world:                                   # optional, and so is each key in it
              bounds: {min: [-500, -500, 0], max: [1500, 1500, 1200]}
              min_altitude: 20                       # >= 0, default 0
              safety_margin: 5                       # >= 0, default 0; added to buildings
              buildings:
                - {name: tower-a, center: [400, 300], side: 60, height: 500}
              cylinders:
                - {name: mast, center: [900, 200], radius: 10, height: 300}
              footprints:                            # building footprints from GeoJSON files
                - {file: city.geojson, coordinates: wgs84, height_property: height,
                   tolerance: 3, invalid: refuse}    # all but file optional (these are the defaults)
            wind: [3, 0, 0]                          # optional: a steady wind, m/s, below the airspeed
            directions: course                       # optional: what a waypoint's direction means
                                                     # in wind: course (default) or heading
            waypoints:                               # at least two
              - {name: W1, position: [0, 0, 100], heading: 90, pitch: 0}   # pitch optional
              - {name: W2, position: [600, 400, 300], direction: [1, 0, 0.2]}
        With a geographic origin (docs/autopilot.md section 1), the local frame is east-north-up
        at it (x east, y north, z up, metres; headings from east, counter-clockwise), and any
        building, cylinder or waypoint may be placed by its WGS84 coordinates in place of
        'center' or 'position':
            origin: {lat: 47.3769, lon: 8.5417, alt: 408}   # alt above the WGS84 ellipsoid
            world: {buildings: [{name: hall, geo: [47.3771, 8.5420], side: 40, height: 60}]}
            waypoints:
              - {name: W1, geo: [47.3760, 8.5400, 508], heading: 90}     # [lat, lon, alt]

        A building of side a is enclosed by a cylinder of radius a / sqrt(2) + safety_margin
        (docs/method.md section 9); plain cylinders are taken as given, without the margin. Unknown
        top-level keys are allowed (other tools may add sections) unless they look like a
        misspelt known one; inside the known maps every key must be known. Rejected, with
        the file, the line and the field or name at fault: malformed YAML, unknown or
        misspelt keys (with a "did you mean" hint), duplicate keys, a name given twice (with
        the line of both), a name that is empty, not UTF-8 or longer than
        MissionLimits::maxNameBytes, more than MissionLimits::maxWaypoints waypoints or
        MissionLimits::maxObstacles obstacles, a file larger than MissionLimits::maxFileBytes,
        missing fields,
        values that are not numbers, non-positive sizes, negative margins or altitudes, an
        invalid vehicle, and a waypoint inside an obstacle, below the floor or outside the
        bounds. */
    class Mission
    {
    public:
        /** \brief The file it came from (or the source name given to parse()). */
        std::string file;
        /** \brief The vehicle. */
        Vehicle vehicle;
        /** \brief The world: bounds, minimum altitude, buildings and cylinders. */
        World world;
        /** \brief The safety margin that was added to each building. */
        double safetyMargin{0.0};
        /** \brief The steady wind the mission is flown in, m/s (zero: calm; docs/wind.md). */
        Eigen::Vector3d wind{Eigen::Vector3d::Zero()};
        /** \brief What the waypoints' directions mean in wind: ground courses (the default) or
            air headings. */
        DirectionKind directions{DirectionKind::GroundCourse};
        /** \brief The local east-north-up frame at the mission's geographic origin, when it has
            one ('origin:'); the mission's positions are local to it. */
        std::optional<GeoFrame> frame;
        /** \brief The footprints left out of the world ('invalid: skip'), each with its reason:
            reported, never dropped silently. */
        std::vector<SkippedFootprint> skippedFootprints;
        /** \brief The waypoints, in flight order. */
        std::vector<Waypoint> waypoints;

        /** \brief Loads the mission file \e path. \throws MissionError. */
        static Mission load(const std::string &path);
        /** \brief Parses a mission from YAML text; \e sourceName stands for the file name in
            messages. \throws MissionError. */
        static Mission parse(const std::string &yaml, const std::string &sourceName = "<string>");

        /** \brief The waypoint called \e name, or nullptr. */
        const Waypoint *findWaypoint(const std::string &name) const;
        /** \brief The configurations of the waypoints, in order. */
        std::vector<Configuration> configurations() const;
    };
}  // namespace csc3d

#endif
