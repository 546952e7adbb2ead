#include "csc3d/ompl/CSCStateSpace.h"

#include "csc3d/ompl/Compat.h"
#include "csc3d/core/ArcGeometry.h"
#include "csc3d/core/DubinsAirplaneSolver.h"
#include "csc3d/core/Units.h"
#include "PairCache.h"

#include <ompl/util/Exception.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>
#include <ostream>

namespace ob = ompl::base;

namespace csc3d
{
    namespace ompl
    {
        namespace
        {
            // Two states are the same configuration when their positions agree to within a
            // nanometre and their directions to 1e-12. (Bounds and pitch: kBoundsTolerance and
            // kPitchTolerance of csc3d/core/ArcGeometry.h.)
            constexpr double identicalPositionTolerance = 1e-9;
            constexpr double identicalDirectionTolerance = 1e-12;

            std::atomic<std::uint64_t> nextCacheKey{1};

            StateValues valuesOf(const ob::State *s)
            {
                const auto *st = s->as<CSCStateSpace::StateType>();
                return {st->getX(), st->getY(), st->getZ(), st->getHeading(), st->getPitch()};
            }

            bool allFinite(const StateValues &v)
            {
                for (double x : v)
                    if (!std::isfinite(x))
                        return false;
                return true;
            }

            Eigen::Vector3d directionOf(double heading, double pitch)
            {
                const double cg = std::cos(pitch);
                return {cg * std::cos(heading), cg * std::sin(heading), std::sin(pitch)};
            }
        }  // namespace

        double CSCConnection::length() const
        {
            switch (kind)
            {
                case Kind::Identical:
                    return 0.0;
                case Kind::Path:
                    return path.length();
                case Kind::NoPath:
                    break;
            }
            return std::numeric_limits<double>::infinity();
        }

        PathPoint CSCConnection::sample(double s) const
        {
            return inWind() ? groundSample(path, s, wind, airspeed) : path.sample(s);
        }

        WindPath CSCConnection::windPath() const
        {
            WindPath w;
            w.air = path;
            w.wind = wind;
            w.airspeed = airspeed;
            w.status = kind == Kind::Path && path.ok() ? WindStatus::Solved : WindStatus::AirPathUnsolved;
            return w;
        }

        // ---------------------------------------------------------------- StateType

        void CSCStateSpace::StateType::setConfiguration(const Configuration &c)
        {
            setPosition(c.position);
            setHeading(c.heading());
            setPitch(c.pitch());
        }

        Eigen::Vector3d CSCStateSpace::StateType::direction() const
        {
            return directionOf(getHeading(), getPitch());
        }

        Configuration CSCStateSpace::StateType::configuration() const
        {
            return Configuration(getPosition(), direction());
        }

        // ---------------------------------------------------------------- the space

        CSCStateSpace::CSCStateSpace(const RadiusModel &model, const SolverOptions &options)
          : solver_(std::make_unique<CSCSolver>(model, options))
        {
            setName("CSC" + getName());
            type_ = ob::STATE_SPACE_UNKNOWN;

            auto position = std::make_shared<ob::RealVectorStateSpace>(3);
            position->setName(getName() + ":position");
            position->setDimensionName(0, "x");
            position->setDimensionName(1, "y");
            position->setDimensionName(2, "z");
            auto heading = std::make_shared<ob::SO2StateSpace>();
            heading->setName(getName() + ":heading");
            auto pitch = std::make_shared<ob::RealVectorStateSpace>(1);
            pitch->setName(getName() + ":pitch");
            pitch->setDimensionName(0, "pitch");

            // The weights matter only for what this class does not override (getMeasure and
            // the component-wise fallback interpolation, which ignores them).
            addSubspace(position, 1.0);
            addSubspace(heading, 1.0);
            addSubspace(pitch, 1.0);
            lock();

            setMaxPitch(defaultMaxPitch);
            invalidateCache();
        }

        void CSCStateSpace::invalidateCache()
        {
            cacheKey_ = nextCacheKey.fetch_add(1, std::memory_order_relaxed);
        }

