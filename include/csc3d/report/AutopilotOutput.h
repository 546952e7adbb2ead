#ifndef CSC3D_REPORT_AUTOPILOT_OUTPUT_H
#define CSC3D_REPORT_AUTOPILOT_OUTPUT_H

/** \file
    \brief A planned mission as a ground station and an autopilot take it (docs/autopilot.md):
    the path cut into waypoints (exportPoints()), written as a QGroundControl plan file, as the
    MAVLink waypoint text format (QGC WPL 110), and as a table of path setpoints for guided path
    following. In geographic coordinates when the mission has an origin, in its local metres
    otherwise. Part of csc3d::report. */

#include "csc3d/geo/GeoFrame.h"
#include "csc3d/mission/MissionReport.h"

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <ostream>
#include <vector>

namespace csc3d
{
    /** \brief How finely a path is cut into waypoints. */
    struct ExportOptions
    {
        /** \brief The default chord tolerance, metres. */
        static constexpr double defaultChordTolerance = 0.5;

        /** \brief Metres of path between waypoints (air arc length in wind), at most; 0 (the
            default): as few as keep every chord within chordTolerance of the path. */
        double spacing{0.0};
        /** \brief The most, in metres, that the chord between two consecutive waypoints strays
            from the path, when spacing is 0. */
        double chordTolerance{defaultChordTolerance};
    };

    /** \brief The bounds of an export, checked before any point is made. */
    struct ExportLimits
    {
        /** \brief The most points one export writes. */
        static constexpr std::size_t maxPoints = 100000;
    };

    /** \brief One point of the exported path: on the planned ground path, with its geometry. */
    struct ExportPoint
    {
        /** \brief Local position, metres. */
        Eigen::Vector3d position{Eigen::Vector3d::Zero()};
        /** \brief Unit tangent of the ground path (the course). */
        Eigen::Vector3d tangent{Eigen::Vector3d::UnitX()};
        /** \brief Curvature vector of the ground path, d tangent / d (ground arc length), 1/m:
            towards the centre of the turn, zero on a straight. */
        Eigen::Vector3d curvature{Eigen::Vector3d::Zero()};
        /** \brief Distance flown over the ground from the mission's start, metres. */
        double distance{0.0};
        /** \brief Time from the mission's start at the airspeed, seconds. */
        double time{0.0};
        /** \brief Index of the mission segment (0-based). */
        std::size_t segment{0};
    };

    /** \brief The path of \e report cut into points: every end of a piece (arc or straight) and,
        within each piece, equally spaced points at most options.spacing apart or, with a spacing
        of 0, the fewest that keep every chord within options.chordTolerance (a piece of
        curvature k takes steps of sqrt(8 tol / k); in wind the ground path's second derivative
        in air arc length is the air path's, so the bound holds on the ground too). Ground points
        in wind (the air path carried by the wind, report.wind).
        \throws std::invalid_argument, before any point is made, for a report that is not ok(),
        a piece that is not a CSC path (missionPath()), a spacing or tolerance that is not
        positive and finite, or more than ExportLimits::maxPoints points (the message gives the
        least spacing or tolerance that fits). */
    std::vector<ExportPoint> exportPoints(const MissionReport &report, const ExportOptions &options = {});

    /** \brief Writes \e points as a QGroundControl plan file (JSON, "fileType": "Plan",
        version 1): one SimpleItem MAV_CMD_NAV_WAYPOINT (16) a point; with \e frame, in
        MAV_FRAME_GLOBAL_RELATIVE_ALT (3), latitude and longitude in degrees and the altitude
        above the origin (the planned home position, at the origin, its height above the
        ellipsoid); without, in MAV_FRAME_LOCAL_ENU (4), x east, y north and z up, metres.
        \e airspeed is the cruise speed. */
    void writeQgcPlan(std::ostream &out, const std::vector<ExportPoint> &points, double airspeed,
                      const std::optional<GeoFrame> &frame);

    /** \brief Writes \e points as the MAVLink waypoint text format: "QGC WPL 110", then one
        tab-separated line of 12 columns a waypoint (INDEX, CURRENT_WP, COORD_FRAME, COMMAND,
        PARAM1 to PARAM4, X/LAT, Y/LON, Z/ALT, AUTOCONTINUE). Line 0 is the home position (the
        origin, or the local (0, 0, 0)), then the points, in the frames of writeQgcPlan(). */
    void writeWaypointList(std::ostream &out, const std::vector<ExportPoint> &points,
                           const std::optional<GeoFrame> &frame);

    /** \brief Writes \e points as a CSV table of path setpoints: the header, then one line a
        point: distance, time, x, y, z (and latitude, longitude, altitude above the ellipsoid
        with \e frame), the unit tangent, the curvature vector, its magnitude, the segment
        (1-based). */
    void writeSetpointTable(std::ostream &out, const std::vector<ExportPoint> &points,
                            const std::optional<GeoFrame> &frame);
}  // namespace csc3d

#endif
