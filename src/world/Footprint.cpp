// A footprint covered by circles: its strips across the principal axis, each in its smallest
// enclosing circle (docs/autopilot.md section 3).
#include "csc3d/world/Footprint.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace csc3d
{
    namespace
    {
        /** The circle's radius is grown by this, relative, so that rounding leaves no point out. */
        constexpr double kCircleSlack = 1e-12;

        double cross(const Eigen::Vector2d &a, const Eigen::Vector2d &b) { return a.x() * b.y() - a.y() * b.x(); }

        bool contains(const CoverCircle &c, const Eigen::Vector2d &p)
        {
            return (p - c.centre).norm() <= c.radius * (1.0 + kCircleSlack) + kCircleSlack;
        }

        CoverCircle through(const Eigen::Vector2d &a, const Eigen::Vector2d &b)
        {
            return {0.5 * (a + b), 0.5 * (a - b).norm()};
        }

        /** The circle through three points; the circle of the farthest pair when they are
            collinear. */
        CoverCircle through(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &c)
        {
            const Eigen::Vector2d ab = b - a, ac = c - a;
            const double d = 2.0 * cross(ab, ac);
            if (!(std::abs(d) > 1e-14 * std::max(1.0, ab.squaredNorm() + ac.squaredNorm())))
            {
                CoverCircle best = through(a, b);
                for (const CoverCircle &k : {through(a, c), through(b, c)})
                    if (k.radius > best.radius)
                        best = k;
                return best;
            }
            const Eigen::Vector2d u(ac.y() * ab.squaredNorm() - ab.y() * ac.squaredNorm(),
                                    ab.x() * ac.squaredNorm() - ac.x() * ab.squaredNorm());
            const Eigen::Vector2d centre = a + u / d;
            return {centre, std::max({(a - centre).norm(), (b - centre).norm(), (c - centre).norm()})};
        }

        /** Whether segments pq and rs meet (closed segments). */
        bool segmentsMeet(const Eigen::Vector2d &p, const Eigen::Vector2d &q, const Eigen::Vector2d &r,
                          const Eigen::Vector2d &s)
        {
            auto orient = [](const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &c) {
                const double v = cross(b - a, c - a);
                return (v > 0.0) - (v < 0.0);
            };
            auto onSegment = [](const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &c) {
                return std::min(a.x(), b.x()) <= c.x() && c.x() <= std::max(a.x(), b.x()) &&
                       std::min(a.y(), b.y()) <= c.y() && c.y() <= std::max(a.y(), b.y());
            };
            const int o1 = orient(p, q, r), o2 = orient(p, q, s), o3 = orient(r, s, p), o4 = orient(r, s, q);
            if (o1 != o2 && o3 != o4)
                return true;
            return (o1 == 0 && onSegment(p, q, r)) || (o2 == 0 && onSegment(p, q, s)) ||
                   (o3 == 0 && onSegment(r, s, p)) || (o4 == 0 && onSegment(r, s, q));
        }
    }  // namespace

    const char *ringProblemName(RingProblem problem)
    {
        switch (problem)
        {
            case RingProblem::None:
                return "none";
            case RingProblem::TooFewPoints:
                return "too few points";
            case RingProblem::TooManyPoints:
                return "too many points";
            case RingProblem::NotFinite:
                return "not finite";
            case RingProblem::NotClosed:
                return "not closed";
            case RingProblem::SelfIntersecting:
                return "self-intersecting";
            case RingProblem::ZeroArea:
                return "zero area";
        }
        return "none";
    }

    RingProblem checkRing(const std::vector<Eigen::Vector2d> &ring)
    {
        if (ring.size() < 4)
            return RingProblem::TooFewPoints;
        if (ring.size() > FootprintLimits::maxRingPoints)
            return RingProblem::TooManyPoints;
        for (const Eigen::Vector2d &p : ring)
            if (!p.allFinite())
                return RingProblem::NotFinite;
        if (ring.front() != ring.back())
            return RingProblem::NotClosed;
        const std::size_t n = ring.size() - 1;  // edges i: ring[i] -> ring[i + 1]
        double area = 0.0;
        for (std::size_t i = 0; i < n; ++i)
            area += cross(ring[i], ring[i + 1]);
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = i + 1; j < n; ++j)
            {
                const bool neighbours = j == i + 1 || (i == 0 && j == n - 1);
                if (neighbours)
                {
                    // neighbours share one end; they must not fold back onto each other
                    const Eigen::Vector2d &shared = j == i + 1 ? ring[j] : ring[i];
                    const Eigen::Vector2d a = (j == i + 1 ? ring[i] : ring[i + 1]) - shared;
                    const Eigen::Vector2d b = (j == i + 1 ? ring[j + 1] : ring[j]) - shared;
                    if (cross(a, b) == 0.0 && a.dot(b) > 0.0)
                        return RingProblem::SelfIntersecting;
                    continue;
                }
                if (segmentsMeet(ring[i], ring[i + 1], ring[j], ring[j + 1]))
                    return RingProblem::SelfIntersecting;
            }
        if (!(std::abs(area) > 0.0))
            return RingProblem::ZeroArea;
        return RingProblem::None;
    }

    CoverCircle enclosingCircle(std::vector<Eigen::Vector2d> points)
    {
        std::minstd_rand shuffle(1);  // a fixed order, at the cost of one word of state
        std::shuffle(points.begin(), points.end(), shuffle);
        CoverCircle c{points.front(), 0.0};
        for (std::size_t i = 1; i < points.size(); ++i)
        {
            if (contains(c, points[i]))
                continue;
            c = {points[i], 0.0};
            for (std::size_t j = 0; j < i; ++j)
            {
                if (contains(c, points[j]))
                    continue;
                c = through(points[i], points[j]);
                for (std::size_t k = 0; k < j; ++k)
                    if (!contains(c, points[k]))
                        c = through(points[i], points[j], points[k]);
            }
        }
        // grown so that every point is inside, whatever the rounding
        double r = c.radius;
        for (const Eigen::Vector2d &p : points)
            r = std::max(r, (p - c.centre).norm());
        c.radius = r * (1.0 + kCircleSlack) + kCircleSlack;
        return c;
    }

    std::vector<CoverCircle> coverFootprint(const std::vector<Eigen::Vector2d> &ring, double tolerance)
    {
        std::vector<Eigen::Vector2d> v(ring.begin(), ring.end() - 1);
        // the principal axis of the vertices' spread
        Eigen::Vector2d mean = Eigen::Vector2d::Zero();
        for (const Eigen::Vector2d &p : v)
            mean += p;
        mean /= static_cast<double>(v.size());
        Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
        for (const Eigen::Vector2d &p : v)
            cov += (p - mean) * (p - mean).transpose();
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
        const Eigen::Vector2d u = eig.eigenvectors().col(1).normalized(), w(-u.y(), u.x());
        double lo = std::numeric_limits<double>::infinity(), hi = -lo, wlo = lo, whi = -lo;
        for (const Eigen::Vector2d &p : v)
        {
            lo = std::min(lo, (p - mean).dot(u));
            hi = std::max(hi, (p - mean).dot(u));
            wlo = std::min(wlo, (p - mean).dot(w));
            whi = std::max(whi, (p - mean).dot(w));
        }
        const double width = whi - wlo, length = hi - lo;
        const double strip = std::isinf(tolerance) ? length : 2.0 * std::sqrt(tolerance * tolerance + tolerance * width);
        const std::size_t strips = static_cast<std::size_t>(std::min<double>(
            static_cast<double>(FootprintLimits::maxCircles), std::max(1.0, std::ceil(length / strip))));
        if (strips == 1)
            return {enclosingCircle(v)};
        std::vector<CoverCircle> out;
        const double step = length / static_cast<double>(strips);
        for (std::size_t k = 0; k < strips; ++k)
        {
            const double a = lo + step * static_cast<double>(k), b = k + 1 == strips ? hi : a + step;
            std::vector<Eigen::Vector2d> points;
            for (std::size_t i = 0; i + 1 < ring.size(); ++i)
            {
                const Eigen::Vector2d &p = ring[i], &q = ring[i + 1];
                const double sp = (p - mean).dot(u), sq = (q - mean).dot(u);
                if (sp >= a && sp <= b)
                    points.push_back(p);
                for (double line : {a, b})  // where the edge crosses the strip's lines
                    if ((sp - line) * (sq - line) < 0.0)
                        points.push_back(p + (q - p) * ((line - sp) / (sq - sp)));
            }
            if (!points.empty())
                out.push_back(enclosingCircle(points));
        }
        return out;
    }
}  // namespace csc3d
