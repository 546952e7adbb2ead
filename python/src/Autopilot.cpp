// Bindings of the exports an autopilot and a ground station read (docs/autopilot.md): the points
// of a planned path, and the QGroundControl plan file, QGC WPL 110 and setpoint table of
// `csc3d plan --qgc --wpl --setpoints`.
#include "Bindings.h"

#include "csc3d/mission/Mission.h"
#include "csc3d/report/AutopilotOutput.h"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <fstream>
#include <functional>
#include <stdexcept>

namespace csc3d::python
{
    namespace
    {
        ExportOptions options(double spacing, double chordTolerance)
        {
            ExportOptions o;
            o.spacing = spacing;
            o.chordTolerance = chordTolerance;
            return o;
        }

        py::dict pointsDict(const MissionReport &report, double spacing, double chordTolerance)
        {
            const std::vector<ExportPoint> points = exportPoints(report, options(spacing, chordTolerance));
            const py::ssize_t n = static_cast<py::ssize_t>(points.size());
            py::array_t<double> position({n, py::ssize_t{3}}), tangent({n, py::ssize_t{3}}),
                curvature({n, py::ssize_t{3}}), distance(n), time(n);
            py::array_t<long> segment(n);
            auto p = position.mutable_unchecked<2>(), t = tangent.mutable_unchecked<2>(),
                 k = curvature.mutable_unchecked<2>();
            auto d = distance.mutable_unchecked<1>(), tm = time.mutable_unchecked<1>();
            auto sg = segment.mutable_unchecked<1>();
            for (py::ssize_t i = 0; i < n; ++i)
            {
                const ExportPoint &e = points[static_cast<std::size_t>(i)];
                for (int c = 0; c < 3; ++c)
                {
                    p(i, c) = e.position[c];
                    t(i, c) = e.tangent[c];
                    k(i, c) = e.curvature[c];
                }
                d(i) = e.distance;
                tm(i) = e.time;
                sg(i) = static_cast<long>(e.segment);
            }
            py::dict out;
            out["position"] = position;
            out["tangent"] = tangent;
            out["curvature"] = curvature;
            out["distance"] = distance;
            out["time"] = time;
            out["segment"] = segment;
            return out;
        }

        /** Makes the points (their bound checked) before the file is opened, then writes it. */
        void writeTo(const std::string &path, const MissionReport &report, double spacing, double chordTolerance,
                     const std::function<void(std::ostream &, const std::vector<ExportPoint> &)> &write)
        {
            const std::vector<ExportPoint> points = exportPoints(report, options(spacing, chordTolerance));
            std::ofstream out(path);
            if (!out)
                throw std::invalid_argument("cannot write '" + path + "'");
            write(out, points);
            if (!out)
                throw std::invalid_argument("error writing '" + path + "'");
        }
    }  // namespace

    void bindAutopilot(py::module_ &m)
    {
        const char *cut = "spacing: metres of path between points at most (0: by the chord tolerance); "
                          "chord_tolerance: the most a chord strays from the path, m.";
        m.def("export_points", &pointsDict, py::arg("report"), py::kw_only(), py::arg("spacing") = 0.0,
              py::arg("chord_tolerance") = ExportOptions::defaultChordTolerance,
              (std::string("The planned path cut into points on it, as `csc3d plan --setpoints` does: a dict of "
                           "arrays position, tangent, curvature (N x 3), distance, time and segment (N). ") +
               cut + " ValueError for more than 100000 points.")
                  .c_str());
        m.def(
            "write_qgc_plan",
            [](const std::string &path, const MissionReport &report, const Mission &mission, double spacing,
               double tolerance) {
                writeTo(path, report, spacing, tolerance, [&](std::ostream &o, const std::vector<ExportPoint> &p) {
                    writeQgcPlan(o, p, mission.vehicle.airspeed(), mission.frame);
                });
            },
            py::arg("path"), py::arg("report"), py::arg("mission"), py::kw_only(), py::arg("spacing") = 0.0,
            py::arg("chord_tolerance") = ExportOptions::defaultChordTolerance,
            "Writes the QGroundControl plan file of `csc3d plan --qgc` (geographic with the mission's origin).");
        m.def(
            "write_waypoint_list",
            [](const std::string &path, const MissionReport &report, const Mission &mission, double spacing,
               double tolerance) {
                writeTo(path, report, spacing, tolerance, [&](std::ostream &o, const std::vector<ExportPoint> &p) {
                    writeWaypointList(o, p, mission.frame);
                });
            },
            py::arg("path"), py::arg("report"), py::arg("mission"), py::kw_only(), py::arg("spacing") = 0.0,
            py::arg("chord_tolerance") = ExportOptions::defaultChordTolerance,
            "Writes the QGC WPL 110 file of `csc3d plan --wpl`.");
        m.def(
            "write_setpoints",
            [](const std::string &path, const MissionReport &report, const Mission &mission, double spacing,
               double tolerance) {
                writeTo(path, report, spacing, tolerance, [&](std::ostream &o, const std::vector<ExportPoint> &p) {
                    writeSetpointTable(o, p, mission.frame);
                });
            },
            py::arg("path"), py::arg("report"), py::arg("mission"), py::kw_only(), py::arg("spacing") = 0.0,
            py::arg("chord_tolerance") = ExportOptions::defaultChordTolerance,
            "Writes the path setpoint table of `csc3d plan --setpoints`.");
    }
}  // namespace csc3d::python