        void CSCStateSpace::setBounds(const ob::RealVectorBounds &bounds)
        {
            if (bounds.low.size() != 3 || bounds.high.size() != 3)
                throw ::ompl::Exception("CSCStateSpace::setBounds: the position bounds must be 3-dimensional");
            for (std::size_t i = 0; i < 3; ++i)
            {
                if (!std::isfinite(bounds.low[i]) || !std::isfinite(bounds.high[i]))
                    throw ::ompl::Exception("CSCStateSpace::setBounds: the position bounds must be finite");
                if (bounds.low[i] > bounds.high[i])
                    throw ::ompl::Exception("CSCStateSpace::setBounds: a lower bound is above its upper bound");
            }
            as<ob::RealVectorStateSpace>(0)->setBounds(bounds);
        }

        void CSCStateSpace::setBounds(const Eigen::Vector3d &low, const Eigen::Vector3d &high)
        {
            ob::RealVectorBounds b(3);
            for (int i = 0; i < 3; ++i)
            {
                b.low[i] = low[i];
                b.high[i] = high[i];
            }
            setBounds(b);
        }

        const ob::RealVectorBounds &CSCStateSpace::getBounds() const
        {
            return as<ob::RealVectorStateSpace>(0)->getBounds();
        }

        void CSCStateSpace::setMaxPitch(double maxPitch)
        {
            if (!(maxPitch > 0.0 && maxPitch <= halfPi))
                throw ::ompl::Exception("CSCStateSpace::setMaxPitch: the bound must be in (0, pi/2] radians");
            if (family_ != PathFamily::CSC && !(maxPitch < halfPi))
                throw ::ompl::Exception(std::string("CSCStateSpace::setMaxPitch: the ") + pathFamilyName(family_) +
                                        " family needs a bound below pi/2 radians");
            maxPitch_ = maxPitch;
            setPitchBounds();
            invalidateCache();
        }

        PitchLimits CSCStateSpace::pitchLimits() const
        {
            const RadiusModel &model = radiusModel();
            return model.kind() == RadiusModel::Kind::PlaneDependent ? model.vehicle().pitchLimits(maxPitch_)
                                                                     : PitchLimits{maxPitch_, maxPitch_};
        }

        void CSCStateSpace::setPitchBounds()
        {
            const PitchLimits limits = pitchLimits();
            ob::RealVectorBounds b(1);
            b.setLow(-limits.descent);
            b.setHigh(limits.climb);
            as<ob::RealVectorStateSpace>(2)->setBounds(b);
        }

        void CSCStateSpace::setPitchLimitedPaths(bool on)
        {
            pitchLimited_ = on;
            invalidateCache();
        }

        void CSCStateSpace::setRadiusModel(const RadiusModel &model)
        {
            if (family_ != PathFamily::CSC && model.kind() != RadiusModel::Kind::PlaneDependent)
                throw ::ompl::Exception(std::string("CSCStateSpace::setRadiusModel: the ") + pathFamilyName(family_) +
                                        " family needs a plane-dependent radius model (its vehicle)");
            if (inWind())
                checkWindAirspeed(model, airspeed_, "CSCStateSpace::setRadiusModel");
            solver_ = std::make_unique<CSCSolver>(model, solver_->options());
            setPitchBounds();  // the vehicle's climb and descent limits may differ
            invalidateCache();
        }

        void CSCStateSpace::checkWindAirspeed(const RadiusModel &model, double airspeed, const char *where)
        {
            if (!(std::isfinite(airspeed) && airspeed > 0.0))
                throw ::ompl::Exception(std::string(where) + ": the airspeed must be positive and finite");
            if (model.kind() == RadiusModel::Kind::PlaneDependent &&
                !(std::abs(airspeed - model.vehicle().airspeed()) <= 1e-12 * model.vehicle().airspeed()))
                throw ::ompl::Exception(std::string(where) + ": the airspeed of " + std::to_string(airspeed) +
                                        " m/s is not that of the radius model's vehicle, " +
                                        std::to_string(model.vehicle().airspeed()) + " m/s, whose radii it sets");
        }

        void CSCStateSpace::setWind(const Eigen::Vector3d &wind, double airspeed, DirectionKind directions)
        {
            checkWindAirspeed(radiusModel(), airspeed, "CSCStateSpace::setWind");
            try
            {
                checkWind(wind, airspeed, "CSCStateSpace::setWind");
            }
            catch (const std::invalid_argument &e)
            {
                throw ::ompl::Exception(e.what());
            }
            wind_ = wind;
            airspeed_ = airspeed;
            windDirections_ = directions;
            invalidateCache();
        }

