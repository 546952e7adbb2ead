// The inner loops: bank, load factor and airspeed.
#include "csc3d/flight_jsbsim/Autopilot.h"

#include <algorithm>
#include <cmath>

namespace csc3d
{
    void Autopilot::start(const ControlSurfaces &trim)
    {
        bankSum_ = trim.aileron;
        loadSum_ = -trim.elevator;
        slipSum_ = -trim.rudder;
        speedSum_ = trim.throttle;
    }

    ControlSurfaces Autopilot::step(const AutopilotCommand &command, const AutopilotMeasurement &measured, double dt)
    {
        const AutopilotGains &k = gains_;
        const double most = k.maxDeflection;
        ControlSurfaces out;

        const double ePhi = command.bank - measured.bank;
        const double aileron = k.bank * ePhi + bankSum_ - k.rollRate * measured.p;
        if (std::abs(aileron) < most || aileron * ePhi < 0.0)  // held at the limit
            bankSum_ = std::clamp(bankSum_ + k.bankIntegral * ePhi * dt, -most, most);
        out.aileron = std::clamp(aileron, -most, most);

        const double eN = command.loadFactor - measured.loadFactor;
        const double elevator = -(k.loadFactor * eN + loadSum_) + k.pitchRate * measured.q;
        if (std::abs(elevator) < most || elevator * eN > 0.0)
            loadSum_ = std::clamp(loadSum_ + k.loadFactorIntegral * eN * dt, -most, most);
        out.elevator = std::clamp(elevator, -most, most);

        // C_ndr < 0: a rudder against the sideslip yaws the nose into the wind
        const double beta = measured.sideslip;
        const double rudder = -(k.sideslip * beta + slipSum_);
        if (std::abs(rudder) < most || rudder * beta > 0.0)
            slipSum_ = std::clamp(slipSum_ + k.sideslipIntegral * beta * dt, -most, most);
        out.rudder = std::clamp(rudder, -most, most);

        const double eV = command.airspeed - measured.airspeed;
        const double throttle = k.airspeed * eV + speedSum_;
        if ((throttle > 0.0 && throttle < 1.0) || (throttle >= 1.0 && eV < 0.0) || (throttle <= 0.0 && eV > 0.0))
            speedSum_ = std::clamp(speedSum_ + k.airspeedIntegral * eV * dt, 0.0, 1.0);
        out.throttle = std::clamp(throttle, 0.0, 1.0);
        return out;
    }
}  // namespace csc3d
