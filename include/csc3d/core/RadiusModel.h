#ifndef CSC3D_CORE_RADIUS_MODEL_H
#define CSC3D_CORE_RADIUS_MODEL_H

#include "csc3d/core/Vehicle.h"

#include <Eigen/Core>
#include <string>

namespace csc3d
{
    /** \brief Where the turn radius of each arc comes from. All three kinds go through the same
        solver code (docs/method.md sections 3 and 8). */
    class RadiusModel
    {
    public:
        /** \brief The kinds of radius model. */
        enum class Kind
        {
            /** \brief r(psi) of the arc's own plane, from a vehicle (the paper's method),
                optionally scaled by a factor k >= 1 (a widened turn). */
            PlaneDependent,
            /** \brief One radius in every plane (the conventional 3D CSC; flyable when R = rv). */
            Fixed,
            /** \brief One given radius for the first arc and one for the second. */
            Given
        };

        /** \brief Plane-dependent radii k * r(psi) of \e vehicle.
            \throws std::invalid_argument if scale is not finite, below 1, or k * rv overflows. */
        static RadiusModel planeDependent(const Vehicle &vehicle, double scale = 1.0);
        /** \brief The same radius \e radius in every plane.
            \throws std::invalid_argument unless radius is finite and at least 1e-6 m. */
        static RadiusModel fixed(double radius);
        /** \brief Radius \e r1 for the first arc, \e r2 for the second.
            \throws std::invalid_argument unless both are finite and at least 1e-6 m. */
        static RadiusModel given(double r1, double r2);

        /** \brief The model with every radius \e k times as large: a plane-dependent model of
            scale k scale(), a fixed or given one of k times its radii.
            \throws std::invalid_argument as the factories do (a plane-dependent scale below 1,
            a radius below 1e-6 m, a non-finite one). */
        RadiusModel scaled(double k) const;

        /** \brief The kind of this model. */
        Kind kind() const { return kind_; }
        /** \brief kindName(kind()): "plane-dependent", "fixed" or "given". */
        std::string name() const;
        /** \brief The name of \e kind as reports write it: "plane-dependent", "fixed" or
            "given". */
        static const char *kindName(Kind kind);
        /** \brief The vehicle (meaningful for Kind::PlaneDependent only). */
        const Vehicle &vehicle() const { return vehicle_; }
        /** \brief The scale factor k of a plane-dependent model (1 otherwise). */
        double scale() const { return scale_; }
        /** \brief The vehicle whose every r(psi) is this plane-dependent model's radius k r(psi):
            the same load factor and gravity, airspeed sqrt(k) times (r grows with va^2). The
            one place a widened turn becomes a vehicle, for the families that take one (the
            Dubins-airplane solver).
            \throws std::logic_error unless kind() is Kind::PlaneDependent. */
        Vehicle turningVehicle() const;

        /** \brief Radius of arc \e arc (0: first, 1: second) lying in a plane with unit normal
            \e unitNormal. */
        double radius(int arc, const Eigen::Vector3d &unitNormal) const;

        /** \brief Radius of arc \e arc in terms of sigma = sin(psi) of its plane, and d r/d sigma. */
        double radius(int arc, double sigma, double *dr_dsigma) const
        {
            if (kind_ == Kind::PlaneDependent)
            {
                if (!dr_dsigma)
                    return scale_ * vehicle_.turnRadiusFromSinPsi(sigma);
                const double r = scale_ * vehicle_.turnRadiusFromSinPsi(sigma, *dr_dsigma);
                *dr_dsigma *= scale_;
                return r;
            }
            if (dr_dsigma)
                *dr_dsigma = 0.0;
            return arc == 0 ? r1_ : r2_;
        }

        /** \brief The largest radius either arc can have: a bound used for existence tests
            (4 times this separation assures a path, docs/method.md section 7). */
        double maxRadius() const;
        /** \brief The smallest radius either arc can have. */
        double minRadius() const;

    private:
        RadiusModel() = default;
        Kind kind_{Kind::PlaneDependent};
        Vehicle vehicle_{};
        double scale_{1.0};
        double r1_{0.0}, r2_{0.0};
    };
}  // namespace csc3d

#endif