        void CSCStateSpace::setSolverOptions(const SolverOptions &options)
        {
            solver_ = std::make_unique<CSCSolver>(solver_->radiusModel(), options);
            invalidateCache();
        }

        void CSCStateSpace::setPathFamily(PathFamily family)
        {
            if (family != PathFamily::CSC)
            {
                if (radiusModel().kind() != RadiusModel::Kind::PlaneDependent)
                    throw ::ompl::Exception(std::string("CSCStateSpace::setPathFamily: the ") + pathFamilyName(family) +
                                            " family needs a plane-dependent radius model (its vehicle)");
                if (!(maxPitch_ < halfPi))
                    throw ::ompl::Exception(std::string("CSCStateSpace::setPathFamily: the ") + pathFamilyName(family) +
                                            " family needs a pitch bound below pi/2 radians");
            }
            family_ = family;
            invalidateCache();
        }

        // ---------------------------------------------------------------- paths

        DubinsAirplanePath CSCStateSpace::solveAirplane(const Configuration &a, const Configuration &b) const
        {
            return solveDubinsAirplane(radiusModel().turningVehicle(), a, b, pitchLimits());
        }

        double CSCStateSpace::maxAbsSinPitch(const CSCPath &path)
        {
            return csc3d::maxAbsSinPitch(path);
        }

        bool CSCStateSpace::accepts(const CSCPath &path) const
        {
            return path.ok() && (!pitchLimited_ || withinPitch(path, pitchLimits()));
        }

        CSCConnection CSCStateSpace::solvePair(const ob::State *from, const ob::State *to, double bound,
                                               bool *beyondBound) const
        {
            CSCConnection c;
            const auto *a = from->as<StateType>();
            const auto *b = to->as<StateType>();
            const Eigen::Vector3d pa = a->getPosition(), pb = b->getPosition();
            const Eigen::Vector3d va = a->direction(), vb = b->direction();
            const double scale = std::max({1.0, pa.cwiseAbs().maxCoeff(), pb.cwiseAbs().maxCoeff()});
            if ((pa - pb).norm() <= identicalPositionTolerance * scale && (va - vb).norm() <= identicalDirectionTolerance)
            {
                c.kind = CSCConnection::Kind::Identical;
                return c;
            }
            if (inWind())
            {
                try
                {
                    return solveInWind(Configuration(pa, va), Configuration(pb, vb));
                }
                catch (const std::exception &)
                {
                    return c;
                }
            }
            try
            {
                const Configuration ca(pa, va), cb(pb, vb);
                const double callerBound = bound;
                double airplaneLength = std::numeric_limits<double>::infinity();
                if (family_ != PathFamily::CSC)
                {
                    DubinsAirplanePath airplane = solveAirplane(ca, cb);
                    if (airplane.ok() && std::isfinite(airplane.length()))
                    {
                        c.kind = CSCConnection::Kind::Path;
                        c.path = std::move(airplane);
                        airplaneLength = c.path.length();
                        bound = std::min(bound, airplaneLength);  // what a CSC path must beat
                    }
                    if (family_ == PathFamily::DubinsAirplane)
                        return c;
                }
                // a single arc, where one joins the pair, bounds what a CSC path must beat
                CSCPath arc;
                const bool haveArc = singleArcPath(solver_->radiusModel(), ca, cb, arc) && accepts(arc);
                const CSCPath p = solver_->solveShortest(ca, cb, [this](const CSCPath &q) { return accepts(q); },
                                                         haveArc ? std::min(arc.length(), bound) : bound);
                // Beyond the caller's bound when no CSC path (or arc) beats it and no
                // Dubins-airplane path does (a Dubins-airplane path that beats it is the answer,
                // or a CSC path shorter than it, which the cutoff above finds). Without a bound,
                // every variant refused is the answer: no path, which is cached like any other.
                if (beyondBound != nullptr)
                    *beyondBound = callerBound < std::numeric_limits<double>::infinity() &&
                                   !(airplaneLength < callerBound) && !p.ok() &&
                                   (!haveArc || !(arc.length() < bound)) &&
                                   (p.status == CSCStatus::BeyondBound || p.status == CSCStatus::Refused);
                // the CSC path where shorterFlyable() takes it over the Dubins-airplane path
                const FlyablePath none;
                FlyablePath csc(p);
                if (csc.ok() && &shorterFlyable(csc, c.kind == CSCConnection::Kind::Path ? c.path : none) == &csc)
                {
                    c.kind = CSCConnection::Kind::Path;
                    c.path = std::move(csc);
                }
                else if (haveArc && arc.length() <= airplaneLength)
                {
                    c.kind = CSCConnection::Kind::Path;
                    c.path = arc;
                }
            }
            catch (const std::exception &)
            {
                c.kind = CSCConnection::Kind::NoPath;
            }
            return c;
        }

