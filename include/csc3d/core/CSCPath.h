#ifndef CSC3D_CORE_CSC_PATH_H
#define CSC3D_CORE_CSC_PATH_H

#include "csc3d/core/Configuration.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <functional>
#include <vector>

namespace csc3d
{
    /** \brief Which way round an arc goes (docs/method.md section 3): the short way turns through theta,
        the long way through 2 pi - theta with the centre on the other side. The value is the
        sign s of the paper. */
    enum class ArcSense : int
    {
        Short = 1,
        Long = -1
    };

    /** \brief The four CSC variants, in the order of docs/method.md section 3. */
    enum class CSCVariant : int
    {
        ShortShort = 0,
        ShortLong = 1,
        LongShort = 2,
        LongLong = 3
    };

    /** \brief All four variants, in order. */
    constexpr std::array<CSCVariant, 4> allVariants{CSCVariant::ShortShort, CSCVariant::ShortLong,
                                                    CSCVariant::LongShort, CSCVariant::LongLong};

    /** \brief The sense of the first arc of \e v. */
    constexpr ArcSense firstArcSense(CSCVariant v)
    {
        return (static_cast<int>(v) & 2) ? ArcSense::Long : ArcSense::Short;
    }
    /** \brief The sense of the second arc of \e v. */
    constexpr ArcSense secondArcSense(CSCVariant v)
    {
        return (static_cast<int>(v) & 1) ? ArcSense::Long : ArcSense::Short;
    }
    /** \brief The variant with the given arc senses. */
    constexpr CSCVariant makeVariant(ArcSense first, ArcSense second)
    {
        return static_cast<CSCVariant>((first == ArcSense::Long ? 2 : 0) + (second == ArcSense::Long ? 1 : 0));
    }
    /** \brief "short-short", "short-long", "long-short" or "long-long". */
    const char *variantName(CSCVariant v);
    /** \brief "short" or "long". */
    const char *arcSenseName(ArcSense s);

    /** \brief Outcome of solving one variant. */
    enum class CSCStatus : int
    {
        /** \brief A valid path: closes on the goal to the solver tolerance, S > 0. The one
            exception is the empty path from a configuration to itself: short-short, every
            piece of length 0. */
        Ok = 0,
        /** \brief The iteration did not reach the closure tolerance. */
        NotConverged,
        /** \brief The straight segment vanished or points backwards (X . x <= 0). */
        StraightReversed,
        /** \brief The input is degenerate for this variant: a non-finite input, or start equal
            to goal for any variant but short-short. */
        Degenerate,
        /** \brief Not solved yet (a default-constructed path). */
        Unsolved,
        /** \brief No path shorter than the bound the caller gave exists
            (CSCSolver::solveShortest with a bound). */
        BeyondBound,
        /** \brief Ok paths exist, and the caller's filter refused each of them
            (CSCSolver::solveShortest with a filter). */
        Refused
    };

    /** \brief "ok", "did not converge", "straight segment reversed", "degenerate", "unsolved",
        "beyond bound", "refused". */
    const char *statusName(CSCStatus s);

    /** \brief A point of a path: position and unit tangent. */
    struct PathPoint
    {
        /** \brief Position. */
        Eigen::Vector3d position;
        /** \brief Unit tangent (direction of flight). */
        Eigen::Vector3d tangent;
    };

    /** \brief \e n points evenly spaced in arc length over [0, length], both ends included
        (one point: the start), of a path whose point at arc length s is sample(s).
        \throws std::invalid_argument, before allocating, when \e n is above
        PathBounds::maxSamples (csc3d/core/Bounds.h). */
    std::vector<PathPoint> evenlySpacedSamples(const std::function<PathPoint(double)> &sample, double length,
                                               std::size_t n);

    /** \brief sample(s[i]) for every i: the points at the arc lengths \e s of a path whose
        point at arc length s is sample(s). */
    std::vector<PathPoint> samplesAtArcLengths(const std::function<PathPoint(double)> &sample,
                                               const std::vector<double> &s);

    /** \brief The arc lengths at which a path of length \e length is sampled every \e spacing
        metres: 0, spacing, 2 spacing, ... while below length - 1e-9 max(1, length), then
        length itself (so the last interval may be shorter, never shorter than that tolerance);
        just 0 for a length of 0. Empty when spacing is not positive and finite, length is not
        finite and >= 0, or there would be more than \e maxPoints points. What every sampler at
        a spacing uses (DubinsAirplanePath::samplesAtSpacing, checkFlyability(), the Python
        samples(spacing)); those that return the points check the spacing first with
        checkSpacing() (csc3d/core/Bounds.h) and pass PathBounds::maxSamples + 2 here. */
    std::vector<double> arcLengthsAtSpacing(double length, double spacing, std::size_t maxPoints);

