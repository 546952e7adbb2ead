#ifndef CSC3D_CORE_FORMAT_H
#define CSC3D_CORE_FORMAT_H

/** \file
    \brief The number formats of every text the project writes (tables, messages, file
    headers): one home, so that a number reads the same in each. Part of csc3d::core. */

#include <Eigen/Core>
#include <string>

namespace csc3d
{
    /** \brief \e value with \e decimals decimals (printf's "%.*f"); "-" when it is not finite,
        as the tables write a missing number. */
    std::string fixedText(double value, int decimals);

    /** \brief \e value with at most \e digits significant digits (printf's "%.*g"; 6 digits is
        "%g"); "nan", "inf" or "-inf" when it is not finite. */
    std::string significantText(double value, int digits = 6);

    /** \brief The shortest text that reads back as exactly \e value (std::to_chars); "nan",
        "inf" or "-inf" when it is not finite. */
    std::string exactText(double value);

    /** \brief "(x, y, z)", each by exactText(). */
    std::string vectorText(const Eigen::Vector3d &v);
}  // namespace csc3d

#endif
