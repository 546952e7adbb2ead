#ifndef CSC3D_CORE_DUBINS_AIRPLANE_SOLVER_H
#define CSC3D_CORE_DUBINS_AIRPLANE_SOLVER_H

/** \file
    \brief The Dubins-airplane construction of Owen, Beard and McLain (2014) with a continuous
    flight-path angle (docs/dubins-airplane.md): solveDubinsAirplane() and the radius of the
    vertical transition arcs. Part of csc3d::core. */

#include "csc3d/core/Configuration.h"
#include "csc3d/core/DubinsAirplanePath.h"
#include "csc3d/core/Units.h"
#include "csc3d/core/Vehicle.h"

namespace csc3d
{
    /** \brief Options of solveDubinsAirplane(). */
    struct DubinsAirplaneOptions
    {
        /** \brief The bound gamma_max on |flight-path angle| everywhere on the path, radians,
            in (0, pi/2); the project's default of 60 degrees (docs/method.md section 2). */
        double maxPitch{defaultMaxPitch};
        /** \brief Points of the scan of gamma over [-gamma_max, gamma_max] (and of the
            intermediate turn's angle over [0, 2 pi]) in which sign changes are looked for
            before each is refined by bisection; clamped to [8, 100000]. */
        int scanPoints{128};
        /** \brief Whether a pair whose ends are both level is solved by the scan as any other,
            rather than by the pieces on which its height balance is monotone
            (docs/dubins-airplane.md section 3): the same paths, found in a few evaluations
            instead of hundreds; the scan is the reference the tests hold the pieces to. */
        bool scanLevelEnds{false};
    };

    /** \brief The radius of the transition arc in the vertical plane that changes the
        flight-path angle from \e fromPitch to \e toPitch (radians): the vehicle's r(psi) with
        sin(psi) the largest elevation component of the arc's principal normal, which is
        cos(gamma) over the angles a pull-up passes (so rv when it passes level flight) and
        negative for a push-over (so the vehicle's value at 0, rh). Consistent with
        checkFlyability() (include/csc3d/core/Flyability.h). */
    double transitionRadius(const Vehicle &vehicle, double fromPitch, double toPitch);

    /** \brief The shortest Dubins-airplane path the construction of docs/dubins-airplane.md
        finds from \e start to \e goal for \e vehicle: transition arcs at both ends and the
        horizontal Dubins path at rh (or wider, high case) flown at one flight-path angle gamma,
        or the turns at the end pitches and the climb, between two transitions, on the straight
        segment; gamma found by a 1-D root search so that the path closes in height, with whole helix turns
        or an intermediate turn when the climb is too steep for the Dubins length at
        gamma_max. Never loops without bound, no NaN in a solved path; a path
        whose status is not Solved says why (invalid input, an end pitch beyond the bound, no
        path found within the bound).
        \throws std::invalid_argument for a pair out of range (checkPairInRange(),
        csc3d/core/Bounds.h): the only exception. */
    DubinsAirplanePath solveDubinsAirplane(const Vehicle &vehicle, const Configuration &start,
                                           const Configuration &goal,
                                           const DubinsAirplaneOptions &options = DubinsAirplaneOptions());

    /** \brief solveDubinsAirplane() with the default options but for the pitch bound
        \e maxPitch (radians): what every caller that only bounds the pitch asks. */
    DubinsAirplanePath solveDubinsAirplane(const Vehicle &vehicle, const Configuration &start,
                                           const Configuration &goal, double maxPitch);

    /** \brief The Dubins-airplane path within the bounds \e limits: climbing pairs (the goal
        not below the start) at limits.climb, descending ones at limits.descent (a
        Dubins-airplane path's height is monotone along it), and refused
        (DubinsAirplaneStatus::NoPathWithinPitch) when a point of it then leaves the other
        bound (an end pitch against the climb); solveDubinsAirplane(vehicle, start, goal,
        limits.climb) when the two are one. Each bound must be below pi/2. */
    DubinsAirplanePath solveDubinsAirplane(const Vehicle &vehicle, const Configuration &start,
                                           const Configuration &goal, const PitchLimits &limits);
}  // namespace csc3d

#endif
