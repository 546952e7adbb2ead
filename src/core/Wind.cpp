// A path of a family in a steady wind: the air heading of a course, the ground image of an air
// path, and the flight time that meets the moving goal (docs/wind.md).
#include "csc3d/core/Wind.h"

#include "csc3d/core/ArcGeometry.h"
#include "csc3d/core/Bounds.h"
#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/DubinsAirplaneSolver.h"
#include "csc3d/core/Format.h"
#include "csc3d/core/WindPieces.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

namespace csc3d
{
    namespace
    {
        /** The flight time is solved until the ground image closes on the ground goal to this
            times the pair's length scale max(1 m, |D|, rmax): |W| |L(T) / va - T| below it. */
        constexpr double kTimeClosureRelative = 1e-9;
        /** Evaluations of the family's path the flight time may take (docs/wind.md measures
            how many it takes: a few fixed-point steps, then a handful of bracketed ones). */
        constexpr int kMaxTimeIterations = 100;
        /** No root is looked for beyond kMaxTimeFactor (|D| + kMaxTimeRadii rmax) / (va - |W|):
            a path of a family is at most |D| plus a few turns long when it exists, and the goal
            recedes at most at |W|. */
        constexpr double kMaxTimeFactor = 10.0;
        constexpr double kMaxTimeRadii = 10.0;
        /** Flight times closer than this relative to max(1 s, T) are the same. */
        constexpr double kTimeResolution = 1e-13;
        /** The ground length's Simpson step on each piece: at most this many metres, and at
            least kMinGroundIntervals intervals a piece, at most kMaxGroundIntervals in all. */
        constexpr double kGroundStep = 1.0;
        constexpr int kMinGroundIntervals = 32;
        constexpr int kMaxGroundIntervals = 1 << 16;
        constexpr double kInf = std::numeric_limits<double>::infinity();

        std::string prefixed(const std::string &what, const std::string &message)
        {
            return what.empty() ? message : what + ": " + message;
        }

        /** The configuration with position \e p and the unit direction \e u as it is. */
        Configuration exactly(const Eigen::Vector3d &p, const Eigen::Vector3d &u)
        {
            Configuration c;
            c.position = p;
            c.direction = u;
            return c;
        }

        /** The least root T of f(T) = L(T) / va - T, L the length of the family's path to the
            goal moved to g - W T: from T = 0 a fixed-point step T <- L(T) / va, then secant
            steps until the root is bracketed, then the Illinois method (docs/wind.md). */
        class TimeRoot
        {
        public:
            /** \e pathTo solves the family's air path from the air start to an air goal. */
            TimeRoot(const std::function<FlyablePath(const Configuration &)> &pathTo, const Configuration &airStart,
                     const Configuration &goal, const Eigen::Vector3d &goalHeading, const Eigen::Vector3d &wind,
                     double airspeed, double maxRadius)
              : pathTo_(pathTo),
                goal_(goal),
                goalHeading_(goalHeading),
                wind_(wind),
                va_(airspeed),
                tol_(kTimeClosureRelative * std::max({1.0, (goal.position - airStart.position).norm(), maxRadius})),
                maxT_(windTimeBound((goal.position - airStart.position).norm(), maxRadius, airspeed, wind.norm()))
            {
            }

