// Bindings of the geometry core: the vehicle, the radius models, configurations, CSC paths and
// the solver.
#include "Bindings.h"

#include "csc3d/core/ArcGeometry.h"
#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/Configuration.h"
#include "csc3d/core/RadiusModel.h"
#include "csc3d/core/Vehicle.h"

#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <limits>
#include <sstream>

namespace csc3d::python
{
    namespace
    {
        using Vec3 = Eigen::Vector3d;
        using Rows = Eigen::Matrix<double, 2, 3, Eigen::RowMajor>;

        Rows rows(const Vec3 &a, const Vec3 &b)
        {
            Rows r;
            r.row(0) = a.transpose();
            r.row(1) = b.transpose();
            return r;
        }

        std::string modelRepr(const RadiusModel &model)
        {
            std::ostringstream o;
            o.precision(6);
            switch (model.kind())
            {
            case RadiusModel::Kind::PlaneDependent:
                o << "RadiusModel.plane_dependent(airspeed=" << model.vehicle().airspeed()
                  << ", load_factor=" << model.vehicle().loadFactor() << ", scale=" << model.scale() << ")";
                break;
            case RadiusModel::Kind::Fixed:
                o << "RadiusModel.fixed(" << model.maxRadius() << ")";
                break;
            case RadiusModel::Kind::Given:
                o << "RadiusModel.given(" << model.radius(0, 0.0, nullptr) << ", " << model.radius(1, 0.0, nullptr)
                  << ")";
                break;
            }
            return o.str();
        }

        std::string pathRepr(const CSCPath &p)
        {
            std::ostringstream o;
            o.precision(8);
            o << "Path(" << variantName(p.variant) << ", " << statusName(p.status);
            if (p.ok())
                o << ", length=" << p.length() << ", r1=" << p.r1() << ", r2=" << p.r2();
            o << ')';
            return o.str();
        }
    }  // namespace

