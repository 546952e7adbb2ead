#ifndef CSC3D_OMPL_CSC_STATE_SPACE_H
#define CSC3D_OMPL_CSC_STATE_SPACE_H

#include "csc3d/core/ArcGeometry.h"
#include "csc3d/core/CSCPath.h"
#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/Configuration.h"
#include "csc3d/core/PathFamily.h"
#include "csc3d/core/RadiusModel.h"
#include "csc3d/core/Wind.h"
#include "csc3d/ompl/CSCPositionProjection.h"
#include "csc3d/ompl/CSCStateSampler.h"

#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateSpace.h>
#include <ompl/base/spaces/RealVectorBounds.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>

#include <Eigen/Core>
#include <cstdint>
#include <iosfwd>
#include <limits>
#include <memory>

namespace csc3d
{
    /** \brief The OMPL plugin: a state space whose distance and interpolation are CSC paths, its
        motion validator, and the helpers that set OMPL up to plan in it. */
    namespace ompl
    {
        /** \brief How the space joins one state to another. */
        struct CSCConnection
        {
            /** \brief The three cases. */
            enum class Kind
            {
                /** \brief The two states are the same configuration: a motion of length 0. */
                Identical,
                /** \brief An ok path of the space's family joins them (the \e path member). */
                Path,
                /** \brief The space's family has no path between them (no CSC variant is ok or,
                    with pitch-limited paths, none stays within the flight-path angle bound; no
                    Dubins-airplane path within the bound): there is no motion between them. */
                NoPath
            };

            /** \brief Which case this is. */
            Kind kind{Kind::NoPath};
            /** \brief The path (a CSC or a Dubins-airplane path, FlyablePath::family says
                which); meaningful only when kind == Kind::Path. In wind it is the air-relative
                path, which starts where the ground path starts (see CSCStateSpace::setWind()). */
            FlyablePath path;
            /** \brief The wind the path is flown in, m/s (zero in still air). */
            Eigen::Vector3d wind{Eigen::Vector3d::Zero()};
            /** \brief The airspeed the path is flown at, m/s (meaningful in wind only). */
            double airspeed{1.0};

            /** \brief True unless kind == Kind::NoPath. */
            bool connected() const { return kind != Kind::NoPath; }
            /** \brief True when the path is flown in a wind (not exactly zero). */
            bool inWind() const { return !wind.isZero(0.0); }
            /** \brief 0 when identical, the path's length when there is a path (in wind, the
                air-relative length: airspeed times the flight time), infinity otherwise. */
            double length() const;
            /** \brief The ground point at arc length \e s of the path (in wind, air arc length):
                path.sample(s) in still air, csc3d::groundPoint() of it in wind. */
            PathPoint sample(double s) const;
            /** \brief The path as a WindPath (solved, its air path \e path), for the ground
                checks of csc3d/core/Wind.h and World::checkPath(const WindPath &). */
            WindPath windPath() const;
        };

        /** \brief The configuration space of a fixed-wing MAV (docs/method.md section 2) as an OMPL
            state space, with distance and interpolation given by variable-radius 3D CSC paths
            ("Waypoint Following For Fixed-Wing MAVs in 3D Space", AIAA 2018-1592).

            A state is a position in metres (a bounded RealVectorStateSpace(3)), a heading chi
            (SO2StateSpace) and a flight-path angle gamma within [-maxPitch, maxPitch]
            (RealVectorStateSpace(1), 60 degrees by default). Built from a csc3d::RadiusModel:
            planeDependent(vehicle) is the paper's space, fixed(vehicle.rv()) the conventional one.
            The path between two states is the shortest ok CSC variant (or single arc) whose
            flight-path angle stays within the bound at every point, or that of another family
            (setPathFamily()). distance() is its length and is <b>not symmetric</b>: as for OMPL's
            DubinsStateSpace, isMetricSpace() and hasSymmetricDistance() are false. A pair with no
            path has distance() == noPathDistance() (finite) and interpolate() gives its end; the
            motion validator rejects it. Solved pairs are cached per thread. docs/ompl.md, "The
            state space", says each of these in full, and why. */
        class CSCStateSpace : public ::ompl::base::CompoundStateSpace
        {
        public:
            /** \brief A state of the space: position, heading and flight-path angle. */
            class StateType : public ::ompl::base::CompoundStateSpace::StateType
            {
            public:
                /** \brief An uninitialised state (allocate states with CSCStateSpace::allocState()). */
                StateType() = default;