            WindPath solve()
            {
                WindPath out;
                out.wind = wind_;
                out.airspeed = va_;
                Point a{0.0, 0.0}, b{0.0, 0.0}, before{0.0, 0.0};
                out.air = pathAt(a.T);
                a.f = residual(out.air, a.T);
                if (!std::isfinite(a.f))
                {
                    out.status = WindStatus::AirPathUnsolved;
                    return out;
                }
                bool bracketed = false, twoAbove = false;
                int side = 0;
                double T = a.T + a.f;
                FlyablePath best = out.air;
                double bestF = a.f;
                for (int it = 1; it <= kMaxTimeIterations && !closes(bestF); ++it)
                {
                    out.iterations = it;
                    FlyablePath p = pathAt(T);
                    const double f = residual(p, T);
                    if (!std::isfinite(f))
                    {
                        // the family has no path at T: come back toward the last T that had one
                        const double back = bracketed ? 0.5 * (a.T + b.T) : 0.5 * (a.T + T);
                        if (!(std::abs(back - a.T) > kTimeResolution * std::max(1.0, back)))
                            break;
                        T = back;
                        continue;
                    }
                    if (std::abs(f) < std::abs(bestF))
                    {
                        best = std::move(p);
                        bestF = f;
                    }
                    if (f > 0.0)
                    {
                        before = a;
                        twoAbove = true;
                        a = {T, f};
                        if (side == 1 && bracketed)
                            b.f *= 0.5;
                        side = 1;
                    }
                    else
                    {
                        b = {T, f};
                        if (side == -1)
                            a.f *= 0.5;
                        side = -1;
                        bracketed = true;
                    }
                    T = bracketed ? inBracket(a, b) : std::min(aheadOf(a, before, twoAbove), maxT_);
                    if (!bracketed && !(T > a.T))
                        break;  // above the root at the largest time tried: none
                    if (bracketed && !(b.T - a.T > kTimeResolution * std::max(1.0, b.T)))
                        break;
                }
                out.air = std::move(best);
                out.status = closes(bestF) ? WindStatus::Solved : WindStatus::NoTimeRoot;
                return out;
            }

        private:
            /** A flight time and its residual f(T). */
            struct Point
            {
                double T, f;
            };

            /** Before the root is bracketed: the secant through the last two points above it
                (f falls with T), or a fixed-point step T + f(T) = L(T) / va from the first. */
            static double aheadOf(const Point &a, const Point &before, bool twoAbove)
            {
                if (twoAbove && before.f > a.f)
                {
                    const double s = a.T + a.f * (a.T - before.T) / (before.f - a.f);
                    if (std::isfinite(s) && s > a.T)
                        return s;
                }
                return a.T + a.f;
            }

            /** Within the bracket: the Illinois method's false position, or the midpoint. */
            static double inBracket(const Point &a, const Point &b)
            {
                const double s = b.T - b.f * (b.T - a.T) / (b.f - a.f);
                return s > a.T && s < b.T ? s : 0.5 * (a.T + b.T);
            }

        private:
            /** The family's air path to the goal at time \e T; none (not ok) where the goal has
                moved out of the range the solvers serve. */
            FlyablePath pathAt(double T) const
            {
                try
                {
                    return pathTo_(exactly(goal_.position - wind_ * T, goalHeading_));
                }
                catch (const std::invalid_argument &)
                {
                    return FlyablePath();
                }
            }

            double residual(const FlyablePath &p, double T) const
            {
                return p.ok() ? p.length() / va_ - T : std::numeric_limits<double>::quiet_NaN();
            }

            /** The ground goal is missed by |W| |f|. */
            bool closes(double f) const { return wind_.norm() * std::abs(f) <= tol_; }

            const std::function<FlyablePath(const Configuration &)> &pathTo_;
            const Configuration &goal_;
            const Eigen::Vector3d goalHeading_, wind_;
            const double va_, tol_, maxT_;
        };
    }  // namespace

    const char *directionKindName(DirectionKind kind)
    {
        return kind == DirectionKind::AirHeading ? "heading" : "course";
    }

    DirectionKind directionKindFromName(const std::string &name)
    {
        if (name == "course")
            return DirectionKind::GroundCourse;
        if (name == "heading")
            return DirectionKind::AirHeading;
        throw std::invalid_argument("directions: '" + name + "' is not 'course' or 'heading'");
    }

    const char *windStatusName(WindStatus status)
    {
        switch (status)
        {
            case WindStatus::Solved:
                return "solved";
            case WindStatus::AirPathUnsolved:
                return "no air path";
            case WindStatus::NoTimeRoot:
                return "no flight time meets the goal";
            case WindStatus::Unsolved:
                break;
        }
        return "unsolved";
    }

