#ifndef CSC3D_GEO_GEO_FRAME_H
#define CSC3D_GEO_GEO_FRAME_H

/** \file
    \brief Geographic coordinates and the local east-north-up frame csc3d plans in
    (docs/autopilot.md section 1). Latitude and longitude are WGS84, in degrees; altitudes are
    heights above the WGS84 ellipsoid, metres. The conversion is GeographicLib's
    LocalCartesian (Karney), exact to well below a millimetre. Part of csc3d::geo. */

#include <Eigen/Core>

#include <memory>
#include <string>

namespace csc3d
{
    /** \brief A point on or above the Earth: WGS84 latitude and longitude, degrees, and the
        height above the WGS84 ellipsoid, metres. */
    struct GeoPoint
    {
        /** \brief Latitude, degrees, in [-90, 90] (positive north). */
        double latitude{0.0};
        /** \brief Longitude, degrees, in [-180, 180] (positive east). */
        double longitude{0.0};
        /** \brief Height above the WGS84 ellipsoid, metres. */
        double altitude{0.0};
    };

    /** \brief The bounds of a geographic point (docs/guarantees.md lists them). */
    struct GeoLimits
    {
        /** \brief The largest |height| above the ellipsoid, metres: an aircraft's, with room. */
        static constexpr double maxAltitude = 100000.0;
    };

    /** \brief Refuses a point that is not a place: a value that is not finite, a latitude
        beyond +-90 degrees, a longitude beyond +-180 degrees, or a height beyond
        GeoLimits::maxAltitude.
        \throws std::invalid_argument "<what>: latitude 91 is beyond +-90 degrees" (no
        "<what>: " when \e what is empty). */
    void checkGeoPoint(const GeoPoint &point, const std::string &what = std::string());

    /** \brief The local east-north-up frame at an origin: x east, y north, z up along the
        ellipsoid's normal at the origin, metres, the origin at (0, 0, 0). A point's local
        position and back. Copies share the conversion (it is immutable). */
    class GeoFrame
    {
    public:
        /** \brief The frame at \e origin. \throws std::invalid_argument as checkGeoPoint(). */
        explicit GeoFrame(const GeoPoint &origin);

        /** \brief The origin. */
        const GeoPoint &origin() const { return origin_; }

        /** \brief The local position of \e point, metres.
            \throws std::invalid_argument as checkGeoPoint(). */
        Eigen::Vector3d toLocal(const GeoPoint &point) const;

        /** \brief The geographic point at local position \e local (longitude in [-180, 180)).
            \throws std::invalid_argument for a position that is not finite. */
        GeoPoint toGeographic(const Eigen::Vector3d &local) const;

    private:
        struct Conversion;
        GeoPoint origin_;
        std::shared_ptr<const Conversion> conversion_;
    };
}  // namespace csc3d

#endif
