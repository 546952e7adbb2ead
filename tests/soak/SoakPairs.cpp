// The pairs of the soak: the radius models and the configuration pairs of each kind.
#include "SoakPairs.h"

#include "RandomPairs.h"
#include "csc3d/core/Units.h"
#include "csc3d/core/Vehicle.h"

#include <cmath>
#include <sstream>

namespace csc3d_soak
{
    using csc3d::Configuration;
    using csc3d::RadiusModel;
    using csc3d::Vehicle;
    using Eigen::Vector3d;

    const char *const kPairKindNames[kPairKinds] = {
        "well separated (> 4 rmax)", "close (< 4 rmax)",        "very close (< 1 m)",   "coincident positions",
        "identical configurations",  "same direction",          "opposite directions",  "goal straight ahead",
        "goal straight behind",      "axis-aligned, on a grid", "along the separation", "directions a hair apart",
        "level flight",              "steep (|pitch| > 80 deg)", "far from the origin"};

    Vector3d PairSource::direction(double maxPitch)
    {
        return csc3d_test::randomDirection(rng_, maxPitch);
    }

    Vector3d PairSource::unit()
    {
        return direction(csc3d::halfPi);
    }

    ModelChoice PairSource::model()
    {
        const Vehicle paper;
        switch (pick(8))
        {
            case 0:
                return {RadiusModel::fixed(paper.rv()), "fixed rv"};
            case 1:
                return {RadiusModel::fixed(paper.rh()), "fixed rh"};
            case 2:
            {
                const double r1 = uniform(5.0, 200.0), r2 = uniform(5.0, 200.0);
                return {RadiusModel::given(r1, r2), "given " + std::to_string(r1) + ", " + std::to_string(r2)};
            }
            case 3:
            {
                const double k = uniform(1.0, 3.0);
                return {RadiusModel::planeDependent(paper, k), "plane-dependent, k = " + std::to_string(k)};
            }
            case 4:
            {
                const Vehicle v(uniform(8.0, 40.0), uniform(1.05, 3.0), 9.81);
                std::ostringstream s;
                s.precision(17);
                s << "plane-dependent, vehicle " << v.airspeed() << " m/s, load factor " << v.loadFactor();
                return {RadiusModel::planeDependent(v), s.str()};
            }
            default:
                return {RadiusModel::planeDependent(paper), "plane-dependent, paper's vehicle"};
        }
    }

    std::pair<Configuration, Configuration> PairSource::pair(PairKind kind, double rmax)
    {
        const double pitch60 = csc3d::pi / 3;
        switch (kind)
        {
            case WellSeparated:
                return csc3d_test::randomPair(rng_, 4.0 * rmax * (1.0 + 1e-9), 4.0 * rmax + 3000.0, pitch60);
            case Close:
                return csc3d_test::randomPair(rng_, 0.0, 4.0 * rmax, csc3d::halfPi);
            case VeryClose:
                return csc3d_test::randomPair(rng_, 0.0, std::pow(10.0, uniform(-9.0, 0.0)), csc3d::halfPi);
            case CoincidentPositions:
            {
                auto p = csc3d_test::randomPair(rng_, 0.0, 1.0, csc3d::halfPi);
                p.second.position = p.first.position;
                return p;
            }
            case Identical:
            {
                auto p = csc3d_test::randomPair(rng_, 0.0, 1.0, csc3d::halfPi);
                p.second = p.first;
                return p;
            }
            case SameDirection:
            {
                auto p = csc3d_test::randomPair(rng_, 0.0, 6.0 * rmax, csc3d::halfPi);
                p.second.direction = p.first.direction;
                return p;
            }
            case OppositeDirections:
            {
                auto p = csc3d_test::randomPair(rng_, 0.0, 6.0 * rmax, csc3d::halfPi);
                p.second.direction = -p.first.direction;
                return p;
            }
            case StraightAhead:
            case StraightBehind:
                return onTheStartLine(kind, rmax);
            case AxisAligned:
                return axisAligned();
            case AlongSeparation:
                return alongSeparation(rmax);
            case HairApart:
            {
                auto p = csc3d_test::randomPair(rng_, 0.0, 6.0 * rmax, csc3d::halfPi);
                const double eps = std::pow(10.0, uniform(-15.0, -3.0));
                p.second = Configuration(p.second.position, p.first.direction + eps * unit());
                return p;
            }
            case Level:
                return level(rmax);
            case Steep:
                return steep(rmax);
            case FarFromOrigin:
            default:
                return farFromOrigin(rmax);
        }
    }

