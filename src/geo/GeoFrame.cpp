// The local east-north-up frame at an origin, by GeographicLib's LocalCartesian.
#include "csc3d/geo/GeoFrame.h"

#include "csc3d/core/Format.h"

#include <GeographicLib/LocalCartesian.hpp>

#include <cmath>
#include <stdexcept>

namespace csc3d
{
    namespace
    {
        std::string prefixed(const std::string &what, const std::string &message)
        {
            return what.empty() ? message : what + ": " + message;
        }
    }  // namespace

    struct GeoFrame::Conversion
    {
        GeographicLib::LocalCartesian local;
    };

    void checkGeoPoint(const GeoPoint &p, const std::string &what)
    {
        if (!std::isfinite(p.latitude) || !std::isfinite(p.longitude) || !std::isfinite(p.altitude))
            throw std::invalid_argument(prefixed(what, "a latitude, longitude or altitude is not a finite number"));
        if (std::abs(p.latitude) > 90.0)
            throw std::invalid_argument(
                prefixed(what, "latitude " + significantText(p.latitude) + " is beyond +-90 degrees"));
        if (std::abs(p.longitude) > 180.0)
            throw std::invalid_argument(
                prefixed(what, "longitude " + significantText(p.longitude) + " is beyond +-180 degrees"));
        if (std::abs(p.altitude) > GeoLimits::maxAltitude)
            throw std::invalid_argument(prefixed(what, "altitude " + significantText(p.altitude) +
                                                           " m is beyond +-" + significantText(GeoLimits::maxAltitude) +
                                                           " m of the ellipsoid"));
    }

    GeoFrame::GeoFrame(const GeoPoint &origin) : origin_(origin)
    {
        checkGeoPoint(origin, "origin");
        auto c = std::make_shared<Conversion>();
        c->local = GeographicLib::LocalCartesian(origin.latitude, origin.longitude, origin.altitude);
        conversion_ = std::move(c);
    }

    Eigen::Vector3d GeoFrame::toLocal(const GeoPoint &point) const
    {
        checkGeoPoint(point);
        Eigen::Vector3d out;
        conversion_->local.Forward(point.latitude, point.longitude, point.altitude, out.x(), out.y(), out.z());
        return out;
    }

    GeoPoint GeoFrame::toGeographic(const Eigen::Vector3d &local) const
    {
        if (!local.allFinite())
            throw std::invalid_argument("GeoFrame::toGeographic: the local position is not finite");
        GeoPoint p;
        conversion_->local.Reverse(local.x(), local.y(), local.z(), p.latitude, p.longitude, p.altitude);
        return p;
    }
}  // namespace csc3d
