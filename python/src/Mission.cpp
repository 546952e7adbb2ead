// Bindings of mission planning: the planner with its fallbacks, its report, and plan_mission()
// (what `csc3d plan` does, from src/cli/Plan.cpp).
#include "Bindings.h"

#include "csc3d/core/PathFamily.h"
#include "csc3d/mission/MissionPlanner.h"
#include "csc3d/report/Json.h"
#include "csc3d/report/MissionOutput.h"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <sstream>

namespace csc3d::python
{
    namespace
    {
        RadiusModel::Kind radiiFromName(const std::string &name)
        {
            if (name == "plane-dependent")
                return RadiusModel::Kind::PlaneDependent;
            if (name == "fixed")
                return RadiusModel::Kind::Fixed;
            throw std::invalid_argument("unknown radii '" + name + "' (one of plane-dependent, fixed)");
        }

        /** Points of missionSamples(): N x 6 (x, y, z, tx, ty, tz), or with \e full N x 9 with
            s first and the 1-based segment and piece last, as the CSV of `csc3d plan --csv`. */
        py::array_t<double> samplesArray(const MissionReport &report, double spacing, bool full)
        {
            const std::vector<MissionSample> samples = missionSamples(report, spacing);
            const py::ssize_t columns = full ? 9 : 6, offset = full ? 1 : 0;
            py::array_t<double> a({static_cast<py::ssize_t>(samples.size()), columns});
            auto r = a.mutable_unchecked<2>();
            for (std::size_t i = 0; i < samples.size(); ++i)
            {
                const py::ssize_t row = static_cast<py::ssize_t>(i);
                const MissionSample &s = samples[i];
                for (int k = 0; k < 3; ++k)
                {
                    r(row, offset + k) = s.point.position[k];
                    r(row, offset + 3 + k) = s.point.tangent[k];
                }
                if (full)
                {
                    r(row, 0) = s.s;
                    r(row, 7) = static_cast<double>(s.segment + 1);
                    r(row, 8) = static_cast<double>(s.piece + 1);
                }
            }
            return a;
        }

        MissionReport planWith(const Mission &mission, bool fixedRadius, const std::string &planner, double timeLimit,
                               double maxScale, bool noPlanner, unsigned long seed, const std::string &family)
        {
            MissionPlannerOptions o;  // as "csc3d plan" makes them from its options
            o.radii = fixedRadius ? RadiusModel::Kind::Fixed : RadiusModel::Kind::PlaneDependent;
            o.planner = planner;
            o.plannerTimeLimit = timeLimit;
            o.maxScale = maxScale;
            o.tryPlanner = !noPlanner;
            o.family = pathFamilyFromName(family);
            setPlannerSeed(seed);
            py::gil_scoped_release release;
            return MissionPlanner(mission, o).plan(mission);
        }
    }  // namespace

