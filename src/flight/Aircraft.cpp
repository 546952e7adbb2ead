// The point-mass model as the aircraft of a flight.
#include "csc3d/flight/Aircraft.h"

#include <cmath>

namespace csc3d
{
    void PointMassAircraft::start(const FlightState &state, const Eigen::Vector3d &wind)
    {
        state_ = state;
        wind_ = wind;
        airframe_ = AirframeState{};
        airframe_.airspeed = model_.vehicle().airspeed();
        acceleration_ = 0.0;
        stepped_ = false;
    }

    void PointMassAircraft::step(const FlightControl &control, double dt)
    {
        const FlightControl flown = model_.saturate(control);
        const FlightStateRate r = model_.rate(state_, control, wind_);
        acceleration_ = model_.vehicle().airspeed() * std::hypot(r.pitchRate, std::cos(state_.pitch) * r.headingRate);
        state_ = model_.step(state_, control, wind_, dt);
        airframe_.rollRate = stepped_ && dt != 0.0 ? (flown.bank - airframe_.bank) / dt : 0.0;  // the first banks at once
        stepped_ = true;
        airframe_.bank = flown.bank;
        airframe_.loadFactor = flown.loadFactor;
    }
}  // namespace csc3d
