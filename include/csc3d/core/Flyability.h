#ifndef CSC3D_CORE_FLYABILITY_H
#define CSC3D_CORE_FLYABILITY_H

/** \file
    \brief A check that a sampled path is flyable by a vehicle (docs/dubins-airplane.md
    section 6): at every sampling interval the radius of curvature against r(psi) of the
    elevation of the curve's principal normal, the change of the flight-path angle against what
    the spacing allows, the bound on the flight-path angle, and the continuity of position and
    direction. Works on any path given as samples or as a sampling function (CSCPath,
    DubinsAirplanePath). Returns data, not text. Part of csc3d::core. */

#include "csc3d/core/CSCPath.h"
#include "csc3d/core/DubinsAirplanePath.h"
#include "csc3d/core/PathFamily.h"
#include "csc3d/core/Units.h"
#include "csc3d/core/Vehicle.h"

#include <cstddef>
#include <functional>
#include <limits>
#include <vector>

namespace csc3d
{
    /** \brief The first thing found wrong with a sampled path. */
    enum class FlyabilityViolation : int
    {
        /** \brief Nothing: the path is flyable at the sampling checked. */
        None = 0,
        /** \brief Not enough input: fewer than two samples, arc lengths that do not increase,
            or sample and arc-length counts that differ. */
        BadInput,
        /** \brief A position or tangent is not finite, or a tangent is not of unit length
            (to 1e-6). */
        NonFinite,
        /** \brief Consecutive positions are farther apart than their arc-length spacing
            allows (a gap in the path). */
        PositionGap,
        /** \brief The flight-path angle is beyond the bound. */
        PitchBound,
        /** \brief The flight-path angle changes between consecutive samples by more than the
            tightest turn (rh) allows over their spacing (a jump in pitch). */
        PitchJump,
        /** \brief The radius of curvature is below r(psi) of the elevation of the principal
            normal (a turn tighter than the load factor allows; also a kink in direction). */
        Curvature
    };

    /** \brief "none", "bad input", "non-finite", "position gap", "pitch bound", "pitch jump",
        "curvature". */
    const char *flyabilityViolationName(FlyabilityViolation v);

    /** \brief Tolerances of checkFlyability(). */
    struct FlyabilityOptions
    {
        /** \brief Spacing of the samples (metres) when a sampling function is checked. One that
            is not positive and finite, or that gives more than PathBounds::maxCheckedSamples
            points (csc3d/core/Bounds.h), is reported as FlyabilityViolation::BadInput. */
        double spacing{0.5};
        /** \brief The bound on |flight-path angle|, radians (pi/2 or more: no bound); the
            vehicle's own climb and descent limits (Vehicle::pitchLimits()) are checked too. */
        double maxPitch{defaultMaxPitch};
        /** \brief Relative allowance on radii: a measured radius passes when at least
            (1 - radiusTolerance) times the allowed one. Covers the second-order error of the
            estimate from a finite spacing (a helix's tangent turns along a small circle). */
        double radiusTolerance{1e-3};
        /** \brief Allowance on the flight-path angle against the bound, radians. */
        double pitchTolerance{1e-9};
        /** \brief A turn of the tangent below this (radians) over an interval counts as
            straight: no radius is measured there. */
        double straightAngle{1e-9};
        /** \brief The wind a chain's pieces are flown in (checkChainFlyability()): each piece is
            an air path starting where it starts on the ground, so a join is where the piece's
            ground image ends, its air path's end moved by wind L / airspeed (docs/wind.md). */
        Eigen::Vector3d wind{Eigen::Vector3d::Zero()};
    };

    /** \brief What checkFlyability() found: the first violation along the path, where it is
        and the measured and allowed values. */
    struct FlyabilityReport
    {
        /** \brief The first violation (FlyabilityViolation::None when flyable). */
        FlyabilityViolation violation{FlyabilityViolation::None};
        /** \brief Arc length of the violation: the middle of the sampling interval for a
            curvature, a gap or a pitch jump, the sample for the others; 0 when flyable. */
        double s{0.0};
        /** \brief Index of the interval (its first sample) or of the sample. */
        std::size_t index{0};
        /** \brief The measured value: radius of curvature (m), gap (m), |pitch change| (rad)
            or |pitch| (rad). */
        double measured{0.0};
        /** \brief The allowed value of the same quantity. */
        double allowed{0.0};
        /** \brief The smallest ratio of measured to allowed radius of curvature over the path
            (infinity when nothing curves): how close the path comes to the load factor. */
        double minRadiusRatio{std::numeric_limits<double>::infinity()};
        /** \brief The largest |flight-path angle| seen, radians. */
        double maxAbsPitch{0.0};
        /** \brief The steepest climb seen, radians (0 when the path never climbs). */
        double maxClimb{0.0};
        /** \brief The steepest descent seen, radians, positive (0 when it never descends). */
        double maxDescent{0.0};

