// The bounds of the core's inputs (csc3d/core/Bounds.h): samples along a path, and the range of
// pairs the solvers serve. Each bound is refused with std::invalid_argument before any work or
// allocation, naming the argument and the bound; values within it are served.
#include "csc3d/core/Bounds.h"
#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/DubinsAirplaneSolver.h"
#include "csc3d/core/Format.h"
#include "csc3d/core/Flyability.h"
#include "csc3d/core/PathFamily.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

using namespace csc3d;

namespace
{
    /** The message of the std::invalid_argument \e call throws, or "" when it throws none. */
    std::string refusal(const std::function<void()> &call)
    {
        try
        {
            call();
        }
        catch (const std::invalid_argument &e)
        {
            return e.what();
        }
        return "";
    }

    bool contains(const std::string &s, const std::string &part) { return s.find(part) != std::string::npos; }

    const Vehicle kVehicle;
    const RadiusModel kModel = RadiusModel::planeDependent(kVehicle);
}  // namespace

TEST(Bounds, SampleCountsAboveTheBoundAreRefusedBeforeAllocating)
{
    const CSCSolver s(kModel);
    const CSCPath csc = s.solve(Configuration({0, 0, 100}, {1, 0, 0}), Configuration({600, 300, 250}, {0, 1, 0})).shortest();
    const DubinsAirplanePath da =
        solveDubinsAirplane(kVehicle, Configuration({0, 0, 100}, {1, 0, 0}), Configuration({600, 300, 150}, {0, 1, 0}));
    ASSERT_TRUE(csc.ok());
    ASSERT_TRUE(da.ok());
    EXPECT_EQ(csc.samples(PathBounds::maxSamples).size(), PathBounds::maxSamples);
    // the largest count would not fit in memory: only a check before the allocation refuses it
    // with std::invalid_argument (and not std::length_error or std::bad_alloc)
    for (std::size_t n : {PathBounds::maxSamples + 1, std::numeric_limits<std::size_t>::max()})
    {
        const std::string why = refusal([&] { csc.samples(n); });
        EXPECT_TRUE(contains(why, "samples: n = " + std::to_string(n))) << why;
        EXPECT_TRUE(contains(why, "PathBounds::maxSamples = 1000000")) << why;
        EXPECT_FALSE(refusal([&] { da.samples(n); }).empty());
    }
}

TEST(Bounds, SpacingsAreCheckedAgainstTheLength)
{
    const DubinsAirplanePath da =
        solveDubinsAirplane(kVehicle, Configuration({0, 0, 100}, {1, 0, 0}), Configuration({600, 300, 150}, {0, 1, 0}));
    ASSERT_TRUE(da.ok());
    const double L = da.length();
    // at the bound: served, with L / spacing points and the end
    const double least = L / static_cast<double>(PathBounds::maxSamples);
    EXPECT_LE(da.samplesAtSpacing(least * (1.0 + 1e-12)).size(), PathBounds::maxSamples + 2);
    for (double spacing : {least * 0.99, 1e-12, 0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()})
    {
        const std::string why = refusal([&] { da.samplesAtSpacing(spacing); });
        EXPECT_TRUE(contains(why, "samplesAtSpacing: spacing = ")) << spacing << ": " << why;
        EXPECT_TRUE(contains(why, "PathBounds::maxSamples") || contains(why, "finite and positive")) << why;
    }
    EXPECT_NO_THROW(checkSpacing(1.0, static_cast<double>(PathBounds::maxSamples), "x"));
    EXPECT_THROW(checkSpacing(1.0, std::nextafter(static_cast<double>(PathBounds::maxSamples), 2e6), "x"),
                 std::invalid_argument);
    EXPECT_THROW(checkSpacing(1.0, std::numeric_limits<double>::infinity(), "x"), std::invalid_argument);
    // the flyability check reports a spacing that would take too many points as bad input
    FlyabilityOptions o;
    o.spacing = L / static_cast<double>(PathBounds::maxCheckedSamples) / 2.0;
    const FlyabilityReport r = checkFlyability(
        kVehicle, [&da](double s) { return da.sample(s); }, L, o);
    EXPECT_EQ(r.violation, FlyabilityViolation::BadInput);
}

