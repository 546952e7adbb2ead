// The csc3d Python module: bindings of the C++ library (python/csc3d/__init__.py re-exports them).
#include "Bindings.h"

#include "csc3d/mission/Mission.h"

#include <sstream>

namespace csc3d::python
{
    Eigen::Matrix<double, 6, 1> pointRow(const PathPoint &point)
    {
        Eigen::Matrix<double, 6, 1> r;
        r << point.position, point.tangent;
        return r;
    }

    py::array_t<double> pointsArray(const std::vector<PathPoint> &points)
    {
        py::array_t<double> a({static_cast<py::ssize_t>(points.size()), static_cast<py::ssize_t>(6)});
        auto r = a.mutable_unchecked<2>();
        for (std::size_t i = 0; i < points.size(); ++i)
        {
            const py::ssize_t row = static_cast<py::ssize_t>(i);
            for (int k = 0; k < 3; ++k)
            {
                r(row, k) = points[i].position[k];
                r(row, 3 + k) = points[i].tangent[k];
            }
        }
        return a;
    }

    CSCVariant variantFromName(const std::string &name)
    {
        std::string names;
        for (CSCVariant v : allVariants)
        {
            if (name == variantName(v))
                return v;
            names += (names.empty() ? "" : ", ") + std::string(variantName(v));
        }
        throw std::invalid_argument("unknown variant '" + name + "' (one of " + names + ")");
    }

    py::object jsonObject(const nlohmann::json &j) { return py::module_::import("json").attr("loads")(j.dump()); }

    std::string vectorText(const Eigen::Vector3d &v)
    {
        std::ostringstream o;
        o.precision(6);
        o << '(' << v.x() << ", " << v.y() << ", " << v.z() << ')';
        return o.str();
    }
}  // namespace csc3d::python

PYBIND11_MODULE(_csc3d, m)
{
    using namespace csc3d::python;
    m.doc() = "Variable-radius 3D CSC paths for fixed-wing aircraft (bindings of the csc3d C++ library).";

    // std::invalid_argument becomes ValueError with the C++ message (pybind11's own rule); a
    // mission file that cannot be used becomes MissionError, a ValueError with file, line, column.
    static py::exception<csc3d::MissionError> missionError(m, "MissionError", PyExc_ValueError);
    missionError.doc() = "A mission file that cannot be used (a ValueError): the message is "
                         "'file:line:column: message'; attributes file, line, column, message.";
    py::register_exception_translator([](std::exception_ptr p) {
        try
        {
            if (p)
                std::rethrow_exception(p);
        }
        catch (const csc3d::MissionError &e)
        {
            py::object error = py::reinterpret_borrow<py::object>(missionError.ptr())(e.what());
            error.attr("file") = e.file();
            error.attr("line") = e.line();
            error.attr("column") = e.column();
            error.attr("message") = e.message();
            PyErr_SetObject(missionError.ptr(), error.ptr());
        }
    });

    bindCore(m);
    bindFamilies(m);
    bindWind(m);
    bindWorld(m);
    bindMission(m);
    bindFlight(m);
    bindAutopilot(m);
}
