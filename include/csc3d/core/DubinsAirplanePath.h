#ifndef CSC3D_CORE_DUBINS_AIRPLANE_PATH_H
#define CSC3D_CORE_DUBINS_AIRPLANE_PATH_H

/** \file
    \brief A Dubins-airplane path (docs/dubins-airplane.md): a horizontal Dubins path flown as
    helices and straight climbs at a flight-path angle gamma (the whole path, or its straight
    segment with the turns at the end pitches), with arcs in the vertical plane that make the
    flight-path angle continuous where it changes.
    A small value type: sampling is a pure function of it. Part of csc3d::core. */

#include "csc3d/core/CSCPath.h"
#include "csc3d/core/Configuration.h"
#include "csc3d/core/Helix.h"

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace csc3d
{
    /** \brief The words of a horizontal Dubins path (Owen, Beard and McLain 2014, after
        Dubins 1957): L a left (counter-clockwise seen from above) turn, R a right turn, S a
        straight segment. */
    enum class DubinsWord : int
    {
        /** \brief Left turn, straight, left turn. */
        LSL = 0,
        /** \brief Right turn, straight, right turn. */
        RSR = 1,
        /** \brief Left turn, straight, right turn (the inner tangent). */
        LSR = 2,
        /** \brief Right turn, straight, left turn (the inner tangent). */
        RSL = 3,
        /** \brief Right, left, right: three turns, the middle one of at least half a turn. */
        RLR = 4,
        /** \brief Left, right, left: three turns, the middle one of at least half a turn. */
        LRL = 5
    };

    /** \brief "LSL", "RSR", "LSR", "RSL", "RLR" or "LRL". */
    const char *dubinsWordName(DubinsWord w);

    /** \brief The altitude cases of Owen, Beard and McLain (2014), section III. */
    enum class DubinsAltitudeCase : int
    {
        /** \brief The climb fits the Dubins path at a flight-path angle within the bound:
            gamma is found so that the path closes (|gamma| <= gamma_max). */
        Low = 0,
        /** \brief The climb needs less than one extra turn at gamma_max: an intermediate turn
            of the opposite sense is inserted after part of the first turn. */
        Medium = 1,
        /** \brief The climb needs at least one extra turn at gamma_max: whole helix turns are
            added (to the first turn climbing, the last descending) and the horizontal radius
            is enlarged so that the length fits exactly. */
        High = 2
    };

    /** \brief "low", "medium" or "high". */
    const char *altitudeCaseName(DubinsAltitudeCase c);

    /** \brief Outcome of solveDubinsAirplane(). */
    enum class DubinsAirplaneStatus : int
    {
        /** \brief Not solved yet (a default-constructed path). */
        Unsolved = 0,
        /** \brief A path: it starts at the start configuration, ends at the goal one, and its
            flight-path angle stays within the bound. */
        Solved,
        /** \brief No path was found whose flight-path angle stays within the bound. */
        NoPathWithinPitch,
        /** \brief The start or goal direction is steeper than the bound. */
        EndPitchBeyondBound,
        /** \brief A non-finite position or direction, a zero direction, or a pitch bound
            outside (0, pi/2). */
        InvalidInput
    };

    /** \brief "unsolved", "solved", "no path within the pitch bound", "end pitch beyond the
        bound", "invalid input". */
    const char *dubinsStatusName(DubinsAirplaneStatus s);

    /** \brief The kinds of piece of a Dubins-airplane path. */
    enum class DubinsPieceKind : int
    {
        /** \brief An arc in the vertical plane of the heading that changes the flight-path
            angle from startPitch to endPitch at radius \e radius (a pull-up or a push-over). */
        Transition = 0,
        /** \brief A helix about a vertical axis: a turn of the horizontal Dubins path flown
            at the constant flight-path angle startPitch (= endPitch). */
        Helix = 1,
        /** \brief A straight climb (or descent, or level flight) at startPitch (= endPitch). */
        Straight = 2
    };

    /** \brief "transition", "helix" or "straight". */
    const char *dubinsPieceKindName(DubinsPieceKind k);

    /** \brief One piece of a Dubins-airplane path. Every point of it is a closed-form
        function of these fields (at()). */
    struct DubinsAirplanePiece
    {
        /** \brief What kind of piece this is. */
        DubinsPieceKind kind{DubinsPieceKind::Straight};
        /** \brief Position where the piece starts. */
        Eigen::Vector3d start{Eigen::Vector3d::Zero()};
        /** \brief Heading chi (radians, about ez from the x axis) at the start. */
        double heading{0.0};
        /** \brief Flight-path angle at the start (radians). */
        double startPitch{0.0};
        /** \brief Flight-path angle at the end (radians); equal to startPitch except for a
            transition. */
        double endPitch{0.0};
        /** \brief Radius of a transition arc, or horizontal radius R of a helix (metres);
            unused for a straight piece. */
        double radius{0.0};
        /** \brief Helix: +1 a left turn, -1 a right turn. Transition: +1 a pull-up (the
            flight-path angle grows), -1 a push-over. Unused for a straight piece. */
        int sense{1};
        /** \brief Helix: the horizontal angle turned, radians (more than 2 pi with whole helix
            turns). Unused otherwise. */
        double turn{0.0};
        /** \brief Arc length of the piece (metres). */
        double length{0.0};

        /** \brief Position and unit tangent after arc length \e s from the piece's start
            (clamped to [0, length]). */
        PathPoint at(double s) const;
        /** \brief at(length). */
        PathPoint end() const { return at(length); }
        /** \brief The curvature 1 / (radius of curvature): 1 / radius for a transition,
            cos^2(gamma) / R for a helix, 0 for a straight piece. */
        double curvature() const;
        /** \brief A helix piece as the core's Helix (makeHelix() with climb = tan(startPitch)),
            the form the world's exact check takes; meaningful only when kind ==
            DubinsPieceKind::Helix.
            \throws std::invalid_argument as makeHelix() for a piece no solved path has (a
            radius that is not positive, a negative turn, a non-finite field). */
        Helix helix() const;
        /** \brief A transition as the circular arc in the vertical plane of the heading that it
            is; meaningful only when kind == DubinsPieceKind::Transition. */
        CircularArc transitionArc() const;
    };

    /** \brief The word of a Dubins-airplane path as flown (DubinsAirplanePath::flownWord()): what
        names the path in a report, without the path. */
    struct DubinsFlownWord
    {
        /** \brief The word of the horizontal Dubins path (DubinsAirplanePath::word). */
        DubinsWord word{DubinsWord::LSL};
        /** \brief The word flown after the partial first turn, or before the partial last turn
            (DubinsAirplanePath::restWord). */
        DubinsWord restWord{DubinsWord::LSL};
        /** \brief Whether an intermediate turn is flown (DubinsAirplanePath::intermediateTurn). */
        bool intermediateTurn{false};
        /** \brief Whether it comes before the last turn (DubinsAirplanePath::intermediateTurnAtEnd). */
        bool intermediateTurnAtEnd{false};

        /** \brief dubinsWordName(word) without an intermediate turn; with one, the partial turn's
            letter before dubinsWordName(restWord) ("RLSR") or after it ("RSLR"). */
        std::string name() const;
    };

    /** \brief A Dubins-airplane path between two configurations (docs/dubins-airplane.md):
        start transition, the horizontal Dubins path at flight-path angle gamma (with helix
        turns or an intermediate turn in the medium and high cases), goal transition. A small
        value type: everything about the path is in it, and sampling is a pure function of it.
        Only a path whose status is DubinsAirplaneStatus::Solved is a path. */
    class DubinsAirplanePath
    {
    public:
        /** \brief Whether a path was found, and why not. */
        DubinsAirplaneStatus status{DubinsAirplaneStatus::Unsolved};
        /** \brief Start configuration, as given to the solver. */
        Configuration start;
        /** \brief Goal configuration, as given to the solver. */
        Configuration goal;
        /** \brief The word of the horizontal Dubins path. With an intermediate turn, its first
            (last) letter is the sense of the partial turn flown on the start (goal) circle, and
            restWord is flown after (before) it. */
        DubinsWord word{DubinsWord::LSL};
        /** \brief With an intermediate turn, the word flown after the partial first turn (before
            the partial last turn): in the paper's medium case the word with that turn reversed
            (RSR with the intermediate turn at the start flies R, then LSR: RLSR). Equal to word
            otherwise. */
        DubinsWord restWord{DubinsWord::LSL};
        /** \brief Which altitude case of the paper the path is. */
        DubinsAltitudeCase altitudeCase{DubinsAltitudeCase::Low};
        /** \brief The flight-path angle gamma of the helices and straight climbs (radians). */
        double gamma{0.0};
        /** \brief Horizontal radius R of the helices: the vehicle's rh, or larger in the high
            case. */
        double horizontalRadius{0.0};
        /** \brief Whole helix turns added (to the first turn when climbing, to the last when
            descending); 0 in the low and medium cases. */
        int helixTurns{0};
        /** \brief True when the helix turns are on the first turn, false on the last. */
        bool helixTurnsAtStart{true};
        /** \brief True when an intermediate turn is flown (the medium case, and the high case
            when an enlarged radius does not close): part psi of the start circle and then
            restWord, or restWord and then part psi of the goal circle (intermediateTurnAtEnd). */
        bool intermediateTurn{false};
        /** \brief True when the intermediate turn comes before the last turn, false after the
            first. */
        bool intermediateTurnAtEnd{false};
        /** \brief True when the turns are flown at the end pitches and the climb on the
            straight segment, between two transitions there (a low-case path of a CSC word; gamma
            is the straight's flight-path angle). False when the whole horizontal path is flown at
            gamma, with the transitions at the two ends. */
        bool climbOnStraight{false};
        /** \brief The pieces in flight order; pieces of zero length are left out. */
        std::vector<DubinsAirplanePiece> pieces;

        /** \brief True when status is DubinsAirplaneStatus::Solved. */
        bool ok() const { return status == DubinsAirplaneStatus::Solved; }
        /** \brief Sum of the pieces' lengths (infinity unless ok()). */
        double length() const;
        /** \brief The word as flown: word, restWord and where the intermediate turn is. */
        DubinsFlownWord flownWord() const { return {word, restWord, intermediateTurn, intermediateTurnAtEnd}; }
        /** \brief flownWord().name(): "LSR", or "RLSR" or "RSLR" with an intermediate turn. */
        std::string wordName() const { return flownWord().name(); }
        /** \brief Arc lengths where pieces meet: 0, the end of each piece (pieces.size() + 1
            values). */
        std::vector<double> pieceBoundaries() const;
        /** \brief Index of the piece holding arc length \e s (clamped, 0 for a NaN \e s as
            sample() gives the start; -1 when there are no pieces). */
        int pieceAt(double s) const;
        /** \brief Position and unit tangent at arc length \e s, clamped to [0, length()]; the
            start configuration for a path without pieces or a NaN \e s. */
        PathPoint sample(double s) const;
        /** \brief \e n evenly spaced points from s = 0 to s = L inclusive (n >= 2; n == 1
            gives the start, n == 0 nothing). \throws std::invalid_argument for \e n above
            PathBounds::maxSamples. */
        std::vector<PathPoint> samples(std::size_t n) const;
        /** \brief The points at s = 0, spacing, 2 spacing, ... and s = L last (so the last
            interval may be shorter: arcLengthsAtSpacing()).
            \throws std::invalid_argument, before allocating, for a spacing that is not positive
            and finite or for L / spacing above PathBounds::maxSamples (checkSpacing()). */
        std::vector<PathPoint> samplesAtSpacing(double spacing) const;
    };

    /** \brief The arc length of the first point of \e path outside the box [lo, hi]
        (strictly), or +infinity when the whole path is inside (or it is not ok()). Exact: the
        transitions are circular arcs (firstArcExit()), the helices firstBoxExit(Helix), the
        straight pieces linear. */
    double firstBoxExit(const DubinsAirplanePath &path, const Eigen::Vector3d &lo, const Eigen::Vector3d &hi);

    /** \brief The least and the largest flight-path angle over every point of \e path, radians
        (each piece's pitch is monotone between its end pitches): (0, 0) unless ok(). */
    std::pair<double, double> pitchRange(const DubinsAirplanePath &path);

    /** \brief The largest |flight-path angle| over every point of \e path, radians (each piece
        changes its pitch monotonically, so the largest of its end pitches); 0 unless ok(). */
    double maxAbsPitch(const DubinsAirplanePath &path);
}  // namespace csc3d

#endif
