#include "csc3d/core/Helix.h"

#include "csc3d/core/ArcGeometry.h"
#include "csc3d/core/Units.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace csc3d
{
    double Helix::length() const { return horizontalLength() * std::sqrt(1.0 + climb * climb); }

    double Helix::flightPathAngle() const { return std::atan(climb); }

    double Helix::turnSign() const { return radial.cross(startTangent).z() >= 0.0 ? 1.0 : -1.0; }

    Eigen::Vector3d Helix::point(double phi) const
    {
        Eigen::Vector3d p = centre + radius * (std::cos(phi) * radial + std::sin(phi) * startTangent);
        p.z() += radius * phi * climb;
        return p;
    }

    Eigen::Vector3d Helix::tangent(double phi) const
    {
        Eigen::Vector3d t = std::cos(phi) * startTangent - std::sin(phi) * radial;
        t.z() += climb;
        return t / std::sqrt(1.0 + climb * climb);
    }

    PathPoint Helix::at(double s) const
    {
        const double L = length();
        const double phi = L > 0.0 ? angle * std::min(1.0, std::max(0.0, s / L)) : 0.0;
        return {point(phi), tangent(phi)};
    }

    CircularArc Helix::horizontalArc() const
    {
        CircularArc a;
        a.centre = centre;
        a.radial = radial;
        a.startTangent = startTangent;
        a.radius = radius;
        // Below 2 pi, as a CircularArc's angle is: the sliver left out ends at the start point.
        a.angle = std::min(angle, std::nextafter(2.0 * pi, 0.0));
        return a;
    }

    double firstBoxExit(const Helix &helix, const Eigen::Vector3d &lo, const Eigen::Vector3d &hi)
    {
        const double inf = std::numeric_limits<double>::infinity();
        const double stretch = std::sqrt(1.0 + helix.climb * helix.climb);  // length per horizontal metre
        // the height: the start point, then linear in the length
        const Eigen::Vector3d loZ(-inf, -inf, lo.z()), hiZ(inf, inf, hi.z());
        const double sinGamma = helix.climb / stretch;
        double first = firstSegmentExit(helix.centre + helix.radius * helix.radial, Eigen::Vector3d(0.0, 0.0, sinGamma),
                                        helix.length(), loZ, hiZ);
        // the horizontal coordinates, on the first turn (the arc keeps the start height)
        const Eigen::Vector3d loXY(lo.x(), lo.y(), -inf), hiXY(hi.x(), hi.y(), inf);
        const double h = firstArcExit(helix.horizontalArc(), loXY, hiXY);
        if (h < inf)
            first = std::min(first, h * stretch);
        return first;
    }

    Helix makeHelix(const Eigen::Vector3d &position, const Eigen::Vector3d &heading, bool left, double radius,
                    double angle, double climb)
    {
        if (!position.allFinite() || !heading.allFinite() || !std::isfinite(radius) || !std::isfinite(angle) ||
            !std::isfinite(climb))
            throw std::invalid_argument("makeHelix: every value must be finite");
        if (!(radius > 0.0))
            throw std::invalid_argument("makeHelix: the radius must be positive, got " + std::to_string(radius));
        if (!(angle >= 0.0))
            throw std::invalid_argument("makeHelix: the angle must be >= 0, got " + std::to_string(angle));
        const Eigen::Vector3d h(heading.x(), heading.y(), 0.0);
        const double n = h.norm();
        if (!(n > 0.0) || std::abs(heading.z()) > 1e-12 * heading.norm())
            throw std::invalid_argument("makeHelix: the heading must be a nonzero horizontal vector");
        Helix x;
        x.startTangent = h / n;
        // The axis is to the left of the heading for a left turn: radial points from it to the start.
        const Eigen::Vector3d toLeft(-x.startTangent.y(), x.startTangent.x(), 0.0);
        x.radial = left ? Eigen::Vector3d(-toLeft) : toLeft;
        x.centre = position - radius * x.radial;
        x.radius = radius;
        x.angle = angle;
        x.climb = climb;
        return x;
    }
}  // namespace csc3d
