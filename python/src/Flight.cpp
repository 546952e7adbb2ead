// Bindings of the flight layer: flying a planned mission with the point-mass aircraft and the
// guidance law (what `csc3d fly` does, from src/cli/Fly.cpp), the figures and the flown states.
#include "Bindings.h"

#include "csc3d/flight/Flight.h"
#include "csc3d/flight_jsbsim/JSBSimAircraft.h"
#include "csc3d/report/FlightOutput.h"
#include "csc3d/report/Json.h"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <memory>
#include <sstream>

namespace csc3d::python
{
    namespace
    {
        /** A flight with what names its hits and segments: the plan it flew and the world. */
        struct FlownMission
        {
            FlightReport flight;
            MissionReport plan;
            std::shared_ptr<const World> world;
        };

        /** One number of each flown instant, as a 1-D array. */
        template <typename T, typename F>
        py::array_t<T> column(const FlownMission &f, F value)
        {
            py::array_t<T> a(static_cast<py::ssize_t>(f.flight.samples.size()));
            auto r = a.template mutable_unchecked<1>();
            for (std::size_t i = 0; i < f.flight.samples.size(); ++i)
                r(static_cast<py::ssize_t>(i)) = value(f.flight.samples[i]);
            return a;
        }

        py::array_t<double> positions(const FlownMission &f)
        {
            py::array_t<double> a({static_cast<py::ssize_t>(f.flight.samples.size()), static_cast<py::ssize_t>(3)});
            auto r = a.mutable_unchecked<2>();
            for (std::size_t i = 0; i < f.flight.samples.size(); ++i)
                for (int k = 0; k < 3; ++k)
                    r(static_cast<py::ssize_t>(i), k) = f.flight.samples[i].state.position[k];
            return a;
        }

        FlownMission fly(const MissionReport &plan, const Mission &mission, double rate, const Eigen::Vector3d &wind,
                         const std::string &model)
        {
            if (model != "point-mass" && model != "jsbsim")
                throw std::invalid_argument("model '" + model + "': the models are 'point-mass' and 'jsbsim'");
            const Vehicle own = JSBSimAircraftOptions().vehicle;
            if (model == "jsbsim" && plan.vehicle.airspeed() != own.airspeed())
                throw std::invalid_argument("model 'jsbsim' flies the Aerosonde, with its own vehicle: plan the mission with "
                                            "jsbsim_vehicle() (25 m/s, load factor 1.5)");
            FlightOptions options;
            options.rate = rate;
            options.wind = wind;
            FlownMission f{FlightReport(), plan, std::make_shared<World>(mission.world)};
            py::gil_scoped_release release;
            if (model == "point-mass")
                f.flight = flyMission(plan, *f.world, options);
            else
            {
                options.guidance.lookahead = JSBSimAircraftOptions().lookahead;
                JSBSimAircraft aircraft(plan.vehicle);
                f.flight = flyMission(plan, *f.world, options, aircraft);
            }
            return f;
        }

        /** Defines the read-only property \e name of \e flight: value() of each flown instant. */
        template <typename T, typename F>
        void defColumn(py::class_<FlownMission> &flight, const char *name, F value, const char *doc)
        {
            flight.def_property_readonly(
                name, [value](const FlownMission &f) { return column<T>(f, value); }, doc);
        }
    }  // namespace

