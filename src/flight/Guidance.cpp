// The path-following law: curvature feed-forward plus nonlinear (L1) guidance feedback.
#include "csc3d/flight/Guidance.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace csc3d
{
    namespace
    {
        /** The bank's cosine the load factor is divided by is at least this (the bank limit is at
            most 90 degrees; the load factor is clamped after). */
        constexpr double kMinBankCosine = 0.1;
    }  // namespace

    void GuidanceOptions::validate() const
    {
        auto fail = [](const char *what, double v) {
            std::ostringstream o;
            o << what << " = " << v << ": it must be finite and > 0";
            throw std::invalid_argument(o.str());
        };
        if (!std::isfinite(lookahead) || !(lookahead > 0.0))
            fail("guidance lookahead", lookahead);
        if (!std::isfinite(pitchTimeConstant) || !(pitchTimeConstant > 0.0))
            fail("guidance pitch time constant", pitchTimeConstant);
    }

    PathFollower::PathFollower(const PointMassModel &model, const GuidanceOptions &options)
      : model_(model), options_(options)
    {
        options_.validate();
    }

    double PathFollower::anticipationTime() const
    {
        const FlightLimits &L = model_.limits();
        if (!options_.anticipateRoll || !std::isfinite(L.maxRollRate))
            return 0.0;
        return 2.0 * std::acos(1.0 / L.maxLoadFactor) / L.maxRollRate;
    }

    GuidanceCommand PathFollower::command(const FlightState &state, const Eigen::Vector3d &wind,
                                          const PathSample &nearest) const
    {
        const double va = model_.vehicle().airspeed(), g = model_.vehicle().gravity();
        const Eigen::Vector3d d = state.direction();
        const Eigen::Vector3d ground = va * d + wind;
        const double speed = ground.norm();
        const Eigen::Vector3d vg = speed > 1e-9 ? Eigen::Vector3d(ground / speed) : d;
        auto normalTo = [](const Eigen::Vector3d &a, const Eigen::Vector3d &u) { return Eigen::Vector3d(a - a.dot(u) * u); };

        // Feed-forward: the path's curvature at the ground speed.
        Eigen::Vector3d a = speed * speed * normalTo(nearest.curvature, vg);
        // Feedback: nonlinear guidance towards the point L1 from the aircraft on the tangent line
        // at the nearest point (the nearest point itself when the path is farther than L1).
        const double L1 = options_.lookahead;
        const Eigen::Vector3d e = nearest.position - state.position;
        const Eigen::Vector3d cross = normalTo(e, nearest.tangent);
        const double ahead = std::sqrt(std::max(L1 * L1 - cross.squaredNorm(), 0.0));
        const Eigen::Vector3d r = cross + ahead * nearest.tangent;
        a += 2.0 * speed * speed / (L1 * L1) * normalTo(r, vg);

        // The wind triangle: the air velocity turns only normal to itself. Add the part along
        // the ground velocity that makes the acceleration normal to d (the ground track turns as
        // asked; the ground speed changes).
        const double along = vg.dot(d);
        a = normalTo(a, vg);
        a -= a.dot(d) / std::max(along, 0.2) * vg;
        a = normalTo(a, d);

        // The flight-path-angle limit: the climb rate va gamma_dot = a . e_gamma is limited so
        // that gamma approaches its limits (the airframe's maxPitch and the vehicle's own climb
        // and descent limits) with the time constant.
        const double ch = std::cos(state.heading), sh = std::sin(state.heading);
        const double cg = std::cos(state.pitch), sg = std::sin(state.pitch);
        const Eigen::Vector3d eGamma(-sg * ch, -sg * sh, cg), eChi(-sh, ch, 0.0);
        const PitchLimits limit = model_.vehicle().pitchLimits(model_.limits().maxPitch);
        const double tau = options_.pitchTimeConstant;
        double aGamma = a.dot(eGamma);
        const double aChi = a.dot(eChi);
        aGamma = std::clamp(aGamma, va * (-limit.descent - state.pitch) / tau, va * (limit.climb - state.pitch) / tau);

        // The lift that gives it: a minus gravity's part normal to d.
        const double lGamma = aGamma + g * cg, lChi = aChi;
        GuidanceCommand out;
        out.acceleration = aGamma * eGamma + aChi * eChi;
        double n = std::hypot(lGamma, lChi) / g;
        double phi = n > 0.0 ? std::atan2(lChi, lGamma) : 0.0;
        if (std::abs(phi) > halfPi)  // the lift points down: push with negative n
        {
            n = -n;
            phi = std::atan2(-lChi, -lGamma);
        }
        out.demandedLoadFactor = n;
        out.demandedBank = phi;
        out.control = model_.saturate(FlightControl{n, phi});
        const FlightLimits &L = model_.limits();
        out.saturated = std::abs(n) > L.maxLoadFactor || std::abs(phi) > L.maxBank || !std::isfinite(n);
        return out;
    }

    GuidanceCommand PathFollower::command(const FlightState &state, const Eigen::Vector3d &wind,
                                          const PathSample &nearest, double bank, double dt) const
    {
        GuidanceCommand out = command(state, wind, nearest);
        const double step = model_.limits().maxRollRate * std::abs(dt);
        const double wanted = out.control.bank;
        if (!std::isfinite(bank) || !(std::abs(wanted - bank) > step))
            return out;
        const double phi = wanted > bank ? bank + step : bank - step;
        // the lift asked for, n g (cos phi e_gamma + sin phi e_chi) in (e_gamma, e_chi): at the
        // bank flown, its part along e_gamma is kept (the climb as asked; the turn lags)
        const double lGamma = out.demandedLoadFactor * std::cos(out.demandedBank);
        const double n = lGamma / std::max(std::cos(phi), kMinBankCosine);
        out.control = model_.saturate(FlightControl{n, phi});
        out.saturated = true;
        out.rollLimited = true;
        return out;
    }
}  // namespace csc3d