    void bindCore(py::module_ &m)
    {
        m.attr("VARIANTS") = py::make_tuple("short-short", "short-long", "long-short", "long-long");

        py::class_<Vehicle>(m, "Vehicle",
                            "A fixed-wing vehicle: airspeed (m/s), maximum load factor (> 1) and gravity (m/s^2).")
            .def(py::init<double, double, double>(), py::arg("airspeed") = 15.0, py::arg("load_factor") = 1.2002,
                 py::arg("gravity") = 9.81,
                 "The vehicle; the defaults are the paper's (15 m/s, 1.2002, 9.81). Raises ValueError "
                 "naming a bad value.")
            .def_property_readonly("airspeed", &Vehicle::airspeed, "Airspeed va, m/s.")
            .def_property_readonly("load_factor", &Vehicle::loadFactor, "Maximum load factor eta.")
            .def_property_readonly("gravity", &Vehicle::gravity, "Gravity g, m/s^2.")
            .def_property_readonly("rh", &Vehicle::rh, "Horizontal-plane radius r(0), the smallest, m.")
            .def_property_readonly("rv", &Vehicle::rv, "Vertical-plane radius r(pi/2), the largest, m.")
            .def("turn_radius", &Vehicle::turnRadius, py::arg("psi"),
                 "Minimum turn radius r(psi) in a plane whose normal makes angle psi (rad) with the vertical.")
            .def("turn_radius_for_normal", &Vehicle::turnRadiusForNormal, py::arg("normal"),
                 "Minimum turn radius in the plane with this normal (need not be unit).")
            .def(
                "with_pitch_limits",
                [](const Vehicle &v, double climb, double descent) { return v.withPitchLimits({climb, descent}); },
                py::arg("max_climb"), py::arg("max_descent"),
                "The same vehicle climbing at most max_climb and descending at most max_descent (radians, each "
                "in (0, pi/2]): every family, the flyability check and the flight keep them (docs/autopilot.md).")
            .def_property_readonly(
                "max_climb", [](const Vehicle &v) { return v.pitchLimits().climb; },
                "The steepest climb, radians (pi/2: no limit).")
            .def_property_readonly(
                "max_descent", [](const Vehicle &v) { return v.pitchLimits().descent; },
                "The steepest descent, radians, positive (pi/2: no limit).")
            .def("__repr__", [](const Vehicle &v) {
                std::ostringstream o;
                o.precision(6);
                o << "Vehicle(airspeed=" << v.airspeed() << ", load_factor=" << v.loadFactor()
                  << ", gravity=" << v.gravity() << ")";
                return o.str();
            });

        py::class_<RadiusModel>(m, "RadiusModel",
                                "Where each arc's turn radius comes from: plane_dependent (k r(psi) of the arc's "
                                "plane), fixed (one radius in every plane) or given (r1, r2).")
            .def_static("plane_dependent", &RadiusModel::planeDependent, py::arg("vehicle") = Vehicle(),
                        py::arg("scale") = 1.0, "k r(psi) of the vehicle, k = scale >= 1.")
            .def_static("fixed", &RadiusModel::fixed, py::arg("radius"), "The same radius in every plane.")
            .def_static("given", &RadiusModel::given, py::arg("r1"), py::arg("r2"),
                        "Radius r1 for the first arc, r2 for the second.")
            .def_property_readonly("kind", &RadiusModel::name, "'plane-dependent', 'fixed' or 'given'.")
            .def_property_readonly("vehicle", &RadiusModel::vehicle,
                                   "The vehicle (meaningful for plane-dependent models).")
            .def_property_readonly("scale", &RadiusModel::scale, "The scale k of a plane-dependent model.")
            .def_property_readonly("max_radius", &RadiusModel::maxRadius, "The largest radius either arc can have.")
            .def_property_readonly("min_radius", &RadiusModel::minRadius, "The smallest radius either arc can have.")
            .def(
                "radius",
                [](const RadiusModel &model, int arc, const Vec3 &normal) {
                    if (arc != 0 && arc != 1)
                        throw std::invalid_argument("arc must be 0 (first) or 1 (second)");
                    return model.radius(arc, normalizedDirection(normal, "normal"));
                },
                py::arg("arc"), py::arg("normal"),
                "Radius of arc 0 (first) or 1 (second) in the plane with this normal.")
            .def("__repr__", &modelRepr);

        py::class_<Configuration>(m, "Configuration", "A position (m) and a unit direction of flight.")
            .def(py::init<const Vec3 &, const Vec3 &>(), py::arg("position"), py::arg("direction"),
                 "From a position and a direction (normalised). Raises ValueError for a zero or "
                 "non-finite direction.")
            .def_static("from_heading_pitch", &Configuration::fromHeadingPitch, py::arg("position"),
                        py::arg("heading"), py::arg("pitch") = 0.0,
                        "From a position, heading (yaw about z) and flight-path angle, radians.")
            .def_readonly("position", &Configuration::position, "Position, m.")
            .def_readonly("direction", &Configuration::direction, "Unit direction of flight.")
            .def_property_readonly("heading", &Configuration::heading, "Heading atan2(vy, vx), rad.")
            .def_property_readonly("pitch", &Configuration::pitch, "Flight-path angle asin(vz), rad.")
            .def("__repr__", [](const Configuration &c) {
                return "Configuration(position=" + vectorText(c.position) + ", direction=" +
                       vectorText(c.direction) + ")";
            });

        py::class_<CircularArc>(m, "Arc", "A circular arc of a path, in its own inclined plane.")
            .def_readonly("centre", &CircularArc::centre, "Centre of the circle.")
            .def_readonly("radial", &CircularArc::radial, "Unit vector from the centre to the start point.")
            .def_readonly("start_tangent", &CircularArc::startTangent, "Unit tangent at the start.")
            .def_readonly("radius", &CircularArc::radius, "Radius, m.")
            .def_readonly("angle", &CircularArc::angle, "Angle turned, rad, in [0, 2 pi).")
            .def_property_readonly("length", &CircularArc::length, "Arc length radius * angle.")
            .def_property_readonly("normal", &CircularArc::normal, "Unit normal of the arc's plane.")
            .def("__repr__", [](const CircularArc &a) {
                std::ostringstream o;
                o.precision(8);
                o << "Arc(centre=" << vectorText(a.centre) << ", radius=" << a.radius << ", angle=" << a.angle << ")";
                return o.str();
            });

        py::class_<CSCPath>(m, "Path",
                            "One CSC path (arc, straight, arc) of one variant; only an ok path is flyable.")
            .def_property_readonly(
                "variant", [](const CSCPath &p) { return std::string(variantName(p.variant)); },
                "'short-short', 'short-long', 'long-short' or 'long-long'.")
            .def_property_readonly(
                "status", [](const CSCPath &p) { return std::string(statusName(p.status)); },
                "'ok', 'did not converge', 'straight segment reversed', 'degenerate', 'unsolved', "
                "'beyond bound' or 'refused'.")
            .def_property_readonly("ok", &CSCPath::ok, "True when the status is 'ok'.")
            .def("__bool__", &CSCPath::ok, "True when the status is 'ok'.")
            .def_readonly("start", &CSCPath::start, "Start configuration.")
            .def_readonly("goal", &CSCPath::goal, "Goal configuration.")
            .def_property_readonly("length", &CSCPath::length, "Total length a1 + S + a2 (inf unless ok).")
            .def_property_readonly("r1", &CSCPath::r1, "Radius of the first arc.")
            .def_property_readonly("r2", &CSCPath::r2, "Radius of the second arc.")
            .def_readonly("theta1", &CSCPath::theta1, "acos(v1 . x), rad.")
            .def_readonly("theta2", &CSCPath::theta2, "acos(v2 . x), rad.")
            .def_readonly("straight", &CSCPath::straight, "Length S of the straight segment.")
            .def_readonly("direction", &CSCPath::direction, "Unit direction x of the straight segment.")
            .def_readonly("arc1", &CSCPath::arc1, "The first arc.")
            .def_readonly("arc2", &CSCPath::arc2, "The second arc.")
            .def_property_readonly(
                "tangent_points", [](const CSCPath &p) { return rows(p.tangentPoint1(), p.tangentPoint2()); },
                "The tangent points P1 (end of arc 1) and P2 (start of arc 2), a 2 x 3 array.")
            .def_property_readonly(
                "centres", [](const CSCPath &p) { return rows(p.arc1.centre, p.arc2.centre); },
                "The centres of the two arcs, a 2 x 3 array.")
            .def_property_readonly(
                "angles", [](const CSCPath &p) { return py::make_tuple(p.arc1.angle, p.arc2.angle); },
                "The angles the two arcs turn through, rad.")
            .def_readonly("residual", &CSCPath::residual, "Closure residual, m.")
            .def_readonly("iterations", &CSCPath::iterations, "Iterations the solver took.")
            .def_property_readonly("piece_boundaries", &CSCPath::pieceBoundaries,
                                   "Arc lengths where the pieces meet: (0, a1, a1 + S, L).")
            .def_property_readonly("max_pitch", &maxAbsPitch,
                                   "Largest |flight-path angle| over every point of the path, rad.")
            .def(
                "sample",
                [](const CSCPath &p, double s) { return pointRow(p.sample(s)); },
                py::arg("s"), "Position and tangent at arc length s (clamped), an array x, y, z, tx, ty, tz.")
            .def(
                "samples",
                [](const CSCPath &p, std::size_t n) {
                    if (n < 1)
                        throw std::invalid_argument("samples: n must be at least 1");
                    return pointsArray(p.samples(n));
                },
                py::arg("n") = 100, "n evenly spaced points from s = 0 to L, an n x 6 array (x, y, z, tx, ty, tz).")
            .def("__repr__", &pathRepr);

        py::class_<CSCSolution>(m, "Solution", "The four CSC variants between two configurations.")
            .def_property_readonly(
                "variants", [](const CSCSolution &s) { return std::vector<CSCPath>(s.variants.begin(), s.variants.end()); },
                "The four paths, in the order of VARIANTS.")
            .def_property_readonly(
                "shortest_index",
                [](const CSCSolution &s) -> py::object {
                    return s.shortestIndex >= 0 ? py::object(py::int_(s.shortestIndex)) : py::none();
                },
                "Index of the shortest ok variant, or None.")
            .def_property_readonly("shortest", &CSCSolution::shortest,
                                   "The shortest ok variant (variant 0 when none is ok).")
            .def_property_readonly("ok", &CSCSolution::ok, "True when some variant is ok.")
            .def("__getitem__",
                 [](const CSCSolution &s, const std::string &name) {
                     return s.variants[static_cast<int>(variantFromName(name))];
                 },
                 py::arg("variant"), "The path of a variant by name ('short-long').")
            .def("__getitem__",
                 [](const CSCSolution &s, int i) {
                     if (i < -4 || i > 3)
                         throw py::index_error("a solution has four variants (index 0 to 3)");
                     return s.variants[static_cast<std::size_t>((i + 4) % 4)];
                 },
                 py::arg("index"), "The path of a variant by index, in the order of VARIANTS.")
            .def("__len__", [](const CSCSolution &) { return 4; }, "Four: one path per variant.")
            .def(
                "__iter__",
                [](const CSCSolution &s) {
                    return py::iter(py::cast(std::vector<CSCPath>(s.variants.begin(), s.variants.end())));
                },
                "The four paths, in the order of VARIANTS.")
            .def("__repr__", [](const CSCSolution &s) {
                std::string r = "Solution(";
                for (std::size_t i = 0; i < 4; ++i)
                    r += (i ? ", " : "") + pathRepr(s.variants[i]);
                return r + ")";
            });

        py::class_<CSCSolver>(m, "Solver", "The variable-radius 3D CSC solver of a radius model.")
            .def(py::init([](const RadiusModel &model, double relativeTolerance, int maxIterations,
                             double multiStartSeparation, bool exactShortest) {
                     SolverOptions o;
                     o.relativeTolerance = relativeTolerance;
                     o.maxIterations = maxIterations;
                     o.multiStartSeparation = multiStartSeparation;
                     o.exactShortest = exactShortest;
                     return CSCSolver(model, o);
                 }),
                 py::arg("model") = RadiusModel::planeDependent(Vehicle()), py::kw_only(),
                 py::arg("relative_tolerance") = SolverOptions().relativeTolerance,
                 py::arg("max_iterations") = SolverOptions().maxIterations,
                 py::arg("multi_start_separation") = SolverOptions().multiStartSeparation,
                 py::arg("exact_shortest") = SolverOptions().exactShortest,
                 "A solver of the model (default: r(psi) of the paper's vehicle); exact_shortest=False is "
                 "the fast mode (docs/method.md section 12).")
            .def_property_readonly("model", &CSCSolver::radiusModel, "The radius model.")
            .def("solve", py::overload_cast<const Configuration &, const Configuration &>(&CSCSolver::solve, py::const_),
                 py::arg("start"), py::arg("goal"), "All four variants: a Solution.")
            .def(
                "solve_variant",
                [](const CSCSolver &s, const Configuration &a, const Configuration &b, const std::string &variant) {
                    return s.solve(a, b, variantFromName(variant));
                },
                py::arg("start"), py::arg("goal"), py::arg("variant"), "One variant by name: a Path.")
            .def(
                "solve_shortest",
                [](const CSCSolver &s, const Configuration &a, const Configuration &b,
                   const std::optional<CSCSolver::PathFilter> &accept, double bound) {
                    return s.solveShortest(a, b, accept ? *accept : CSCSolver::PathFilter(), bound);
                },
                py::arg("start"), py::arg("goal"), py::arg("accept") = py::none(),
                py::arg("bound") = std::numeric_limits<double>::infinity(),
                "The shortest ok path that accept(path) accepts (every path when None) and shorter "
                "than bound; when none, a path whose status says why ('beyond bound', 'refused', ...).")
            .def(
                "length_lower_bound",
                [](const CSCSolver &s, const Configuration &a, const Configuration &b,
                   const std::optional<std::string> &variant) {
                    return variant ? s.lengthLowerBound(a, b, variantFromName(*variant)) : s.lengthLowerBound(a, b);
                },
                py::arg("start"), py::arg("goal"), py::arg("variant") = py::none(),
                "A lower bound on the length of the variant's paths (of every variant when None).")
            .def("__repr__", [](const CSCSolver &s) { return "Solver(" + modelRepr(s.radiusModel()) + ")"; });

        m.def(
            "solve", [](const Configuration &a, const Configuration &b, const RadiusModel &model) {
                return CSCSolver(model).solve(a, b);
            },
            py::arg("start"), py::arg("goal"), py::arg("model") = RadiusModel::planeDependent(Vehicle()),
            "All four CSC variants from start to goal under the model: Solver(model).solve(start, goal).");
        m.def(
            "solve_shortest",
            [](const Configuration &a, const Configuration &b, const RadiusModel &model,
               const std::optional<CSCSolver::PathFilter> &accept, double bound) {
                return CSCSolver(model).solveShortest(a, b, accept ? *accept : CSCSolver::PathFilter(), bound);
            },
            py::arg("start"), py::arg("goal"), py::arg("model") = RadiusModel::planeDependent(Vehicle()),
            py::arg("accept") = py::none(), py::arg("bound") = std::numeric_limits<double>::infinity(),
            "The shortest acceptable CSC path: Solver(model).solve_shortest(start, goal, accept, bound).");
    }
}  // namespace csc3d::python