                /** \brief x in metres. */
                double getX() const { return position()[0]; }
                /** \brief y in metres. */
                double getY() const { return position()[1]; }
                /** \brief z in metres. */
                double getZ() const { return position()[2]; }
                /** \brief Heading chi in radians, in [-pi, pi). */
                double getHeading() const
                {
                    return as<::ompl::base::SO2StateSpace::StateType>(1)->value;
                }
                /** \brief Flight-path angle gamma in radians (positive climbing). */
                double getPitch() const
                {
                    return as<::ompl::base::RealVectorStateSpace::StateType>(2)->values[0];
                }
                /** \brief The position as a vector. */
                Eigen::Vector3d getPosition() const
                {
                    const double *p = position();
                    return {p[0], p[1], p[2]};
                }

                /** \brief Sets the position. */
                void setXYZ(double x, double y, double z)
                {
                    double *p = position();
                    p[0] = x;
                    p[1] = y;
                    p[2] = z;
                }
                /** \brief Sets the position. */
                void setPosition(const Eigen::Vector3d &p) { setXYZ(p.x(), p.y(), p.z()); }
                /** \brief Sets the heading chi in radians (not wrapped: call enforceBounds() on
                    the space to bring it into [-pi, pi)). */
                void setHeading(double heading)
                {
                    as<::ompl::base::SO2StateSpace::StateType>(1)->value = heading;
                }
                /** \brief Sets the flight-path angle gamma in radians (not clamped). */
                void setPitch(double pitch)
                {
                    as<::ompl::base::RealVectorStateSpace::StateType>(2)->values[0] = pitch;
                }
                /** \brief Sets position, heading and pitch from a configuration (heading and
                    pitch as Configuration::heading() and Configuration::pitch() give them). */
                void setConfiguration(const Configuration &c);

                /** \brief The unit direction of flight (cos g cos h, cos g sin h, sin g). */
                Eigen::Vector3d direction() const;
                /** \brief The state as a core configuration (position and direction). */
                Configuration configuration() const;
                /** \brief The space that allocated this state (CSCStateSpace::allocState()), or
                    nullptr for a state allocated otherwise. NearestNeighborsCSC reads the radius
                    bounds of its lower bound from it. */
                const CSCStateSpace *space() const { return space_; }

            private:
                const double *position() const
                {
                    return as<::ompl::base::RealVectorStateSpace::StateType>(0)->values;
                }
                double *position() { return as<::ompl::base::RealVectorStateSpace::StateType>(0)->values; }
                friend class CSCStateSpace;
                const CSCStateSpace *space_{nullptr};
            };

            /** \brief Default bound on |flight-path angle|: 60 degrees, in radians. */
            static constexpr double defaultMaxPitch = csc3d::defaultMaxPitch;

            /** \brief A space whose paths use the arc radii of \e model, solved with \e options.
                Position bounds are all zero until setBounds() is called. */
            explicit CSCStateSpace(const RadiusModel &model, const SolverOptions &options = SolverOptions());

            /** \brief Destructor. */
            ~CSCStateSpace() override = default;

            /** @name Settings
                @{ */

            /** \brief Sets the position bounds (3 dimensions).
                \throws ompl::Exception if they are not 3-dimensional, not finite or low > high. */
            void setBounds(const ::ompl::base::RealVectorBounds &bounds);
            /** \brief Sets the position bounds to the box [low, high]. */
            void setBounds(const Eigen::Vector3d &low, const Eigen::Vector3d &high);
            /** \brief The position bounds. */
            const ::ompl::base::RealVectorBounds &getBounds() const;