    void bindFlight(py::module_ &m)
    {
        py::class_<FlightFigures>(m, "FlightFigures", "The figures of one segment of a flight, or of all of it.")
            .def_readonly("index", &FlightFigures::index, "0-based index of the segment.")
            .def_readonly("time", &FlightFigures::time, "Time flown, s.")
            .def_readonly("max_cross_track", &FlightFigures::maxCrossTrack, "Largest cross-track error, m.")
            .def_readonly("rms_cross_track", &FlightFigures::rmsCrossTrack, "RMS cross-track error over time, m.")
            .def_readonly("max_load_factor", &FlightFigures::maxLoadFactor, "Largest load factor flown.")
            .def_readonly("max_demanded_load_factor", &FlightFigures::maxDemandedLoadFactor,
                          "Largest load factor the guidance asked for.")
            .def_readonly("saturated_time", &FlightFigures::saturatedTime, "Time with the command saturated, s.")
            .def_readonly("clear", &FlightFigures::clear, "True when every flown chord is clear of the world.")
            .def_readonly("hit_time", &FlightFigures::hitTime, "Start time of the first chord not clear, s.")
            .def_readonly("min_clearance", &FlightFigures::minClearance,
                          "Smallest clearance of the states flown, m (inf in an empty world).")
            .def("__repr__", [](const FlightFigures &f) {
                std::ostringstream o;
                o.precision(6);
                o << "FlightFigures(time=" << f.time << ", max_cross_track=" << f.maxCrossTrack
                  << ", max_load_factor=" << f.maxLoadFactor << ", clear=" << (f.clear ? "True" : "False") << ")";
                return o.str();
            });

        py::class_<FlownMission> flight(m, "Flight",
                                 "A planned mission flown by the point-mass aircraft under the guidance law "
                                 "(docs/fly.md): its figures and every flown state, one per integration step.");
        flight
            .def_property_readonly(
                "ok", [](const FlownMission &f) { return f.flight.ok(); }, "True when it completed clear of the world.")
            .def_property_readonly(
                "end", [](const FlownMission &f) { return flightEndName(f.flight.end); },
                "'completed' or 'time limit'.")
            .def_property_readonly(
                "path_length", [](const FlownMission &f) { return f.flight.pathLength; }, "Length of the path, m.")
            .def_property_readonly(
                "chord_deviation", [](const FlownMission &f) { return f.flight.chordDeviation; },
                "Bound on the distance between the flown curve and the chords checked, m.")
            .def_property_readonly(
                "segments", [](const FlownMission &f) { return f.flight.segments; },
                "The figures of each segment, in order.")
            .def_property_readonly(
                "total", [](const FlownMission &f) { return f.flight.total; }, "The figures of the whole flight.")
            .def_property_readonly("position", &positions, "Position of each state, m (N x 3 array).")
            .def(
                "table",
                [](const FlownMission &f) {
                    std::ostringstream o;
                    printFlightTable(o, f.flight, f.plan, *f.world);
                    return o.str();
                },
                "The per-segment table `csc3d fly` prints.")
            .def(
                "to_dict", [](const FlownMission &f) { return jsonObject(flightJson(f.flight, f.plan, *f.world)); },
                "The flight as `csc3d fly --json` writes it.")
            .def("__repr__", [](const FlownMission &f) {
                std::ostringstream o;
                o.precision(6);
                o << "Flight(" << flightEndName(f.flight.end) << ", " << f.flight.samples.size()
                  << " states, max_cross_track=" << f.flight.total.maxCrossTrack
                  << ", clear=" << (f.flight.total.clear ? "True" : "False") << ")";
                return o.str();
            });
        // Every flown state, one per integration step.
        defColumn<double>(flight, "time", [](const FlightSample &s) { return s.time; }, "Time of each state, s.");
        defColumn<double>(flight, "heading", [](const FlightSample &s) { return s.state.heading; },
                          "Heading of each state, rad.");
        defColumn<double>(flight, "pitch", [](const FlightSample &s) { return s.state.pitch; },
                          "Flight-path angle of each state, rad.");
        defColumn<double>(flight, "load_factor", [](const FlightSample &s) { return s.control.loadFactor; },
                          "Load factor flown from each state.");
        defColumn<double>(flight, "bank", [](const FlightSample &s) { return s.control.bank; },
                          "Bank angle flown from each state, rad.");
        defColumn<double>(flight, "demanded_load_factor", [](const FlightSample &s) { return s.demandedLoadFactor; },
                          "Load factor the guidance asked for (before saturation).");
        defColumn<bool>(flight, "saturated", [](const FlightSample &s) { return s.saturated; },
                        "True where the command was saturated (bool array).");
        defColumn<double>(flight, "cross_track", [](const FlightSample &s) { return s.crossTrack; },
                          "Cross-track error of each state, m.");
        defColumn<long>(flight, "segment", [](const FlightSample &s) { return static_cast<long>(s.segment); },
                        "0-based mission segment of the nearest path point of each state (int array).");

        m.def("fly_mission", &fly, py::arg("report"), py::arg("mission"), py::kw_only(),
              py::arg("rate") = FlightOptions().rate, py::arg("wind") = Eigen::Vector3d::Zero().eval(),
              py::arg("model") = std::string("point-mass"),
              "Flies a planned mission (a MissionReport with every segment planned) in the mission's world, as "
              "`csc3d fly` does: rate in Hz, a constant wind in m/s; model 'point-mass' or 'jsbsim' (the Aerosonde "
              "flown by JSBSim in six degrees of freedom, docs/fly6dof.md; plan with jsbsim_vehicle()). Raises "
              "ValueError naming the value at fault (a plan with a failed segment, a rate or wind out of bounds, an "
              "unknown model), RuntimeError when JSBSim cannot be run.");
        m.def("jsbsim_vehicle", [] { return JSBSimAircraftOptions().vehicle; },
              "The vehicle the 'jsbsim' model flies: the Aerosonde at 25 m/s and a load factor of 1.5.");
    }
}  // namespace csc3d::python