    void bindMission(py::module_ &m)
    {
        py::class_<SegmentReport>(m, "SegmentReport", "What was done for one pair of consecutive waypoints.")
            .def_readonly("index", &SegmentReport::index, "0-based index of the segment.")
            .def_readonly("from_", &SegmentReport::from, "Name of the start waypoint.")
            .def_readonly("to", &SegmentReport::to, "Name of the goal waypoint.")
            .def_readonly("start", &SegmentReport::start, "The start configuration.")
            .def_readonly("goal", &SegmentReport::goal, "The goal configuration.")
            .def_readonly("wind", &SegmentReport::wind, "The wind it was planned for, m/s (its pieces are air paths).")
            .def_property_readonly("time", &SegmentReport::time, "Its flight time, s.")
            .def_property_readonly(
                "method", [](const SegmentReport &s) { return std::string(methodName(s.method)); },
                "'variant', 'wider-turn', 'planner' or 'failed'.")
            .def_property_readonly(
                "variant",
                [](const SegmentReport &s) -> py::object {
                    if (s.method != SegmentMethod::Variant && s.method != SegmentMethod::WiderTurn)
                        return py::none();
                    if (s.pieces.front().family == PathFamily::DubinsAirplane)
                        return py::str(s.pieces.front().dubinsAirplane.wordName());
                    return py::str(variantName(s.variant));
                },
                "The variant of a variant or wider-turn segment (the word of a Dubins-airplane path), else None.")
            .def_property_readonly(
                "family", [](const SegmentReport &s) { return pathFamilyName(s.family); },
                "The family the segment was planned with: 'csc', 'dubins-airplane' or 'shortest-flyable'.")
            .def_readonly("shortest_variant", &SegmentReport::shortestVariant,
                          "True when that variant is the shortest of the four.")
            .def_readonly("scale", &SegmentReport::scale, "The turn-radius scale k (1 unless wider-turn).")
            .def_property_readonly(
                "pieces",
                [](const SegmentReport &s) {
                    py::list out;
                    for (const FlyablePath &p : s.pieces)
                        out.append(p.family == PathFamily::DubinsAirplane ? py::cast(p.dubinsAirplane) : py::cast(p.csc));
                    return out;
                },
                "The pieces, start to goal: each a Path (csc) or a DubinsAirplanePath (dubins-airplane).")
            .def_readonly("flyable_pieces", &SegmentReport::pieces,
                          "The same pieces as FlyablePaths (each with its family).")
            .def_readonly("flyability", &SegmentReport::flyability,
                          "The flyability check of the segment's whole path (a FlyabilityReport), at the "
                          "mission's pitch bound.")
            .def_readonly("length", &SegmentReport::length, "Total length, m (0 when failed).")
            .def_readonly("time_ms", &SegmentReport::timeMs, "Time spent on the segment, ms.")
            .def_readonly("separation", &SegmentReport::separation, "Distance between the waypoints, m.")
            .def_readonly("closer_than_4rv", &SegmentReport::closerThan4rv, "True when closer than 4 rv.")
            .def_readonly("max_pitch", &SegmentReport::maxPitch, "Largest |flight-path angle| of the pieces, rad.")
            .def_property_readonly(
                "planner",
                [](const SegmentReport &s) -> py::object { return s.planner.empty() ? py::object(py::none()) : py::object(py::str(s.planner)); },
                "The planner that ran, or None.")
            .def_readonly("planner_states", &SegmentReport::plannerStates, "States of the planner's solution.")
            .def_property_readonly("flags", &flagTexts, "The notes of the table ('closer than 4 rv', ...).")
            .def_property_readonly("attempts", &attemptTexts, "Each thing tried that did not clear, as text.")
            .def_property_readonly(
                "failure",
                [](const SegmentReport &s) -> py::object { return s.ok() ? py::object(py::none()) : py::object(py::str(failureText(s))); },
                "Why the segment failed, as one line, or None.")
            .def_property_readonly("ok", &SegmentReport::ok, "True unless the method is 'failed'.")
            .def_property_readonly("min_radius", &SegmentReport::minRadius,
                                   "Smallest radius of the pieces (arcs; helices' horizontal and transitions' radii).")
            .def_property_readonly("max_radius", &SegmentReport::maxRadius, "Largest radius of the pieces, likewise.")
            .def(
                "sample",
                [](const SegmentReport &s, double at) {
                    if (!s.ok())
                        throw std::invalid_argument("sample: segment " + s.from + " -> " + s.to + " has no path");
                    return pointRow(s.sample(at));
                },
                py::arg("s"), "Position and tangent at arc length s from the segment's start (clamped).")
            .def("to_dict", [](const SegmentReport &s) { return jsonObject(segmentJson(s)); },
                 "The segment as `csc3d plan --json` writes it.")
            .def("__repr__", [](const SegmentReport &s) {
                std::ostringstream o;
                o.precision(6);
                o << "SegmentReport(" << s.index + 1 << ": " << s.from << " -> " << s.to << ", " << methodName(s.method);
                if (s.ok())
                    o << ", length=" << s.length;
                o << ")";
                return o.str();
            });

        py::class_<MissionReport>(m, "MissionReport", "The planned mission: one SegmentReport per segment, and totals.")
            .def_readonly("vehicle", &MissionReport::vehicle, "The vehicle.")
            .def_property_readonly("radius_model", &MissionReport::radiusModelName, "'plane-dependent' or 'fixed'.")
            .def_readonly("segments", &MissionReport::segments, "The segments, in order.")
            .def_readonly("total_length", &MissionReport::totalLength, "Sum of the planned segments' lengths, m.")
            .def_readonly("total_time_ms", &MissionReport::totalTimeMs, "Time of the whole mission, ms.")
            .def_readonly("wind", &MissionReport::wind, "The wind it was planned for, m/s.")
            .def_readonly("tracking_clearance", &MissionReport::trackingClearance,
                          "The clearance its paths keep beyond the safety margins, m.")
            .def_readonly("planning_load_factor", &MissionReport::planningLoadFactor,
                          "The load factor its paths were planned with.")
            .def_property_readonly("ok", &MissionReport::ok, "True when every segment was planned.")
            .def_property_readonly("failures", &MissionReport::failures, "Number of failed segments.")
            .def_property_readonly(
                "family", [](const MissionReport &r) { return pathFamilyName(r.family); }, "The family of the paths.")
            .def_readonly("max_pitch", &MissionReport::maxPitch,
                          "The pitch bound of the paths and the flyability check, rad (pi/2: none).")
            .def_property_readonly("unflyable", &MissionReport::unflyable,
                                   "Number of planned segments that fail the flyability check.")
            .def(
                "count", [](const MissionReport &r, const std::string &method) {
                    for (SegmentMethod s : {SegmentMethod::Variant, SegmentMethod::WiderTurn, SegmentMethod::Planner,
                                            SegmentMethod::Failed})
                        if (method == methodName(s))
                            return r.count(s);
                    throw std::invalid_argument("unknown method '" + method +
                                                "' (one of variant, wider-turn, planner, failed)");
                },
                py::arg("method"), "Number of segments joined with method ('variant', 'wider-turn', ...).")
            .def("samples", &samplesArray, py::arg("spacing") = 1.0, py::arg("full") = false,
                 "The dense path: points every spacing metres and at each segment's ends, an N x 6 array "
                 "(x, y, z, tx, ty, tz); full=True gives N x 9 (s first, segment and piece last) as "
                 "`csc3d plan --csv`.")
            .def(
                "table",
                [](const MissionReport &r) {
                    std::ostringstream o;
                    printMissionTable(o, r);
                    return o.str();
                },
                "The per-segment table `csc3d plan` prints.")
            .def("to_dict", [](const MissionReport &r) { return jsonObject(reportJson(r)); },
                 "The report as `csc3d plan --json` writes it (without mission and vehicle).")
            .def("__repr__", [](const MissionReport &r) {
                std::ostringstream o;
                o.precision(6);
                o << "MissionReport(" << r.radiusModelName() << ", " << r.segments.size() - r.failures() << " of "
                  << r.segments.size() << " segments planned, total_length=" << r.totalLength << ")";
                return o.str();
            });

        py::class_<MissionPlanner>(m, "MissionPlanner",
                                   "Plans paths through waypoints with the fallbacks: other variants, a wider turn, "
                                   "a sampling planner.")
            .def(py::init([](const Vehicle &vehicle, const World &world, const std::string &radii, bool tryOtherVariants,
                             bool tryWiderTurn, double maxScale, bool tryPlanner, const std::string &planner,
                             double plannerTimeLimit, int plannerSolutions, double maxPitch, const std::string &family,
                             double plannerMaxPitch, const std::optional<Eigen::Vector3d> &wind,
                             const std::string &directions, double trackingClearance, double loadMargin) {
                     MissionPlannerOptions o;
                     o.wind = wind;
                     o.directions = directionKindFromName(directions);
                     o.trackingClearance = trackingClearance;
                     o.loadMargin = loadMargin;
                     o.family = pathFamilyFromName(family);
                     o.plannerMaxPitch = plannerMaxPitch;
                     o.radii = radiiFromName(radii);
                     o.tryOtherVariants = tryOtherVariants;
                     o.tryWiderTurn = tryWiderTurn;
                     o.maxScale = maxScale;
                     o.tryPlanner = tryPlanner;
                     o.planner = planner;
                     o.plannerTimeLimit = plannerTimeLimit;
                     o.plannerSolutions = plannerSolutions;
                     o.maxPitch = maxPitch;
                     return std::make_unique<MissionPlanner>(vehicle, world, o);
                 }),
                 py::arg("vehicle"), py::arg("world"), py::kw_only(), py::arg("radii") = "plane-dependent",
                 py::arg("try_other_variants") = MissionPlannerOptions().tryOtherVariants,
                 py::arg("try_wider_turn") = MissionPlannerOptions().tryWiderTurn,
                 py::arg("max_scale") = MissionPlannerOptions().maxScale,
                 py::arg("try_planner") = MissionPlannerOptions().tryPlanner,
                 py::arg("planner") = MissionPlannerOptions().planner,
                 py::arg("planner_time_limit") = MissionPlannerOptions().plannerTimeLimit,
                 py::arg("planner_solutions") = MissionPlannerOptions().plannerSolutions,
                 py::arg("max_pitch") = MissionPlannerOptions().maxPitch, py::arg("family") = "csc",
                 py::arg("planner_max_pitch") = MissionPlannerOptions().plannerMaxPitch, py::arg("wind") = py::none(),
                 py::arg("directions") = "course",
                 py::arg("tracking_clearance") = MissionPlannerOptions().trackingClearance,
                 py::arg("load_margin") = MissionPlannerOptions().loadMargin,
                 "A planner for the vehicle in the world; radii 'plane-dependent' (r(psi)) or 'fixed' (rv); family "
                 "'csc', 'dubins-airplane' or 'shortest-flyable'; wind (m/s) to plan the minimum-time paths for, "
                 "the waypoints' directions 'course' or 'heading' in it; a tracking clearance (m) kept beyond the "
                 "safety margins and a load margin below eta (docs/wind.md). Raises ValueError for an option out of "
                 "range.")
            .def_property_readonly("pitch_bound", &MissionPlanner::pitchBound,
                                   "The pitch bound every path keeps and the flyability check applies, rad.")
            .def_property_readonly(
                "family", [](const MissionPlanner &p) { return pathFamilyName(p.options().family); },
                "The family of the paths.")
            .def_property_readonly("vehicle", &MissionPlanner::vehicle, "The vehicle.")
            .def_property_readonly("world", &MissionPlanner::world, "The world.")
            .def("radius_model", &MissionPlanner::radiusModel, py::arg("k") = 1.0,
                 "The radius model of turn-radius scale k.")
            .def(
                "plan",
                [](const MissionPlanner &p, const std::vector<Waypoint> &waypoints) {
                    // as plan_mission: runs repeat unless set_planner_seed() came first
                    setPlannerSeed(defaultPlannerSeed);
                    py::gil_scoped_release release;
                    return p.plan(waypoints);
                },
                py::arg("waypoints"),
                "Plans every segment of the waypoints (at least two): a MissionReport. The planner fallback is "
                "seeded with the default seed unless set_planner_seed() came first, so that runs repeat.")
            .def("__repr__", [](const MissionPlanner &p) {
                return std::string("MissionPlanner(") + RadiusModel::kindName(p.options().radii) + ", " +
                       std::to_string(p.world().size()) + " obstacles)";
            });

        m.def(
            "plan_mission",
            [](const Mission &mission, bool fixedRadius, const std::string &planner, double timeLimit, double maxScale,
               bool noPlanner, unsigned long seed, const std::string &family) {
                return planWith(mission, fixedRadius, planner, timeLimit, maxScale, noPlanner, seed, family);
            },
            py::arg("mission"), py::kw_only(), py::arg("fixed_radius") = false,
            py::arg("planner") = MissionPlannerOptions().planner, py::arg("time_limit") = MissionPlannerOptions().plannerTimeLimit,
            py::arg("max_scale") = MissionPlannerOptions().maxScale, py::arg("no_planner") = false,
            py::arg("seed") = defaultPlannerSeed, py::arg("family") = "csc",
            "Plans a Mission as `csc3d plan` does, with the same options and fallbacks: a MissionReport.");
        m.def(
            "plan_mission",
            [](const std::string &path, bool fixedRadius, const std::string &planner, double timeLimit,
               double maxScale, bool noPlanner, unsigned long seed, const std::string &family) {
                return planWith(Mission::load(path), fixedRadius, planner, timeLimit, maxScale, noPlanner, seed, family);
            },
            py::arg("mission"), py::kw_only(), py::arg("fixed_radius") = false,
            py::arg("planner") = MissionPlannerOptions().planner, py::arg("time_limit") = MissionPlannerOptions().plannerTimeLimit,
            py::arg("max_scale") = MissionPlannerOptions().maxScale, py::arg("no_planner") = false,
            py::arg("seed") = defaultPlannerSeed, py::arg("family") = "csc", "Loads the mission file at that path, then plans it.");
        m.def(
            "comparison_table",
            [](const MissionReport &variable, const MissionReport &fixed) {
                if (variable.segments.size() != fixed.segments.size())
                    throw std::invalid_argument("comparison_table: the reports have different numbers of segments");
                std::ostringstream o;
                printComparisonTable(o, variable, fixed);
                return o.str();
            },
            py::arg("variable"), py::arg("fixed"),
            "The side-by-side table of `csc3d plan --compare` of two reports of the same waypoints.");
        m.def("saving_percent", &savingPercent, py::arg("variable"), py::arg("fixed"),
              "100 (fixed - variable) / fixed.");
        m.def("available_planners", &availablePlanners, "The planners MissionPlanner(planner=...) accepts.");
        m.def("has_planner_fallback", &hasPlannerFallback, "True when built with the OMPL planner fallback.");
        m.def("set_planner_seed", &setPlannerSeed, py::arg("seed"),
              "Seeds the planner fallback (only before its first run in the process); True when set.");
    }
}  // namespace csc3d::python
