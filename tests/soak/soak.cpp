// The soak: a large number of random configuration pairs through the CSC solver and, when the
// OMPL plugin is built, through CSCStateSpace's distance() and interpolate(). Valid
// configurations only (NaN and infinities are the fuzzers' business, tests/fuzz), but all the
// awkward ones: close, very close, coincident and identical pairs, equal and opposite
// directions, goals straight ahead and straight behind, axis-aligned and vertical directions,
// directions along the separation, directions a hair apart, level flight, large coordinates.
//
// Every ok variant is re-verified from its public fields (tests/PathProperties.h: it closes on
// the goal, is tangent continuous, each arc lies in its plane with the radius the model
// prescribes for that plane, the length is the sum of its parts). A pair separated by more than
// 4 times the largest radius must have an ok variant (docs/method.md section 7). Each OMPL connection is
// verified in the same way, against the solver's variants, and at the interpolated states; every
// 1000 pairs, NearestNeighborsCSC (nearest, nearestK, nearestR) against a brute force over the
// last 256 states of the pitch-limited space; every 20,000 pairs from the 2,000th, BoundedRRTstar
// between two random states of a 2 km box, whose tree with its lower bounds must be the one it
// builds solving every pair in full, each edge a valid motion of its recorded length. Every
// fourth pair also at two turn-radius scales
// through ScaledPairSolver, against a new solve of the pair scaled, and checked as a path of the
// scaled radii.
//
//   csc3d_soak [--pairs N] [--seed S] [--no-ompl] [--examples K] [--tolerate NAME[,NAME]]
//
// Prints the counts (pairs, ok variants, refused variants by reason, pairs with no ok variant
// by kind of pair, failures by kind, with the first K failures in full) and exits 1 when there
// is any failure. --tolerate counts the failures of a named known bug (arc-plane-noise: see
// tests/fuzz/regressions/README.md) apart, as known, instead of as failures.
#include "PathProperties.h"
#include "RandomPairs.h"
#ifdef CSC3D_SOAK_WITH_OMPL
#include "BoundedPlannerRun.h"
#endif

#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/PathFamily.h"

#ifdef CSC3D_SOAK_WITH_OMPL
#include "csc3d/core/Units.h"
#include "csc3d/ompl/CSCMotionValidator.h"
#include "csc3d/ompl/CSCStateSpace.h"
#include "csc3d/ompl/NearestNeighborsCSC.h"

