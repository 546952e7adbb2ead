#ifndef CSC3D_CORE_UNITS_H
#define CSC3D_CORE_UNITS_H

/** \file
    \brief The angle constants and conversions every layer uses: pi, degrees and radians, and
    the default bound on the flight-path angle. Part of csc3d::core. */

namespace csc3d
{
    /** \brief pi. */
    constexpr double pi = 3.14159265358979323846;

    /** \brief pi / 2: a vertical flight-path angle, or no bound on it. */
    constexpr double halfPi = pi / 2.0;

    /** \brief \e degrees in radians. */
    constexpr double degToRad(double degrees) { return degrees * (pi / 180.0); }

    /** \brief \e radians in degrees. */
    constexpr double radToDeg(double radians) { return radians * (180.0 / pi); }

    /** \brief The default bound on the flight-path angle of sampled states and planned pieces:
        60 degrees (pi / 3), in radians. */
    constexpr double defaultMaxPitch = pi / 3.0;
}  // namespace csc3d

#endif