            /** \brief Sets the bound on |flight-path angle| to \e maxPitch radians, in (0, pi/2].
                It bounds the states (sampling, satisfiesBounds, enforceBounds) and, when
                pitch-limited paths are on, every point of a path.
                \throws ompl::Exception if maxPitch is outside (0, pi/2], or is pi/2 when the family
                is not PathFamily::CSC. */
            void setMaxPitch(double maxPitch);
            /** \brief The bound on |flight-path angle| in radians. */
            double getMaxPitch() const { return maxPitch_; }
            /** \brief The steepest climb of states and paths, radians: the smaller of getMaxPitch()
                and, with a plane-dependent radius model, its vehicle's climb limit
                (Vehicle::pitchLimits()). */
            double getMaxClimb() const { return pitchLimits().climb; }
            /** \brief The steepest descent, likewise, radians (positive). */
            double getMaxDescent() const { return pitchLimits().descent; }
            /** \brief Both: the states' pitch lies in [-getMaxDescent(), getMaxClimb()], and so
                does every point of a path when pitch-limited paths are on. */
            PitchLimits pitchLimits() const;

            /** \brief When on (the default), the path between two states is the shortest ok
                variant whose flight-path angle stays within the bound at every point; when off,
                it is the shortest ok variant whatever its flight-path angle. */
            void setPitchLimitedPaths(bool on);
            /** \brief Whether paths are pitch-limited. */
            bool getPitchLimitedPaths() const { return pitchLimited_; }

            /** \brief Replaces the radius model (and so the solver).
                \throws ompl::Exception when the family is not PathFamily::CSC and \e model is not
                plane-dependent. */
            void setRadiusModel(const RadiusModel &model);
            /** \brief The radius model. */
            const RadiusModel &radiusModel() const { return solver_->radiusModel(); }
            /** \brief Replaces the solver options. */
            void setSolverOptions(const SolverOptions &options);
            /** \brief The solver used for every pair. */
            const CSCSolver &solver() const { return *solver_; }

            /** \brief Sets the family of the paths between states (PathFamily::CSC, the default;
                see the class comment).
                \throws ompl::Exception for another family when the radius model is not
                plane-dependent or the pitch bound is pi/2. */
            void setPathFamily(PathFamily family);
            /** \brief The family of the paths between states. */
            PathFamily getPathFamily() const { return family_; }

            /** \brief Plans for a steady uniform wind \e wind (m/s) at \e airspeed (m/s), as
                OMPL's TrochoidStateSpace does in 2D (docs/wind.md, section 8). The path between
                two states is then the minimum-time path of the family: an air-relative path
                flown at the airspeed (each arc at its plane's radius, the pitch bound on the
                air path) that the wind carries onto the second state's position
                (csc3d::solveFlyableInWind()). \e directions says what a state's heading and
                pitch are: the air heading (the default, TrochoidStateSpace's yaw), or the ground
                course. distance() is the flight time in metres of air, airspeed times the
                time (TrochoidStateSpace's length), so that it stays a length and with no wind
                is the path length; interpolate() follows the ground path, its states at equal
                times; the motion validator checks the ground path (exactly, with a
                CSCPathValidityChecker that checks a WindPath, such as FCLValidityChecker). A
                zero wind gives today's space to the bit.
                \throws ompl::Exception for a wind that is not finite or not below the airspeed,
                an airspeed that is not positive and finite, or, with a plane-dependent radius
                model, one that is not its vehicle's (whose radii it sets). */
            void setWind(const Eigen::Vector3d &wind, double airspeed,
                         DirectionKind directions = DirectionKind::AirHeading);
            /** \brief The wind, m/s (zero unless setWind() set one). */
            const Eigen::Vector3d &getWind() const { return wind_; }
            /** \brief The airspeed setWind() was given, m/s (0 until it is called). */
            double getAirspeed() const { return airspeed_; }
            /** \brief What a state's direction means in wind (setWind()). */
            DirectionKind getWindDirections() const { return windDirections_; }
            /** \brief True when the space plans in a wind (not exactly zero). */
            bool inWind() const { return !wind_.isZero(0.0); }

            /** @} */

            /** @name CSC paths between states
                @{ */

            /** \brief How \e from is joined to \e to (cached per thread; see the class comment).
                Never throws; a state with a non-finite value has no path to or from it. */
            CSCConnection connect(const ::ompl::base::State *from, const ::ompl::base::State *to) const;

