// Bindings of the world: obstacles, the exact path check, waypoints and mission files.
#include "Bindings.h"

#include "csc3d/mission/Mission.h"
#include "csc3d/world/World.h"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <sstream>

namespace csc3d::python
{
    namespace
    {
        using Vec3 = Eigen::Vector3d;

        /** Rows of \e points (N x 3 or wider: the first three columns are the position). */
        template <typename F>
        py::array_t<bool> perRow(const py::array_t<double, py::array::c_style | py::array::forcecast> &points, F f)
        {
            if (points.ndim() != 2 || points.shape(1) < 3)
                throw std::invalid_argument("points must be an N x 3 (or N x 6) array");
            const auto p = points.unchecked<2>();
            py::array_t<bool> out(points.shape(0));
            auto o = out.mutable_unchecked<1>();
            for (py::ssize_t i = 0; i < points.shape(0); ++i)
                o(i) = f(Vec3(p(i, 0), p(i, 1), p(i, 2)));
            return out;
        }
    }  // namespace

    void bindWorld(py::module_ &m)
    {
        py::class_<Obstacle>(m, "Obstacle", "A solid vertical cylinder on the ground (a building or a cylinder).")
            .def_readonly("name", &Obstacle::name, "Its name.")
            .def_property_readonly(
                "kind", [](const Obstacle &o) { return o.kind == Obstacle::Kind::Building ? "building" : "cylinder"; },
                "'building' (square base, enclosed by its cylinder) or 'cylinder'.")
            .def_readonly("centre", &Obstacle::centre, "Centre (x, y) of the base.")
            .def_readonly("radius", &Obstacle::radius, "Radius of the (enclosing) cylinder, m.")
            .def_readonly("height", &Obstacle::height, "Height: z spans [0, height].")
            .def_readonly("side", &Obstacle::side, "Side of a building's square base (0 for a cylinder).")
            .def_readonly("margin", &Obstacle::margin, "Safety margin added to a building (0 for a cylinder).")
            .def("contains", &Obstacle::contains, py::arg("point"), py::arg("grow") = 0.0,
                 "True when the point lies in the closed cylinder grown by grow.")
            .def("signed_distance", &Obstacle::signedDistance, py::arg("point"),
                 "Signed distance to the solid cylinder (negative inside).")
            .def("__repr__", [](const Obstacle &o) {
                std::ostringstream s;
                s.precision(6);
                s << "Obstacle('" << o.name << "', " << (o.kind == Obstacle::Kind::Building ? "building" : "cylinder")
                  << ", centre=(" << o.centre.x() << ", " << o.centre.y() << "), radius=" << o.radius
                  << ", height=" << o.height << ")";
                return s.str();
            });

        py::class_<PathCheckResult>(m, "PathCheck", "The answer of the exact check of a whole path.")
            .def_readonly("valid", &PathCheckResult::valid, "True when no point of the path is invalid.")
            .def("__bool__", [](const PathCheckResult &r) { return r.valid; }, "True when valid.")
            .def_readonly("first_invalid_length", &PathCheckResult::firstInvalidLength,
                          "Arc length of the first invalid point (inf when valid).")
            .def_readonly("piece", &PathCheckResult::piece,
                          "Piece of that point: 0 first arc, 1 straight, 2 second arc; -1 when valid.")
            .def_property_readonly(
                "hit", [](const PathCheckResult &r) { return std::string(hitKindName(r.hit)); },
                "What is hit first: 'none', 'obstacle', 'ground', 'min_altitude', 'bounds', 'unsolved path', "
                "'non-finite path'.")
            .def_readonly("obstacle", &PathCheckResult::obstacle, "Index of the obstacle hit, or -1.")
            .def("__repr__", [](const PathCheckResult &r) {
                if (r.valid)
                    return std::string("PathCheck(valid)");
                std::ostringstream s;
                s.precision(8);
                s << "PathCheck(hits " << hitKindName(r.hit);
                if (r.obstacle >= 0)
                    s << ' ' << r.obstacle;
                s << " at s = " << r.firstInvalidLength << ", piece " << r.piece << ")";
                return s.str();
            });

        py::class_<World>(m, "World",
                          "The ground (z = 0), an optional minimum altitude and bounds, and cylinders; "
                          "checks whole paths exactly.")
            .def(py::init([](const std::optional<std::pair<Vec3, Vec3>> &bounds, double minAltitude) {
                     World w;
                     if (bounds)
                         w.setBounds(bounds->first, bounds->second);
                     w.setMinAltitude(minAltitude);
                     return w;
                 }),
                 py::arg("bounds") = py::none(), py::arg("min_altitude") = 0.0,
                 "A world with bounds (lo, hi) or unbounded (None) and a minimum altitude.")
            .def("set_bounds", &World::setBounds, py::arg("lo"), py::arg("hi"), "Sets the bounds to the box [lo, hi].")
            .def("clear_bounds", &World::clearBounds, "Removes the bounds.")
            .def_property_readonly(
                "bounds",
                [](const World &w) -> py::object {
                    return w.hasBounds() ? py::object(py::make_tuple(w.boundsMin(), w.boundsMax())) : py::none();
                },
                "The bounds (lo, hi), or None when unbounded.")
            .def_property("min_altitude", &World::minAltitude, &World::setMinAltitude, "The minimum altitude, m.")
            .def_property_readonly("floor", &World::floor, "The lowest valid z: max(0, min_altitude).")
            .def("add_building", &World::addBuilding, py::arg("name"), py::arg("centre"), py::arg("side"),
                 py::arg("height"), py::arg("margin") = 0.0,
                 "Adds a building of square side, enclosed by a cylinder of radius side / sqrt(2) + margin; "
                 "returns its index.")
            .def("add_cylinder", &World::addCylinder, py::arg("name"), py::arg("centre"), py::arg("radius"),
                 py::arg("height"), "Adds a vertical cylinder from z = 0 to height; returns its index.")
            .def_property_readonly("obstacles", &World::obstacles, "The obstacles, in the order added.")
            .def("__len__", &World::size, "The number of obstacles.")
            .def(
                "find_obstacle",
                [](const World &w, const std::string &name) -> py::object {
                    const Obstacle *o = w.findObstacle(name);
                    return o ? py::cast(*o) : py::none();
                },
                py::arg("name"), "The obstacle of that name, or None.")
            .def("is_state_valid", &World::isStateValid, py::arg("point"),
                 "True when the point is in no obstacle, not below the floor and inside the bounds.")
            .def(
                "are_states_valid",
                [](const World &w, const py::array_t<double, py::array::c_style | py::array::forcecast> &points) {
                    return perRow(points, [&](const Vec3 &p) { return w.isStateValid(p); });
                },
                py::arg("points"), "is_state_valid of each row of an N x 3 (or N x 6) array: a bool array.")
            .def(
                "colliding_with",
                [](const World &w, const Vec3 &p) -> py::object {
                    const Hit h = w.collidingWith(p);
                    return h ? py::cast(w.hitName(h)) : py::none();
                },
                py::arg("point"), "What the point hits (an obstacle's name, 'ground', 'bounds', ...), or None.")
            .def(
                "hit_name", [](const World &w, const PathCheckResult &r) { return w.hitName(r.hit, r.obstacle); },
                py::arg("check"), "How reports name what a PathCheck hit: the obstacle's name, or the kind.")
            .def("clearance", &World::clearance, py::arg("point"),
                 "Signed distance to the nearest invalid region (negative inside one).")
            .def("check_path", py::overload_cast<const FlyablePath &>(&World::checkPath, py::const_), py::arg("path"),
                 "Exact check of every point of a FlyablePath of either family: a PathCheck.")
            .def("check_path", py::overload_cast<const CSCPath &>(&World::checkPath, py::const_), py::arg("path"),
                 "Exact check of every point of a Path (not samples): a PathCheck.")
            .def("check_path", py::overload_cast<const DubinsAirplanePath &>(&World::checkPath, py::const_),
                 py::arg("path"), "Exact check of every point of a DubinsAirplanePath: a PathCheck.")
            .def("__repr__", [](const World &w) {
                std::ostringstream s;
                s.precision(6);
                s << "World(" << w.size() << " obstacles";
                if (w.hasBounds())
                    s << ", bounds=(" << vectorText(w.boundsMin()) << ", " << vectorText(w.boundsMax()) << ")";
                s << ", min_altitude=" << w.minAltitude() << ")";
                return s.str();
            });

        py::class_<Waypoint>(m, "Waypoint", "A named configuration of a mission.")
            .def(py::init([](const std::string &name, const Configuration &c) { return Waypoint{name, c, 0}; }),
                 py::arg("name"), py::arg("configuration"), "A waypoint called name at the configuration.")
            .def_readonly("name", &Waypoint::name, "Its name.")
            .def_readonly("configuration", &Waypoint::configuration, "Position and direction of flight.")
            .def_property_readonly(
                "position", [](const Waypoint &w) { return w.configuration.position; }, "Position, m.")
            .def_property_readonly(
                "direction", [](const Waypoint &w) { return w.configuration.direction; }, "Unit direction.")
            .def_readonly("line", &Waypoint::line, "Line of the waypoint in its file (0 when not from a file).")
            .def("__repr__", [](const Waypoint &w) {
                return "Waypoint('" + w.name + "', position=" + vectorText(w.configuration.position) +
                       ", direction=" + vectorText(w.configuration.direction) + ")";
            });

        py::class_<Mission>(m, "Mission", "A mission file: a vehicle, a world and waypoints (docs/mission.md).")
            .def_static("load", &Mission::load, py::arg("path"), "Loads a mission file; raises MissionError.")
            .def_static("parse", &Mission::parse, py::arg("text"), py::arg("source_name") = "<string>",
                        "Parses mission YAML text; raises MissionError.")
            .def_readonly("file", &Mission::file, "The file it came from.")
            .def_readonly("vehicle", &Mission::vehicle, "The vehicle.")
            .def_readonly("world", &Mission::world, "The world.")
            .def_readonly("safety_margin", &Mission::safetyMargin, "The margin added to each building, m.")
            .def_readonly("waypoints", &Mission::waypoints, "The waypoints, in flight order.")
            .def_property_readonly(
                "origin",
                [](const Mission &mi) -> py::object {
                    if (!mi.frame)
                        return py::none();
                    const GeoPoint &o = mi.frame->origin();
                    return py::make_tuple(o.latitude, o.longitude, o.altitude);
                },
                "The geographic origin (lat, lon, alt above the ellipsoid), or None (docs/autopilot.md).")
            .def(
                "to_geographic",
                [](const Mission &mi, const Eigen::Vector3d &local) {
                    if (!mi.frame)
                        throw std::invalid_argument("to_geographic: the mission has no origin");
                    const GeoPoint g = mi.frame->toGeographic(local);
                    return py::make_tuple(g.latitude, g.longitude, g.altitude);
                },
                py::arg("local"), "The (lat, lon, alt) of a local east-north-up position; ValueError without an origin.")
            .def(
                "to_local",
                [](const Mission &mi, double lat, double lon, double alt) -> Eigen::Vector3d {
                    if (!mi.frame)
                        throw std::invalid_argument("to_local: the mission has no origin");
                    return mi.frame->toLocal({lat, lon, alt});
                },
                py::arg("lat"), py::arg("lon"), py::arg("alt"),
                "The local east-north-up position of a WGS84 point; ValueError without an origin or out of range.")
            .def_property_readonly(
                "skipped_footprints",
                [](const Mission &mi) {
                    py::list out;
                    for (const SkippedFootprint &f : mi.skippedFootprints)
                        out.append(py::make_tuple(f.file, f.feature, f.reason));
                    return out;
                },
                "The footprints left out ('invalid: skip'): (file, feature index, reason) each.")
            .def("__repr__", [](const Mission &mi) {
                return "Mission('" + mi.file + "', " + std::to_string(mi.waypoints.size()) + " waypoints, " +
                       std::to_string(mi.world.size()) + " obstacles)";
            });
    }
}  // namespace csc3d::python