    /** \brief A circular arc in 3D: starts at centre + radius * radial with tangent
        \e startTangent and turns through \e angle about the axis radial x startTangent. */
    struct CircularArc
    {
        /** \brief Centre of the circle. */
        Eigen::Vector3d centre{Eigen::Vector3d::Zero()};
        /** \brief Unit vector from the centre to the arc's start point. */
        Eigen::Vector3d radial{Eigen::Vector3d::UnitY()};
        /** \brief Unit tangent at the start point (orthogonal to radial). */
        Eigen::Vector3d startTangent{Eigen::Vector3d::UnitX()};
        /** \brief Radius of the circle. */
        double radius{0.0};
        /** \brief Angle turned, in [0, 2 pi). */
        double angle{0.0};

        /** \brief Arc length radius * angle. */
        double length() const { return radius * angle; }
        /** \brief Unit normal of the arc's plane, the rotation axis (radial x startTangent). */
        Eigen::Vector3d normal() const { return radial.cross(startTangent); }
        /** \brief Position and tangent after arc length \e s from the start (not clamped). */
        PathPoint at(double s) const;
        /** \brief The position of at(s), without its tangent. */
        Eigen::Vector3d positionAt(double s) const;
    };

    /** \brief One CSC path between two configurations: arc, straight segment, arc. A small
        value type: everything about the path is in it, and sampling is a pure function of it.
        Only a path whose status is CSCStatus::Ok is a flyable path. */
    class CSCPath
    {
    public:
        /** \brief Which variant this is. */
        CSCVariant variant{CSCVariant::ShortShort};
        /** \brief Whether the variant was solved, and why not. */
        CSCStatus status{CSCStatus::Unsolved};
        /** \brief Start configuration (p0, v1). */
        Configuration start;
        /** \brief Goal configuration (pf, v2). */
        Configuration goal;
        /** \brief First arc, from p0 to the first tangent point. */
        CircularArc arc1;
        /** \brief Second arc, from the second tangent point to pf. */
        CircularArc arc2;
        /** \brief Unit direction x of the straight segment. */
        Eigen::Vector3d direction{Eigen::Vector3d::UnitX()};
        /** \brief Length S of the straight segment. */
        double straight{0.0};
        /** \brief theta1 = acos(v1 . x) in [0, pi]. */
        double theta1{0.0};
        /** \brief theta2 = acos(v2 . x) in [0, pi]. */
        double theta2{0.0};
        /** \brief Closure residual |X(x) - S x| in metres at the solution. */
        double residual{0.0};
        /** \brief Iterations the solver took. */
        int iterations{0};

        /** \brief True when status is CSCStatus::Ok. */
        bool ok() const { return status == CSCStatus::Ok; }
        /** \brief Total length a1 + S + a2 (infinity unless ok()). */
        double length() const;
        /** \brief Radius of the first arc. */
        double r1() const { return arc1.radius; }
        /** \brief Radius of the second arc. */
        double r2() const { return arc2.radius; }
        /** \brief First tangent point P1 (end of the first arc). */
        Eigen::Vector3d tangentPoint1() const { return arc1.at(arc1.length()).position; }
        /** \brief Second tangent point P2 (start of the second arc). */
        Eigen::Vector3d tangentPoint2() const { return arc2.at(0.0).position; }
        /** \brief Arc lengths where the pieces meet: {0, a1, a1 + S, L}. */
        std::array<double, 4> pieceBoundaries() const;
        /** \brief Index of the piece (0: first arc, 1: straight, 2: second arc) holding arc length s. */
        int pieceAt(double s) const;
        /** \brief Position and unit tangent at arc length \e s, clamped to [0, length()]. */
        PathPoint sample(double s) const;
        /** \brief \e n evenly spaced points from s = 0 to s = L inclusive (n >= 2; n == 1 gives
            the start). \throws std::invalid_argument for \e n above PathBounds::maxSamples. */
        std::vector<PathPoint> samples(std::size_t n) const;
        /** \brief sample(s[i]) for every i, the same points, with the pieces' boundaries and the
            straight segment's start computed once for all (what a check of many points needs). */
        std::vector<PathPoint> samplesAt(const std::vector<double> &s) const;
    };

    /** \brief \e path magnified \e k times about the point \e about: every position p (the
        configurations', the arcs' centres) becomes about + k (p - about), and the radii, the
        straight segment and the residual grow k times; directions, planes and angles stay. A
        path of radii r(psi) becomes the path of radii k r(psi) in the same planes. */
    CSCPath magnified(const CSCPath &path, const Eigen::Vector3d &about, double k);
}  // namespace csc3d

#endif
