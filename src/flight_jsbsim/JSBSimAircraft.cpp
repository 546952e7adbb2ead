// The six-degree-of-freedom aircraft: JSBSim runs flown by the inner loops.
#include "csc3d/flight_jsbsim/JSBSimAircraft.h"

#include "csc3d/core/Units.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace csc3d
{
    namespace
    {
        constexpr double kFoot = 0.3048;  // metres

        /** What a frame reads, in this order. */
        const std::vector<std::string> &frameProperties()
        {
            static const std::vector<std::string> names = {
                "attitude/phi-rad",      "attitude/theta-rad",    "attitude/psi-rad",      "velocities/p-rad_sec",
                "velocities/q-rad_sec",  "velocities/vt-fps",     "aero/alpha-rad",        "aero/beta-rad",
                "velocities/v-north-fps", "velocities/v-east-fps", "velocities/v-down-fps", "forces/fwz-aero-lbs"};
            return names;
        }

        /** The height hold of the trim flight: load factor per metre of height error and per
            m/s of vertical speed. */
        constexpr double kTrimHeight = 0.02, kTrimClimb = 0.1;

        /** The wind's properties, and the wind \e w in their terms: north, east and down, ft/s.
            They are set once the run has started: JSBSim's initialisation clears the wind. */
        const std::vector<std::string> kWindProperties = {"atmosphere/wind-north-fps", "atmosphere/wind-east-fps",
                                                          "atmosphere/wind-down-fps"};
        std::vector<double> windValues(const Eigen::Vector3d &w) { return {w.y() / kFoot, w.x() / kFoot, -w.z() / kFoot}; }
    }  // namespace

    JSBSimAircraft::JSBSimAircraft(const Vehicle &vehicle, JSBSimAircraftOptions options)
      : vehicle_(vehicle), options_(std::move(options)), autopilot_(options_.gains)
    {
    }

    JSBSimAircraft::~JSBSimAircraft() = default;

    void JSBSimAircraft::begin(const JSBSimInitial &initial, const ControlSurfaces &surfaces)
    {
        JSBSimInitial ic = initial;
        ic.properties.push_back({options_.controls.elevator, surfaces.elevator});
        ic.properties.push_back({options_.controls.aileron, surfaces.aileron});
        ic.properties.push_back({options_.controls.rudder, surfaces.rudder});
        ic.properties.push_back({options_.controls.throttle, surfaces.throttle});
        session_.reset();
        session_ = std::make_unique<JSBSimSession>(options_.setup, ic);
        weight_ = session_->get({"inertia/weight-lbs"}).front();
        if (!(weight_ > 0.0))
            throw JSBSimError("the aircraft weighs nothing (inertia/weight-lbs)");
        autopilot_ = Autopilot(options_.gains);
        autopilot_.start(surfaces);
        surfaces_ = surfaces;
        time_ = 0.0;
        acceleration_ = 0.0;
        read();
    }

    void JSBSimAircraft::read()
    {
        const std::vector<double> v = session_->get(frameProperties());
        const double phi = v[0], theta = v[1], psi = v[2];
        const Eigen::Vector3d ground(v[9] * kFoot, v[8] * kFoot, -v[10] * kFoot);  // east, north, up
        const Eigen::Vector3d air = ground - wind_;
        velocity_ = ground;
        state_.heading = std::atan2(air.y(), air.x());
        state_.pitch = std::asin(std::clamp(air.z() / std::max(air.norm(), 1e-9), -1.0, 1.0));
        // the bank about the air velocity: the lift's direction (minus the body z axis, less its
        // part along the air velocity) against the vertical plane of the air velocity
        const double cf = std::cos(phi), sf = std::sin(phi), ct = std::cos(theta), st = std::sin(theta),
                     cp = std::cos(psi), sp = std::sin(psi);
        const Eigen::Vector3d zNed(cf * st * cp + sf * sp, cf * st * sp - sf * cp, cf * ct);
        const Eigen::Vector3d z(zNed.y(), zNed.x(), -zNed.z());  // east-north-up
        const Eigen::Vector3d d = state_.direction();
        const Eigen::Vector3d lift = -(z - z.dot(d) * d);
        const double ch = std::cos(state_.heading), sh = std::sin(state_.heading), cg = std::cos(state_.pitch),
                     sg = std::sin(state_.pitch);
        const Eigen::Vector3d up(-sg * ch, -sg * sh, cg), left(-sh, ch, 0.0);
        const double bank = std::atan2(lift.dot(left), lift.dot(up));

        airframe_.airspeed = v[5] * kFoot;
        airframe_.angleOfAttack = v[6];
        airframe_.sideslip = v[7];
        airframe_.loadFactor = v[11] / weight_;
        airframe_.bank = bank;
        airframe_.rollRate = -v[3];  // positive towards +chi, as the bank
        measured_.bank = -bank;
        measured_.p = v[3];
        measured_.q = v[4];
        measured_.sideslip = v[7];
        measured_.loadFactor = airframe_.loadFactor;
        measured_.airspeed = airframe_.airspeed;
    }

    void JSBSimAircraft::frame(const AutopilotCommand &command)
    {
        const double dt = session_->dt();
        surfaces_ = autopilot_.step(command, measured_, dt);
        session_->set({options_.controls.elevator, options_.controls.aileron, options_.controls.rudder,
                       options_.controls.throttle},
                      {surfaces_.elevator, surfaces_.aileron, surfaces_.rudder, surfaces_.throttle});
        session_->iterate();
        const Eigen::Vector3d before = velocity_;
        read();
        state_.position += 0.5 * (before + velocity_) * dt;
        acceleration_ = std::max(acceleration_, (velocity_ - before).norm() / dt);
        time_ += dt;
    }

    JSBSimTrim JSBSimAircraft::trim(double altitude)
    {
        const double va = vehicle_.airspeed();
        // a first guess: level at the airspeed, 5 degrees nose up
        JSBSimInitial ic;
        ic.altitude = altitude;
        ic.theta = degToRad(5.0);
        ic.vNorth = va;
        wind_ = Eigen::Vector3d::Zero();
        state_ = FlightState{};
        state_.position.z() = altitude;
        begin(ic, {-0.1, 0.0, 0.0, 0.35});
        const int frames = static_cast<int>(std::ceil(options_.trimTime / session_->dt()));
        for (int i = 0; i < frames; ++i)
        {
            const double n = 1.0 + kTrimHeight * (altitude - state_.position.z()) - kTrimClimb * velocity_.z();
            frame({0.0, std::clamp(n, 0.5, 1.5), va});
        }
        JSBSimTrim t;
        const std::vector<double> r = session_->get(
            {"accelerations/udot-ft_sec2", "accelerations/wdot-ft_sec2", "accelerations/qdot-rad_sec2", "attitude/theta-rad"});
        t.altitude = state_.position.z();
        t.airspeed = airframe_.airspeed;
        t.angleOfAttack = airframe_.angleOfAttack;
        t.pitch = r[3];
        t.surfaces = surfaces_;
        t.udot = r[0] * kFoot;
        t.wdot = r[1] * kFoot;
        t.qdot = r[2];
        t.climbRate = velocity_.z();
        session_.reset();
        return t;
    }

    void JSBSimAircraft::start(const FlightState &state, const Eigen::Vector3d &wind)
    {
        trim_ = trim(state.position.z());
        const double va = vehicle_.airspeed();
        const Eigen::Vector3d ground = va * state.direction() + wind;
        JSBSimInitial ic;
        ic.altitude = state.position.z();
        ic.theta = state.pitch + trim_.angleOfAttack;
        ic.psi = halfPi - state.heading;
        ic.vNorth = ground.y();
        ic.vEast = ground.x();
        ic.vDown = -ground.z();
        wind_ = wind;
        state_ = state;
        begin(ic, trim_.surfaces);
        session_->set(kWindProperties, windValues(wind));
        read();
        state_.position = state.position;
        stopped_ = false;
    }

    void JSBSimAircraft::step(const FlightControl &control, double dt)
    {
        if (!session_)
            throw JSBSimError("step() before start()");
        const int frames = std::max(1, static_cast<int>(std::lround(dt / session_->dt())));
        acceleration_ = 0.0;
        try
        {
            for (int i = 0; i < frames && !stopped_; ++i)
            {
                frame({-control.bank, control.loadFactor, vehicle_.airspeed()});
                stopped_ = state_.position.z() < kGroundHeight;
            }
        }
        catch (const JSBSimError &)
        {
            if (!(state_.position.z() < 2.0 * kGroundHeight + velocity_.norm() * session_->dt()))
                throw;
            stopped_ = true;  // JSBSim ended the run on the ground
        }
    }

    void JSBSimAircraft::hold(const AutopilotCommand &command, double seconds)
    {
        if (!session_)
            throw JSBSimError("hold() before start()");
        const int frames = static_cast<int>(std::ceil(seconds / session_->dt() - 1e-9));
        for (int i = 0; i < frames; ++i)
            frame(command);
    }
}  // namespace csc3d
