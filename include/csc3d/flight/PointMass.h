#ifndef CSC3D_FLIGHT_POINT_MASS_H
#define CSC3D_FLIGHT_POINT_MASS_H

/** \file
    \brief The point-mass model of a fixed-wing aircraft at constant airspeed (docs/fly.md
    section 1): its state, its controls (load factor and bank), their limits, the equations of
    motion and a fixed-step fourth-order Runge-Kutta step. Part of csc3d::flight. */

#include "csc3d/core/Units.h"
#include "csc3d/core/Vehicle.h"

#include <Eigen/Core>

namespace csc3d
{
    /** \brief The default bank-angle limit of FlightLimits: 60 degrees, in radians. */
    constexpr double defaultMaxBank = pi / 3.0;

    /** \brief The default flight-path-angle limit of FlightLimits: 80 degrees, in radians
        (the heading equation is singular at 90 degrees). */
    constexpr double defaultFlightMaxPitch = degToRad(80.0);

    /** \brief The default roll-rate limit of FlightLimits: 75 degrees a second, in radians a
        second. The bank of a small fixed-wing aircraft cannot jump: ArduPilot flies its tuned
        small-aircraft models with a roll-rate limit of 70 to 75 degrees a second (RLL2SRV_RMAX
        in Tools/autotest/models/plane-3d.parm and default_params/plane-jet.parm; docs/fly.md
        section 1). */
    constexpr double defaultMaxRollRate = degToRad(75.0);

    /** \brief The state of the aircraft: position, heading chi (about the vertical, from the x
        axis) and flight-path angle gamma (positive climbing) of its velocity through the air. */
    struct FlightState
    {
        /** \brief Position, metres. */
        Eigen::Vector3d position{Eigen::Vector3d::Zero()};
        /** \brief Heading chi of the air velocity, radians, in (-pi, pi]. */
        double heading{0.0};
        /** \brief Flight-path angle gamma of the air velocity, radians. */
        double pitch{0.0};

        /** \brief The unit direction of the air velocity, (cos g cos chi, cos g sin chi, sin g). */
        Eigen::Vector3d direction() const;
    };

    /** \brief The controls: load factor n = L / (m g) and bank angle phi about the air
        velocity (positive turns towards +chi, to the left seen from above). */
    struct FlightControl
    {
        /** \brief Load factor n (1 in level flight; negative pushes the aircraft downwards
            relative to its wings). */
        double loadFactor{1.0};
        /** \brief Bank angle phi, radians. */
        double bank{0.0};
    };

    /** \brief The limits the aircraft flies within: |n| <= maxLoadFactor, |phi| <= maxBank,
        |gamma| <= maxPitch, |d phi / dt| <= maxRollRate. */
    struct FlightLimits
    {
        /** \brief Largest |load factor|: the vehicle's eta by default. */
        double maxLoadFactor{Vehicle().loadFactor()};
        /** \brief Largest |bank angle|, radians. */
        double maxBank{defaultMaxBank};
        /** \brief Largest |flight-path angle|, radians (below pi/2). */
        double maxPitch{defaultFlightMaxPitch};
        /** \brief Largest |roll rate|, radians a second: how fast the bank may change from one
            step to the next (infinity: at once). */
        double maxRollRate{defaultMaxRollRate};

        /** \brief The limits of \e vehicle: its load factor eta, and the default bank and
            flight-path-angle limits. */
        static FlightLimits of(const Vehicle &vehicle);

        /** \brief Checks the limits.
            \throws std::invalid_argument naming the value unless maxLoadFactor is finite and
            > 1, maxBank in (0, pi/2], maxPitch in (0, pi/2) and maxRollRate > 0 (infinity
            allowed). */
        void validate() const;
    };

    /** \brief The time derivative of a FlightState. */
    struct FlightStateRate
    {
        /** \brief Velocity over the ground, m/s: airspeed times direction() plus the wind. */
        Eigen::Vector3d velocity{Eigen::Vector3d::Zero()};
        /** \brief d chi / dt, rad/s. */
        double headingRate{0.0};
        /** \brief d gamma / dt, rad/s. */
        double pitchRate{0.0};
    };

    /** \brief The point-mass model at constant airspeed va in a constant wind w (docs/fly.md
        section 1):

            d position / dt = va (cos g cos chi, cos g sin chi, sin g) + w
            d gamma / dt    = g / va (n cos phi - cos gamma)
            d chi / dt      = g n sin phi / (va cos gamma)

        The lift per unit mass is g n (cos phi e_gamma + sin phi e_chi), with e_gamma the unit
        vector normal to the air velocity in its vertical plane (pointing up) and e_chi the
        horizontal one (pointing to +chi). */
    class PointMassModel
    {
    public:
        /** \brief The model of \e vehicle within \e limits.
            \throws std::invalid_argument when the limits are not valid (FlightLimits::validate). */
        PointMassModel(const Vehicle &vehicle, const FlightLimits &limits);
        /** \brief The model of \e vehicle within FlightLimits::of(vehicle). */
        explicit PointMassModel(const Vehicle &vehicle);

        /** \brief The vehicle (airspeed va, gravity g). */
        const Vehicle &vehicle() const { return vehicle_; }
        /** \brief The limits. */
        const FlightLimits &limits() const { return limits_; }

        /** \brief \e control within the limits: the load factor clamped to
            [-maxLoadFactor, maxLoadFactor], the bank to [-maxBank, maxBank]; a non-finite value
            becomes level flight (n = 1, phi = 0). */
        FlightControl saturate(const FlightControl &control) const;

        /** \brief The equations of motion at \e state under \e control (as given, not
            saturated) in the wind \e wind. */
        FlightStateRate rate(const FlightState &state, const FlightControl &control,
                             const Eigen::Vector3d &wind) const;

        /** \brief One step of length \e dt of the classical fourth-order Runge-Kutta method,
            \e control saturated and held over the step, in the wind \e wind. The heading of the
            result is wrapped into (-pi, pi] and its flight-path angle clamped to
            [-maxPitch, maxPitch] (the airframe's limit). \e dt may be negative (backwards). */
        FlightState step(const FlightState &state, const FlightControl &control, const Eigen::Vector3d &wind,
                         double dt) const;

    private:
        Vehicle vehicle_;
        FlightLimits limits_;
    };

    /** \brief \e angle wrapped into (-pi, pi]. */
    double wrapAngle(double angle);
}  // namespace csc3d

#endif