        CSCConnection CSCStateSpace::solveInWind(const Configuration &a, const Configuration &b) const
        {
            const RadiusModel &model = radiusModel();
            WindOptions options;
            options.directions = windDirections_;
            options.flyable.maxPitch = pitchLimited_ ? maxPitch_ : halfPi;
            options.flyable.solver = solver_->options();
            options.radiusScale = model.scale();
            // a fixed-radius model's paths are CSC paths, which take the airspeed alone of the vehicle
            const Vehicle vehicle = model.kind() == RadiusModel::Kind::PlaneDependent ? model.vehicle() : Vehicle(airspeed_);
            WindPath w = solveFlyableInWind(vehicle, model, a, b, family_, wind_, options);
            CSCConnection c;
            if (!w.ok())
                return c;
            c.kind = CSCConnection::Kind::Path;
            c.path = std::move(w.air);
            c.wind = wind_;
            c.airspeed = airspeed_;
            return c;
        }

        double CSCStateSpace::distanceLowerBound(const ob::State *from, const ob::State *to) const
        {
            const StateValues a = valuesOf(from), b = valuesOf(to);
            if (!allFinite(a) || !allFinite(b))
                return 0.0;
            return distanceLowerBound(from->as<StateType>()->configuration(), to->as<StateType>()->configuration());
        }

        double CSCStateSpace::distanceLowerBound(const Configuration &from, const Configuration &to) const
        {
            if (inWind())
                return std::min(airspeed_ * leastFlightTime(to.position - from.position, wind_, airspeed_),
                                noPathDistance());
            // identical states (distance 0) have d = 0 and parallel directions: the bound is 0
            const double bound = family_ == PathFamily::CSC ? solver_->lengthLowerBound(from, to)
                                                             : (to.position - from.position).norm();
            return std::min(bound, noPathDistance());
        }

        CSCConnection CSCStateSpace::connect(const ob::State *from, const ob::State *to) const
        {
            bool beyond = false;
            return connectWithin(from, to, std::numeric_limits<double>::infinity(), beyond);
        }

        CSCConnection CSCStateSpace::connectWithin(const ob::State *from, const ob::State *to, double bound,
                                                   bool &beyond) const
        {
            beyond = false;
            const StateValues a = valuesOf(from), b = valuesOf(to);
            if (!allFinite(a) || !allFinite(b))
                return CSCConnection{};
            PairCache &cache = PairCache::forThisThread();
            if (const CSCConnection *hit = cache.find(cacheKey_, a, b))
                return *hit;
            CSCConnection c = solvePair(from, to, bound, &beyond);
            if (!beyond)  // a pair left beyond the bound is not its connection: not cached
                cache.insert(cacheKey_, a, b, c);
            return c;
        }

        double CSCStateSpace::firstBoundsExit(const FlyablePath &path) const
        {
            const ob::RealVectorBounds &b = getBounds();
            const Eigen::Vector3d lo(b.low[0], b.low[1], b.low[2]), hi(b.high[0], b.high[1], b.high[2]);
            return firstBoxExit(path, (lo.array() - kBoundsTolerance).matrix(), (hi.array() + kBoundsTolerance).matrix());
        }

        double CSCStateSpace::firstBoundsExit(const CSCConnection &connection) const
        {
            if (!connection.inWind())
                return firstBoundsExit(connection.path);
            const ob::RealVectorBounds &b = getBounds();
            const Eigen::Vector3d lo(b.low[0], b.low[1], b.low[2]), hi(b.high[0], b.high[1], b.high[2]);
            return firstBoxExit(connection.windPath(), (lo.array() - kBoundsTolerance).matrix(),
                                (hi.array() + kBoundsTolerance).matrix());
        }

