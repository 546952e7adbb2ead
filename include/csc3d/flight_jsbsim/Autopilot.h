#ifndef CSC3D_FLIGHT_JSBSIM_AUTOPILOT_H
#define CSC3D_FLIGHT_JSBSIM_AUTOPILOT_H

/** \file
    \brief The inner loops that fly a six-degree-of-freedom aircraft to the guidance's commands
    (docs/fly6dof.md section 3): bank by the ailerons, load factor by the elevator, sideslip by
    the rudder, airspeed by the throttle. Part of csc3d::flight_jsbsim. */

namespace csc3d
{
    /** \brief The gains and limits of the inner loops. The defaults are tuned for the Aerosonde
        at 25 m/s; docs/fly6dof.md measures their step responses. Angles in radians, rates in
        radians a second. */
    struct AutopilotGains
    {
        /** \brief Aileron per radian of bank error. */
        double bank{0.6};
        /** \brief Aileron per radian a second of roll rate (damping). */
        double rollRate{0.1};
        /** \brief Aileron per radian of bank error and second (integral). */
        double bankIntegral{0.3};
        /** \brief Rudder per radian of sideslip (turn coordination). */
        double sideslip{0.5};
        /** \brief Rudder per radian of sideslip and second (integral). */
        double sideslipIntegral{4.0};
        /** \brief Elevator per unit of load factor error (proportional). */
        double loadFactor{0.1};
        /** \brief Elevator per unit of load factor error and second (integral). */
        double loadFactorIntegral{1.0};
        /** \brief Elevator per radian a second of pitch rate (damping). */
        double pitchRate{0.3};
        /** \brief Throttle per m/s of airspeed error. */
        double airspeed{0.02};
        /** \brief Throttle per m/s of airspeed error and second (integral). */
        double airspeedIntegral{0.01};
        /** \brief Largest surface deflection, radians (the aircraft's own). */
        double maxDeflection{0.5236};
    };

    /** \brief What the inner loops measure, in JSBSim's body axes (roll positive right wing
        down). */
    struct AutopilotMeasurement
    {
        /** \brief Bank about the air velocity, positive right wing down, radians. */
        double bank{0.0};
        /** \brief Body roll and pitch rates p and q, radians a second. */
        double p{0.0}, q{0.0};
        /** \brief Sideslip, radians (positive: the air from the right). */
        double sideslip{0.0};
        /** \brief Load factor, lift over weight. */
        double loadFactor{1.0};
        /** \brief Airspeed, m/s. */
        double airspeed{0.0};
    };

    /** \brief What the inner loops ask of the aircraft. */
    struct AutopilotCommand
    {
        /** \brief Bank about the air velocity, positive right wing down, radians. */
        double bank{0.0};
        /** \brief Load factor. */
        double loadFactor{1.0};
        /** \brief Airspeed, m/s. */
        double airspeed{0.0};
    };

    /** \brief The surfaces and the throttle. */
    struct ControlSurfaces
    {
        /** \brief Elevator, radians (positive trailing edge down: nose down). */
        double elevator{0.0};
        /** \brief Aileron, radians (positive rolls right). */
        double aileron{0.0};
        /** \brief Rudder, radians (positive yaws left: C_ndr < 0). */
        double rudder{0.0};
        /** \brief Throttle in [0, 1]. */
        double throttle{0.0};
    };

    /** \brief Three proportional-integral loops with rate damping, each integral held while
        its output is at its limit (no wind-up):

            aileron  = k_phi e_phi + k_phi,i int e_phi - k_p p,          e_phi = phi_c - phi
            elevator = -(k_n e_n + k_n,i int e_n) + k_q q,                e_n = n_c - n
            rudder   = -(k_beta beta + k_beta,i int beta)                  (beta to zero)
            throttle = k_v e_v + k_v,i int e_v,                           e_v = v_c - v

        The integrals start at the trim (start()), so that the aircraft trimmed flies on. */
    class Autopilot
    {
    public:
        /** \brief The loops with \e gains. */
        explicit Autopilot(const AutopilotGains &gains = {}) : gains_(gains) {}

        /** \brief Starts the integrals at the trim surfaces \e trim. */
        void start(const ControlSurfaces &trim);
        /** \brief The surfaces for \e command at \e measured, integrating over \e dt seconds. */
        ControlSurfaces step(const AutopilotCommand &command, const AutopilotMeasurement &measured, double dt);
        /** \brief The gains. */
        const AutopilotGains &gains() const { return gains_; }

    private:
        AutopilotGains gains_;
        double bankSum_{0.0}, loadSum_{0.0}, slipSum_{0.0}, speedSum_{0.0};
    };
}  // namespace csc3d

#endif
