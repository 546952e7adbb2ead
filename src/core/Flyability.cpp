#include "csc3d/core/Flyability.h"

#include "csc3d/core/Bounds.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace csc3d
{
    const char *flyabilityViolationName(FlyabilityViolation v)
    {
        switch (v)
        {
            case FlyabilityViolation::None:
                return "none";
            case FlyabilityViolation::BadInput:
                return "bad input";
            case FlyabilityViolation::NonFinite:
                return "non-finite";
            case FlyabilityViolation::PositionGap:
                return "position gap";
            case FlyabilityViolation::PitchBound:
                return "pitch bound";
            case FlyabilityViolation::PitchJump:
                return "pitch jump";
            case FlyabilityViolation::Curvature:
                return "curvature";
        }
        return "unknown";
    }

    namespace
    {
        FlyabilityReport violation(FlyabilityReport r, FlyabilityViolation v, double s, std::size_t index,
                                   double measured, double allowed)
        {
            r.violation = v;
            r.s = s;
            r.index = index;
            r.measured = measured;
            r.allowed = allowed;
            return r;
        }

        bool finitePoint(const PathPoint &p)
        {
            // |tangent| within 1e-6 of 1, compared squared
            constexpr double lo = (1.0 - 1e-6) * (1.0 - 1e-6), hi = (1.0 + 1e-6) * (1.0 + 1e-6);
            const double n2 = p.tangent.squaredNorm();
            return p.position.allFinite() && p.tangent.allFinite() && n2 >= lo && n2 <= hi;
        }

        double pitchOf(const Eigen::Vector3d &t)
        {
            return std::asin(std::clamp(t.z() / t.norm(), -1.0, 1.0));
        }
    }  // namespace

    FlyabilityReport checkFlyability(const Vehicle &vehicle, const std::vector<double> &s,
                                     const std::vector<PathPoint> &points, const FlyabilityOptions &options)
    {
        FlyabilityReport r;
        if (s.size() != points.size() || points.empty())
            return violation(r, FlyabilityViolation::BadInput, 0.0, 0, 0.0, 0.0);
        const double rh = vehicle.rh();
        // the options' bound and the vehicle's own climb and descent limits
        const PitchLimits limits = vehicle.pitchLimits(options.maxPitch);
        // Each sample's pitch and unit tangent are computed once, for the sample's own check and
        // for both intervals it ends.
        auto pitchWithinBound = [&](std::size_t i, double pitch, FlyabilityReport &out) {
            const double g = std::abs(pitch);
            out.maxAbsPitch = std::max(out.maxAbsPitch, g);
            out.maxClimb = std::max(out.maxClimb, pitch);
            out.maxDescent = std::max(out.maxDescent, -pitch);
            const double bound = pitch >= 0.0 ? limits.climb : limits.descent;
            if (bound < halfPi && g > bound + options.pitchTolerance)
            {
                out = violation(out, FlyabilityViolation::PitchBound, s[i], i, g, bound);
                return false;
            }
            return true;
        };
        if (!finitePoint(points[0]) || !std::isfinite(s[0]))
            return violation(r, FlyabilityViolation::NonFinite, s[0], 0, 0.0, 0.0);
        double pitchA = pitchOf(points[0].tangent);
        if (!pitchWithinBound(0, pitchA, r))
            return r;
        Eigen::Vector3d ta = points[0].tangent.normalized();
        for (std::size_t i = 0; i + 1 < points.size(); ++i)
        {
            const double ds = s[i + 1] - s[i];
            if (!(ds > 0.0) || !std::isfinite(ds))
                return violation(r, FlyabilityViolation::BadInput, s[i], i, ds, 0.0);
            if (!finitePoint(points[i + 1]) || !std::isfinite(s[i + 1]))
                return violation(r, FlyabilityViolation::NonFinite, s[i + 1], i + 1, 0.0, 0.0);
            const double mid = s[i] + 0.5 * ds;
            const PathPoint &a = points[i], &b = points[i + 1];
            const double gap2 = (b.position - a.position).squaredNorm();
            const double gapAllowed = ds * (1.0 + 1e-9) + 1e-9;
            if (gap2 > gapAllowed * gapAllowed)
                return violation(r, FlyabilityViolation::PositionGap, mid, i, std::sqrt(gap2), gapAllowed);
            // along a straight segment the tangent is the same vector at every sample: the same
            // unit tangent and pitch, and no turn (atan2(0, 1) = 0)
            const bool sameTangent = b.tangent == a.tangent;
            const Eigen::Vector3d tb = sameTangent ? ta : Eigen::Vector3d(b.tangent.normalized());
            const double pitchB = sameTangent ? pitchA : pitchOf(b.tangent);
            const double dPitch = std::abs(pitchB - pitchA);
            const double dPitchAllowed = ds / rh * (1.0 + options.radiusTolerance) + options.pitchTolerance;
            if (dPitch > dPitchAllowed)
                return violation(r, FlyabilityViolation::PitchJump, mid, i, dPitch, dPitchAllowed);
            const double dTheta = sameTangent ? 0.0 : std::atan2(ta.cross(tb).norm(), ta.dot(tb));
            if (dTheta > options.straightAngle)
            {
                const double radius = ds / dTheta;
                const Eigen::Vector3d normal = (tb - ta).normalized();
                const double allowed = vehicle.turnRadiusFromSinPsi(std::max(0.0, normal.z()));
                r.minRadiusRatio = std::min(r.minRadiusRatio, radius / allowed);
                if (radius < allowed * (1.0 - options.radiusTolerance))
                    return violation(r, FlyabilityViolation::Curvature, mid, i, radius, allowed);
            }
            if (!pitchWithinBound(i + 1, pitchB, r))
                return r;
            ta = tb;
            pitchA = pitchB;
        }
        return r;
    }

    FlyabilityReport checkFlyabilityUniform(const Vehicle &vehicle, const std::vector<PathPoint> &points,
                                            double spacing, double length, const FlyabilityOptions &options)
    {
        std::vector<double> s(points.size());
        for (std::size_t i = 0; i < s.size(); ++i)
            s[i] = spacing * static_cast<double>(i);
        if (s.size() >= 2 && length > 0.0 && std::isfinite(length))
            s.back() = length;
        return checkFlyability(vehicle, s, points, options);
    }

    namespace
    {
        /** checkFlyability() of the points \e sampleAll gives at the arc lengths \e s;
            BadInput when there are none (a bad spacing, too many points, a path not ok). */
        template <typename SampleAll>
        FlyabilityReport checkAt(const Vehicle &vehicle, const std::vector<double> &s, const FlyabilityOptions &options,
                                 const SampleAll &sampleAll)
        {
            if (s.empty())
            {
                FlyabilityReport r;
                r.violation = FlyabilityViolation::BadInput;
                return r;
            }
            return checkFlyability(vehicle, s, sampleAll(s), options);
        }

        /** The points of \e path at the arc lengths \e s. */
        std::vector<PathPoint> pointsAt(const CSCPath &path, const std::vector<double> &s) { return path.samplesAt(s); }
        std::vector<PathPoint> pointsAt(const FlyablePath &path, const std::vector<double> &s) { return path.samplesAt(s); }
        std::vector<PathPoint> pointsAt(const DubinsAirplanePath &path, const std::vector<double> &s)
        {
            return samplesAtArcLengths([&path](double si) { return path.sample(si); }, s);
        }
    }  // namespace

    FlyabilityReport checkFlyability(const Vehicle &vehicle, const std::function<PathPoint(double)> &sampler,
                                     double length, const FlyabilityOptions &options)
    {
        const std::vector<double> s =
            sampler ? arcLengthsAtSpacing(length, options.spacing, PathBounds::maxCheckedSamples) : std::vector<double>();
        return checkAt(vehicle, s, options,
                       [&sampler](const std::vector<double> &at) { return samplesAtArcLengths(sampler, at); });
    }

    namespace
    {
        /** The arc lengths at which a path of pieces meeting at \e b (0 first, increasing, the
            length last) is checked: each curved piece at its start, every \e spacing from it
            and at its end; a piece for which straight(k) holds at its two ends only. Along a
            straight piece every point has the one tangent and lies on the chord, so points
            between its ends would add intervals that cannot fail. A piece shorter than
            1e-9 max(1, L) is merged into its neighbour (as arcLengthsAtSpacing() treats the
            last interval). Empty on a bad spacing or more than \e maxPoints points. */
        template <typename IsStraight>
        std::vector<double> pieceArcLengths(const std::vector<double> &b, const IsStraight &straight, double spacing,
                                            std::size_t maxPoints)
        {
            std::vector<double> s;
            if (!(spacing > 0.0) || !std::isfinite(spacing) || b.empty() || !std::isfinite(b.back()))
                return s;
            const double length = b.back(), tol = 1e-9 * std::max(1.0, length);
            double points = 1.0;
            for (std::size_t k = 0; k + 1 < b.size(); ++k)
                points += straight(k) ? 1.0 : std::ceil(std::max(0.0, b[k + 1] - b[k]) / spacing) + 1.0;
            if (!(points <= static_cast<double>(maxPoints)))
                return s;
            s.reserve(static_cast<std::size_t>(points));
            s.push_back(0.0);
            for (std::size_t k = 0; k + 1 < b.size(); ++k)
            {
                const double from = b[k], to = b[k + 1];
                if (!(to - s.back() > tol))
                    continue;
                if (!straight(k))
                    for (std::size_t j = 1; from + static_cast<double>(j) * spacing < to - tol; ++j)
                        s.push_back(from + static_cast<double>(j) * spacing);
                s.push_back(to);
            }
            if (s.size() > 1)
                s.back() = length;
            else if (length > 0.0)
                s.push_back(length);
            return s;
        }

        /** The arc lengths at which \e path is checked: its arcs at \e spacing, its straight
            segment at its ends. */
        std::vector<double> checkedArcLengths(const CSCPath &path, double spacing)
        {
            const std::array<double, 4> b = path.pieceBoundaries();
            return pieceArcLengths(std::vector<double>(b.begin(), b.end()), [](std::size_t k) { return k == 1; },
                                   spacing, PathBounds::maxCheckedSamples);
        }
        /** The same for a Dubins-airplane path: transitions and helices at \e spacing, straight
            pieces at their ends. */
        std::vector<double> checkedArcLengths(const DubinsAirplanePath &path, double spacing)
        {
            return pieceArcLengths(
                path.pieceBoundaries(),
                [&path](std::size_t k) { return path.pieces[k].kind == DubinsPieceKind::Straight; }, spacing,
                PathBounds::maxCheckedSamples);
        }
        std::vector<double> checkedArcLengths(const FlyablePath &path, double spacing)
        {
            return path.family == PathFamily::DubinsAirplane ? checkedArcLengths(path.dubinsAirplane, spacing)
                                                             : checkedArcLengths(path.csc, spacing);
        }

        /** checkFlyability() of a path's points at checkedArcLengths(); BadInput unless it is
            ok. */
        template <typename Path>
        FlyabilityReport checkSampled(const Vehicle &vehicle, const Path &path, const FlyabilityOptions &options)
        {
            const std::vector<double> s = path.ok() ? checkedArcLengths(path, options.spacing) : std::vector<double>();
            return checkAt(vehicle, s, options, [&path](const std::vector<double> &at) { return pointsAt(path, at); });
        }
    }  // namespace

    FlyabilityReport checkFlyability(const Vehicle &vehicle, const CSCPath &path, const FlyabilityOptions &options)
    {
        return checkSampled(vehicle, path, options);
    }

    FlyabilityReport checkFlyability(const Vehicle &vehicle, const DubinsAirplanePath &path,
                                     const FlyabilityOptions &options)
    {
        return checkSampled(vehicle, path, options);
    }

    FlyabilityReport checkFlyability(const Vehicle &vehicle, const FlyablePath &path, const FlyabilityOptions &options)
    {
        return checkSampled(vehicle, path, options);
    }

    FlyabilityReport checkChainFlyability(const Vehicle &vehicle, const std::vector<FlyablePath> &pieces,
                                          const FlyabilityOptions &options)
    {
        FlyabilityReport total;
        if (pieces.empty() ||
            std::any_of(pieces.begin(), pieces.end(), [](const FlyablePath &p) { return !p.ok(); }))
        {
            total.violation = FlyabilityViolation::BadInput;
            return total;
        }
        double offset = 0.0;
        for (std::size_t k = 0; k < pieces.size(); ++k)
        {
            const FlyablePath &p = pieces[k];
            const FlyabilityReport r = checkFlyability(vehicle, p, options);
            total.minRadiusRatio = std::min(total.minRadiusRatio, r.minRadiusRatio);
            total.maxAbsPitch = std::max(total.maxAbsPitch, r.maxAbsPitch);
            total.maxClimb = std::max(total.maxClimb, r.maxClimb);
            total.maxDescent = std::max(total.maxDescent, r.maxDescent);
            if (!r.flyable())
            {
                total.violation = r.violation;
                total.s = offset + r.s;
                total.index = r.index;
                total.measured = r.measured;
                total.allowed = r.allowed;
                return total;
            }
            const double L = p.length();
            offset += L;
            if (k + 1 == pieces.size())
                break;
            // The join: the construction closes to 1e-6 max(1, L) m and 1e-8 in direction.
            const PathPoint end = p.sample(L), next = pieces[k + 1].sample(0.0);
            const Eigen::Vector3d joint =
                options.wind.isZero(0.0) ? end.position : Eigen::Vector3d(end.position + options.wind * (L / vehicle.airspeed()));
            const double gap = (next.position - joint).norm(), gapAllowed = 1e-6 * std::max(1.0, L);
            const double turn = (next.tangent - end.tangent).norm();
            const double pitchJump = std::abs(std::asin(std::clamp(next.tangent.z(), -1.0, 1.0)) -
                                              std::asin(std::clamp(end.tangent.z(), -1.0, 1.0)));
            total.s = offset;
            if (gap > gapAllowed)
            {
                total.violation = FlyabilityViolation::PositionGap;
                total.measured = gap;
                total.allowed = gapAllowed;
                return total;
            }
            if (turn > 1e-8)
            {
                total.violation = pitchJump > 1e-8 ? FlyabilityViolation::PitchJump : FlyabilityViolation::Curvature;
                total.measured = pitchJump > 1e-8 ? pitchJump : 0.0;
                total.allowed = pitchJump > 1e-8 ? 0.0 : vehicle.rh();
                return total;
            }
            total.s = 0.0;
        }
        return total;
    }

}  // namespace csc3d
