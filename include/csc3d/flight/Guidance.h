#ifndef CSC3D_FLIGHT_GUIDANCE_H
#define CSC3D_FLIGHT_GUIDANCE_H

/** \file
    \brief The path to follow (a chain of arcs and straight segments, such as the CSC pieces of
    a planned mission) and the path-following guidance law that turns the aircraft's state into
    a load factor and a bank angle (docs/fly.md section 2). Part of csc3d::flight. */

#include "csc3d/core/CSCPath.h"
#include "csc3d/flight/PointMass.h"

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace csc3d
{
    /** \brief A point of a ReferencePath: position, unit tangent and curvature vector. */
    struct PathSample
    {
        /** \brief Position. */
        Eigen::Vector3d position{Eigen::Vector3d::Zero()};
        /** \brief Unit tangent. */
        Eigen::Vector3d tangent{Eigen::Vector3d::UnitX()};
        /** \brief Curvature vector d tangent / d s: towards the centre, of length 1 / radius, on
            an arc; zero on a straight segment. */
        Eigen::Vector3d curvature{Eigen::Vector3d::Zero()};
    };

    /** \brief One piece of a ReferencePath as a span of arc length: where it starts, how long
        it is, its curvature (1 / radius, 0 for a straight segment) and its segment tag. */
    struct PathSpan
    {
        /** \brief Arc length where the piece starts. */
        double start{0.0};
        /** \brief Arc length of the piece. */
        double length{0.0};
        /** \brief Curvature, 1/m. */
        double curvature{0.0};
        /** \brief The segment tag. */
        std::size_t segment{0};
    };

    /** \brief A path to follow: circular arcs and straight segments end to end, each tagged with
        the index of the mission segment it belongs to. Arc length s runs from 0 to length(). */
    class ReferencePath
    {
    public:
        /** \brief An empty path. */
        ReferencePath() = default;
        /** \brief The pieces of \e path (first arc, straight segment, second arc; pieces of
            length 0 are left out), tagged \e segment, moved by \e offset (an air path moved
            into the air frame of the flight's start).
            \throws std::invalid_argument unless path.ok(). */
        void append(const CSCPath &path, std::size_t segment = 0,
                    const Eigen::Vector3d &offset = Eigen::Vector3d::Zero());
        /** \brief A circular arc, tagged \e segment (an arc of length 0 is left out). */
        void appendArc(const CircularArc &arc, std::size_t segment = 0);
        /** \brief The straight segment from \e from along the unit \e direction for \e length
            metres, tagged \e segment (a length of 0 is left out). */
        void appendLine(const Eigen::Vector3d &from, const Eigen::Vector3d &direction, double length,
                        std::size_t segment = 0);

        /** \brief Total arc length. */
        double length() const { return length_; }
        /** \brief True when the path has no piece. */
        bool empty() const { return pieces_.empty(); }
        /** \brief The point at arc length \e s, clamped to [0, length()]. Requires !empty(). */
        PathSample at(double s) const;
        /** \brief The mean of the curvature vector over arc lengths [a, b] (clamped to the
            path), exactly: the change of the unit tangent over b - a; the curvature at \e a
            when the interval is empty. */
        Eigen::Vector3d meanCurvature(double a, double b) const;
        /** \brief The pieces, in order, as spans of arc length. */
        std::vector<PathSpan> spans() const;
        /** \brief The segment tag of the piece holding arc length \e s (clamped). Requires
            !empty(). */
        std::size_t segmentAt(double s) const;
        /** \brief The arc length in [lo, hi] (clamped to [0, length()]) of the point of the path
            nearest to \e p: exact on each piece (an arc's by the angle of p projected into its
            plane, a segment's by projection). Requires !empty(). */
        double nearest(const Eigen::Vector3d &p, double lo, double hi) const;

    private:
        struct Piece
        {
            bool arc{false};
            CircularArc circle;
            Eigen::Vector3d from{Eigen::Vector3d::Zero()};
            Eigen::Vector3d direction{Eigen::Vector3d::UnitX()};
            double s0{0.0};
            double length{0.0};
            std::size_t segment{0};
        };
        std::size_t pieceIndex(double s) const;
        PathSample pieceAt(const Piece &piece, double local) const;
        double pieceNearest(const Piece &piece, const Eigen::Vector3d &p, double lo, double hi) const;

        std::vector<Piece> pieces_;
        double length_{0.0};
    };

    /** \brief Settings of the guidance law (docs/fly.md section 2). */
    struct GuidanceOptions
    {
        /** \brief The distance L1 to the reference point of the nonlinear guidance feedback,
            metres: the aircraft aims at the point L1 from it on the tangent line at the nearest
            point of the path. Linearised, the feedback is a PD law on the cross-track error with
            natural frequency sqrt(2) V / L1 and damping 1 / sqrt(2) (Park, Deyst and How, 2004). */
        double lookahead{25.0};
        /** \brief Time constant of the approach to the flight-path-angle limit, seconds. */
        double pitchTimeConstant{1.0};
        /** \brief When true (the default), the feed-forward is the path's mean curvature over
            the arc length flown in anticipationTime(), centred on the nearest point: a smoothed
            path that a roll-rate-limited bank can follow, which leaves the path before a jump of
            curvature and is back on it, with its heading, after (docs/fly.md section 2). */
        bool anticipateRoll{true};

        /** \brief Checks the options.
            \throws std::invalid_argument naming the value unless both are finite and > 0. */
        void validate() const;
    };

    /** \brief What the guidance law asks for at one instant. */
    struct GuidanceCommand
    {
        /** \brief The control within the limits (what is flown). */
        FlightControl control;
        /** \brief The load factor the law asked for before saturation (may exceed the limit). */
        double demandedLoadFactor{1.0};
        /** \brief The bank angle the law asked for before saturation, radians. */
        double demandedBank{0.0};
        /** \brief True when the load factor or the bank was clamped to its limit, or the bank
            to the roll-rate limit. */
        bool saturated{false};
        /** \brief True when the bank was held to the roll-rate limit. */
        bool rollLimited{false};
        /** \brief The commanded acceleration normal to the air velocity, m/s^2. */
        Eigen::Vector3d acceleration{Eigen::Vector3d::Zero()};
    };

    /** \brief The path-following law (docs/fly.md section 2): a feed-forward of the path's
        curvature at the nearest point, V^2 kappa, plus the nonlinear guidance feedback of
        Park, Deyst and How (2004) in 3D, 2 V^2 / L1^2 times the part normal to the ground
        velocity of the vector to a reference point L1 away on the tangent line at the nearest
        point; V is the ground speed. The acceleration is then made normal to the air velocity
        (the wind triangle), its climb component limited so that |gamma| stays within the
        limit, and turned into the lift it needs, a + g (up normal to the air velocity):
        n = |lift| / g and phi its angle from e_gamma (a downward lift gives n < 0). n and phi
        are then clamped to their limits. */
    class PathFollower
    {
    public:
        /** \brief The law for \e model with \e options.
            \throws std::invalid_argument when the options are not valid. */
        PathFollower(const PointMassModel &model, const GuidanceOptions &options = {});

        /** \brief The model. */
        const PointMassModel &model() const { return model_; }
        /** \brief The options. */
        const GuidanceOptions &options() const { return options_; }
        /** \brief The time the bank takes at the roll-rate limit to reverse a level turn at the
            load-factor limit (from a turn one way to a turn the other, the largest change of
            bank between two arcs), 2 acos(1 / maxLoadFactor) / maxRollRate, seconds: 0 with no
            roll-rate limit or without GuidanceOptions::anticipateRoll. */
        double anticipationTime() const;

        /** \brief The command at \e state in the wind \e wind, \e nearest being the point of
            the path nearest to the aircraft. */
        GuidanceCommand command(const FlightState &state, const Eigen::Vector3d &wind,
                                const PathSample &nearest) const;

        /** \brief The command within the roll-rate limit too: the bank moves from \e bank (the
            bank flown over the last step) by at most maxRollRate \e dt towards the bank asked
            for, and the load factor is the part of the lift asked for along the lift direction
            of that bank (the acceleration nearest to the one asked for), then clamped. */
        GuidanceCommand command(const FlightState &state, const Eigen::Vector3d &wind, const PathSample &nearest,
                                double bank, double dt) const;

    private:
        PointMassModel model_;
        GuidanceOptions options_;
    };
}  // namespace csc3d

#endif