#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>
#endif

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace
{
    using csc3d::CSCPath;
    using csc3d::PathFamily;
    using csc3d::CSCSolution;
    using csc3d::CSCSolver;
    using csc3d::Configuration;
    using csc3d::RadiusModel;
    using csc3d::Vehicle;
    using Eigen::Vector3d;


    // ------------------------------------------------------------------ options

    struct Options
    {
        std::uint64_t pairs{1000000};
        std::uint64_t seed{20180};
        bool ompl{true};
        int examples{10};
        std::string tolerate;
    };

    [[noreturn]] void usage(const char *why)
    {
        std::fprintf(stderr,
                     "csc3d_soak: %s\nusage: csc3d_soak [--pairs N] [--seed S] [--no-ompl] [--examples K] "
                     "[--tolerate NAME[,NAME]]\n",
                     why);
        std::exit(2);
    }

    std::uint64_t parseCount(const char *text, const char *what)
    {
        char *end = nullptr;
        errno = 0;
        const unsigned long long v = std::strtoull(text, &end, 10);
        if (!*text || *end || errno != 0 || text[0] == '-')
            usage((std::string(what) + " must be a non-negative integer").c_str());
        return v;
    }

    Options parseOptions(int argc, char **argv)
    {
        Options o;
        for (int i = 1; i < argc; ++i)
        {
            const std::string a = argv[i];
            auto value = [&]() -> const char * {
                if (i + 1 >= argc)
                    usage((a + " needs a value").c_str());
                return argv[++i];
            };
            if (a == "--pairs")
                o.pairs = parseCount(value(), "--pairs");
            else if (a == "--seed")
                o.seed = parseCount(value(), "--seed");
            else if (a == "--no-ompl")
                o.ompl = false;
            else if (a == "--examples")
                o.examples = static_cast<int>(std::min<std::uint64_t>(parseCount(value(), "--examples"), 1000));
            else if (a == "--tolerate")
                o.tolerate = value();
            else if (a == "--help" || a == "-h")
                usage("help");
            else
                usage(("unknown argument " + a).c_str());
        }
        return o;
    }

    // ------------------------------------------------------------------ the pairs

    /** The kinds of pair the soak draws, in turn. */
    enum PairKind
    {
        WellSeparated,
        Close,
        VeryClose,
        CoincidentPositions,
        Identical,
        SameDirection,
        OppositeDirections,
        StraightAhead,
        StraightBehind,
        AxisAligned,
        AlongSeparation,
        HairApart,
        Level,
        Steep,
        FarFromOrigin,
        kPairKinds
    };

    const char *const kPairKindNames[kPairKinds] = {
        "well separated (> 4 rmax)", "close (< 4 rmax)",        "very close (< 1 m)",   "coincident positions",
        "identical configurations",  "same direction",          "opposite directions",  "goal straight ahead",
        "goal straight behind",      "axis-aligned, on a grid", "along the separation", "directions a hair apart",
        "level flight",              "steep (|pitch| > 80 deg)", "far from the origin"};

    /** A radius model of the soak and its description. */
    struct ModelChoice
    {
        RadiusModel model;
        std::string name;
    };

    class PairSource
    {
    public:
        explicit PairSource(std::uint64_t seed) : rng_(seed) {}

        double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
        int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
        Vector3d direction(double maxPitch) { return csc3d_test::randomDirection(rng_, maxPitch); }
        Vector3d unit() { return direction(csc3d::halfPi); }

        /** One of the models, with a vehicle drawn at random for some. */
        ModelChoice model()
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

        /** A pair of kind \e kind for a model whose largest radius is \e rmax. */
        std::pair<Configuration, Configuration> pair(PairKind kind, double rmax)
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
                {
                    auto p = csc3d_test::randomPair(rng_, 0.0, 1.0, csc3d::halfPi);
                    const double s = (kind == StraightAhead ? 1.0 : -1.0) * uniform(1e-3, 8.0 * rmax);
                    p.second.position = p.first.position + s * p.first.direction;
                    const int d = pick(3);  // same, opposite, or any direction at the goal
                    p.second.direction = d == 0 ? p.first.direction : d == 1 ? Vector3d(-p.first.direction) : unit();
                    return p;
                }
                case AxisAligned:
                {
                    static const Vector3d axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
                    const double step = std::pow(10.0, pick(4));  // 1, 10, 100 or 1000 m grid
                    // a Vector3d, not Eigen's expression of a temporary that ends with the lambda
                    auto grid = [&]() -> Vector3d { return Vector3d(pick(11) - 5, pick(11) - 5, pick(11) - 5) * step; };
                    return {Configuration(grid(), axes[pick(6)]), Configuration(grid(), axes[pick(6)])};
                }
                case AlongSeparation:
                {
                    auto p = csc3d_test::randomPair(rng_, 1e-3, 8.0 * rmax, csc3d::halfPi);
                    const Vector3d u = (p.second.position - p.first.position).normalized();
                    const int d = pick(4);
                    p.first.direction = d & 1 ? Vector3d(-u) : u;
                    p.second.direction = d & 2 ? Vector3d(-u) : u;
                    return p;
                }
                case HairApart:
                {
                    auto p = csc3d_test::randomPair(rng_, 0.0, 6.0 * rmax, csc3d::halfPi);
                    const double eps = std::pow(10.0, uniform(-15.0, -3.0));
                    p.second = Configuration(p.second.position, p.first.direction + eps * unit());
                    return p;
                }
                case Level:
                {
                    const double z = uniform(0.0, 500.0);
                    const double a = uniform(-csc3d::pi, csc3d::pi), b = uniform(-csc3d::pi, csc3d::pi), c = uniform(-csc3d::pi, csc3d::pi);
                    const double d = uniform(0.0, 8.0 * rmax);
                    const Vector3d p0(uniform(-1000, 1000), uniform(-1000, 1000), z);
                    return {Configuration(p0, Vector3d(std::cos(a), std::sin(a), 0.0)),
                            Configuration(p0 + d * Vector3d(std::cos(c), std::sin(c), 0.0),
                                          Vector3d(std::cos(b), std::sin(b), 0.0))};
                }
                case Steep:
                {
                    auto p = csc3d_test::randomPair(rng_, 0.0, 8.0 * rmax, csc3d::halfPi);
                    auto steep = [&] {
                        const double g = (pick(2) ? 1.0 : -1.0) * csc3d::degToRad(uniform(80.0, 90.0));
                        const double h = uniform(-csc3d::pi, csc3d::pi);
                        return Vector3d(std::cos(g) * std::cos(h), std::cos(g) * std::sin(h), std::sin(g));
                    };
                    return {Configuration(p.first.position, steep()), Configuration(p.second.position, steep())};
                }
                case FarFromOrigin:
                default:
                {
                    auto p = csc3d_test::randomPair(rng_, 0.0, 8.0 * rmax, csc3d::halfPi);
                    const Vector3d offset = unit() * std::pow(10.0, uniform(5.0, 7.0));
                    p.first.position += offset;
                    p.second.position += offset;
                    return p;
                }
            }
        }

    private:
        std::mt19937_64 rng_;
    };

    // ------------------------------------------------------------------ bookkeeping

    std::string vec(const Vector3d &v)
    {
        std::ostringstream s;
        s.precision(17);
        s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
        return s.str();
    }

    struct Report
    {
        std::uint64_t pairs{0}, variants{0}, okVariants{0}, pairsWithPath{0};
        std::map<std::string, std::uint64_t> refusedVariants;  // by status
        std::array<std::uint64_t, kPairKinds> pairsByKind{}, pairsWithoutPath{};
        std::map<std::string, std::uint64_t> failures, known;  // by kind
        std::uint64_t omplPairs{0}, omplPath{0}, omplIdentical{0}, omplNoPath{0}, omplInterpolations{0};
        std::uint64_t omplBounded{0}, boundedSolves{0}, scaledSolves{0}, nnQueries{0}, plannerRuns{0};
        int examplesShown{0}, examplesWanted{10};
        std::string tolerate;
        PairKind currentKind{WellSeparated};  // the kind of the pair being soaked

        bool tolerated(const std::string &issue) const
        {
            return ("," + tolerate + ",").find("," + issue + ",") != std::string::npos;
        }

        /** Records a failure of kind \e kind; the first few are printed in full. */
        void fail(const std::string &kind, const std::string &detail, const std::string &issue = "")
        {
            const bool isKnown = !issue.empty() && tolerated(issue);
            (isKnown ? known : failures)[kind + " [" + kPairKindNames[currentKind] + "]"]++;
            if (!isKnown && examplesShown < examplesWanted)
            {
                ++examplesShown;
                std::printf("FAILURE %s\n%s\n", kind.c_str(), detail.c_str());
                std::fflush(stdout);
            }
        }

        std::uint64_t failureCount() const
        {
            std::uint64_t n = 0;
            for (const auto &f : failures)
                n += f.second;
            return n;
        }
    };

    std::string describePair(std::uint64_t index, PairKind kind, const Configuration &a, const Configuration &b,
                             const std::string &model)
    {
        std::ostringstream s;
        s << "  pair " << index << " (" << kPairKindNames[kind] << "), model " << model << "\n  start " << vec(a.position)
          << " direction " << vec(a.direction) << "\n  goal  " << vec(b.position) << " direction " << vec(b.direction);
        return s.str();
    }

    /** Whether the reasons checkPath() gives are all of the known bug arc-plane-noise: where x is
        within rounding of +-v (sin theta tiny) the arc's radial vector and its radius come from
        rounding noise, so the arc's radius is not its plane's, its normal is not unit, its
        points leave the circle and the sampled length differs. */
    bool onlyArcPlaneNoise(const CSCPath &p, const std::string &why)
    {
        const bool noisy[2] = {std::sin(p.theta1) < 1e-6, std::sin(p.theta2) < 1e-6};
        std::istringstream in(why);
        std::string item;
        bool any = false;
        while (std::getline(in, item, ';'))
        {
            if (item.find_first_not_of(' ') == std::string::npos)
                continue;
            any = true;
            const bool arc1 = item.find("arc 1:") != std::string::npos || item.find("arc 1 (") != std::string::npos;
            const bool arc2 = item.find("arc 2:") != std::string::npos || item.find("arc 2 (") != std::string::npos;
            const bool sampled = item.find("sampled length") != std::string::npos;
            if (!((arc1 && noisy[0]) || (arc2 && noisy[1]) || (sampled && (noisy[0] || noisy[1]))))
                return false;
        }
        return any;
    }

    /** \e p moved by -\e offset (every position field; the rest is free of the position). */
    CSCPath relocated(CSCPath p, const Vector3d &offset)
    {
        p.start.position -= offset;
        p.goal.position -= offset;
        p.arc1.centre -= offset;
        p.arc2.centre -= offset;
        return p;
    }

    /** The checks of an ok solver variant, as a list of reasons ("" when it passes). Far from
        the origin a position carries a rounding error of its own (1.9e-9 m at 1e7 m, in the
        goal, the arc centres, the tangent points), which the absolute tolerances of checkPath()
        (1e-9 m) do not allow for: there the geometry is checked on the path moved next to the
        origin, the continuity at the tangent points with a tolerance of a few rounding errors
        of the coordinates, and the closure of the path itself relative to their size. */
    std::string checkVariant(const CSCPath &p, const RadiusModel &model)
    {
        const double coord = std::max(p.start.position.cwiseAbs().maxCoeff(), p.goal.position.cwiseAbs().maxCoeff());
        if (coord <= 1e4)
            return csc3d_test::checkPath(p, model, 1e-6, 64);
        const std::string all = csc3d_test::checkPath(relocated(p, p.start.position), model, 1e-6, 64);
        const double L = p.length();
        const auto b = p.pieceBoundaries();
        std::string why;
        std::istringstream in(all);
        std::string item;
        while (std::getline(in, item, ';'))
        {
            if (item.find_first_not_of(' ') == std::string::npos)
                continue;
            const std::size_t at = item.find("position jumps at tangent point ");
            if (at != std::string::npos)
            {
                const int j = item[at + 32] - '0';
                const double eps = 1e-6;
                const csc3d::PathPoint l = p.sample(b[j] - eps), r = p.sample(b[j] + eps);
                if ((l.position - r.position).norm() <= 2 * eps + 8 * std::numeric_limits<double>::epsilon() * coord)
                    continue;  // within the rounding of the coordinates
            }
            why += item.substr(item.find_first_not_of(' ')) + "; ";
        }
        const csc3d::PathPoint e = p.sample(L);
        const double scale = std::max({1.0, (p.goal.position - p.start.position).norm(), coord});
        if ((e.position - p.goal.position).norm() > 1e-6 * scale)
            why += "ends " + std::to_string((e.position - p.goal.position).norm()) + " m from the goal; ";
        return why;
    }

    /** How the known bug arc-plane-noise shows on \e p: the longest arc whose x is within
        rounding of +-v is a full loop (a long arc, x = v), a half turn (x = -v) or of length
        about 0 (a short arc, x = v). */
    std::string arcPlaneNoiseShape(const CSCPath &p)
    {
        double longest = 0.0;
        if (std::sin(p.theta1) < 1e-6)
            longest = std::max(longest, p.arc1.angle);
        if (std::sin(p.theta2) < 1e-6)
            longest = std::max(longest, p.arc2.angle);
        if (longest > 4.0)
            return " (on a full loop)";
        if (longest > 1.0)
            return " (on a half turn)";
        return " (on arcs of length ~0)";
    }

    // ------------------------------------------------------------------ the OMPL part