    void checkWind(const Eigen::Vector3d &wind, double airspeed, const std::string &what)
    {
        if (!wind.allFinite())
            throw std::invalid_argument(prefixed(what, "a component of the wind is not finite"));
        if (!(wind.norm() < airspeed))
            throw std::invalid_argument(prefixed(what, "the wind of " + significantText(wind.norm()) +
                                                           " m/s is not below the airspeed of " +
                                                           significantText(airspeed) + " m/s"));
    }

    Eigen::Vector3d airHeadingForCourse(const Eigen::Vector3d &course, const Eigen::Vector3d &wind, double airspeed)
    {
        checkWind(wind, airspeed);
        const Eigen::Vector3d d = normalizedDirection(course, "course");
        // va u = lambda d - W with |u| = 1: lambda^2 - 2 lambda (d . W) + |W|^2 - va^2 = 0, whose
        // larger root is positive when |W| < va
        const double dw = d.dot(wind);
        const double lambda = dw + std::sqrt(std::max(0.0, dw * dw - wind.squaredNorm() + airspeed * airspeed));
        return (lambda * d - wind).normalized();
    }

    Eigen::Vector3d courseForAirHeading(const Eigen::Vector3d &heading, const Eigen::Vector3d &wind, double airspeed)
    {
        checkWind(wind, airspeed);
        const Eigen::Vector3d u = normalizedDirection(heading, "heading");
        return (airspeed * u + wind).normalized();
    }

    double crabAngle(const Eigen::Vector3d &heading, const Eigen::Vector3d &course)
    {
        const Eigen::Vector2d h = heading.head<2>(), c = course.head<2>();
        if (!(h.norm() > 0.0) || !(c.norm() > 0.0))
            return 0.0;
        return std::atan2(c.x() * h.y() - c.y() * h.x(), c.dot(h));
    }

    double WindPath::time() const
    {
        return ok() ? air.length() / airspeed : std::numeric_limits<double>::infinity();
    }

    PathPoint WindPath::sample(double s) const { return groundSample(air, s, wind, airspeed); }

    PathPoint groundSample(const FlyablePath &air, double s, const Eigen::Vector3d &wind, double airspeed)
    {
        const double L = air.length();
        s = std::isfinite(L) ? std::max(0.0, std::min(s, L)) : 0.0;
        return groundPoint(air.sample(s), s, wind, airspeed);
    }

    PathPoint groundPoint(const PathPoint &air, double s, const Eigen::Vector3d &wind, double airspeed)
    {
        return {air.position + wind * (s / airspeed), (airspeed * air.tangent + wind).normalized()};
    }

    Eigen::Vector3d WindPath::groundVelocity(double s) const { return airspeed * air.sample(s).tangent + wind; }

    double WindPath::groundLength() const
    {
        const double L = air.length();
        if (!std::isfinite(L))
            return std::numeric_limits<double>::infinity();
        if (wind.isZero(0.0))
            return L;
        // the ground speed is smooth within each piece; its derivative jumps where they meet
        std::vector<double> ends{0.0};
        if (air.family == PathFamily::CSC)
            for (double b : air.csc.pieceBoundaries())
                ends.push_back(b);
        else
            for (const DubinsAirplanePiece &piece : air.dubinsAirplane.pieces)
                ends.push_back(ends.back() + piece.length);
        ends.back() = L;
        const int budget = kMaxGroundIntervals / static_cast<int>(ends.size());
        double total = 0.0;
        for (std::size_t i = 0; i + 1 < ends.size(); ++i)
        {
            const double a = ends[i], l = ends[i + 1] - a;
            if (!(l > 0.0))
                continue;
            const int half = static_cast<int>(std::min<double>(
                budget / 2, std::max<double>(kMinGroundIntervals / 2, std::ceil(l / (2.0 * kGroundStep)))));
            const int n = 2 * half;
            const double h = l / n;
            double sum = 0.0;
            for (int k = 0; k <= n; ++k)
            {
                const double w = (k == 0 || k == n) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
                sum += w * groundVelocity(a + h * k).norm();
            }
            total += sum * h / 3.0;
        }
        return total / airspeed;
    }

