#include "csc3d/core/CSCPath.h"

#include "csc3d/core/ArcGeometry.h"
#include "csc3d/core/Bounds.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace csc3d
{
    const char *variantName(CSCVariant v)
    {
        switch (v)
        {
            case CSCVariant::ShortShort:
                return "short-short";
            case CSCVariant::ShortLong:
                return "short-long";
            case CSCVariant::LongShort:
                return "long-short";
            case CSCVariant::LongLong:
                return "long-long";
        }
        return "unknown";
    }

    const char *arcSenseName(ArcSense s)
    {
        return s == ArcSense::Short ? "short" : "long";
    }

    const char *statusName(CSCStatus s)
    {
        switch (s)
        {
            case CSCStatus::Ok:
                return "ok";
            case CSCStatus::NotConverged:
                return "did not converge";
            case CSCStatus::StraightReversed:
                return "straight segment reversed";
            case CSCStatus::Degenerate:
                return "degenerate";
            case CSCStatus::Unsolved:
                return "unsolved";
            case CSCStatus::BeyondBound:
                return "beyond bound";
            case CSCStatus::Refused:
                return "refused";
        }
        return "unknown";
    }

    PathPoint CircularArc::at(double s) const
    {
        if (!(radius > 0.0))
            return {centre, startTangent};
        return arcPathPoint(*this, s / radius);
    }

    Eigen::Vector3d CircularArc::positionAt(double s) const
    {
        if (!(radius > 0.0))
            return centre;
        return arcPoint(*this, s / radius);
    }

    double CSCPath::length() const
    {
        if (!ok())
            return std::numeric_limits<double>::infinity();
        return arc1.length() + straight + arc2.length();
    }

    std::array<double, 4> CSCPath::pieceBoundaries() const
    {
        const double a1 = arc1.length();
        const double s = a1 + straight;
        return {0.0, a1, s, s + arc2.length()};
    }

    int CSCPath::pieceAt(double s) const
    {
        const auto b = pieceBoundaries();
        if (s < b[1])
            return 0;
        if (s < b[2])
            return 1;
        return 2;
    }

    namespace
    {
        /** CSCPath::sample(s) given the path's pieceBoundaries() \e b and, when known, the start
            of its straight segment (else computed here, for a point on the straight only). */
        PathPoint sampleOf(const CSCPath &path, const std::array<double, 4> &b, const Eigen::Vector3d *straightStart,
                           double s)
        {
            if (!(s > 0.0))  // also catches NaN
                return {path.start.position, path.start.direction};
            if (s >= b[3])
                return path.arc2.at(path.arc2.length());
            if (s < b[1])
                return path.arc1.at(s);
            if (s < b[2])
            {
                const Eigen::Vector3d p1 = straightStart != nullptr ? *straightStart : path.arc1.positionAt(b[1]);
                return {p1 + (s - b[1]) * path.direction, path.direction};
            }
            return path.arc2.at(s - b[2]);
        }
    }  // namespace

    PathPoint CSCPath::sample(double s) const { return sampleOf(*this, pieceBoundaries(), nullptr, s); }

    std::vector<PathPoint> CSCPath::samplesAt(const std::vector<double> &s) const
    {
        const std::array<double, 4> b = pieceBoundaries();
        const Eigen::Vector3d straightStart = arc1.positionAt(b[1]);
        std::vector<PathPoint> out;
        out.reserve(s.size());
        for (double si : s)
            out.push_back(sampleOf(*this, b, &straightStart, si));
        return out;
    }

    std::vector<PathPoint> evenlySpacedSamples(const std::function<PathPoint(double)> &sample, double length,
                                               std::size_t n)
    {
        checkSampleCount(static_cast<double>(n), "samples: n", std::to_string(n));
        std::vector<PathPoint> out;
        if (n == 0)
            return out;
        out.reserve(n);
        if (n == 1)
        {
            out.push_back(sample(0.0));
            return out;
        }
        for (std::size_t i = 0; i < n; ++i)
            out.push_back(sample(length * static_cast<double>(i) / static_cast<double>(n - 1)));
        return out;
    }

    std::vector<PathPoint> samplesAtArcLengths(const std::function<PathPoint(double)> &sample,
                                               const std::vector<double> &s)
    {
        std::vector<PathPoint> out;
        out.reserve(s.size());
        for (double si : s)
            out.push_back(sample(si));
        return out;
    }

    std::vector<double> arcLengthsAtSpacing(double length, double spacing, std::size_t maxPoints)
    {
        std::vector<double> s;
        if (!(spacing > 0.0) || !std::isfinite(spacing) || !(length >= 0.0) || !std::isfinite(length))
            return s;
        const double last = length - 1e-9 * std::max(1.0, length);  // points below this, then length
        const double steps = std::ceil(std::max(0.0, last) / spacing);
        if (!(steps + 2.0 <= static_cast<double>(maxPoints)))
            return s;
        s.reserve(static_cast<std::size_t>(steps) + 2);
        s.push_back(0.0);
        for (std::size_t i = 1; static_cast<double>(i) * spacing < last; ++i)
            s.push_back(static_cast<double>(i) * spacing);
        if (length > 0.0)
            s.push_back(length);
        return s;
    }

    CSCPath magnified(const CSCPath &path, const Eigen::Vector3d &about, double k)
    {
        CSCPath p = path;
        auto grow = [&](Eigen::Vector3d &v) { v = about + k * (v - about); };
        grow(p.start.position);
        grow(p.goal.position);
        for (CircularArc *a : {&p.arc1, &p.arc2})
        {
            grow(a->centre);
            a->radius *= k;
        }
        p.straight *= k;
        p.residual *= k;
        return p;
    }

    std::vector<PathPoint> CSCPath::samples(std::size_t n) const
    {
        return evenlySpacedSamples([this](double s) { return sample(s); }, pieceBoundaries()[3], n);
    }
}  // namespace csc3d