#ifdef CSC3D_SOAK_WITH_OMPL
    namespace ob = ::ompl::base;
    using csc3d::ompl::CSCConnection;
    using csc3d::ompl::CSCStateSpace;

    /** What an ok path must be, for a connection path (which may also be a single arc, with no
        straight segment): no NaN, closes on the goal, starts at the start, radii of its planes. */
    std::string verifyConnectionPath(const CSCPath &p, const RadiusModel &model, const Configuration &a,
                                     const Configuration &b)
    {
        std::ostringstream why;
        if (!csc3d_test::noNaN(p))
            return "a field is NaN";
        if (!p.ok())
            return "the path is not ok";
        const double L = p.length();
        const double scale = std::max({1.0, (b.position - a.position).norm(), a.position.cwiseAbs().maxCoeff(),
                                       b.position.cwiseAbs().maxCoeff()});
        if (!std::isfinite(L) || L < 0.0)
            why << "length " << L << "; ";
        const csc3d::PathPoint s = p.sample(0.0), e = p.sample(L);
        if ((s.position - a.position).norm() > 1e-6 * scale || (s.tangent - a.direction).norm() > 1e-6)
            why << "does not start at the start state; ";
        if ((e.position - b.position).norm() > 1e-6 * scale)
            why << "ends " << (e.position - b.position).norm() << " m from the goal state; ";
        if ((e.tangent - b.direction).norm() > 1e-6)
            why << "ends with direction error " << (e.tangent - b.direction).norm() << "; ";
        const csc3d::CircularArc *arcs[2] = {&p.arc1, &p.arc2};
        for (int i = 0; i < 2; ++i)
        {
            if (arcs[i]->angle == 0.0)
                continue;  // an absent arc (a single-arc connection)
            const double expected = csc3d_test::expectedRadius(model, i, arcs[i]->normal());
            if (std::abs(arcs[i]->radius - expected) > 1e-7 * expected)
                why << "arc " << i + 1 << " (turning " << arcs[i]->angle << " rad): radius " << arcs[i]->radius
                    << " but its plane needs " << expected << "; ";
        }
        return why.str();
    }

    class OmplSoak
    {
    public:
        OmplSoak()
        {
            ::ompl::msg::setLogLevel(::ompl::msg::LOG_WARN);
            const Vehicle paper;
            // the paper's space (pitch-limited paths, |pitch| <= 60 degrees) and the conventional
            // fixed-radius one without the pitch limit
            spaces_[0] = std::make_shared<CSCStateSpace>(RadiusModel::planeDependent(paper));
            spaces_[1] = std::make_shared<CSCStateSpace>(RadiusModel::fixed(paper.rv()));
            spaces_[1]->setMaxPitch(csc3d::halfPi);
            spaces_[1]->setPitchLimitedPaths(false);
            for (auto &s : spaces_)
            {
                s->setBounds(Vector3d::Constant(-2e7), Vector3d::Constant(2e7));
                s->setup();
            }
        }

        void run(std::uint64_t index, PairKind kind, const Configuration &a, const Configuration &b, Report &report)
        {
            CSCStateSpace &space = *spaces_[index % 2];
            const std::string spaceName = index % 2 ? "fixed rv, no pitch limit" : "plane-dependent, pitch <= 60 deg";
            ob::ScopedState<CSCStateSpace> sa(spaces_[index % 2]), sb(spaces_[index % 2]), out(spaces_[index % 2]),
                alias(spaces_[index % 2]);
            sa->setConfiguration(a);
            sb->setConfiguration(b);
            const Configuration ca = sa->configuration(), cb = sb->configuration();
            const std::string where = describePair(index, kind, ca, cb, "OMPL space: " + spaceName);
            ++report.omplPairs;

            // the bounded distance first (before the pair is in the space's cache), with a bound
            // from the lower bound the nearest neighbours prune with
            const double lower = space.distanceLowerBound(sa.get(), sb.get());
            const double bound = (index % 3 == 0 ? 1.0 : (index % 3 == 1 ? 1.2 : 2.0)) * lower + 1.0;
            const double within = space.distanceWithin(sa.get(), sb.get(), bound);
            ++report.omplBounded;

            const CSCConnection c = space.connect(sa.get(), sb.get());
            const double d = space.distance(sa.get(), sb.get());
            if (lower > d)
                report.fail("ompl: distanceLowerBound above the distance", where);
            if (d < bound ? within != d : within < bound)
                report.fail("ompl: distanceWithin disagrees with distance",
                            where + "\n  distance " + std::to_string(d) + ", bound " + std::to_string(bound) +
                                ", distanceWithin " + std::to_string(within));
            if (!std::isfinite(d) || d < 0.0)
            {
                report.fail("ompl: distance not finite and >= 0", where + "\n  distance " + std::to_string(d));
                return;
            }
            // the solver's own variants, for what the space must find
            const CSCSolver &solver = space.solver();
            const CSCSolution sol = solver.solve(ca, cb);
            const double limit = std::sin(space.getMaxPitch()) + 1e-9;
            double bestFeasible = std::numeric_limits<double>::infinity();
            for (const CSCPath &p : sol.variants)
                if (p.ok() && (!space.getPitchLimitedPaths() || CSCStateSpace::maxAbsSinPitch(p) <= limit - 2e-9))
                    bestFeasible = std::min(bestFeasible, p.length());
            const double scale = std::max({1.0, (cb.position - ca.position).norm(), ca.position.cwiseAbs().maxCoeff()});

            switch (c.kind)
            {
                case CSCConnection::Kind::Identical:
                    ++report.omplIdentical;
                    if (d != 0.0)
                        report.fail("ompl: identical states at a distance", where + "\n  distance " + std::to_string(d));
                    break;
                case CSCConnection::Kind::Path:
                {
                    ++report.omplPath;
                    // the space of the soak joins pairs by CSC paths (PathFamily::CSC)
                    if (c.path.family != PathFamily::CSC)
                    {
                        report.fail("ompl: a connection of the CSC space is not a CSC path", where);
                        break;
                    }
                    const CSCPath &path = c.path.csc;
                    const std::string why = verifyConnectionPath(path, space.radiusModel(), ca, cb);
                    if (!why.empty())
                    {
                        const bool noise = onlyArcPlaneNoise(path, why);
                        report.fail(std::string("ompl: connection path fails its checks") +
                                        (noise ? arcPlaneNoiseShape(path) : ""),
                                    where + "\n  " + why, noise ? "arc-plane-noise" : "");
                    }
                    if (d != path.length())
                        report.fail("ompl: distance is not the path's length", where);
                    if (space.getPitchLimitedPaths() && CSCStateSpace::maxAbsSinPitch(path) > limit)
                        report.fail("ompl: path steeper than the pitch bound", where);
                    if (d > bestFeasible + 1e-9 * scale)
                        report.fail("ompl: distance longer than the solver's shortest feasible variant",
                                    where + "\n  distance " + std::to_string(d) + ", solver " +
                                        std::to_string(bestFeasible));
                    break;
                }
                case CSCConnection::Kind::NoPath:
                    ++report.omplNoPath;
                    if (d != space.noPathDistance())
                        report.fail("ompl: no path but distance is not noPathDistance()", where);
                    if (std::isfinite(bestFeasible))
                        report.fail("ompl: no path although the solver has a feasible variant",
                                    where + "\n  solver length " + std::to_string(bestFeasible));
                    break;
            }

            // interpolation: the ends exactly, the points of the path in between
            for (double t : {0.0, 0.3, 0.7, 1.0})
            {
                ++report.omplInterpolations;
                space.interpolate(sa.get(), sb.get(), t, out.get());
                const Configuration q = out->configuration();
                if (!q.position.allFinite() || !q.direction.allFinite())
                {
                    report.fail("ompl: interpolate gives a non-finite state", where + "\n  t " + std::to_string(t));
                    continue;
                }
                if (t == 0.0 && !space.equalStates(out.get(), sa.get()))
                    report.fail("ompl: interpolate(t = 0) is not the start state", where);
                if (t == 1.0 && !space.equalStates(out.get(), sb.get()))
                    report.fail("ompl: interpolate(t = 1) is not the goal state", where);
                if (t > 0.0 && t < 1.0)
                {
                    // no path: the goal state itself (CSCStateSpace.h); identical: the start
                    Configuration expect = c.kind == CSCConnection::Kind::NoPath ? cb : ca;
                    if (c.kind == CSCConnection::Kind::Path)
                    {
                        const csc3d::PathPoint pp = c.path.sample(t * c.path.length());
                        expect.position = pp.position;
                        expect.direction = pp.tangent;
                    }
                    if ((q.position - expect.position).norm() > 1e-6 * scale ||
                        (q.direction - expect.direction).norm() > 1e-6)
                        report.fail("ompl: interpolated state is not on the path",
                                    where + "\n  t " + std::to_string(t) + ": " + vec(q.position) + " expected " +
                                        vec(expect.position));
                    // the output may be the start state itself
                    space.copyState(alias.get(), sa.get());
                    space.interpolate(alias.get(), sb.get(), t, alias.get());
                    if (!space.equalStates(alias.get(), out.get()))
                        report.fail("ompl: interpolate into the start state differs", where);
                }
            }
        }

        ~OmplSoak()
        {
            for (ob::State *st : pool_)
                spaces_[0]->freeState(st);
        }

        /** Keeps the pair's states of the pitch-limited space (the last kPool), and every 1000
            pairs checks the exact nearest neighbours against a brute force over them. */
        void remember(std::uint64_t index, const Configuration &a, const Configuration &b, Report &report)
        {
            for (const Configuration *c : {&a, &b})
            {
                ob::State *st = pool_.size() < kPool ? spaces_[0]->allocState() : pool_[next_ % kPool];
                st->as<CSCStateSpace::StateType>()->setConfiguration(*c);
                if (pool_.size() < kPool)
                    pool_.push_back(st);
                ++next_;
            }
            if (index % 1000 == 999 && pool_.size() == kPool)
                checkNearestNeighbors(index, report);
            if (index % kPlannerEvery == 1999)  // also in the suite's short soak (soak.short)
                checkPlanner(index, report);
        }

    private:
        static constexpr std::size_t kPool = 256;
        static constexpr std::uint64_t kPlannerEvery = 20000;

        /** Every kPlannerEvery pairs from the 2,000th: BoundedRRTstar between two random states of a 2 km box
            builds, with its lower bounds, the tree it builds solving every pair in full, and every
            edge of it is a valid motion (a fresh space and validator) of the length recorded. */
        void checkPlanner(std::uint64_t index, Report &report)
        {
            ++report.plannerRuns;
            std::mt19937_64 rng(index);
            std::uniform_real_distribution<double> xy(0.0, 2000.0), z(50.0, 950.0), heading(-csc3d::pi, csc3d::pi);
            const Configuration start = Configuration::fromHeadingPitch({xy(rng), xy(rng), z(rng)}, heading(rng), 0.0);
            const Configuration goal = Configuration::fromHeadingPitch({xy(rng), xy(rng), z(rng)}, heading(rng), 0.0);
            const std::string where = "pair " + std::to_string(index) + ": BoundedRRTstar from " +
                                      vec(start.position) + " to " + vec(goal.position);
            const auto seed = static_cast<std::uint32_t>(index % 4000000000u + 1);
            const auto boxSpace = [] {
                auto space = std::make_shared<CSCStateSpace>(RadiusModel::planeDependent(Vehicle()));
                space->setBounds(Vector3d::Zero(), Vector3d(2000.0, 2000.0, 1000.0));
                return space;
            };
            const auto everywhere = [](const ob::State *) { return true; };
            std::vector<csc3d_test::TreeEdge> trees[2];
            for (const bool useBounds : {true, false})
            {
                csc3d_test::BoundedPlannerRun run(boxSpace(), everywhere, start, goal, seed, useBounds);
                run.runTo(80);
                trees[useBounds ? 0 : 1] = run.edges();
            }
            const std::vector<csc3d_test::TreeEdge> &bounded = trees[0];
            if (!csc3d_test::sameTree(bounded, trees[1]))
                report.fail("ompl: BoundedRRTstar's tree differs from its exhaustive search's", where);

            const auto space = boxSpace();
            auto si = std::make_shared<ob::SpaceInformation>(space);
            si->setStateValidityChecker([](const ob::State *) { return true; });
            si->setMotionValidator(std::make_shared<csc3d::ompl::CSCMotionValidator>(si));
            si->setup();
            ob::ScopedState<CSCStateSpace> a(space), b(space);
            for (const csc3d_test::TreeEdge &e : bounded)
            {
                space->copyFromReals(a.get(), e.from);
                space->copyFromReals(b.get(), e.to);
                const double d = space->distance(a.get(), b.get());
                if (!si->checkMotion(a.get(), b.get()) || !(std::abs(d - e.length) <= 1e-9 * std::max(1.0, d)))
                {
                    report.fail("ompl: a BoundedRRTstar tree edge is not a valid motion of its recorded length",
                                where + "\n  recorded " + std::to_string(e.length) + ", distance " +
                                    std::to_string(d));
                    break;
                }
            }
        }

        void checkNearestNeighbors(std::uint64_t index, Report &report)
        {
            const CSCStateSpace *sp = spaces_[0].get();
            const auto dist = [sp](ob::State *const &e, ob::State *const &q) { return sp->distance(e, q); };
            // the first 250 are the elements, the other 6 the queries (a query may equal an element)
            std::vector<ob::State *> elements(pool_.begin(), pool_.begin() + 250);
            csc3d::ompl::NearestNeighborsCSC<ob::State *> nn;
            nn.setDistanceFunction(dist);
            nn.add(elements);
            const std::string where = "pair " + std::to_string(index) + ": nearest neighbours over the last " +
                                      std::to_string(kPool) + " states";
            for (std::size_t qi = 250; qi < kPool; ++qi)
            {
                ob::State *q = pool_[qi];
                std::vector<double> brute;
                for (ob::State *e : elements)
                    brute.push_back(dist(e, q));
                std::sort(brute.begin(), brute.end());
                ++report.nnQueries;
                if (dist(nn.nearest(q), q) != brute[0])
                    report.fail("ompl: NearestNeighborsCSC::nearest is not the nearest", where);
                std::vector<ob::State *> found;
                nn.nearestK(q, 5, found);
                bool same = found.size() == 5;
                for (std::size_t k = 0; same && k < found.size(); ++k)
                    same = dist(found[k], q) == brute[k];
                if (!same)
                    report.fail("ompl: NearestNeighborsCSC::nearestK differs from a brute force", where);
                const double radius = brute[3];
                nn.nearestR(q, radius, found);
                const auto within = static_cast<std::size_t>(
                    std::count_if(brute.begin(), brute.end(), [radius](double d) { return d <= radius; }));
                bool inRadius = found.size() == within;
                for (ob::State *f : found)
                    inRadius = inRadius && dist(f, q) <= radius;
                if (!inRadius)
                    report.fail("ompl: NearestNeighborsCSC::nearestR differs from a brute force", where);
            }
        }

        std::array<std::shared_ptr<CSCStateSpace>, 2> spaces_;
        std::vector<ob::State *> pool_;
        std::size_t next_{0};
    };
