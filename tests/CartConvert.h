// GeographicLib's own converter, CartConvert (Debian's geographiclib-tools), run as a separate
// program: the independent reference of the geographic tests. Shared by tests/geo and the export
// tests.
#ifndef CSC3D_TESTS_CART_CONVERT_H
#define CSC3D_TESTS_CART_CONVERT_H

#include <Eigen/Core>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

namespace csc3d_test
{
    /** True when \e path names an executable CartConvert. */
    inline bool haveCartConvert(const std::string &path) { return !path.empty() && ::access(path.c_str(), X_OK) == 0; }

    /** CartConvert -r -l LAT0 LON0 H0 on \e local (metres east, north, up): the latitude,
        longitude and height of each. \throws std::runtime_error when it cannot be run. */
    inline std::vector<std::array<double, 3>> cartConvertToGeographic(const std::string &program, double lat0,
                                                                      double lon0, double h0,
                                                                      const std::vector<Eigen::Vector3d> &local)
    {
        char name[] = "/tmp/csc3d-cartconvert-XXXXXX";
        const int fd = ::mkstemp(name);
        if (fd < 0)
            throw std::runtime_error("cannot make a temporary file");
        ::close(fd);
        {
            std::ofstream in(name);
            in.precision(17);
            for (const Eigen::Vector3d &p : local)
                in << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
        }
        std::ostringstream cmd;
        cmd.precision(17);
        cmd << '"' << program << "\" -r -p 9 -l " << lat0 << ' ' << lon0 << ' ' << h0 << " < " << name;
        FILE *out = ::popen(cmd.str().c_str(), "r");
        if (!out)
            throw std::runtime_error("cannot run " + program);
        std::vector<std::array<double, 3>> result;
        std::array<double, 3> row{};
        while (std::fscanf(out, "%lf %lf %lf", &row[0], &row[1], &row[2]) == 3)
            result.push_back(row);
        const int status = ::pclose(out);
        std::remove(name);
        if (status != 0 || result.size() != local.size())
            throw std::runtime_error(program + " failed (status " + std::to_string(status) + ")");
        return result;
    }
}  // namespace csc3d_test

#endif
