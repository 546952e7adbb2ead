#include "csc3d/core/DubinsAirplanePath.h"

#include "Trigonometry.h"
#include "csc3d/core/ArcGeometry.h"
#include "csc3d/core/Bounds.h"
#include "csc3d/core/Units.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace csc3d
{
    const char *dubinsWordName(DubinsWord w)
    {
        switch (w)
        {
            case DubinsWord::LSL:
                return "LSL";
            case DubinsWord::RSR:
                return "RSR";
            case DubinsWord::LSR:
                return "LSR";
            case DubinsWord::RSL:
                return "RSL";
            case DubinsWord::RLR:
                return "RLR";
            case DubinsWord::LRL:
                return "LRL";
        }
        return "unknown";
    }

    const char *altitudeCaseName(DubinsAltitudeCase c)
    {
        switch (c)
        {
            case DubinsAltitudeCase::Low:
                return "low";
            case DubinsAltitudeCase::Medium:
                return "medium";
            case DubinsAltitudeCase::High:
                return "high";
        }
        return "unknown";
    }

    const char *dubinsPieceKindName(DubinsPieceKind k)
    {
        switch (k)
        {
            case DubinsPieceKind::Transition:
                return "transition";
            case DubinsPieceKind::Helix:
                return "helix";
            case DubinsPieceKind::Straight:
                return "straight";
        }
        return "unknown";
    }

    const char *dubinsStatusName(DubinsAirplaneStatus s)
    {
        switch (s)
        {
            case DubinsAirplaneStatus::Unsolved:
                return "unsolved";
            case DubinsAirplaneStatus::Solved:
                return "solved";
            case DubinsAirplaneStatus::NoPathWithinPitch:
                return "no path within the pitch bound";
            case DubinsAirplaneStatus::EndPitchBeyondBound:
                return "end pitch beyond the bound";
            case DubinsAirplaneStatus::InvalidInput:
                return "invalid input";
        }
        return "unknown";
    }

    namespace
    {
        /** The unit direction of heading \e heading (its sine and cosine \e h) at pitch \e p. */
        Eigen::Vector3d directionOf(const SinCos &h, const SinCos &p) { return {p.cos * h.cos, p.cos * h.sin, p.sin}; }

        Eigen::Vector3d directionOf(double heading, double pitch)
        {
            return directionOf(sinCosOf(heading), sinCosOf(pitch));
        }
    }  // namespace

    PathPoint DubinsAirplanePiece::at(double s) const
    {
        s = std::isnan(s) ? 0.0 : std::min(std::max(s, 0.0), length);
        switch (kind)
        {
            case DubinsPieceKind::Transition:
            {
                // gamma(s) = gamma0 + sense s / r; the position integrates (cos gamma h, sin gamma).
                const SinCos h = sinCosOf(heading), p0 = sinCosOf(startPitch);
                const double g = startPitch + sense * s / radius;
                const SinCos p = sinCosOf(g);
                const double horizontal = sense * radius * (p.sin - p0.sin);
                const double vertical = sense * radius * (p0.cos - p.cos);
                return {start + horizontal * Eigen::Vector3d(h.cos, h.sin, 0.0) + vertical * Eigen::Vector3d::UnitZ(),
                        directionOf(h, p)};
            }
            case DubinsPieceKind::Helix:
            {
                // Horizontal position c + sense R (sin chi, -cos chi), chi = chi0 + sense phi,
                // phi = s cos(gamma) / R; height grows by s sin(gamma).
                const SinCos p = sinCosOf(startPitch), h = sinCosOf(heading);
                const double chi = heading + sense * (s * p.cos / radius);
                const SinCos c = sinCosOf(chi);
                const double sr = sense * radius;
                const Eigen::Vector3d q(start.x() + sr * (c.sin - h.sin), start.y() - sr * (c.cos - h.cos),
                                        start.z() + s * p.sin);
                return {q, directionOf(c, p)};
            }
            case DubinsPieceKind::Straight:
            default:
            {
                const Eigen::Vector3d t = directionOf(heading, startPitch);
                return {start + s * t, t};
            }
        }
    }

    double DubinsAirplanePiece::curvature() const
    {
        switch (kind)
        {
            case DubinsPieceKind::Transition:
                return 1.0 / radius;
            case DubinsPieceKind::Helix:
            {
                const double c = std::cos(startPitch);
                return c * c / radius;
            }
            default:
                return 0.0;
        }
    }

    Helix DubinsAirplanePiece::helix() const
    {
        return makeHelix(start, Eigen::Vector3d(std::cos(heading), std::sin(heading), 0.0), sense > 0, radius, turn,
                         std::tan(startPitch));
    }

    CircularArc DubinsAirplanePiece::transitionArc() const
    {
        // In the vertical plane of the heading: the centre is on the side the flight-path angle
        // turns toward (above for a pull-up, sense +1).
        const Eigen::Vector3d up = directionOf(heading, startPitch + halfPi);
        CircularArc a;
        a.startTangent = directionOf(heading, startPitch);
        a.radial = -static_cast<double>(sense) * up;
        a.radius = radius;
        a.centre = start - radius * a.radial;
        a.angle = radius > 0.0 ? length / radius : 0.0;
        return a;
    }

    double DubinsAirplanePath::length() const
    {
        if (!ok())
            return std::numeric_limits<double>::infinity();
        double sum = 0.0;
        for (const DubinsAirplanePiece &p : pieces)
            sum += p.length;
        return sum;
    }

    std::string DubinsFlownWord::name() const
    {
        const std::string w = dubinsWordName(word);
        if (!intermediateTurn)
            return w;
        const std::string rest = dubinsWordName(restWord);
        return intermediateTurnAtEnd ? rest + w.back() : w.front() + rest;
    }

    std::vector<double> DubinsAirplanePath::pieceBoundaries() const
    {
        std::vector<double> b(1, 0.0);
        b.reserve(pieces.size() + 1);
        for (const DubinsAirplanePiece &p : pieces)
            b.push_back(b.back() + p.length);
        return b;
    }

    int DubinsAirplanePath::pieceAt(double s) const
    {
        if (pieces.empty())
            return -1;
        if (!(s > 0.0))  // also a NaN s, which samples to the start
            return 0;
        double end = 0.0;
        for (std::size_t i = 0; i < pieces.size(); ++i)
        {
            end += pieces[i].length;
            if (s < end)
                return static_cast<int>(i);
        }
        return static_cast<int>(pieces.size()) - 1;
    }

    PathPoint DubinsAirplanePath::sample(double s) const
    {
        if (pieces.empty() || !(s > 0.0))  // also a NaN s
            return {start.position, start.direction};
        double begin = 0.0;
        for (std::size_t i = 0; i + 1 < pieces.size(); ++i)
        {
            if (s < begin + pieces[i].length)
                return pieces[i].at(s - begin);
            begin += pieces[i].length;
        }
        // At the length or beyond: the end of the last piece. Pieces far shorter than the
        // length's rounding (a turn at a radius of 1e-19 m after a long straight) vanish from
        // the sum, and at(s - begin) would give their start instead of the goal's tangent.
        if (s >= begin + pieces.back().length)
            return pieces.back().end();
        return pieces.back().at(s - begin);
    }

    std::vector<PathPoint> DubinsAirplanePath::samples(std::size_t n) const
    {
        return evenlySpacedSamples([this](double s) { return sample(s); }, pieceBoundaries().back(), n);
    }

    std::vector<PathPoint> DubinsAirplanePath::samplesAtSpacing(double spacing) const
    {
        const double length = pieceBoundaries().back();
        checkSpacing(spacing, length, "samplesAtSpacing: spacing");
        return samplesAtArcLengths([this](double s) { return sample(s); },
                                   arcLengthsAtSpacing(length, spacing, PathBounds::maxSamples + 2));
    }

    double firstBoxExit(const DubinsAirplanePath &path, const Eigen::Vector3d &lo, const Eigen::Vector3d &hi)
    {
        const double inf = std::numeric_limits<double>::infinity();
        if (!path.ok())
            return inf;
        double begin = 0.0;
        for (const DubinsAirplanePiece &p : path.pieces)
        {
            double e = inf;
            switch (p.kind)
            {
                case DubinsPieceKind::Transition:
                    e = firstArcExit(p.transitionArc(), lo, hi);
                    break;
                case DubinsPieceKind::Helix:
                    e = firstBoxExit(p.helix(), lo, hi);
                    break;
                case DubinsPieceKind::Straight:
                    e = firstSegmentExit(p.start, p.at(0.0).tangent, p.length, lo, hi);
                    break;
            }
            if (e < inf)
                return begin + std::min(e, p.length);
            begin += p.length;
        }
        return inf;
    }

    std::pair<double, double> pitchRange(const DubinsAirplanePath &path)
    {
        double lo = 0.0, hi = 0.0;
        bool first = true;
        if (path.ok())
            for (const DubinsAirplanePiece &p : path.pieces)
                for (double g : {p.startPitch, p.endPitch})
                {
                    lo = first ? g : std::min(lo, g);
                    hi = first ? g : std::max(hi, g);
                    first = false;
                }
        return {lo, hi};
    }

    double maxAbsPitch(const DubinsAirplanePath &path)
    {
        double m = 0.0;
        if (path.ok())
            for (const DubinsAirplanePiece &p : path.pieces)
                m = std::max({m, std::fabs(p.startPitch), std::fabs(p.endPitch)});
        return m;
    }
}  // namespace csc3d
