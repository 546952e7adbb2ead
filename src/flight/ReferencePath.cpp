// The path to follow: arcs and straight segments end to end, with an exact nearest point.
#include "csc3d/core/ArcGeometry.h"
#include "csc3d/flight/Guidance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace csc3d
{
    void ReferencePath::append(const CSCPath &path, std::size_t segment, const Eigen::Vector3d &offset)
    {
        if (!path.ok())
            throw std::invalid_argument("ReferencePath::append: the path is not ok");
        CircularArc a1 = path.arc1, a2 = path.arc2;
        a1.centre += offset;
        a2.centre += offset;
        appendArc(a1, segment);
        appendLine(path.tangentPoint1() + offset, path.direction, path.straight, segment);
        appendArc(a2, segment);
    }

    void ReferencePath::appendArc(const CircularArc &arc, std::size_t segment)
    {
        if (!(arc.length() > 0.0))
            return;
        Piece p;
        p.arc = true;
        p.circle = arc;
        p.s0 = length_;
        p.length = arc.length();
        p.segment = segment;
        pieces_.push_back(p);
        length_ += p.length;
    }

    void ReferencePath::appendLine(const Eigen::Vector3d &from, const Eigen::Vector3d &direction, double length,
                                   std::size_t segment)
    {
        if (!(length > 0.0))
            return;
        Piece p;
        p.from = from;
        p.direction = direction.normalized();
        p.s0 = length_;
        p.length = length;
        p.segment = segment;
        pieces_.push_back(p);
        length_ += length;
    }

    std::size_t ReferencePath::pieceIndex(double s) const
    {
        // The last piece whose start is at or before s.
        const auto it = std::upper_bound(pieces_.begin(), pieces_.end(), s,
                                         [](double v, const Piece &p) { return v < p.s0; });
        return it == pieces_.begin() ? 0 : static_cast<std::size_t>(it - pieces_.begin()) - 1;
    }

    PathSample ReferencePath::pieceAt(const Piece &piece, double local) const
    {
        local = std::clamp(local, 0.0, piece.length);
        PathSample out;
        if (piece.arc)
        {
            const double angle = local / piece.circle.radius;
            out.position = arcPoint(piece.circle, angle);
            out.tangent = arcTangent(piece.circle, angle);
            out.curvature = (piece.circle.centre - out.position) / (piece.circle.radius * piece.circle.radius);
        }
        else
        {
            out.position = piece.from + local * piece.direction;
            out.tangent = piece.direction;
            out.curvature.setZero();
        }
        return out;
    }

    PathSample ReferencePath::at(double s) const
    {
        if (!(s > 0.0))
            s = 0.0;
        s = std::min(s, length_);
        const Piece &p = pieces_[pieceIndex(s)];
        return pieceAt(p, s - p.s0);
    }

    Eigen::Vector3d ReferencePath::meanCurvature(double a, double b) const
    {
        a = std::clamp(a, 0.0, length_);
        b = std::clamp(b, 0.0, length_);
        if (!(b - a > 1e-9 * std::max(1.0, length_)))
            return at(a).curvature;
        return (at(b).tangent - at(a).tangent) / (b - a);
    }

    std::vector<PathSpan> ReferencePath::spans() const
    {
        std::vector<PathSpan> out;
        out.reserve(pieces_.size());
        for (const Piece &p : pieces_)
            out.push_back({p.s0, p.length, p.arc ? 1.0 / p.circle.radius : 0.0, p.segment});
        return out;
    }

    std::size_t ReferencePath::segmentAt(double s) const
    {
        if (!(s > 0.0))
            s = 0.0;
        return pieces_[pieceIndex(std::min(s, length_))].segment;
    }

    double ReferencePath::pieceNearest(const Piece &piece, const Eigen::Vector3d &p, double lo, double hi) const
    {
        if (!piece.arc)
            return std::clamp((p - piece.from).dot(piece.direction), lo, hi);
        const CircularArc &c = piece.circle;
        const Eigen::Vector3d q = p - c.centre;
        const double phi = std::atan2(q.dot(c.startTangent), q.dot(c.radial));
        const double a0 = lo / c.radius, a1 = hi / c.radius;
        double best = lo, bestDistance = std::numeric_limits<double>::infinity();
        for (double candidate : {phi, phi + 2.0 * pi, phi - 2.0 * pi, phi + 4.0 * pi})
        {
            const double a = std::clamp(candidate, a0, a1);
            const double d = (arcPoint(c, a) - p).squaredNorm();
            if (d < bestDistance)
            {
                bestDistance = d;
                best = a * c.radius;
            }
        }
        return best;
    }

    double ReferencePath::nearest(const Eigen::Vector3d &p, double lo, double hi) const
    {
        lo = std::clamp(std::isfinite(lo) ? lo : 0.0, 0.0, length_);
        hi = std::clamp(std::isfinite(hi) ? hi : length_, lo, length_);
        double best = lo, bestDistance = std::numeric_limits<double>::infinity();
        for (std::size_t i = pieceIndex(lo); i < pieces_.size() && pieces_[i].s0 <= hi; ++i)
        {
            const Piece &piece = pieces_[i];
            const double local = pieceNearest(piece, p, std::max(lo - piece.s0, 0.0),
                                              std::min(hi - piece.s0, piece.length));
            const double d = (pieceAt(piece, local).position - p).squaredNorm();
            if (d < bestDistance)
            {
                bestDistance = d;
                best = piece.s0 + local;
            }
        }
        return best;
    }
}  // namespace csc3d