TEST(Bounds, EverySolverRefusesAPairBeyondItsRange)
{
    const CSCSolver s(kModel);
    const Configuration a({0, 0, 100}, {1, 0, 0});
    // within range, at its edge: every family closes on the goal
    const Configuration edge(Eigen::Vector3d(0.6, 0.8, 0.0) * PathBounds::maxSeparation + a.position, {0, 1, 0});
    const CSCPath csc = s.solveShortest(a, edge);
    ASSERT_TRUE(csc.ok());
    EXPECT_LT((csc.sample(std::nextafter(csc.length(), 0.0)).position - edge.position).norm(), 1e-6);
    const DubinsAirplanePath da = solveDubinsAirplane(kVehicle, a, edge);
    ASSERT_TRUE(da.ok());
    EXPECT_LT((da.sample(std::nextafter(da.length(), 0.0)).position - edge.position).norm(), 1e-6);
    EXPECT_TRUE(pathExistenceAssured(kModel, a, edge));

    const Configuration beyond(Eigen::Vector3d(0.6, 0.8, 0.0) * PathBounds::maxSeparation * 1.0001 + a.position,
                               {0, 1, 0});
    const Configuration far({1e300, 0, 100}, {0, 1, 0});
    const Configuration farAway({2e8, 2e8, 100}, {0, 1, 0}), farNeighbour({2e8, 2e8 + 600, 100}, {1, 0, 0});
    EXPECT_FALSE(pathExistenceAssured(kModel, a, beyond));
    EXPECT_FALSE(pathExistenceAssured(kModel, a, far));
    for (const auto &[from, to, part] :
         {std::make_tuple(a, beyond, std::string("PathBounds::maxSeparation = 500000 m")),
          std::make_tuple(a, far, std::string("PathBounds::maxCoordinate = 1e+08 m")),
          std::make_tuple(farAway, farNeighbour, std::string("the start position has a coordinate of 2e+08 m"))})
    {
        const std::vector<std::pair<const char *, std::function<void()>>> calls{
            {"CSCSolver::solve", [&] { s.solve(from, to); }},
            {"CSCSolver::solve", [&] { s.solve(from, to, CSCVariant::ShortShort); }},
            {"CSCSolver::solveShortest", [&] { s.solveShortest(from, to); }},
            {"solveDubinsAirplane", [&] { solveDubinsAirplane(kVehicle, from, to); }},
            {"", [&] { solveFlyable(kVehicle, kModel, from, to, PathFamily::ShortestFlyable); }},
            {"ScaledPairSolver", [&] { ScaledPairSolver(s, from, to); }}};
        for (const auto &[name, call] : calls)
        {
            const std::string why = refusal(call);
            EXPECT_TRUE(contains(why, name)) << why;
            EXPECT_TRUE(contains(why, part)) << why;
        }
    }
    // values that are not finite are not refused but reported, as before
    Configuration bad = a;
    bad.position.x() = std::nan("");
    EXPECT_EQ(s.solveShortest(bad, edge).status, CSCStatus::Degenerate);
    EXPECT_EQ(solveDubinsAirplane(kVehicle, bad, edge).status, DubinsAirplaneStatus::InvalidInput);
}

TEST(Bounds, ExistenceIsAssuredBeyondFourLargestRadii)
{
    const Configuration a({0, 0, 100}, {1, 0, 0});
    const double r = kModel.maxRadius();
    EXPECT_FALSE(pathExistenceAssured(kModel, a, Configuration({3.9 * r, 0, 100}, {0, 1, 0})));
    EXPECT_TRUE(pathExistenceAssured(kModel, a, Configuration({4.1 * r, 0, 100}, {0, 1, 0})));
}

// The number formats every text uses (csc3d/core/Format.h).
TEST(Format, NumbersReadTheSameEverywhere)
{
    EXPECT_EQ(fixedText(700.17984, 1), "700.2");
    EXPECT_EQ(fixedText(-0.5, 0), "-0");
    EXPECT_EQ(fixedText(std::nan(""), 3), "-");
    EXPECT_EQ(fixedText(-std::numeric_limits<double>::infinity(), 3), "-");
    EXPECT_EQ(fixedText(-1.7976931348623157e308, 40).size(), 1u + 309u + 1u + 40u) << "the largest number fits";
    EXPECT_EQ(significantText(0.00123456789, 4), "0.001235");
    EXPECT_EQ(significantText(1e-9), "1e-09");
    EXPECT_EQ(significantText(std::nan("")), "nan");
    for (double v : {0.1, 1.0 / 3.0, 4215.918273645, 1e300, -5e-324})
        EXPECT_EQ(std::strtod(exactText(v).c_str(), nullptr), v) << exactText(v);
    EXPECT_EQ(exactText(-std::numeric_limits<double>::infinity()), "-inf");
}