        void CSCStateSpace::setStateFromConnection(ob::State *state, const CSCConnection &connection, double s) const
        {
            if (!connection.inWind())
            {
                setStateFromPath(state, connection.path, s);
                return;
            }
            const PathPoint ground = connection.sample(s);
            const Eigen::Vector3d direction = windDirections_ == DirectionKind::AirHeading
                                                  ? connection.path.sample(s).tangent
                                                  : ground.tangent;
            setState(state, ground.position, direction);
        }

        void CSCStateSpace::setState(ob::State *state, const Eigen::Vector3d &position,
                                     const Eigen::Vector3d &direction) const
        {
            auto *s = state->as<StateType>();
            s->setPosition(position);
            const Eigen::Vector3d v = direction.normalized();
            const double heading = (v.x() == 0.0 && v.y() == 0.0) ? 0.0 : std::atan2(v.y(), v.x());
            s->setHeading(heading);
            s->setPitch(std::asin(std::max(-1.0, std::min(1.0, v.z()))));
            getSubspace(1)->enforceBounds(s->components[1]);
        }

        void CSCStateSpace::setStateFromPath(ob::State *state, const FlyablePath &path, double s) const
        {
            const PathPoint p = path.sample(s);
            setState(state, p.position, p.tangent);
        }

        // ---------------------------------------------------------------- StateSpace interface

        double CSCStateSpace::lengthOf(const CSCConnection &c) const
        {
            return c.kind == CSCConnection::Kind::NoPath ? noPathDistance() : c.length();
        }

        double CSCStateSpace::distance(const ob::State *state1, const ob::State *state2) const
        {
            return lengthOf(connect(state1, state2));
        }

        double CSCStateSpace::distanceWithin(const ob::State *state1, const ob::State *state2, double bound) const
        {
            // with no path the distance is noPathDistance(): a bound above it needs the exact answer
            if (!(bound <= noPathDistance()))
                return distance(state1, state2);
            bool beyond = false;
            const CSCConnection c = connectWithin(state1, state2, bound, beyond);
            return beyond ? bound : lengthOf(c);
        }

        void CSCStateSpace::interpolate(const ob::State *from, const ob::State *to, double t, ob::State *state) const
        {
            if (!(t > 0.0))  // also NaN
            {
                if (state != from)
                    copyState(state, from);
                return;
            }
            if (t >= 1.0)
            {
                if (state != to)
                    copyState(state, to);
                return;
            }
            const CSCConnection c = connect(from, to);  // a copy: state may alias from or to
            switch (c.kind)
            {
                case CSCConnection::Kind::Identical:
                    if (state != from)
                        copyState(state, from);
                    return;
                case CSCConnection::Kind::Path:
                    setStateFromConnection(state, c, t * c.path.length());
                    return;
                case CSCConnection::Kind::NoPath:
                    break;
            }
            // No path: the target itself. A planner extending from \e from toward \e to then
            // forms exactly the motion from -> to, which CSCMotionValidator rejects: no partial
            // progress and no copy of \e from. (Moving part of the way component-wise instead
            // lets a planner creep toward a state it cannot reach in ever smaller steps, which
            // keeps RRTConnect's connect loop running; returning \e from makes RRT and RRT* add
            // copies of it.)
            if (state != to)
                copyState(state, to);
        }

        unsigned int CSCStateSpace::validSegmentCount(const ob::State *state1, const ob::State *state2) const
        {
            const CSCConnection c = connect(state1, state2);
            const unsigned int factor = getValidSegmentCountFactor();
            switch (c.kind)
            {
                case CSCConnection::Kind::Identical:
                    return 0;
                case CSCConnection::Kind::Path:
                {
                    const double seg = getLongestValidSegmentLength();
                    const double L = c.inWind() ? c.path.length() * (1.0 + c.wind.norm() / c.airspeed) : c.path.length();
                    const double n = seg > 0.0 ? std::ceil(L / seg) : 1.0;
                    const double capped = std::min(std::max(n, 1.0), 1e7);
                    return factor * static_cast<unsigned int>(capped);
                }
                case CSCConnection::Kind::NoPath:
                    break;
            }
            return factor;
        }

