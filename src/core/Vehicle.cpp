#include "csc3d/core/Vehicle.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace csc3d
{
    namespace
    {
        void require(bool ok, const char *name, double value, const char *why)
        {
            if (!ok)
            {
                std::ostringstream os;
                os.precision(17);
                os << name << " = " << value << " is not a vehicle: " << why;
                throw std::invalid_argument(os.str());
            }
        }
    }  // namespace

    Vehicle::Vehicle(double airspeed, double loadFactor, double gravity)
      : va_(airspeed), eta_(loadFactor), g_(gravity)
    {
        require(std::isfinite(airspeed) && airspeed > 0.0, "airspeed", airspeed, "it must be finite and > 0 m/s");
        require(std::isfinite(loadFactor) && loadFactor > 1.0, "load factor", loadFactor,
                "it must be finite and > 1 (at or below 1 the vehicle cannot turn)");
        require(std::isfinite(gravity) && gravity > 0.0, "gravity", gravity, "it must be finite and > 0 m/s^2");
        e2m1_ = (eta_ - 1.0) * (eta_ + 1.0);
        root_ = std::sqrt(e2m1_);
        k_ = va_ * va_ / (g_ * e2m1_);
        require(std::isfinite(k_) && k_ > 0.0 && std::isfinite(rv()), "airspeed", airspeed,
                "the turn radius it implies is not a finite positive number");
    }

    Vehicle Vehicle::withPitchLimits(const PitchLimits &limits) const
    {
        require(std::isfinite(limits.climb) && limits.climb > 0.0 && limits.climb <= halfPi, "climb limit",
                limits.climb, "it must be in (0, pi/2] radians");
        require(std::isfinite(limits.descent) && limits.descent > 0.0 && limits.descent <= halfPi, "descent limit",
                limits.descent, "it must be in (0, pi/2] radians");
        Vehicle v = *this;
        v.pitch_ = limits;
        return v;
    }

    double Vehicle::turnRadius(double psi) const
    {
        if (!std::isfinite(psi))
            throw std::invalid_argument("turnRadius: psi is not finite");
        return turnRadiusFromSinPsi(std::abs(std::sin(psi)));
    }

    double Vehicle::turnRadiusForNormal(const Eigen::Vector3d &n) const
    {
        const double norm = n.norm();
        if (!(norm > 0.0) || !std::isfinite(norm))
            return rh();
        return turnRadiusFromSinPsi(std::hypot(n.x(), n.y()) / norm);
    }

    double Vehicle::rv() const
    {
        return k_ * (1.0 + eta_);
    }
}  // namespace csc3d
