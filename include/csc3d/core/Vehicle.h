#ifndef CSC3D_CORE_VEHICLE_H
#define CSC3D_CORE_VEHICLE_H

#include "csc3d/core/Units.h"

#include <Eigen/Core>
#include <cmath>

namespace csc3d
{
    /** \brief Bounds on the flight-path angle gamma of every point of a path: it climbs at most
        at \e climb and descends at most at \e descent, radians, each in (0, pi/2] (pi/2: no
        bound). An aircraft climbs less steeply than it can dive: the climb rests on excess
        power, the descent on drag. */
    struct PitchLimits
    {
        /** \brief The steepest climb, radians. */
        double climb{halfPi};
        /** \brief The steepest descent, radians (positive). */
        double descent{halfPi};

        /** \brief True when the two bounds are one. */
        bool symmetric() const { return climb == descent; }
        /** \brief Whether a point of sine of pitch \e sinPitch keeps the bounds, to within
            \e tolerance on the sine (a bound of pi/2 or more is none). */
        bool keeps(double sinPitch, double tolerance) const
        {
            return (climb >= halfPi || sinPitch <= std::sin(climb) + tolerance) &&
                   (descent >= halfPi || -sinPitch <= std::sin(descent) + tolerance);
        }
    };

    /** \brief A fixed-wing vehicle as docs/method.md section 1 describes it: airspeed, maximum load factor
        and gravity. The tightest turn it can hold depends on the inclination of the plane of
        the turn. */
    class Vehicle
    {
    public:
        /** \brief The paper's Table 1 vehicle: 15 m/s, load factor 1.2002, g = 9.81.
            \throws std::invalid_argument naming the value when airspeed <= 0, load factor <= 1,
            gravity <= 0, or any of them is not finite. */
        explicit Vehicle(double airspeed = 15.0, double loadFactor = 1.2002, double gravity = 9.81);

        /** \brief Airspeed va in m/s. */
        double airspeed() const { return va_; }
        /** \brief Maximum load factor eta (> 1). */
        double loadFactor() const { return eta_; }
        /** \brief Gravity g in m/s^2. */
        double gravity() const { return g_; }

        /** \brief Minimum turn radius r(psi) in a plane whose normal makes angle psi in [0, pi/2]
            with the vertical. Values of psi outside that range are folded into it. */
        double turnRadius(double psi) const;

        /** \brief r(psi) given sigma = sin(psi) in [0, 1] (clamped). No trigonometry:
            r = va^2 (sigma + sqrt(eta^2 - 1 + sigma^2)) / (g (eta^2 - 1)), the formula of
            docs/method.md section 1 with its denominator rationalised (free of cancellation). */
        double turnRadiusFromSinPsi(double sigma) const
        {
            sigma = sigma < 0.0 ? 0.0 : (sigma > 1.0 ? 1.0 : sigma);
            return k_ * (sigma + std::sqrt(e2m1_ + sigma * sigma));
        }

        /** \brief r(sigma) as turnRadiusFromSinPsi(), and d r / d sigma in \e derivative. */
        double turnRadiusFromSinPsi(double sigma, double &derivative) const
        {
            sigma = sigma < 0.0 ? 0.0 : (sigma > 1.0 ? 1.0 : sigma);
            const double root = std::sqrt(e2m1_ + sigma * sigma);
            derivative = k_ * (1.0 + sigma / root);
            return k_ * (sigma + root);
        }

        /** \brief Minimum turn radius in the plane with (not necessarily unit) normal \e n.
            A zero normal is treated as a horizontal plane. */
        double turnRadiusForNormal(const Eigen::Vector3d &n) const;

        /** \brief Horizontal-plane radius rh = r(0), the smallest. */
        double rh() const { return k_ * (0.0 + root_); }
        /** \brief Vertical-plane radius rv = r(pi/2), the largest. */
        double rv() const;

        /** \brief The same vehicle, its flight-path angle bounded by \e limits (docs/autopilot.md
            section 5): every family's paths, the flyability check, the OMPL state space and the
            flight model keep them beside their own bound.
            \throws std::invalid_argument unless both are in (0, pi/2]. */
        Vehicle withPitchLimits(const PitchLimits &limits) const;
        /** \brief The vehicle's own bounds on the flight-path angle (pi/2 each by default: none). */
        const PitchLimits &pitchLimits() const { return pitch_; }
        /** \brief The bounds a path keeps under a symmetric bound \e bound of its own: the
            smaller of \e bound and each of the vehicle's. With the default vehicle,
            {bound, bound}. */
        PitchLimits pitchLimits(double bound) const
        {
            return {pitch_.climb < bound ? pitch_.climb : bound, pitch_.descent < bound ? pitch_.descent : bound};
        }

    private:
        PitchLimits pitch_{};
        double va_, eta_, g_;
        double k_;     // va^2 / (g (eta^2 - 1))
        double e2m1_;  // eta^2 - 1
        double root_;  // sqrt(eta^2 - 1)
    };
}  // namespace csc3d

#endif