        double CSCStateSpace::getMaximumExtent() const
        {
            const ob::RealVectorBounds &b = getBounds();
            double d2 = 0.0;
            for (std::size_t i = 0; i < 3; ++i)
            {
                const double d = b.high[i] - b.low[i];
                d2 += d * d;
            }
            const double D = std::sqrt(d2), R = radiusModel().maxRadius();
            const double csc = D + (4.0 + 4.0 * pi) * R;
            if (inWind())
            {
                const double w = wind_.norm(), timeBound = airspeed_ * windTimeBound(D, R, airspeed_, w);
                return family_ == PathFamily::CSC ? std::min(csc * airspeed_ / (airspeed_ - w), timeBound) : timeBound;
            }
            if (family_ == PathFamily::CSC)
                return csc;
            // the Dubins-airplane paths (see the header)
            // the steeper bound for the cosine, the shallower for the sine (equal when symmetric)
            const PitchLimits limits = pitchLimits();
            const double steep = std::max(limits.climb, limits.descent), shallow = std::min(limits.climb, limits.descent);
            const double airplane = (D + (4.0 + 6.0 * pi) * R) / std::cos(steep) + D / std::sin(shallow) + 2.0 * pi * R;
            return std::max(csc, airplane);
        }

        ob::StateSamplerPtr CSCStateSpace::allocDefaultStateSampler() const
        {
            return std::make_shared<CSCStateSampler>(this);
        }

        ob::State *CSCStateSpace::allocState() const
        {
            auto *state = new StateType();
            allocStateComponents(state);
            state->space_ = this;
            return state;
        }

        void CSCStateSpace::printState(const ob::State *state, std::ostream &out) const
        {
            if (state == nullptr)
            {
                out << "CSCState [null]" << std::endl;
                return;
            }
            const auto *s = state->as<StateType>();
            out << "CSCState [x " << s->getX() << " y " << s->getY() << " z " << s->getZ() << " heading "
                << radToDeg(s->getHeading()) << " deg pitch " << radToDeg(s->getPitch()) << " deg]" << std::endl;
        }

        void CSCStateSpace::printSettings(std::ostream &out) const
        {
            const ob::RealVectorBounds &b = getBounds();
            out << "CSC state space '" << getName() << "' (OMPL " << compat::omplVersionString() << ")" << std::endl
                << "  radius model: " << radiusModel().name() << ", radii " << radiusModel().minRadius() << " .. "
                << radiusModel().maxRadius() << " m" << std::endl
                << "  position bounds: [" << b.low[0] << ", " << b.high[0] << "] x [" << b.low[1] << ", "
                << b.high[1] << "] x [" << b.low[2] << ", " << b.high[2] << "] m" << std::endl
                << "  path family: " << pathFamilyName(family_) << std::endl
                << "  |pitch| <= " << radToDeg(maxPitch_) << " deg (climb <= " << radToDeg(getMaxClimb())
                << " deg, descent <= " << radToDeg(getMaxDescent()) << " deg)"
                << (pitchLimited_ ? ", also along every path" : ", at states only") << std::endl
                << "  wind: " << wind_.x() << ", " << wind_.y() << ", " << wind_.z() << " m/s"
                << (inWind() ? std::string(" at an airspeed of ") + std::to_string(airspeed_) + " m/s, directions " +
                                   directionKindName(windDirections_)
                             : std::string(" (still air)"))
                << std::endl
                << "  maximum extent " << getMaximumExtent() << " m, no-path distance " << noPathDistance() << " m"
                << std::endl;
        }

        void CSCStateSpace::registerProjections()
        {
            registerDefaultProjection(std::make_shared<CSCPositionProjection>(this));
        }

        void CSCStateSpace::setup()
        {
            const ob::RealVectorBounds &b = getBounds();
            for (std::size_t i = 0; i < 3; ++i)
                if (!std::isfinite(b.low[i]) || !std::isfinite(b.high[i]) || !(b.low[i] < b.high[i]))
                    throw ::ompl::Exception("CSCStateSpace::setup: set finite position bounds with low < high first");
            ob::CompoundStateSpace::setup();
        }

        void CSCStateSpace::sanityChecks() const
        {
            const double zero = std::numeric_limits<double>::epsilon();
            const double eps = std::numeric_limits<float>::epsilon();
            ob::StateSpace::sanityChecks(zero, eps, compat::asymmetricPathLengthSanityFlags());
        }
    }  // namespace ompl
}  // namespace csc3d
