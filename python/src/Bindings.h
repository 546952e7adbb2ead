// The pieces of the csc3d Python module (_csc3d): one function per layer bound, and the
// conversions they share.
#ifndef CSC3D_PYTHON_BINDINGS_H
#define CSC3D_PYTHON_BINDINGS_H

#include "csc3d/core/CSCPath.h"

#include <nlohmann/json.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

namespace csc3d::python
{
    namespace py = pybind11;

    /** The core: Vehicle, RadiusModel, Configuration, Arc, Path, Solution, Solver, solve(). */
    void bindCore(py::module_ &m);
    /** The world: Obstacle, Hit, PathCheck, World, Waypoint, Mission (and MissionError). */
    void bindWorld(py::module_ &m);
    /** Missions: MissionPlanner, SegmentReport, MissionReport, plan_mission(). */
    void bindMission(py::module_ &m);
    /** The path families: DubinsAirplanePath, FlyablePath, solve_flyable(), check_flyability(). */
    void bindFamilies(py::module_ &m);
    /** Paths in wind: WindPath, solve_in_wind(), air_heading_for_course(), crab_angle(). */
    void bindWind(py::module_ &m);
    /** The exports for autopilots: export_points(), write_qgc_plan(), write_waypoint_list(),
        write_setpoints(). */
    void bindAutopilot(py::module_ &m);
    /** The flight layer: FlightFigures, Flight, fly_mission(). */
    void bindFlight(py::module_ &m);

    /** A point as one row x, y, z, tx, ty, tz. */
    Eigen::Matrix<double, 6, 1> pointRow(const PathPoint &point);
    /** Points as an N x 6 array, rows x, y, z, tx, ty, tz. */
    py::array_t<double> pointsArray(const std::vector<PathPoint> &points);
    /** The variant called \e name ("short-long"). \throws std::invalid_argument otherwise. */
    CSCVariant variantFromName(const std::string &name);
    /** \e j as the Python object json.loads() makes of it (dicts, lists, numbers, None). */
    py::object jsonObject(const nlohmann::json &j);
    /** "(x, y, z)" of \e v, for __repr__. */
    std::string vectorText(const Eigen::Vector3d &v);
}  // namespace csc3d::python

#endif
