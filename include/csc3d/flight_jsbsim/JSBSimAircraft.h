#ifndef CSC3D_FLIGHT_JSBSIM_JSBSIM_AIRCRAFT_H
#define CSC3D_FLIGHT_JSBSIM_JSBSIM_AIRCRAFT_H

/** \file
    \brief A six-degree-of-freedom aircraft flown by JSBSim under csc3d's inner loops: the
    AircraftModel a flight steps for `csc3d fly --model jsbsim` (docs/fly6dof.md). Part of
    csc3d::flight_jsbsim. */

#include "csc3d/core/Vehicle.h"
#include "csc3d/flight/Aircraft.h"
#include "csc3d/flight_jsbsim/Autopilot.h"
#include "csc3d/flight_jsbsim/JSBSimSession.h"

#include <Eigen/Core>

#include <memory>
#include <string>

namespace csc3d
{
    /** \brief The properties the inner loops drive: the aircraft file's command inputs. */
    struct JSBSimControls
    {
        /** \brief Elevator command, radians (positive trailing edge down). */
        std::string elevator{"fcs/aerosonde/elevator-cmd-rad"};
        /** \brief Aileron command, radians (positive rolls right). */
        std::string aileron{"fcs/aerosonde/aileron-cmd-rad"};
        /** \brief Rudder command, radians. */
        std::string rudder{"fcs/aerosonde/rudder-cmd-rad"};
        /** \brief Throttle command in [0, 1]. */
        std::string throttle{"fcs/aerosonde/throttle-cmd"};
    };

    /** \brief How the aircraft is set up. */
    struct JSBSimAircraftOptions
    {
        /** \brief The vehicle the airframe flies the missions with: the Aerosonde at 25 m/s
            and a load factor of 1.5 (bank 48.2 degrees, lift coefficient 0.94 against its stall
            near 1.6; docs/fly6dof.md section 1). A mission's own vehicle (15 m/s) would ask a
            lift coefficient of 1.7, past its stall. */
        Vehicle vehicle{25.0, 1.5};
        /** \brief Where JSBSim and the aircraft are, and the frame rate. */
        JSBSimSetup setup{};
        /** \brief The aircraft file's command inputs. */
        JSBSimControls controls{};
        /** \brief The inner loops' gains. */
        AutopilotGains gains{};
        /** \brief How long the trim flight flies, seconds (docs/fly6dof.md section 4). */
        double trimTime{40.0};
        /** \brief The guidance's lookahead L1 for this airframe, metres (GuidanceOptions::
            lookahead): two seconds of flight at 25 m/s. The point mass's 25 m leaves the
            airframe's lag no room (docs/fly6dof.md section 3 measures 25 to 120 m). */
        double lookahead{50.0};
    };

    /** \brief Steady level flight at the vehicle's airspeed, found by flying it
        (JSBSimAircraft::trim()): the inner loops and a height hold fly the aircraft level for
        JSBSimAircraftOptions::trimTime seconds, and the result is the state at the end. */
    struct JSBSimTrim
    {
        /** \brief Height above sea level it was trimmed at, metres. */
        double altitude{0.0};
        /** \brief Airspeed, m/s. */
        double airspeed{0.0};
        /** \brief Angle of attack and pitch attitude, radians. */
        double angleOfAttack{0.0}, pitch{0.0};
        /** \brief The surfaces and throttle that hold it. */
        ControlSurfaces surfaces;
        /** \brief What is left of the accelerations: forward and down along the body, m/s^2,
            and in pitch, rad/s^2. */
        double udot{0.0}, wdot{0.0}, qdot{0.0};
        /** \brief Vertical speed, m/s (positive up). */
        double climbRate{0.0};
    };

    /** \brief The aircraft of an AircraftModel flown by JSBSim: start() trims it at the start's
        height (a run of its own), then starts a run at the start state with the trim's attitude,
        surfaces and throttle; each step() flies JSBSim frames under the Autopilot, asking the
        guidance's bank and load factor and the vehicle's airspeed. The position is the ground
        velocity integrated (trapezoidal rule) from the start, in the east-north-up frame of
        the plan: x east, y north, z the height (JSBSim's heights above sea level are z).
        \throws JSBSimError from any step, as JSBSimSession. */
    class JSBSimAircraft : public AircraftModel
    {
    public:
        /** \brief The aircraft for \e vehicle's airspeed and gravity. */
        explicit JSBSimAircraft(const Vehicle &vehicle, JSBSimAircraftOptions options = {});
        ~JSBSimAircraft() override;

        /** \brief Trims the aircraft at height \e altitude (a run of its own). */
        JSBSimTrim trim(double altitude);
        /** \brief The trim of the last start(). */
        const JSBSimTrim &lastTrim() const { return trim_; }

        void start(const FlightState &state, const Eigen::Vector3d &wind) override;
        void step(const FlightControl &control, double dt) override;
        FlightState state() const override { return state_; }
        AirframeState airframe() const override { return airframe_; }
        double lastAcceleration() const override { return acceleration_; }
        /** \brief True once the aircraft reached the ground (its height below
            kGroundHeight, or JSBSim ending the run there): it flies no further. */
        bool stopped() const override { return stopped_; }
        /** \brief The height at which the aircraft is on the ground, metres: its contact points
            are 0.15 m below its centre of gravity. */
        static constexpr double kGroundHeight = 0.2;

        /** \brief Flies \e seconds under the inner loops' \e command alone (bank positive
            right wing down), for tests of the loops and of steady turns. */
        void hold(const AutopilotCommand &command, double seconds);
        /** \brief The surfaces of the last frame. */
        const ControlSurfaces &surfaces() const { return surfaces_; }
        /** \brief The inner loops' measurement at the last frame. */
        const AutopilotMeasurement &measurement() const { return measured_; }
        /** \brief The ground velocity at the last frame, east-north-up, m/s. */
        const Eigen::Vector3d &groundVelocity() const { return velocity_; }
        /** \brief The run's time, seconds. */
        double time() const { return time_; }
        /** \brief The options. */
        const JSBSimAircraftOptions &options() const { return options_; }

    private:
        void begin(const JSBSimInitial &initial, const ControlSurfaces &surfaces);
        void frame(const AutopilotCommand &command);
        void read();

        Vehicle vehicle_;
        JSBSimAircraftOptions options_;
        std::unique_ptr<JSBSimSession> session_;
        Autopilot autopilot_;
        JSBSimTrim trim_;
        Eigen::Vector3d wind_{Eigen::Vector3d::Zero()};
        Eigen::Vector3d velocity_{Eigen::Vector3d::Zero()};
        FlightState state_;
        AirframeState airframe_;
        AutopilotMeasurement measured_;
        ControlSurfaces surfaces_;
        double weight_{0.0}, time_{0.0}, acceleration_{0.0};
        bool stopped_{false};
    };
}  // namespace csc3d

#endif
