#include "csc3d/core/ArcGeometry.h"

#include "csc3d/core/Units.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace csc3d
{
    namespace
    {
        constexpr double kInf = std::numeric_limits<double>::infinity();
        constexpr double kTwoPi = 2.0 * pi;

        /** The angle turned by \e arc, 0 for an arc of radius 0 (a point). */
        double turned(const CircularArc &arc)
        {
            return arc.radius > 0.0 ? std::max(0.0, arc.angle) : 0.0;
        }

        /** Smallest phi in [0, theta] with c + a cos(phi) + b sin(phi) < level, or +infinity. */
        double firstBelow(double c, double a, double b, double level, double theta)
        {
            if (c + a < level)
                return 0.0;
            const double rho = std::hypot(a, b);
            if (c - rho >= level || theta <= 0.0)
                return kInf;
            const double alpha = std::atan2(b, a);
            // Decide from the minimum over [0, theta].
            double m = std::min(c + a, c + a * std::cos(theta) + b * std::sin(theta));
            const double phiMin = std::fmod(alpha + pi + kTwoPi, kTwoPi);
            if (phiMin <= theta)
                m = std::min(m, c - rho);
            if (m >= level)
                return kInf;
            // Locate the first crossing: f decreases through level at phi - alpha = acos(kappa).
            const double kappa = std::max(-1.0, std::min(1.0, (level - c) / rho));
            double phi = std::fmod(alpha + std::acos(kappa) + 2.0 * kTwoPi, kTwoPi);
            if (phi > theta)
                phi = (kTwoPi - phi < 1e-9) ? 0.0 : theta;
            return phi;
        }

        /** max |a cos(phi) + b sin(phi)| over phi in [0, theta]. */
        double maxAbsSinusoid(double a, double b, double theta)
        {
            double m = std::max(std::fabs(a), std::fabs(a * std::cos(theta) + b * std::sin(theta)));
            const double rho = std::hypot(a, b);
            if (!(rho > 0.0))
                return m;
            // The extremes +-rho lie at alpha + k pi.
            const double alpha = std::atan2(b, a);
            for (int k = -2; k <= 4; ++k)
            {
                const double phi = alpha + k * pi;
                if (phi >= 0.0 && phi <= theta)
                    return rho;
            }
            return m;
        }

        /** The least and the largest a cos(phi) + b sin(phi) over phi in [0, theta]. */
        std::pair<double, double> sinusoidRange(double a, double b, double theta)
        {
            const double end = a * std::cos(theta) + b * std::sin(theta);
            double lo = std::min(a, end), hi = std::max(a, end);
            const double rho = std::hypot(a, b);
            if (!(rho > 0.0))
                return {lo, hi};
            // +rho at alpha + 2 k pi, -rho at alpha + (2 k + 1) pi
            const double alpha = std::atan2(b, a);
            for (int k = -2; k <= 4; ++k)
            {
                const double phi = alpha + k * pi;
                if (phi >= 0.0 && phi <= theta)
                    (k % 2 == 0 ? hi : lo) = k % 2 == 0 ? rho : -rho;
            }
            return {lo, hi};
        }
    }  // namespace

    namespace
    {
        /** The point and the tangent of an arc at an angle of cosine \e c and sine \e s. */
        Eigen::Vector3d pointFromCosSin(const CircularArc &arc, double c, double s)
        {
            return arc.centre + arc.radius * (c * arc.radial + s * arc.startTangent);
        }
        Eigen::Vector3d tangentFromCosSin(const CircularArc &arc, double c, double s)
        {
            return c * arc.startTangent - s * arc.radial;
        }
    }  // namespace

    Eigen::Vector3d arcPoint(const CircularArc &arc, double angle)
    {
        return pointFromCosSin(arc, std::cos(angle), std::sin(angle));
    }

    Eigen::Vector3d arcTangent(const CircularArc &arc, double angle)
    {
        return tangentFromCosSin(arc, std::cos(angle), std::sin(angle));
    }

    PathPoint arcPathPoint(const CircularArc &arc, double angle)
    {
        const double c = std::cos(angle), s = std::sin(angle);
        return {pointFromCosSin(arc, c, s), tangentFromCosSin(arc, c, s).normalized()};
    }

    void arcBoundingBox(const CircularArc &arc, Eigen::Vector3d &lo, Eigen::Vector3d &hi)
    {
        const Eigen::Vector3d p0 = arcPoint(arc, 0.0);
        const double theta = turned(arc);
        const Eigen::Vector3d p1 = arcPoint(arc, theta);
        lo = p0.cwiseMin(p1);
        hi = p0.cwiseMax(p1);
        for (int k = 0; k < 3; ++k)
        {
            const double a = arc.radius * arc.radial[k], b = arc.radius * arc.startTangent[k];
            const double rho = std::hypot(a, b);
            if (rho == 0.0)
                continue;
            const double alpha = std::fmod(std::atan2(b, a) + kTwoPi, kTwoPi);  // maximum
            const double beta = std::fmod(alpha + pi, kTwoPi);                 // minimum
            if (alpha <= theta + kBoxAngleSlack)
                hi[k] = std::max(hi[k], arc.centre[k] + rho);
            if (beta <= theta + kBoxAngleSlack)
                lo[k] = std::min(lo[k], arc.centre[k] - rho);
        }
    }

    double firstAngleBelow(const CircularArc &arc, int axis, double level)
    {
        return firstBelow(arc.centre[axis], arc.radius * arc.radial[axis], arc.radius * arc.startTangent[axis],
                          level, turned(arc));
    }

    double firstAngleAbove(const CircularArc &arc, int axis, double level)
    {
        return firstBelow(-arc.centre[axis], -arc.radius * arc.radial[axis], -arc.radius * arc.startTangent[axis],
                          -level, turned(arc));
    }

    double firstAngleOutside(const CircularArc &arc, int axis, double lo, double hi)
    {
        return std::min(firstAngleBelow(arc, axis, lo), firstAngleAbove(arc, axis, hi));
    }

    double firstArcBelow(const CircularArc &arc, int axis, double level)
    {
        const double phi = firstAngleBelow(arc, axis, level);
        return phi == kInf ? kInf : phi * arc.radius;
    }

    double firstArcAbove(const CircularArc &arc, int axis, double level)
    {
        const double phi = firstAngleAbove(arc, axis, level);
        return phi == kInf ? kInf : phi * arc.radius;
    }

    double firstArcExit(const CircularArc &arc, const Eigen::Vector3d &lo, const Eigen::Vector3d &hi)
    {
        double first = kInf;
        for (int k = 0; k < 3; ++k)
            first = std::min(first, firstAngleOutside(arc, k, lo[k], hi[k]));
        return first == kInf ? kInf : first * arc.radius;
    }

    double firstSegmentExit(const Eigen::Vector3d &p, const Eigen::Vector3d &x, double S,
                            const Eigen::Vector3d &lo, const Eigen::Vector3d &hi)
    {
        double first = kInf;
        for (int k = 0; k < 3; ++k)
        {
            if (!(p[k] >= lo[k] && p[k] <= hi[k]))
                return 0.0;
            if (x[k] > 0.0)
                first = std::min(first, (hi[k] - p[k]) / x[k]);
            else if (x[k] < 0.0)
                first = std::min(first, (lo[k] - p[k]) / x[k]);
        }
        return first <= S ? first : kInf;
    }

    double maxAbsTangentZ(const CircularArc &arc)
    {
        // tangent(phi).z = startTangent.z cos(phi) - radial.z sin(phi)
        return maxAbsSinusoid(arc.startTangent.z(), -arc.radial.z(), std::max(0.0, arc.angle));
    }

    namespace
    {
        /** The largest |tangent.z| of \e path's ends and straight (the straight's where it has
            length). */
        double endsAbsSinPitch(const CSCPath &path)
        {
            const double m = std::max(std::fabs(path.start.direction.z()), std::fabs(path.goal.direction.z()));
            return path.straight > 0.0 ? std::max(m, std::fabs(path.direction.z())) : m;
        }
    }  // namespace

    double maxAbsSinPitch(const CSCPath &path)
    {
        double m = endsAbsSinPitch(path);
        for (const CircularArc *arc : {&path.arc1, &path.arc2})
            if (arc->radius > 0.0)
                m = std::max(m, maxAbsTangentZ(*arc));
        return std::min(1.0, m);
    }

    double maxAbsPitch(const CSCPath &path)
    {
        return std::asin(maxAbsSinPitch(path));
    }

    bool withinPitch(const CSCPath &path, double maxPitch)
    {
        if (maxPitch >= halfPi)
            return true;
        const double limit = std::sin(maxPitch) + kPitchTolerance;
        if (std::min(1.0, endsAbsSinPitch(path)) > limit)
            return false;
        // an arc's tangent climbs no more steeply than its sinusoid's amplitude, without
        // trigonometry: that decides most arcs, maxAbsTangentZ() the rest
        for (const CircularArc *arc : {&path.arc1, &path.arc2})
            if (arc->radius > 0.0 && std::min(1.0, std::hypot(arc->startTangent.z(), arc->radial.z())) > limit &&
                std::min(1.0, maxAbsTangentZ(*arc)) > limit)
                return false;
        return true;
    }

    std::pair<double, double> sinPitchRange(const CSCPath &path)
    {
        double lo = std::min(path.start.direction.z(), path.goal.direction.z());
        double hi = std::max(path.start.direction.z(), path.goal.direction.z());
        if (path.straight > 0.0)
        {
            lo = std::min(lo, path.direction.z());
            hi = std::max(hi, path.direction.z());
        }
        for (const CircularArc *arc : {&path.arc1, &path.arc2})
            if (arc->radius > 0.0)
            {
                // tangent(phi).z = startTangent.z cos(phi) - radial.z sin(phi)
                const auto [a, b] = sinusoidRange(arc->startTangent.z(), -arc->radial.z(), std::max(0.0, arc->angle));
                lo = std::min(lo, a);
                hi = std::max(hi, b);
            }
        return {std::max(-1.0, lo), std::min(1.0, hi)};
    }

    bool withinPitch(const CSCPath &path, const PitchLimits &limits)
    {
        if (limits.symmetric())
            return withinPitch(path, limits.climb);
        const auto [lo, hi] = sinPitchRange(path);
        return limits.keeps(lo, kPitchTolerance) && limits.keeps(hi, kPitchTolerance);
    }

    double firstBoxExit(const CSCPath &path, const Eigen::Vector3d &lo, const Eigen::Vector3d &hi)
    {
        const auto pieces = path.pieceBoundaries();
        const double e1 = firstArcExit(path.arc1, lo, hi);
        if (e1 < kInf)
            return e1;
        const double e2 = firstSegmentExit(arcPoint(path.arc1, turned(path.arc1)), path.direction,
                                           std::max(0.0, path.straight), lo, hi);
        if (e2 < kInf)
            return pieces[1] + e2;
        const double e3 = firstArcExit(path.arc2, lo, hi);
        if (e3 < kInf)
            return pieces[2] + e3;
        return kInf;
    }

    bool singleArcPath(const RadiusModel &model, const Configuration &a, const Configuration &b, CSCPath &out)
    {
        const Eigen::Vector3d chord = b.position - a.position;
        const double D = chord.norm();
        if (!(D > 0.0))
            return false;
        const Eigen::Vector3d c = chord / D;
        const Eigen::Vector3d &v1 = a.direction;
        const Eigen::Vector3d n = v1.cross(c);  // normal of the arc's plane
        const double sinAlpha = n.norm(), cosAlpha = v1.dot(c);
        const double alpha = std::atan2(sinAlpha, cosAlpha);  // half the turn angle
        if (!(sinAlpha > 1e-9))
            return false;  // along the chord: a straight line, which the solver handles
        // The end tangent of an arc is the start tangent mirrored about the chord.
        const Eigen::Vector3d v2 = 2.0 * cosAlpha * c - v1;
        if ((v2 - b.direction).norm() > kSingleArcDirectionTolerance)
            return false;
        const double r = D / (2.0 * sinAlpha);
        const Eigen::Vector3d un = n / sinAlpha;
        int arc = -1;
        for (int k : {1, 0})  // as the end of a path's last arc, or the start of a first arc
        {
            const double rk = model.radius(k, un);
            if (std::fabs(r - rk) <= kSingleArcRadiusTolerance * rk)
            {
                arc = k;
                break;
            }
        }
        if (arc < 0)
            return false;
        const Eigen::Vector3d w = un.cross(v1);  // from the start toward the centre
        CircularArc full;
        full.centre = a.position + r * w;
        full.radial = -w;
        full.startTangent = v1;
        full.radius = r;
        full.angle = 2.0 * alpha;
        CircularArc empty = full;
        empty.angle = 0.0;

        out = CSCPath();
        out.start = a;
        out.goal = b;
        out.status = CSCStatus::Ok;
        out.straight = 0.0;
        out.iterations = 0;
        if (arc == 1)
        {
            out.arc1 = empty;
            out.arc2 = full;
            out.direction = v1;
            out.theta1 = 0.0;
            out.theta2 = std::acos(std::max(-1.0, std::min(1.0, v1.dot(b.direction))));
            out.variant = makeVariant(ArcSense::Short, full.angle <= pi ? ArcSense::Short : ArcSense::Long);
        }
        else
        {
            out.arc1 = full;
            empty.centre = full.centre;
            empty.radial = full.at(full.length()).position - full.centre;
            empty.radial.normalize();
            empty.startTangent = v2;
            out.arc2 = empty;
            out.direction = v2;
            out.theta1 = std::acos(std::max(-1.0, std::min(1.0, v1.dot(b.direction))));
            out.theta2 = 0.0;
            out.variant = makeVariant(full.angle <= pi ? ArcSense::Short : ArcSense::Long, ArcSense::Short);
        }
        out.residual = (out.sample(out.length()).position - b.position).norm();
        return out.residual <= 1e-6 * std::max(1.0, D);
    }
}  // namespace csc3d
