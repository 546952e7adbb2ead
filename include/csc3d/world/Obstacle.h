#ifndef CSC3D_WORLD_OBSTACLE_H
#define CSC3D_WORLD_OBSTACLE_H

#include <Eigen/Core>
#include <string>

namespace csc3d
{
    /** \brief One obstacle of a World: a solid vertical cylinder standing on the ground
        (docs/method.md section 9). A building of square side \e a is enclosed by the cylinder of radius
        a / sqrt(2) + margin; a plain cylinder is taken as given. */
    struct Obstacle
    {
        /** \brief Where the obstacle came from. */
        enum class Kind
        {
            /** \brief A building with a square base, enclosed by its circumscribed cylinder. */
            Building,
            /** \brief A plain vertical cylinder. */
            Cylinder
        };

        /** \brief Building or plain cylinder. */
        Kind kind{Kind::Cylinder};
        /** \brief Name, as reports show it ("tower-a"); any text, even a word such as
            "ground" (path checks report the obstacle's index, not its name). */
        std::string name;
        /** \brief Centre (x, y) of the base on the ground. */
        Eigen::Vector2d centre{Eigen::Vector2d::Zero()};
        /** \brief Radius of the (enclosing) cylinder, metres. */
        double radius{0.0};
        /** \brief Height: the cylinder spans z in [0, height]. */
        double height{0.0};
        /** \brief Side of the square base of a building (0 for a plain cylinder). */
        double side{0.0};
        /** \brief Safety margin added to a building's half diagonal (0 for a plain cylinder). */
        double margin{0.0};

        /** \brief True when \e p lies in the closed cylinder grown by \e grow in radius and at
            top and bottom (horizontal distance to the axis <= radius + grow and
            -grow <= z <= height + grow). */
        bool contains(const Eigen::Vector3d &p, double grow = 0.0) const;

        /** \brief Signed Euclidean distance from \e p to the solid cylinder: the distance when
            outside, minus the depth of penetration (distance to the nearest face) when inside. */
        double signedDistance(const Eigen::Vector3d &p) const;
    };
}  // namespace csc3d

#endif
