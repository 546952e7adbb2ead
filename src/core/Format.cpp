#include "csc3d/core/Format.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace csc3d
{
    namespace
    {
        /** "nan", "inf" or "-inf" for a value that is not finite. */
        std::string nonFinite(double value)
        {
            if (std::isnan(value))
                return "nan";
            return value > 0 ? "inf" : "-inf";
        }
    }  // namespace

    std::string fixedText(double value, int decimals)
    {
        if (!std::isfinite(value))
            return "-";
        char buffer[400];  // the largest double with 40 decimals fits
        std::snprintf(buffer, sizeof buffer, "%.*f", decimals < 0 ? 0 : decimals > 40 ? 40 : decimals, value);
        return buffer;
    }

    std::string significantText(double value, int digits)
    {
        if (!std::isfinite(value))
            return nonFinite(value);
        char buffer[64];
        std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
        return buffer;
    }

    std::string exactText(double value)
    {
        if (!std::isfinite(value))
            return nonFinite(value);
        char buffer[64];
        const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
        return std::string(buffer, result.ptr);
    }

    std::string vectorText(const Eigen::Vector3d &v)
    {
        return "(" + exactText(v.x()) + ", " + exactText(v.y()) + ", " + exactText(v.z()) + ")";
    }
}  // namespace csc3d