#endif
}  // namespace

int main(int argc, char **argv)
{
    const Options opt = parseOptions(argc, argv);
    Report report;
    report.examplesWanted = opt.examples;
    report.tolerate = opt.tolerate;
    PairSource source(opt.seed);

#ifdef CSC3D_SOAK_WITH_OMPL
    std::unique_ptr<OmplSoak> ompl;
    if (opt.ompl)
        ompl = std::make_unique<OmplSoak>();
    const bool withOmpl = opt.ompl;
#else
    const bool withOmpl = false;
#endif
    std::printf("csc3d soak: %llu pairs, seed %llu, OMPL space %s\n", static_cast<unsigned long long>(opt.pairs),
                static_cast<unsigned long long>(opt.seed),
                withOmpl ? "on" : (opt.ompl ? "off (not built with the OMPL plugin)" : "off (--no-ompl)"));
    std::fflush(stdout);

    const auto t0 = std::chrono::steady_clock::now();
    for (std::uint64_t i = 0; i < opt.pairs; ++i)
    {
        const PairKind kind = static_cast<PairKind>(i % kPairKinds);
        const ModelChoice mc = source.model();
        const CSCSolver solver(mc.model);
        const auto pr = source.pair(kind, mc.model.maxRadius());
        const Configuration &a = pr.first, &b = pr.second;
        ++report.pairs;
        ++report.pairsByKind[kind];
        report.currentKind = kind;

        const CSCSolution sol = solver.solve(a, b);
        double best = std::numeric_limits<double>::infinity();
        for (const CSCPath &p : sol.variants)
        {
            ++report.variants;
            if (!csc3d_test::noNaN(p))
            {
                report.fail("a field is NaN", describePair(i, kind, a, b, mc.name) + "\n  " +
                                                  csc3d::variantName(p.variant) + ", " + csc3d::statusName(p.status));
                continue;
            }
            if (!p.ok())
            {
                report.refusedVariants[csc3d::statusName(p.status)]++;
                continue;
            }
            ++report.okVariants;
            best = std::min(best, p.length());
            const std::string why = checkVariant(p, mc.model);
            if (!why.empty())
            {
                const bool noise = onlyArcPlaneNoise(p, why);
                report.fail(std::string("ok variant fails its checks") + (noise ? arcPlaneNoiseShape(p) : ""),
                            describePair(i, kind, a, b, mc.name) + "\n  " + csc3d::variantName(p.variant) + ": " + why,
                            noise ? "arc-plane-noise" : "");
            }
        }
        // the lower bounds, and the bounded solve, against the four variants
        for (const CSCPath &p : sol.variants)
            if (p.ok() && solver.lengthLowerBound(a, b, p.variant) > p.length())
                report.fail("lower bound above a variant's length", describePair(i, kind, a, b, mc.name) + "\n  " +
                                                                         csc3d::variantName(p.variant));
        if (sol.ok())
        {
            const double bound = (i % 2 ? 1.01 : 0.99) * best;
            const CSCPath bounded = solver.solveShortest(a, b, CSCSolver::PathFilter(), bound);
            ++report.boundedSolves;
            if (best < bound && (!bounded.ok() || bounded.length() > best * (1.0 + 1e-9) + 1e-9))
                report.fail("bounded solve misses the shortest variant below its bound",
                            describePair(i, kind, a, b, mc.name));
            if (!(best < bound) && bounded.ok() && !(bounded.length() < bound))
                report.fail("bounded solve returns a path beyond its bound", describePair(i, kind, a, b, mc.name));
        }
        // every fourth pair at two turn-radius scales k in [1, 3]: ScaledPairSolver, whose screen
        // is kept from one k to the next, must give exactly what a new solve of the pair with
        // the goal at p0 + D / k gives, magnified k times, and a valid path of the radii k r
        if (i % 4 == 0)
        {
            const double k0 = source.uniform(1.0, 3.0), k1 = source.uniform(1.0, 3.0);
            csc3d::ScaledPairSolver scaled(solver, a, b);
            for (double k : {k0, k1})
            {
                Configuration near = b;
                near.position = a.position + (b.position - a.position) / k;
                const CSCPath fresh = csc3d::magnified(solver.solveShortest(a, near), a.position, k);
                const CSCPath p = scaled.solveShortest(k);
                ++report.scaledSolves;
                const std::string where = describePair(i, kind, a, b, mc.name) + "\n  k " + std::to_string(k);
                if (!csc3d_test::noNaN(p))
                    report.fail("scaled pair solve: a field is NaN", where);
                else if (p.ok() != fresh.ok() || (p.ok() && (p.length() != fresh.length() || p.variant != fresh.variant)))
                    report.fail("scaled pair solve differs from a new solve of the pair scaled", where);
                else if (p.ok())
                {
                    const std::string why = checkVariant(p, mc.model.scaled(k));
                    if (!why.empty())
                        report.fail("scaled pair solve's path fails its checks", where + ": " + why,
                                    onlyArcPlaneNoise(p, why) ? "arc-plane-noise" : "");
                }
            }
        }
        if (sol.ok())
        {
            ++report.pairsWithPath;
            if (sol.shortest().length() != best)
                report.fail("shortestIndex is not the shortest ok variant", describePair(i, kind, a, b, mc.name));
        }
        else
        {
            ++report.pairsWithoutPath[kind];
            const double sep = (b.position - a.position).norm();
            if (sep > 4.0 * mc.model.maxRadius() * (1.0 + 1e-9))
                report.fail("no ok variant beyond 4 rmax (docs/method.md section 7)",
                            describePair(i, kind, a, b, mc.name) + "\n  separation " + std::to_string(sep));
        }
#ifdef CSC3D_SOAK_WITH_OMPL
        if (ompl)
        {
            ompl->run(i, kind, a, b, report);
            ompl->remember(i, a, b, report);
        }
#endif
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    std::printf("\npairs: %llu in %.1f s (%.0f pairs/s)\n", static_cast<unsigned long long>(report.pairs), seconds,
                report.pairs / std::max(seconds, 1e-9));
    std::printf("variants solved: %llu; ok: %llu\n", static_cast<unsigned long long>(report.variants),
                static_cast<unsigned long long>(report.okVariants));
    std::printf("refused variants, by reason:\n");
    for (const auto &r : report.refusedVariants)
        std::printf("  %-28s %llu\n", r.first.c_str(), static_cast<unsigned long long>(r.second));
    std::printf("pairs with an ok variant: %llu; refused pairs (no ok variant), by kind of pair:\n",
                static_cast<unsigned long long>(report.pairsWithPath));
    for (int k = 0; k < kPairKinds; ++k)
        std::printf("  %-28s %llu of %llu\n", kPairKindNames[k], static_cast<unsigned long long>(report.pairsWithoutPath[k]),
                    static_cast<unsigned long long>(report.pairsByKind[k]));
    if (withOmpl)
        std::printf("OMPL space: %llu pairs (%llu paths, %llu identical, %llu with no path), %llu interpolations\n",
                    static_cast<unsigned long long>(report.omplPairs), static_cast<unsigned long long>(report.omplPath),
                    static_cast<unsigned long long>(report.omplIdentical),
                    static_cast<unsigned long long>(report.omplNoPath),
                    static_cast<unsigned long long>(report.omplInterpolations));
    if (withOmpl)
        std::printf("OMPL space: %llu bounded distances (distanceWithin) checked against distance\n",
                    static_cast<unsigned long long>(report.omplBounded));
    if (withOmpl)
        std::printf("OMPL space: %llu nearest-neighbour queries (nearest, 5 nearest, within a radius) checked "
                    "against a brute force\n",
                    static_cast<unsigned long long>(report.nnQueries));
    if (withOmpl)
        std::printf("OMPL space: BoundedRRTstar trees checked against the exhaustive search and edge by edge: %llu\n",
                    static_cast<unsigned long long>(report.plannerRuns));
    std::printf("bounded solves (solveShortest with a bound) checked: %llu\n",
                static_cast<unsigned long long>(report.boundedSolves));
    std::printf("scaled pair solves (ScaledPairSolver) checked: %llu\n",
                static_cast<unsigned long long>(report.scaledSolves));
    if (!report.known.empty())
    {
        std::printf("known bug (--tolerate %s), not counted as failures:\n", report.tolerate.c_str());
        for (const auto &f : report.known)
            std::printf("  %-90s %llu\n", f.first.c_str(), static_cast<unsigned long long>(f.second));
    }
    std::printf("failures: %llu\n", static_cast<unsigned long long>(report.failureCount()));
    for (const auto &f : report.failures)
        std::printf("  %-90s %llu\n", f.first.c_str(), static_cast<unsigned long long>(f.second));
    return report.failureCount() == 0 ? 0 : 1;
}