    Configuration WindPath::groundStart() const
    {
        const PathPoint p = sample(0.0);
        return exactly(p.position, p.tangent);
    }

    Configuration WindPath::groundGoal() const
    {
        const PathPoint p = sample(air.length());
        return exactly(p.position, p.tangent);
    }

    double leastFlightTime(const Eigen::Vector3d &displacement, const Eigen::Vector3d &wind, double airspeed)
    {
        // (va^2 - |W|^2) T^2 + 2 (D . W) T - |D|^2 = 0, whose positive root is the least T
        const double a = airspeed * airspeed - wind.squaredNorm(), b = displacement.dot(wind);
        const double d2 = displacement.squaredNorm();
        if (!(d2 > 0.0))
            return 0.0;
        // the root in the form that does not cancel when b > 0
        const double q = b + std::sqrt(std::max(0.0, b * b + a * d2));
        return q > 0.0 ? d2 / q : 0.0;
    }

    double windTimeBound(double separation, double maxRadius, double airspeed, double windSpeed)
    {
        return kMaxTimeFactor * (separation + kMaxTimeRadii * maxRadius) / (airspeed - windSpeed);
    }

    double windPathChords(const WindPath &path)
    {
        double chords = 0.0;
        forEachWindPiece(path, [&](const WindPiece &p) {
            chords += p.length > 0.0 && !std::isfinite(p.curvature) ? kInf : windChords(p.length, p.curvature);
            return true;
        });
        return chords;
    }

    double firstBoxExit(const WindPath &path, const Eigen::Vector3d &lo, const Eigen::Vector3d &hi)
    {
        if (!path.ok() || !path.air.ok())
            return 0.0;
        if (path.wind.isZero(0.0))
            return firstBoxExit(path.air, lo, hi);
        const double chords = windPathChords(path);
        if (!(chords <= static_cast<double>(PathBounds::maxCheckedSamples)))
            return 0.0;
        if (chords == 0.0)  // a path of length 0 is its start point
            return firstSegmentExit(path.air.sample(0.0).position, Eigen::Vector3d::UnitX(), 0.0, lo, hi);
        double exit = kInf;
        forEachWindPiece(path, [&](const WindPiece &piece) {
            const long n = static_cast<long>(windChords(piece.length, piece.curvature));
            const double h = n > 0 ? piece.length / static_cast<double>(n) : 0.0;
            const double delta = piece.curvature > 0.0 ? piece.curvature * h * h / 8.0 : 0.0;
            const Eigen::Vector3d l = (lo.array() + delta).matrix(), u = (hi.array() - delta).matrix();
            Eigen::Vector3d a = piece.ground(0.0);
            for (long k = 0; k < n; ++k)
            {
                const double s0 = h * static_cast<double>(k), s1 = k + 1 == n ? piece.length : s0 + h;
                const Eigen::Vector3d b = piece.ground(s1), ab = b - a;
                const double len = ab.norm();
                const Eigen::Vector3d d = len > 0.0 ? Eigen::Vector3d(ab / len) : Eigen::Vector3d::UnitX();
                const double t = firstSegmentExit(a, d, len, l, u);
                if (t < kInf)
                {
                    const double fraction = len > 0.0 ? std::min(1.0, t / len) : 0.0;
                    exit = piece.offset + s0 + fraction * (s1 - s0);
                    return false;
                }
                a = b;
            }
            return true;
        });
        return exit;
    }

    const WindPath &fasterInWind(const WindPath &csc, const WindPath &airplane)
    {
        const FlyablePath none;
        const FlyablePath &c = csc.ok() ? csc.air : none, &a = airplane.ok() ? airplane.air : none;
        return airplane.ok() && &shorterFlyable(c, a) == &a ? airplane : csc;
    }

