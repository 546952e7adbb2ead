#ifndef CSC3D_CORE_CONFIGURATION_H
#define CSC3D_CORE_CONFIGURATION_H

#include <Eigen/Core>
#include <string>

namespace csc3d
{
    /** \brief A configuration of docs/method.md section 2: a position and a unit direction of flight. */
    struct Configuration
    {
        /** \brief Position in metres. */
        Eigen::Vector3d position{Eigen::Vector3d::Zero()};
        /** \brief Unit direction of flight. */
        Eigen::Vector3d direction{Eigen::Vector3d::UnitX()};

        Configuration() = default;

        /** \brief From a position and a direction that need not be unit length; it is normalised.
            \throws std::invalid_argument if a component is not finite or the direction is zero. */
        Configuration(const Eigen::Vector3d &position, const Eigen::Vector3d &direction);

        /** \brief From a position, heading chi (yaw about ez) and flight-path angle gamma
            (pitch, positive climbing), both in radians:
            v = (cos gamma cos chi, cos gamma sin chi, sin gamma). */
        static Configuration fromHeadingPitch(const Eigen::Vector3d &position, double heading,
                                              double pitch);

        /** \brief Heading chi = atan2(vy, vx) in (-pi, pi]; 0 for a vertical direction. */
        double heading() const;
        /** \brief Flight-path angle gamma = asin(vz) in [-pi/2, pi/2]. */
        double pitch() const;
    };

    /** \brief Checks that \e v is finite and nonzero and returns it normalised (tiny and huge
        components alike).
        \throws std::invalid_argument "<what>: a component is not finite" or "<what> is zero". */
    Eigen::Vector3d normalizedDirection(const Eigen::Vector3d &v, const std::string &what = "direction");
}  // namespace csc3d

#endif