    PairSource::Pair PairSource::onTheStartLine(PairKind kind, double rmax)
    {
        auto p = csc3d_test::randomPair(rng_, 0.0, 1.0, csc3d::halfPi);
        const double s = (kind == StraightAhead ? 1.0 : -1.0) * uniform(1e-3, 8.0 * rmax);
        p.second.position = p.first.position + s * p.first.direction;
        const int d = pick(3);  // same, opposite, or any direction at the goal
        p.second.direction = d == 0 ? p.first.direction : d == 1 ? Vector3d(-p.first.direction) : unit();
        return p;
    }

    PairSource::Pair PairSource::axisAligned()
    {
        static const Vector3d axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
        const double step = std::pow(10.0, pick(4));  // 1, 10, 100 or 1000 m grid
        // a Vector3d, not Eigen's expression of a temporary that ends with the lambda
        auto grid = [&]() -> Vector3d { return Vector3d(pick(11) - 5, pick(11) - 5, pick(11) - 5) * step; };
        return {Configuration(grid(), axes[pick(6)]), Configuration(grid(), axes[pick(6)])};
    }

    PairSource::Pair PairSource::alongSeparation(double rmax)
    {
        auto p = csc3d_test::randomPair(rng_, 1e-3, 8.0 * rmax, csc3d::halfPi);
        const Vector3d u = (p.second.position - p.first.position).normalized();
        const int d = pick(4);
        p.first.direction = d & 1 ? Vector3d(-u) : u;
        p.second.direction = d & 2 ? Vector3d(-u) : u;
        return p;
    }

    PairSource::Pair PairSource::level(double rmax)
    {
        const double z = uniform(0.0, 500.0);
        const double a = uniform(-csc3d::pi, csc3d::pi), b = uniform(-csc3d::pi, csc3d::pi),
                     c = uniform(-csc3d::pi, csc3d::pi);
        const double d = uniform(0.0, 8.0 * rmax);
        const Vector3d p0(uniform(-1000, 1000), uniform(-1000, 1000), z);
        return {Configuration(p0, Vector3d(std::cos(a), std::sin(a), 0.0)),
                Configuration(p0 + d * Vector3d(std::cos(c), std::sin(c), 0.0),
                              Vector3d(std::cos(b), std::sin(b), 0.0))};
    }

    PairSource::Pair PairSource::steep(double rmax)
    {
        auto p = csc3d_test::randomPair(rng_, 0.0, 8.0 * rmax, csc3d::halfPi);
        auto steep = [&] {
            const double g = (pick(2) ? 1.0 : -1.0) * csc3d::degToRad(uniform(80.0, 90.0));
            const double h = uniform(-csc3d::pi, csc3d::pi);
            return Vector3d(std::cos(g) * std::cos(h), std::cos(g) * std::sin(h), std::sin(g));
        };
        return {Configuration(p.first.position, steep()), Configuration(p.second.position, steep())};
    }

    PairSource::Pair PairSource::farFromOrigin(double rmax)
    {
        auto p = csc3d_test::randomPair(rng_, 0.0, 8.0 * rmax, csc3d::halfPi);
        const Vector3d offset = unit() * std::pow(10.0, uniform(5.0, 7.0));
        p.first.position += offset;
        p.second.position += offset;
        return p;
    }
}  // namespace csc3d_soak