            /** \brief Whether \e path may join two states under the settings of this space: it
                is ok and, when paths are pitch-limited, within the pitch bound at every point.
                connect() takes the shortest variant (or single arc) that this accepts. */
            bool accepts(const CSCPath &path) const;

            /** \brief A lower bound on distance(from, to), in closed form and about a hundred
                times cheaper than distance() on a pair it has not solved: the core's
                CSCSolver::lengthLowerBound() for PathFamily::CSC, the distance between the
                positions for the other families (the CSC bound rests on the CSC's shape),
                capped at noPathDistance(); 0 for a state with a non-finite value. In wind, the
                airspeed times csc3d::leastFlightTime() between the positions (the straight line
                flown in the wind). What NearestNeighborsCSC orders and prunes its candidates by. */
            double distanceLowerBound(const ::ompl::base::State *from, const ::ompl::base::State *to) const;
            /** \brief The same bound between two configurations. */
            double distanceLowerBound(const Configuration &from, const Configuration &to) const;
            /** \brief The value distance() reports for a pair with no path: 2 getMaximumExtent(). */
            double noPathDistance() const { return 2.0 * getMaximumExtent(); }

            /** \brief The largest |sin(flight-path angle)| over every point of \e path:
                csc3d::maxAbsSinPitch (csc3d/core/ArcGeometry.h). */
            static double maxAbsSinPitch(const CSCPath &path);

            /** \brief The arc length of the first point of \e path (of either family) that lies
                outside the position bounds by more than kBoundsTolerance, or infinity when the
                whole path is inside: csc3d::firstBoxExit (csc3d/core/PathFamily.h), exact. */
            double firstBoundsExit(const FlyablePath &path) const;

            /** \brief Writes the point of \e path at arc length \e s into \e state. */
            void setStateFromPath(::ompl::base::State *state, const FlyablePath &path, double s) const;

            /** \brief Writes the point at arc length \e s (in wind, air arc length) of the path of
                \e connection into \e state: its ground position and, in wind, the air heading or
                the ground course as getWindDirections() says. setStateFromPath() in still air. */
            void setStateFromConnection(::ompl::base::State *state, const CSCConnection &connection, double s) const;

            /** \brief The air arc length of the first ground point of the path of \e connection
                outside the position bounds by more than kBoundsTolerance, or infinity:
                firstBoundsExit(connection.path) in still air, csc3d::firstBoxExit(const WindPath
                &) (conservative by 2 kWindChordTolerance) in wind. */
            double firstBoundsExit(const CSCConnection &connection) const;

            /** \brief Writes position and direction into \e state (heading wrapped into [-pi, pi)). */
            void setState(::ompl::base::State *state, const Eigen::Vector3d &position,
                          const Eigen::Vector3d &direction) const;

            /** @} */

            /** @name ompl::base::StateSpace interface
                @{ */

            /** \brief False: a CSC length is not a metric. */
            bool isMetricSpace() const override { return false; }
            /** \brief False: the path from a to b is not the path from b to a. */
            bool hasSymmetricDistance() const override { return false; }
            /** \brief False: interpolate(a, b, t) is not interpolate(b, a, 1 - t). */
            bool hasSymmetricInterpolate() const override { return false; }

            /** \brief Length of the path from \e state1 to \e state2 (see the class comment for
                pairs with no path). */
            double distance(const ::ompl::base::State *state1, const ::ompl::base::State *state2) const override;

            /** \brief distance(state1, state2) when it is less than \e bound; otherwise some
                value at least \e bound. A pair is solved only as far as deciding that needs:
                variants and solver starts that cannot beat \e bound are not tried (what a
                nearest-neighbour search or a rewiring test needs; NearestNeighborsCSC uses it). */
            double distanceWithin(const ::ompl::base::State *state1, const ::ompl::base::State *state2,
                                  double bound) const;
            /** \brief The state at arc length t L of the path from \e from to \e to. \e state may
                be the same memory as \e from or \e to. */
            void interpolate(const ::ompl::base::State *from, const ::ompl::base::State *to, double t,
                             ::ompl::base::State *state) const override;

