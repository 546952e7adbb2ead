#include "csc3d/core/Configuration.h"

#include <cmath>
#include <stdexcept>

namespace csc3d
{
    Eigen::Vector3d normalizedDirection(const Eigen::Vector3d &v, const std::string &what)
    {
        if (!v.allFinite())
            throw std::invalid_argument(what + ": a component is not finite");
        // scale by the largest component first, so that neither tiny nor huge components
        // underflow or overflow the norm
        const double m = v.cwiseAbs().maxCoeff();
        if (!(m > 0.0))
            throw std::invalid_argument(what + " is zero");
        const Eigen::Vector3d s = v / m;
        return s / s.norm();
    }

    Configuration::Configuration(const Eigen::Vector3d &p, const Eigen::Vector3d &d)
      : position(p), direction(normalizedDirection(d))
    {
        if (!p.allFinite())
            throw std::invalid_argument("position: a component is not finite");
    }

    Configuration Configuration::fromHeadingPitch(const Eigen::Vector3d &p, double heading, double pitch)
    {
        if (!std::isfinite(heading))
            throw std::invalid_argument("heading: not finite");
        if (!std::isfinite(pitch))
            throw std::invalid_argument("pitch: not finite");
        const double cg = std::cos(pitch);
        return Configuration(p, Eigen::Vector3d(cg * std::cos(heading), cg * std::sin(heading), std::sin(pitch)));
    }

    double Configuration::heading() const
    {
        if (direction.x() == 0.0 && direction.y() == 0.0)
            return 0.0;
        return std::atan2(direction.y(), direction.x());
    }

    double Configuration::pitch() const
    {
        return std::asin(std::max(-1.0, std::min(1.0, direction.z())));
    }
}  // namespace csc3d
