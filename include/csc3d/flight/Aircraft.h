#ifndef CSC3D_FLIGHT_AIRCRAFT_H
#define CSC3D_FLIGHT_AIRCRAFT_H

/** \file
    \brief The aircraft a flight flies (docs/fly.md section 3): what the guidance reads of it
    (its FlightState), what a report shows of its airframe, and the point-mass model as one
    such aircraft; csc3d::flight_jsbsim provides a six-degree-of-freedom one. Part of
    csc3d::flight. */

#include "csc3d/flight/PointMass.h"

#include <Eigen/Core>

namespace csc3d
{
    /** \brief What an aircraft flies at an instant, beyond its FlightState. */
    struct AirframeState
    {
        /** \brief Airspeed, m/s. */
        double airspeed{0.0};
        /** \brief Angle of attack, radians (0 for the point mass, which has none). */
        double angleOfAttack{0.0};
        /** \brief Sideslip angle, radians (0 for the point mass). */
        double sideslip{0.0};
        /** \brief The load factor flown, lift over weight. */
        double loadFactor{1.0};
        /** \brief The bank flown about the air velocity, radians (positive turns towards +chi,
            as FlightControl::bank). */
        double bank{0.0};
        /** \brief The roll rate, radians a second: the body's for a six-degree-of-freedom
            aircraft, the bank's change over the last step for the point mass. */
        double rollRate{0.0};
    };

    /** \brief An aircraft that a flight steps: placed once, then flown step by step under the
        guidance's commands. */
    class AircraftModel
    {
    public:
        virtual ~AircraftModel() = default;

        /** \brief Places the aircraft at \e state (its air velocity along the state's heading
            and flight-path angle at the vehicle's airspeed), wings level, in the steady wind
            \e wind. */
        virtual void start(const FlightState &state, const Eigen::Vector3d &wind) = 0;
        /** \brief Flies \e dt seconds under \e control, held over the step. */
        virtual void step(const FlightControl &control, double dt) = 0;
        /** \brief Position, and heading and flight-path angle of the air velocity, now. */
        virtual FlightState state() const = 0;
        /** \brief What the airframe flies now. */
        virtual AirframeState airframe() const = 0;
        /** \brief The largest acceleration normal to the velocity over the last step, m/s^2:
            it bounds how far the flown curve strays from the chord of the step. */
        virtual double lastAcceleration() const = 0;
        /** \brief True when the aircraft can fly no further (the flight ends there): never for
            the point mass; a six-degree-of-freedom aircraft that reached the ground. */
        virtual bool stopped() const { return false; }
    };

    /** \brief The point-mass model (PointMassModel) as an AircraftModel: its RK4 step at
        constant airspeed, the control flown at once. */
    class PointMassAircraft : public AircraftModel
    {
    public:
        /** \brief The point mass of \e model. */
        explicit PointMassAircraft(const PointMassModel &model) : model_(model) {}

        void start(const FlightState &state, const Eigen::Vector3d &wind) override;
        void step(const FlightControl &control, double dt) override;
        FlightState state() const override { return state_; }
        AirframeState airframe() const override { return airframe_; }
        double lastAcceleration() const override { return acceleration_; }

    private:
        PointMassModel model_;
        FlightState state_;
        Eigen::Vector3d wind_{Eigen::Vector3d::Zero()};
        AirframeState airframe_;
        double acceleration_{0.0};
        bool stepped_{false};
    };
}  // namespace csc3d

#endif
