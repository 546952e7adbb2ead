// Bindings of paths in wind (docs/wind.md): WindPath, solve_in_wind(), the air heading of a
// course and the crab angle.
#include "Bindings.h"

#include "csc3d/core/Bounds.h"
#include "csc3d/core/Wind.h"
#include "csc3d/report/Json.h"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <sstream>

namespace csc3d::python
{
    void bindWind(py::module_ &m)
    {
        py::class_<WindPath>(m, "WindPath",
                             "A path of a family flown in a steady wind: the air-relative path and the wind that "
                             "carries it over the ground (docs/wind.md).")
            .def_property_readonly(
                "status", [](const WindPath &p) { return windStatusName(p.status); },
                "'solved', 'no air path', 'no flight time meets the goal'.")
            .def_property_readonly("ok", &WindPath::ok, "True when solved.")
            .def_property_readonly("time", &WindPath::time, "Flight time, s (inf unless ok): the cost in wind.")
            .def_property_readonly("air_length", &WindPath::airLength, "Length of the air-relative path, m.")
            .def_property_readonly("ground_length", &WindPath::groundLength, "Length of the ground track, m.")
            .def_readonly("air", &WindPath::air, "The air-relative path: a FlyablePath.")
            .def_readonly("wind", &WindPath::wind, "The wind, m/s.")
            .def_readonly("airspeed", &WindPath::airspeed, "The airspeed, m/s.")
            .def_readonly("iterations", &WindPath::iterations, "Evaluations the flight time took.")
            .def(
                "sample", [](const WindPath &p, double s) { return pointRow(p.sample(s)); }, py::arg("s"),
                "Ground position and course at air arc length s (clamped): x, y, z, cx, cy, cz.")
            .def(
                "samples",
                [](const WindPath &p, double spacing) {
                    std::vector<PathPoint> pts;
                    const double L = p.airLength();
                    checkSpacing(spacing, std::isfinite(L) ? L : 0.0, "samples: spacing");
                    if (p.ok())
                        for (double si : arcLengthsAtSpacing(L, spacing, PathBounds::maxSamples + 2))
                            pts.push_back(p.sample(si));
                    return pointsArray(pts);
                },
                py::arg("spacing") = 1.0,
                "Ground points every spacing metres of air arc length and at the end: an N x 6 array.")
            .def(
                "to_dict",
                [](const WindPath &p, const std::string &directions) {
                    return jsonObject(windPathJson(p, directionKindFromName(directions)));
                },
                py::arg("directions") = "course", "The \"wind\" object of `csc3d solve --wind --json`.")
            .def("__repr__", [](const WindPath &p) {
                std::ostringstream o;
                o.precision(8);
                o << "WindPath(" << windStatusName(p.status) << ", time=" << p.time() << ", wind=" << vectorText(p.wind)
                  << ")";
                return o.str();
            });

        m.def(
            "solve_in_wind",
            [](const Configuration &a, const Configuration &b, const Eigen::Vector3d &wind, const std::string &family,
               const Vehicle &vehicle, const std::optional<RadiusModel> &model, double maxPitch,
               const std::string &directions) {
                WindOptions o;
                o.directions = directionKindFromName(directions);
                o.flyable.maxPitch = maxPitch;
                return solveFlyableInWind(vehicle, model ? *model : RadiusModel::planeDependent(vehicle), a, b,
                                          pathFamilyFromName(family), wind, o);
            },
            py::arg("start"), py::arg("goal"), py::arg("wind"), py::kw_only(), py::arg("family") = "csc",
            py::arg("vehicle") = Vehicle(), py::arg("model") = py::none(), py::arg("max_pitch") = defaultMaxPitch,
            py::arg("directions") = "course",
            "The minimum-time path of the family in a steady wind (m/s, slower than the airspeed): a WindPath. The "
            "directions are ground courses, or air headings with directions='heading'. Raises ValueError for a "
            "wind at or above the airspeed.");
        m.def("air_heading_for_course", &airHeadingForCourse, py::arg("course"), py::arg("wind"), py::arg("airspeed"),
              "The unit air heading that flies the ground course in the wind.");
        m.def("crab_angle", &crabAngle, py::arg("heading"), py::arg("course"),
              "The signed horizontal angle from the course to the heading, rad (counter-clockwise positive).");
    }
}  // namespace csc3d::python
