#include "csc3d/core/RadiusModel.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace csc3d
{
    namespace
    {
        void requirePositive(double r, const char *name)
        {
            if (!(std::isfinite(r) && r >= 1e-6))
            {
                std::ostringstream os;
                os.precision(17);
                os << name << " = " << r << ": a turn radius must be finite and at least 1e-6 m";
                throw std::invalid_argument(os.str());
            }
        }
    }  // namespace

    RadiusModel RadiusModel::planeDependent(const Vehicle &vehicle, double scale)
    {
        if (!(std::isfinite(scale) && scale >= 1.0))
        {
            std::ostringstream os;
            os << "radius scale k = " << scale << ": it must be finite and >= 1";
            throw std::invalid_argument(os.str());
        }
        if (!std::isfinite(scale * vehicle.rv()))
        {
            std::ostringstream os;
            os << "radius scale k = " << scale << ": k * rv overflows";
            throw std::invalid_argument(os.str());
        }
        RadiusModel m;
        m.kind_ = Kind::PlaneDependent;
        m.vehicle_ = vehicle;
        m.scale_ = scale;
        m.r1_ = m.r2_ = 0.0;
        return m;
    }

    RadiusModel RadiusModel::fixed(double radius)
    {
        requirePositive(radius, "fixed radius");
        RadiusModel m;
        m.kind_ = Kind::Fixed;
        m.r1_ = m.r2_ = radius;
        return m;
    }

    RadiusModel RadiusModel::given(double r1, double r2)
    {
        requirePositive(r1, "r1");
        requirePositive(r2, "r2");
        RadiusModel m;
        m.kind_ = Kind::Given;
        m.r1_ = r1;
        m.r2_ = r2;
        return m;
    }

    RadiusModel RadiusModel::scaled(double k) const
    {
        switch (kind_)
        {
            case Kind::PlaneDependent:
                return planeDependent(vehicle_, k * scale_);
            case Kind::Fixed:
                return fixed(k * r1_);
            case Kind::Given:
                break;
        }
        return given(k * r1_, k * r2_);
    }

    Vehicle RadiusModel::turningVehicle() const
    {
        if (kind_ != Kind::PlaneDependent)
            throw std::logic_error("RadiusModel::turningVehicle: a " + name() + " model has no vehicle");
        return Vehicle(vehicle_.airspeed() * std::sqrt(scale_), vehicle_.loadFactor(), vehicle_.gravity())
            .withPitchLimits(vehicle_.pitchLimits());
    }

    std::string RadiusModel::name() const { return kindName(kind_); }

    const char *RadiusModel::kindName(Kind kind)
    {
        switch (kind)
        {
            case Kind::PlaneDependent:
                return "plane-dependent";
            case Kind::Fixed:
                return "fixed";
            case Kind::Given:
                return "given";
        }
        return "unknown";
    }

    double RadiusModel::radius(int arc, const Eigen::Vector3d &n) const
    {
        if (kind_ == Kind::PlaneDependent)
            return scale_ * vehicle_.turnRadiusForNormal(n);
        return arc == 0 ? r1_ : r2_;
    }

    double RadiusModel::maxRadius() const
    {
        return kind_ == Kind::PlaneDependent ? scale_ * vehicle_.rv() : std::max(r1_, r2_);
    }

    double RadiusModel::minRadius() const
    {
        return kind_ == Kind::PlaneDependent ? scale_ * vehicle_.rh() : std::min(r1_, r2_);
    }
}  // namespace csc3d
