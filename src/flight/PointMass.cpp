#include "csc3d/flight/PointMass.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace csc3d
{
    Eigen::Vector3d FlightState::direction() const
    {
        const double cg = std::cos(pitch);
        return {cg * std::cos(heading), cg * std::sin(heading), std::sin(pitch)};
    }

    FlightLimits FlightLimits::of(const Vehicle &vehicle)
    {
        FlightLimits l;
        l.maxLoadFactor = vehicle.loadFactor();
        return l;
    }

    void FlightLimits::validate() const
    {
        auto fail = [](const char *what, double v, const char *rule) {
            std::ostringstream o;
            o << what << " = " << v << " is not a flight limit: it must be " << rule;
            throw std::invalid_argument(o.str());
        };
        if (!std::isfinite(maxLoadFactor) || !(maxLoadFactor > 1.0))
            fail("load factor limit", maxLoadFactor, "finite and > 1");
        if (!std::isfinite(maxBank) || !(maxBank > 0.0) || maxBank > halfPi)
            fail("bank limit", maxBank, "in (0, pi/2] radians");
        if (!std::isfinite(maxPitch) || !(maxPitch > 0.0) || !(maxPitch < halfPi))
            fail("flight-path-angle limit", maxPitch, "in (0, pi/2) radians");
        if (std::isnan(maxRollRate) || !(maxRollRate > 0.0))
            fail("roll-rate limit", maxRollRate, "> 0 radians a second (infinity for none)");
    }

    PointMassModel::PointMassModel(const Vehicle &vehicle, const FlightLimits &limits)
      : vehicle_(vehicle), limits_(limits)
    {
        limits_.validate();
    }

    PointMassModel::PointMassModel(const Vehicle &vehicle) : PointMassModel(vehicle, FlightLimits::of(vehicle)) {}

    FlightControl PointMassModel::saturate(const FlightControl &control) const
    {
        if (!std::isfinite(control.loadFactor) || !std::isfinite(control.bank))
            return FlightControl{};
        FlightControl c = control;
        const double n = limits_.maxLoadFactor, b = limits_.maxBank;
        c.loadFactor = c.loadFactor > n ? n : (c.loadFactor < -n ? -n : c.loadFactor);
        c.bank = c.bank > b ? b : (c.bank < -b ? -b : c.bank);
        return c;
    }

    FlightStateRate PointMassModel::rate(const FlightState &s, const FlightControl &c,
                                         const Eigen::Vector3d &wind) const
    {
        const double va = vehicle_.airspeed(), g = vehicle_.gravity();
        FlightStateRate r;
        r.velocity = va * s.direction() + wind;
        const double cg = std::cos(s.pitch);
        r.pitchRate = g / va * (c.loadFactor * std::cos(c.bank) - cg);
        r.headingRate = g * c.loadFactor * std::sin(c.bank) / (va * cg);
        return r;
    }

    FlightState PointMassModel::step(const FlightState &s, const FlightControl &control, const Eigen::Vector3d &wind,
                                     double dt) const
    {
        const FlightControl c = saturate(control);
        auto advance = [](const FlightState &from, const FlightStateRate &k, double h) {
            FlightState t = from;
            t.position += h * k.velocity;
            t.heading += h * k.headingRate;
            t.pitch += h * k.pitchRate;
            return t;
        };
        const FlightStateRate k1 = rate(s, c, wind);
        const FlightStateRate k2 = rate(advance(s, k1, 0.5 * dt), c, wind);
        const FlightStateRate k3 = rate(advance(s, k2, 0.5 * dt), c, wind);
        const FlightStateRate k4 = rate(advance(s, k3, dt), c, wind);
        FlightState next = s;
        next.position += dt / 6.0 * (k1.velocity + 2.0 * k2.velocity + 2.0 * k3.velocity + k4.velocity);
        next.heading += dt / 6.0 * (k1.headingRate + 2.0 * k2.headingRate + 2.0 * k3.headingRate + k4.headingRate);
        next.pitch += dt / 6.0 * (k1.pitchRate + 2.0 * k2.pitchRate + 2.0 * k3.pitchRate + k4.pitchRate);
        next.heading = wrapAngle(next.heading);
        // the airframe's limit and the vehicle's own climb and descent limits
        const PitchLimits p = vehicle_.pitchLimits(limits_.maxPitch);
        next.pitch = next.pitch > p.climb ? p.climb : (next.pitch < -p.descent ? -p.descent : next.pitch);
        return next;
    }

    double wrapAngle(double angle)
    {
        if (!std::isfinite(angle))
            return 0.0;
        double a = std::remainder(angle, 2.0 * pi);  // in [-pi, pi]
        if (a <= -pi)
            a += 2.0 * pi;
        return a;
    }
}  // namespace csc3d