    std::vector<WindPath> windCandidates(const Vehicle &vehicle, const RadiusModel &model, const Configuration &start,
                                         const Configuration &goal, PathFamily family, const Eigen::Vector3d &wind,
                                         const WindOptions &options)
    {
        const double va = vehicle.airspeed();
        checkWind(wind, va);
        checkPairInRange(start, goal, "windCandidates");
        const bool calm = wind.isZero(0.0), course = options.directions == DirectionKind::GroundCourse;
        const Eigen::Vector3d u0 = course && !calm ? airHeadingForCourse(start.direction, wind, va)
                                                   : normalizedDirection(start.direction, "start direction");
        const Eigen::Vector3d u1 = course && !calm ? airHeadingForCourse(goal.direction, wind, va)
                                                   : normalizedDirection(goal.direction, "goal direction");
        const Configuration airStart = exactly(start.position, u0);
        auto leastTime = [&](const std::function<FlyablePath(const Configuration &)> &pathTo) {
            if (calm)
            {
                WindPath p;
                p.airspeed = va;
                p.air = pathTo(exactly(goal.position, u1));
                p.status = p.air.ok() ? WindStatus::Solved : WindStatus::AirPathUnsolved;
                return p;
            }
            return TimeRoot(pathTo, airStart, goal, u1, wind, va, model.maxRadius()).solve();
        };
        std::vector<WindPath> out;
        if (family != PathFamily::DubinsAirplane)
        {
            // each variant on its own: the shortest variant changes (or leaves the pitch bound)
            // as the goal moves
            const CSCSolver solver(model, options.flyable.solver);
            const PitchLimits limits = vehicle.pitchLimits(options.flyable.maxPitch);
            for (CSCVariant variant : allVariants)
                out.push_back(leastTime([&](const Configuration &g) -> FlyablePath {
                    CSCPath path = solver.solve(airStart, g, variant);
                    if (path.ok() && !withinPitch(path, limits))
                        path.status = CSCStatus::Refused;
                    return path;
                }));
        }
        if (family != PathFamily::CSC)
        {
            const Vehicle turning = options.radiusScale == 1.0
                                        ? vehicle
                                        : RadiusModel::planeDependent(vehicle, options.radiusScale).turningVehicle();
            out.push_back(leastTime([&](const Configuration &g) -> FlyablePath {
                return solveDubinsAirplane(turning, airStart, g, turning.pitchLimits(options.flyable.maxPitch));
            }));
        }
        return out;
    }

    WindPath solveFlyableInWind(const Vehicle &vehicle, const RadiusModel &model, const Configuration &start,
                                const Configuration &goal, PathFamily family, const Eigen::Vector3d &wind,
                                const WindOptions &options)
    {
        const double va = vehicle.airspeed();
        checkWind(wind, va);
        checkPairInRange(start, goal, "solveFlyableInWind");
        if (wind.isZero(0.0))
        {
            WindPath calm;
            calm.airspeed = va;
            calm.air = solveFlyable(vehicle, model, start, goal, family, options.flyable);
            calm.status = calm.air.ok() ? WindStatus::Solved : WindStatus::AirPathUnsolved;
            return calm;
        }
        std::vector<WindPath> candidates = windCandidates(vehicle, model, start, goal, family, wind, options);
        // the fastest CSC variant (a variant with no time root says so when none is solved),
        // then the faster of the two families (fasterInWind())
        WindPath csc;
        const std::size_t variants = family == PathFamily::DubinsAirplane ? 0 : allVariants.size();
        for (std::size_t i = 0; i < variants; ++i)
        {
            WindPath &p = candidates[i];
            if (csc.status == WindStatus::Unsolved || (p.ok() && (!csc.ok() || p.air.length() < csc.air.length())) ||
                (!csc.ok() && p.status == WindStatus::NoTimeRoot))
                csc = std::move(p);
        }
        if (family == PathFamily::CSC)
            return csc;
        WindPath &airplane = candidates.back();
        if (family == PathFamily::DubinsAirplane)
            return airplane;
        return fasterInWind(csc, airplane);
    }
}  // namespace csc3d
