#ifndef CSC3D_CORE_PATH_FAMILY_H
#define CSC3D_CORE_PATH_FAMILY_H

/** \file
    \brief The path families csc3d joins two configurations with, and a path of either family:
    the paper's CSC paths (docs/method.md), the Dubins-airplane paths with a continuous
    flight-path angle (docs/dubins-airplane.md), and the shorter of the two. Part of csc3d::core. */

#include "csc3d/core/CSCPath.h"
#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/Configuration.h"
#include "csc3d/core/DubinsAirplanePath.h"
#include "csc3d/core/RadiusModel.h"
#include "csc3d/core/Units.h"
#include "csc3d/core/Vehicle.h"

#include <array>
#include <utility>
#include <vector>
#include <string>

namespace csc3d
{
    /** \brief Which paths join two configurations. */
    enum class PathFamily : int
    {
        /** \brief The paper's CSC path: two arcs, each in its own plane at that plane's radius,
            and a straight segment (the default). */
        CSC = 0,
        /** \brief The Dubins-airplane path: horizontal Dubins turns flown as helices at one
            flight-path angle, with transitions in the vertical plane that keep the pitch
            continuous. */
        DubinsAirplane = 1,
        /** \brief The shorter of the two for each pair. */
        ShortestFlyable = 2
    };

    /** \brief The three families, in the order of the enum. */
    constexpr std::array<PathFamily, 3> allPathFamilies{PathFamily::CSC, PathFamily::DubinsAirplane,
                                                        PathFamily::ShortestFlyable};

    /** \brief "csc", "dubins-airplane", "shortest-flyable": the names the command line takes. */
    const char *pathFamilyName(PathFamily family);

    /** \brief The family whose pathFamilyName() is \e name (the inverse of pathFamilyName()).
        \throws std::invalid_argument for any other name, with a message that lists the valid
        ones: "unknown path family 'x' (one of csc, dubins-airplane, shortest-flyable)". */
    PathFamily pathFamilyFromName(const std::string &name);

    /** \brief A path of the CSC or the Dubins-airplane family: a small value type, sampled as
        the path it holds. */
    struct FlyablePath
    {
        /** \brief An unsolved CSC path. */
        FlyablePath() = default;
        /** \brief The CSC path \e path (implicit: a CSC path is a path of its family). */
        FlyablePath(const CSCPath &path) : family(PathFamily::CSC), csc(path) {}
        /** \brief The Dubins-airplane path \e path (implicit, likewise). */
        FlyablePath(const DubinsAirplanePath &path) : family(PathFamily::DubinsAirplane), dubinsAirplane(path) {}
        /** \brief The CSC path \e path, moved in. */
        FlyablePath(CSCPath &&path) : family(PathFamily::CSC), csc(std::move(path)) {}
        /** \brief The Dubins-airplane path \e path, moved in (its pieces not copied). */
        FlyablePath(DubinsAirplanePath &&path) : family(PathFamily::DubinsAirplane), dubinsAirplane(std::move(path)) {}

        /** \brief The family of the path held: PathFamily::CSC or PathFamily::DubinsAirplane. */
        PathFamily family{PathFamily::CSC};
        /** \brief The path when family == PathFamily::CSC. */
        CSCPath csc;
        /** \brief The path when family == PathFamily::DubinsAirplane. */
        DubinsAirplanePath dubinsAirplane;

        /** \brief True when the path held is ok (solved). */
        bool ok() const;
        /** \brief Its length (infinity unless ok()). */
        double length() const;
        /** \brief Position and unit tangent at arc length \e s (clamped to [0, length()]). */
        PathPoint sample(double s) const;
        /** \brief sample(s[i]) for every i (CSCPath::samplesAt() for a CSC path). */
        std::vector<PathPoint> samplesAt(const std::vector<double> &s) const;
        /** \brief The start configuration of the path held. */
        const Configuration &start() const;
        /** \brief The goal configuration of the path held. */
        const Configuration &goal() const;
    };

    /** \brief The arc length of the first point of \e path outside the box [lo, hi]
        (strictly), or +infinity when the whole path is inside: firstBoxExit() of the path held
        (csc3d/core/ArcGeometry.h, csc3d/core/DubinsAirplanePath.h). Exact. */
    double firstBoxExit(const FlyablePath &path, const Eigen::Vector3d &lo, const Eigen::Vector3d &hi);

    /** \brief The largest |flight-path angle| over every point of \e path, radians: maxAbsPitch()
        of the path held (exact). */
    double maxAbsPitch(const FlyablePath &path);

    /** \brief The radii of \e path (FlyablePath): r1 and r2 of a CSC path; of a
        Dubins-airplane path the horizontal radius R of each helix and the radius of each
        transition arc, in flight order (straight pieces have none). Empty unless ok(). */
    std::vector<double> pieceRadii(const FlyablePath &path);


    /** \brief Whether every point of \e path keeps |flight-path angle| <= \e maxPitch: withinPitch()
        of a CSC path (csc3d/core/ArcGeometry.h); for a Dubins-airplane path its maxAbsPitch() within
        1e-12 rad of the bound, the tolerance its solver takes the end pitches with. Always true
        for a bound of pi/2 or more. */
    bool withinPitch(const FlyablePath &path, double maxPitch);
    /** \brief Whether every point of \e path keeps the climb and descent bounds \e limits:
        withinPitch(path, limits.climb) when the two are one. */
    bool withinPitch(const FlyablePath &path, const PitchLimits &limits);

    /** \brief Options of solveFlyable(). */
    struct FlyableOptions
    {
        /** \brief The bound on |flight-path angle| every point of the path keeps, radians (the
            CSC path is the shortest variant within it, CSCStateSpace's pitch-limited
            distance). */
        double maxPitch{defaultMaxPitch};
        /** \brief The CSC solver's options: SolverOptions::exactShortest false is the fast mode
            (docs/method.md section 12), for the CSC path and the CSC half of
            PathFamily::ShortestFlyable alike. */
        SolverOptions solver;
    };

    /** \brief The path PathFamily::ShortestFlyable takes of the two families' answers to one
        pair: \e airplane when it is ok and \e csc is not ok or is longer, else \e csc (so the
        CSC path wins a tie, and when neither is ok the CSC path says why). The one home of that
        choice: solveFlyable(), the mission planner and CSCStateSpace all make it here. */
    const FlyablePath &shorterFlyable(const FlyablePath &csc, const FlyablePath &airplane);

    /** \brief The shortest path of \e family from \e start to \e goal within the pitch bound:
        the CSC path of \e model (the shortest ok variant whose every point keeps the bound),
        the Dubins-airplane path of \e vehicle (solveDubinsAirplane()), or, for
        PathFamily::ShortestFlyable, the shorter of those that are ok (the CSC path on a tie).
        When none is ok, the result is not ok and holds the CSC path (or, for
        PathFamily::DubinsAirplane, the Dubins-airplane path), whose status says why.
        \throws std::invalid_argument for a pair out of range (checkPairInRange()). */
    FlyablePath solveFlyable(const Vehicle &vehicle, const RadiusModel &model, const Configuration &start,
                             const Configuration &goal, PathFamily family,
                             const FlyableOptions &options = FlyableOptions());
}  // namespace csc3d

#endif