            /** \brief Number of segments of getLongestValidSegmentLength() on the path (times the
                valid segment count factor); 0 for identical states, 1 for a pair with no path.
                In wind the path's ground length is bounded by its air length times
                1 + |W| / va, and the count is of that. */
            unsigned int validSegmentCount(const ::ompl::base::State *state1,
                                           const ::ompl::base::State *state2) const override;

            /** \brief An upper bound on the length of any ok path between two states within the
                bounds. For CSC paths, the diagonal D of the position box plus (4 + 4 pi) times
                the largest radius R (|S| <= D + 2 r1 + 2 r2 and each arc is at most 2 pi r).
                With the other families, at least (D + (4 + 6 pi) R) / cos(maxPitch) +
                D / sin(maxPitch) + 2 pi R: a Dubins-airplane path climbs at most at maxPitch
                along a horizontal Dubins path of at most D + (4 + 6 pi) R (an intermediate
                turn included) or, with helix turns, over a height of at most D at maxPitch,
                and its two transitions are at most pi R each. In wind, an air-relative length:
                for CSC paths the still-air bound times va / (va - |W|) (the air goal moves at most
                |W| T from the box), and at most va csc3d::windTimeBound() of D and R, beyond which
                no flight time is looked for; with the other families the larger of the two. */
            double getMaximumExtent() const override;

            /** \brief Sampler: positions uniform in the bounds, directions uniform over the part of
                the unit sphere with |gamma| <= maxPitch. */
            ::ompl::base::StateSamplerPtr allocDefaultStateSampler() const override;

            /** \brief Allocates a StateType. */
            ::ompl::base::State *allocState() const override;

            /** \brief Prints position, heading and pitch (degrees) of \e state. */
            void printState(const ::ompl::base::State *state, std::ostream &out) const override;

            /** \brief Prints the settings of the space. */
            void printSettings(std::ostream &out) const override;

            /** \brief Registers the default projection, onto (x, y, z). */
            void registerProjections() override;

            /** \brief Checks that the bounds are finite, then sets up the components. */
            void setup() override;

            /** \brief OMPL's checks minus those an asymmetric path-length space cannot pass (the set
                DubinsStateSpace uses). */
            void sanityChecks() const override;

            /** \brief OMPL's sanityChecks(zero, eps, flags), for checks with other flags. */
            using ::ompl::base::CompoundStateSpace::sanityChecks;

            /** @} */

        private:
            void invalidateCache();
            /** The pitch component's bounds [-descent, climb] of pitchLimits(). */
            void setPitchBounds();
            /** connect() where only a connection shorter than \e bound matters: \e beyond is set
                (and nothing cached) when the pair was found to have none. */
            CSCConnection connectWithin(const ::ompl::base::State *from, const ::ompl::base::State *to, double bound,
                                        bool &beyond) const;
            /** What distance() reports for the connection \e c. */
            double lengthOf(const CSCConnection &c) const;
            CSCConnection solvePair(const ::ompl::base::State *from, const ::ompl::base::State *to,
                                    double bound = std::numeric_limits<double>::infinity(),
                                    bool *beyondBound = nullptr) const;

            /** The Dubins-airplane path from \e a to \e b (the radius model's vehicle, widened by
                its scale; the pitch bound). */
            DubinsAirplanePath solveAirplane(const Configuration &a, const Configuration &b) const;
            /** The minimum-time path of the family from \e a to \e b in the wind. */
            CSCConnection solveInWind(const Configuration &a, const Configuration &b) const;
            /** Throws unless \e airspeed may go with the radius model \e model. */
            static void checkWindAirspeed(const RadiusModel &model, double airspeed, const char *where);

            std::unique_ptr<CSCSolver> solver_;
            PathFamily family_{PathFamily::CSC};
            double maxPitch_{defaultMaxPitch};
            bool pitchLimited_{true};
            std::uint64_t cacheKey_{0};
            Eigen::Vector3d wind_{Eigen::Vector3d::Zero()};
            double airspeed_{0.0};
            DirectionKind windDirections_{DirectionKind::AirHeading};
        };

        /** \brief Shared pointer to a CSCStateSpace. */
        using CSCStateSpacePtr = std::shared_ptr<CSCStateSpace>;
    }  // namespace ompl
}  // namespace csc3d

#endif