        /** \brief True when no violation was found. */
        bool flyable() const { return violation == FlyabilityViolation::None; }
    };

    /** \brief Checks samples \e points at arc lengths \e s (increasing, same count) of a path
        for \e vehicle. Over each interval: the tangent turns through angle dtheta, so the
        radius of curvature is ds / dtheta (exact on a circular arc) and the principal normal
        is unit(t[i+1] - t[i]); the radius must be at least r(psi) with sin(psi) = that
        normal's z component (clamped to 0 below the horizontal: the vehicle's
        turnRadiusFromSinPsi()). The pitch change must be at most ds / rh, the chord at most
        ds, every pitch within the bound. Stops at the first violation. */
    FlyabilityReport checkFlyability(const Vehicle &vehicle, const std::vector<double> &s,
                                     const std::vector<PathPoint> &points,
                                     const FlyabilityOptions &options = FlyabilityOptions());

    /** \brief checkFlyability() of \e points taken at a uniform arc-length \e spacing (the
        last interval may be shorter: it is \e length minus the others when \e length is
        given, positive and finite). */
    FlyabilityReport checkFlyabilityUniform(const Vehicle &vehicle, const std::vector<PathPoint> &points,
                                            double spacing, double length = -1.0,
                                            const FlyabilityOptions &options = FlyabilityOptions());

    /** \brief checkFlyability() of a sampling function over [0, length] at options.spacing
        (and at \e length itself). */
    FlyabilityReport checkFlyability(const Vehicle &vehicle, const std::function<PathPoint(double)> &sampler,
                                     double length, const FlyabilityOptions &options = FlyabilityOptions());

    /** \brief checkFlyability() of a CSC path's points: on each arc at its start, every
        options.spacing from it and at its end; on the straight segment at its two ends, as one
        interval (every point of it has one tangent and lies on that chord, so points between
        could add no interval that fails). Every junction of pieces is a sample, so no interval
        straddles one. BadInput unless path.ok(). */
    FlyabilityReport checkFlyability(const Vehicle &vehicle, const CSCPath &path,
                                     const FlyabilityOptions &options = FlyabilityOptions());

    /** \brief checkFlyability() of a Dubins-airplane path's points, as for a CSC path:
        transitions and helices at options.spacing, each straight piece at its ends. BadInput
        unless path.ok(). */
    FlyabilityReport checkFlyability(const Vehicle &vehicle, const DubinsAirplanePath &path,
                                     const FlyabilityOptions &options = FlyabilityOptions());
    /** \brief checkFlyability() of the path of either family that \e path holds. */
    FlyabilityReport checkFlyability(const Vehicle &vehicle, const FlyablePath &path,
                                     const FlyabilityOptions &options = FlyabilityOptions());

    /** \brief The flyability check of a chain of pieces, start to goal, as one path: each
        piece by checkFlyability() (radius of curvature against r(psi) of the
        normal's elevation, pitch changes, the pitch bound of \e options), and each join: the end
        of a piece must be the start of the next to the construction's closure, 1e-6 max(1, L)
        metres of the piece's length L in position (else FlyabilityViolation::PositionGap) and
        1e-8 in the unit tangent (else FlyabilityViolation::PitchJump when the flight-path angle
        jumps, FlyabilityViolation::Curvature with a measured radius of 0 for a kink). The first
        violation along the chain is returned, its \e s counted from the chain's start (its
        \e index is the interval's within its piece); minRadiusRatio and maxAbsPitch are over the
        whole chain. BadInput for an empty chain or a piece that is not ok. */
    FlyabilityReport checkChainFlyability(const Vehicle &vehicle, const std::vector<FlyablePath> &pieces,
                                          const FlyabilityOptions &options = FlyabilityOptions());
}  // namespace csc3d

#endif
