#include "csc3d/core/Bounds.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace csc3d
{
    namespace
    {
        std::string prefix(std::string_view what) { return what.empty() ? std::string() : std::string(what) + ": "; }
    }  // namespace

    void checkSampleCount(double points, const std::string &argument, const std::string &value)
    {
        if (points <= static_cast<double>(PathBounds::maxSamples))
            return;
        std::ostringstream o;
        o << argument << " = " << value << " gives " << points << " points, more than the PathBounds::maxSamples = "
          << PathBounds::maxSamples << " one call returns";
        throw std::invalid_argument(o.str());
    }

    void checkSpacing(double spacing, double length, const std::string &argument)
    {
        // the text only where it is thrown
        if (!(spacing > 0.0) || !std::isfinite(spacing))
        {
            std::ostringstream o;
            o << argument << " = " << spacing << " m: the spacing must be finite and positive";
            throw std::invalid_argument(o.str());
        }
        if (!(length >= 0.0) || !std::isfinite(length))
            throw std::invalid_argument(argument + ": the length to sample is not finite");
        if (length / spacing <= static_cast<double>(PathBounds::maxSamples))
            return;
        std::ostringstream value;
        value << spacing << " m over " << length << " m";
        checkSampleCount(length / spacing, argument, value.str());
    }

    void checkPairInRange(const Configuration &start, const Configuration &goal, std::string_view what)
    {
        for (const Configuration *c : {&start, &goal})
            for (int i = 0; i < 3; ++i)
            {
                const double x = c->position[i];
                if (!std::isfinite(x) || std::abs(x) <= PathBounds::maxCoordinate)
                    continue;
                std::ostringstream o;
                o << prefix(what) << "the " << (&start == &goal ? "" : c == &start ? "start " : "goal ")
                  << "position has a coordinate of " << x
                  << " m, beyond the PathBounds::maxCoordinate = " << PathBounds::maxCoordinate
                  << " m the solvers serve";
                throw std::invalid_argument(o.str());
            }
        const double separation = (goal.position - start.position).norm();
        if (std::isfinite(separation) && separation > PathBounds::maxSeparation)
        {
            std::ostringstream o;
            o << prefix(what) << "start and goal are " << separation << " m apart, more than the PathBounds::maxSeparation = "
              << PathBounds::maxSeparation << " m the solvers serve";
            throw std::invalid_argument(o.str());
        }
    }
}  // namespace csc3d
