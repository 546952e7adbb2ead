// Bindings of the path families (csc, dubins-airplane, shortest-flyable): the Dubins-airplane
// path, a path of either family, solve_flyable() and the flyability check.
#include "Bindings.h"

#include "csc3d/core/Bounds.h"
#include "csc3d/core/DubinsAirplaneSolver.h"
#include "csc3d/core/Flyability.h"
#include "csc3d/core/PathFamily.h"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <sstream>

namespace csc3d::python
{
    namespace
    {
        /** Points every \e spacing metres and at the end, N x 6; the spacing checked first
            (checkSpacing(): ValueError naming it and PathBounds::maxSamples). */
        template <typename P>
        py::array_t<double> samplesEvery(const P &path, double spacing)
        {
            std::vector<PathPoint> pts;
            const double L = path.length();
            if (std::isfinite(L))
            {
                checkSpacing(spacing, L, "samples: spacing");
                for (double si : arcLengthsAtSpacing(L, spacing, PathBounds::maxSamples + 2))
                    pts.push_back(path.sample(si));
            }
            else if (!(spacing > 0.0) || !std::isfinite(spacing))
                checkSpacing(spacing, 0.0, "samples: spacing");
            return pointsArray(pts);
        }
    }  // namespace

    void bindFamilies(py::module_ &m)
    {
        m.attr("FAMILIES") = py::make_tuple("csc", "dubins-airplane", "shortest-flyable");

        py::class_<DubinsAirplanePiece>(m, "DubinsAirplanePiece", "One piece of a Dubins-airplane path.")
            .def_property_readonly(
                "kind", [](const DubinsAirplanePiece &p) { return dubinsPieceKindName(p.kind); },
                "'transition', 'helix' or 'straight'.")
            .def_readonly("start", &DubinsAirplanePiece::start, "Where it starts.")
            .def_readonly("heading", &DubinsAirplanePiece::heading, "Heading at the start, rad.")
            .def_readonly("start_pitch", &DubinsAirplanePiece::startPitch, "Flight-path angle at the start, rad.")
            .def_readonly("end_pitch", &DubinsAirplanePiece::endPitch, "Flight-path angle at the end, rad.")
            .def_readonly("radius", &DubinsAirplanePiece::radius, "Transition radius, or a helix's horizontal one.")
            .def_readonly("turn", &DubinsAirplanePiece::turn, "A helix's horizontal angle turned, rad.")
            .def_readonly("length", &DubinsAirplanePiece::length, "Its length, m.")
            .def("__repr__", [](const DubinsAirplanePiece &p) {
                std::ostringstream o;
                o.precision(6);
                o << "DubinsAirplanePiece(" << dubinsPieceKindName(p.kind) << ", length=" << p.length << ")";
                return o.str();
            });

        py::class_<DubinsAirplanePath>(m, "DubinsAirplanePath",
                                       "A Dubins-airplane path with a continuous flight-path angle "
                                       "(docs/dubins-airplane.md).")
            .def_property_readonly(
                "status", [](const DubinsAirplanePath &p) { return dubinsStatusName(p.status); },
                "'solved', 'no path within the pitch bound', ...")
            .def_property_readonly("ok", &DubinsAirplanePath::ok, "True when solved.")
            .def_property_readonly("length", &DubinsAirplanePath::length, "Length, m (inf unless ok).")
            .def_property_readonly("word", &DubinsAirplanePath::wordName, "The Dubins word as flown ('LSL', 'RLSR').")
            .def_readonly("gamma", &DubinsAirplanePath::gamma, "Flight-path angle of the climb, rad.")
            .def_readonly("helix_turns", &DubinsAirplanePath::helixTurns, "Whole helix turns added.")
            .def_readonly("climb_on_straight", &DubinsAirplanePath::climbOnStraight,
                          "True when the turns are flown at the end pitches and the climb on the straight.")
            .def_readonly("pieces", &DubinsAirplanePath::pieces, "The pieces in flight order.")
            .def_readonly("start", &DubinsAirplanePath::start, "The start configuration.")
            .def_readonly("goal", &DubinsAirplanePath::goal, "The goal configuration.")
            .def_readonly("horizontal_radius", &DubinsAirplanePath::horizontalRadius,
                          "Horizontal radius R of the helices, m.")
            .def(
                "sample", [](const DubinsAirplanePath &p, double s) { return pointRow(p.sample(s)); }, py::arg("s"),
                "Position and tangent at arc length s (clamped), an array x, y, z, tx, ty, tz.")
            .def("samples", &samplesEvery<DubinsAirplanePath>, py::arg("spacing") = 1.0,
                 "Points every spacing metres and at the end: an N x 6 array.")
            .def("__repr__", [](const DubinsAirplanePath &p) {
                std::ostringstream o;
                o.precision(8);
                o << "DubinsAirplanePath(" << dubinsStatusName(p.status);
                if (p.ok())
                    o << ", " << p.wordName() << ", length=" << p.length();
                return o.str() + ")";
            });

        py::class_<FlyablePath>(m, "FlyablePath", "A path of the csc or the dubins-airplane family.")
            .def_property_readonly(
                "family", [](const FlyablePath &p) { return pathFamilyName(p.family); },
                "'csc' or 'dubins-airplane': the family of the path held.")
            .def_property_readonly("ok", &FlyablePath::ok, "True when the path held is ok.")
            .def_property_readonly("length", &FlyablePath::length, "Length, m (inf unless ok).")
            .def_property_readonly(
                "path",
                [](const FlyablePath &p) -> py::object {
                    return p.family == PathFamily::DubinsAirplane ? py::cast(p.dubinsAirplane) : py::cast(p.csc);
                },
                "The path held: a Path or a DubinsAirplanePath.")
            .def(
                "sample", [](const FlyablePath &p, double s) { return pointRow(p.sample(s)); }, py::arg("s"),
                "Position and tangent at arc length s (clamped), an array x, y, z, tx, ty, tz.")
            .def("samples", &samplesEvery<FlyablePath>, py::arg("spacing") = 1.0,
                 "Points every spacing metres and at the end: an N x 6 array.")
            .def("__repr__", [](const FlyablePath &p) {
                std::ostringstream o;
                o.precision(8);
                o << "FlyablePath(" << pathFamilyName(p.family) << ", length=" << p.length() << ")";
                return o.str();
            });

        m.def(
            "solve_flyable",
            [](const Configuration &a, const Configuration &b, const std::string &family, const Vehicle &vehicle,
               const std::optional<RadiusModel> &model, double maxPitch, bool exactShortest) {
                FlyableOptions o;
                o.maxPitch = maxPitch;
                o.solver.exactShortest = exactShortest;
                const PathFamily f = pathFamilyFromName(family);
                return solveFlyable(vehicle, model ? *model : RadiusModel::planeDependent(vehicle), a, b, f, o);
            },
            py::arg("start"), py::arg("goal"), py::kw_only(), py::arg("family") = "csc",
            py::arg("vehicle") = Vehicle(), py::arg("model") = py::none(), py::arg("max_pitch") = defaultMaxPitch,
            py::arg("exact_shortest") = SolverOptions().exactShortest,
            "The shortest path of the family ('csc', 'dubins-airplane' or 'shortest-flyable') within the pitch "
            "bound: a FlyablePath. The CSC paths use model (default: the vehicle's r(psi)); exact_shortest=False "
            "solves them in the fast mode (docs/method.md section 12).");

        py::class_<FlyabilityReport>(m, "FlyabilityReport", "What the flyability check found.")
            .def_property_readonly("flyable", &FlyabilityReport::flyable, "True when no violation was found.")
            .def_property_readonly(
                "violation", [](const FlyabilityReport &r) { return flyabilityViolationName(r.violation); },
                "'none', 'curvature', 'pitch jump', 'pitch bound', ...")
            .def_readonly("s", &FlyabilityReport::s, "Arc length of the violation, m.")
            .def_readonly("measured", &FlyabilityReport::measured, "The measured value there.")
            .def_readonly("allowed", &FlyabilityReport::allowed, "The allowed value.")
            .def_readonly("min_radius_ratio", &FlyabilityReport::minRadiusRatio,
                          "Smallest radius of curvature over the allowed one along the path.")
            .def_readonly("max_abs_pitch", &FlyabilityReport::maxAbsPitch, "Largest |flight-path angle|, rad.")
            .def("__repr__", [](const FlyabilityReport &r) {
                std::ostringstream o;
                o.precision(6);
                o << "FlyabilityReport(" << flyabilityViolationName(r.violation);
                if (!r.flyable())
                    o << " at s=" << r.s << ", measured=" << r.measured << ", allowed=" << r.allowed;
                return o.str() + ")";
            });

        const auto options = [](double spacing, double maxPitch) {
            FlyabilityOptions o;
            o.spacing = spacing;
            o.maxPitch = maxPitch;
            return o;
        };
        m.def(
            "check_flyability",
            [options](const FlyablePath &p, const Vehicle &v, double spacing, double maxPitch) {
                return checkFlyability(v, p, options(spacing, maxPitch));
            },
            py::arg("path"), py::kw_only(), py::arg("vehicle") = Vehicle(), py::arg("spacing") = 0.5,
            py::arg("max_pitch") = defaultMaxPitch,
            "Samples the path every spacing metres and checks the radius of curvature against r(psi) of the "
            "normal's elevation, pitch continuity and the pitch bound.");
        m.def(
            "check_flyability",
            [options](const CSCPath &p, const Vehicle &v, double spacing, double maxPitch) {
                return checkFlyability(v, p, options(spacing, maxPitch));
            },
            py::arg("path"), py::kw_only(), py::arg("vehicle") = Vehicle(), py::arg("spacing") = 0.5,
            py::arg("max_pitch") = defaultMaxPitch, "The same for a CSC Path.");
    }
}  // namespace csc3d::python
