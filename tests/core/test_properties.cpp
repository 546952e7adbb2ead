// Property tests over many random pairs: every ok variant must close on the goal, be tangent
// continuous, keep each arc in its plane with that plane's radius, and have the length of its
// parts. A second set checks, against the independent many-start search of ReferenceSolver.h,
// that the solver never misses a shorter root of a variant.
#include "TestSeed.h"
#include "PathProperties.h"
#include "RandomPairs.h"
#include "ReferenceSolver.h"
#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/Units.h"

#include <gtest/gtest.h>
#include <functional>
#include <map>

using namespace csc3d;

namespace
{
    const double kPitch60 = csc3d::degToRad(60.0);

    // Beyond 4 rv a common tangent is assured (docs/method.md section 7), but not one of every
    // variant: near a half turn (x close to -v) the short and the long arc swap roles, and a pair
    // can have a short-short path and no short-long one, or the reverse. So: every pair has an ok
    // variant, and a variant refused is checked against the independent search, which must find
    // no root for it either.
    void propertiesOverRandomPairs(const RadiusModel &model, int pairs, std::uint64_t seed, double rv)
    {
        std::mt19937_64 rng(csc3d_test::seedFor(seed));
        const CSCSolver solver(model);
        int failures = 0, refusedChecked = 0;
        for (int i = 0; i < pairs; ++i)
        {
            const auto pr = csc3d_test::randomPair(rng, 4.0 * rv * 1.0001, 2500.0, kPitch60);
            const CSCSolution sol = solver.solve(pr.first, pr.second);
            for (const CSCPath &p : sol.variants)
            {
                ASSERT_TRUE(csc3d_test::noNaN(p));
                if (!p.ok())
                {
                    if (refusedChecked++ < 40)
                    {
                        const auto roots = csc3d_test::referenceRoots(model, pr.first, pr.second, p.variant);
                        EXPECT_TRUE(roots.empty()) << "pair " << i << " " << variantName(p.variant) << " refused ("
                                                   << statusName(p.status) << ") but has a root of length "
                                                   << roots.front();
                    }
                    continue;
                }
                const std::string why = csc3d_test::checkPath(p, model, 1e-6, 200);
                if (!why.empty() && failures++ < 5)
                    ADD_FAILURE() << "pair " << i << " " << variantName(p.variant) << ": " << why
                                  << "\n p0 " << pr.first.position.transpose() << " v1 "
                                  << pr.first.direction.transpose() << "\n pf " << pr.second.position.transpose()
                                  << " v2 " << pr.second.direction.transpose();
                EXPECT_LE(p.residual, 1e-9);
            }
            ASSERT_TRUE(sol.ok()) << "no variant at all for a pair separated by more than 4 rv";
        }
        EXPECT_EQ(failures, 0);
    }
}  // namespace

TEST(Properties, PlaneDependentTenThousandWellSeparatedPairs)
{
    const Vehicle v;
    propertiesOverRandomPairs(RadiusModel::planeDependent(v), 10000, 1, v.rv());
}

TEST(Properties, FixedRadiusTenThousandWellSeparatedPairs)
{
    const Vehicle v;
    propertiesOverRandomPairs(RadiusModel::fixed(v.rv()), 10000, 2, v.rv());
}

TEST(Properties, GivenRadiiAndWidenedTurns)
{
    const Vehicle v;
    propertiesOverRandomPairs(RadiusModel::given(40.0, 90.0), 3000, 3, 90.0);
    propertiesOverRandomPairs(RadiusModel::planeDependent(v, 1.7), 2000, 4, 1.7 * v.rv());
}

TEST(Properties, AnotherVehicle)
{
    const Vehicle v(25.0, 2.0, 9.81);
    propertiesOverRandomPairs(RadiusModel::planeDependent(v), 3000, 5, v.rv());
}

TEST(Properties, LengthMatchesFineSamplingOnAFewPairs)
{
    const Vehicle v;
    const RadiusModel m = RadiusModel::planeDependent(v);
    const CSCSolver solver(m);
    std::mt19937_64 rng(csc3d_test::seedFor(6));
    for (int i = 0; i < 50; ++i)
    {
        const auto pr = csc3d_test::randomPair(rng, 4.0 * v.rv() * 1.0001, 2500.0, kPitch60);
        for (const CSCPath &p : solver.solve(pr.first, pr.second).variants)
            if (p.ok())
            {
                EXPECT_EQ(csc3d_test::checkPath(p, m, 1e-6, 20000), "");
            }
    }
}

// How we know no shorter root is missed: for each pair and variant, the independent search of
// ReferenceSolver.h (the formulas of docs/method.md, finite-difference Gauss-Newton from 96 directions over the
// whole sphere; 200 directions for close pairs) lists the roots it can find; the solver's answer must be ok whenever that search
// finds a root, and no longer than the shortest of them.
namespace
{
    using PairMaker = std::function<std::pair<Configuration, Configuration>(std::mt19937_64 &)>;

    void noShorterRoot(const RadiusModel &model, const PairMaker &makePair, int pairs, std::uint64_t seed,
                       int referenceStarts = 96)
    {
        std::mt19937_64 rng(csc3d_test::seedFor(seed));
        const CSCSolver solver(model);
        int compared = 0, misses = 0;
        for (int i = 0; i < pairs; ++i)
        {
            const auto pr = makePair(rng);
            for (CSCVariant var : allVariants)
            {
                const std::vector<double> roots = csc3d_test::referenceRoots(model, pr.first, pr.second, var, referenceStarts);
                const CSCPath p = solver.solve(pr.first, pr.second, var);
                if (p.ok())
                {
                    EXPECT_EQ(csc3d_test::checkPath(p, model, 1e-6, 200), "");
                }
                if (roots.empty())
                    continue;
                ++compared;
                const double best = *std::min_element(roots.begin(), roots.end());
                if (!p.ok() || p.length() > best + 1e-6 * std::max(1.0, best))
                {
                    if (misses++ < 5)
                        ADD_FAILURE() << "pair " << i << " " << variantName(var) << ": solver "
                                      << (p.ok() ? std::to_string(p.length()) : statusName(p.status))
                                      << " but a root of length " << best << " exists\n p0 "
                                      << pr.first.position.transpose() << " v1 " << pr.first.direction.transpose()
                                      << "\n pf " << pr.second.position.transpose() << " v2 "
                                      << pr.second.direction.transpose();
                }
            }
        }
        EXPECT_EQ(misses, 0);
        EXPECT_GT(compared, pairs);  // the search itself must have found roots to compare with
    }

    void noShorterRoot(const RadiusModel &model, double minSep, double maxSep, int pairs, std::uint64_t seed,
                       int referenceStarts = 96)
    {
        noShorterRoot(
            model, [=](std::mt19937_64 &rng) { return csc3d_test::randomPair(rng, minSep, maxSep, kPitch60); }, pairs,
            seed, referenceStarts);
    }
}  // namespace

TEST(ShortestRoot, WellSeparatedPlaneDependent)
{
    const Vehicle v;
    noShorterRoot(RadiusModel::planeDependent(v), 4.0 * v.rv() * 1.0001, 2500.0, 400, 11);
}

// Just beyond 4 rv a variant can still have several roots: the solver screens the sphere up to
// SolverOptions::multiStartSeparation (5 rv); this covers the band on both sides of that.
TEST(ShortestRoot, JustBeyondFourRvPlaneDependent)
{
    const Vehicle v;
    noShorterRoot(RadiusModel::planeDependent(v), 4.0 * v.rv(), 7.0 * v.rv(), 200, 14, 200);
}

TEST(ShortestRoot, ClosePairsPlaneDependent)
{
    const Vehicle v;
    noShorterRoot(RadiusModel::planeDependent(v), 0.5 * v.rv(), 4.0 * v.rv(), 150, 12, 200);
}

// Close pairs whose shortest path runs nearly straight, a few metres longer than the
// separation: there the bound from the arcs' reach across x (docs/method.md section 11) rules
// out most of the sphere's screened starts and the half-turn seeds of the short-short variant.
TEST(ShortestRoot, NearlyStraightClosePairsPlaneDependent)
{
    const Vehicle v;
    noShorterRoot(
        RadiusModel::planeDependent(v),
        [&](std::mt19937_64 &rng) { return csc3d_test::nearlyStraightPair(rng, 2.0 * v.rv(), 5.0 * v.rv(), 0.35); },
        150, 15, 200);
}

TEST(ShortestRoot, FixedRadius)
{
    const Vehicle v;
    noShorterRoot(RadiusModel::fixed(v.rv()), 0.5 * v.rv(), 2500.0, 100, 13);
}

// A well-separated pair whose shortest short-long root lies next to the second arc's half turn
// and is found only from a seed at a third of the first-order distance (found by comparing
// solver versions over many random pairs).
TEST(ShortestRoot, HalfTurnRootNeedsSeveralSeedDistances)
{
    const Vehicle v;
    const RadiusModel m = RadiusModel::planeDependent(v);
    const Configuration a({-254.51740115128689, 179.40007694710607, -667.20959779913665},
                          {0.55357086813720591, -0.8308997815306054, 0.056256972920806489});
    const Configuration b({-676.91487931583424, 512.78226327656944, -325.40260205785631},
                          {0.62184591391699484, -0.78123685570708012, -0.05455854314085299});
    const std::vector<double> roots = csc3d_test::referenceRoots(m, a, b, CSCVariant::ShortLong, 200);
    ASSERT_FALSE(roots.empty());
    const double best = *std::min_element(roots.begin(), roots.end());
    const CSCPath p = CSCSolver(m).solve(a, b, CSCVariant::ShortLong);
    ASSERT_TRUE(p.ok());
    EXPECT_LE(p.length(), best + 1e-6 * best);
    EXPECT_EQ(csc3d_test::checkPath(p, m), "");
}

// A pair 460.6 m apart, just beyond 4 rv (458.3 m), whose long-short variant has a root of
// 767.08 m beside the 814.76 m one the first start converges to.
TEST(ShortestRoot, PairJustBeyondFourRv)
{
    const Vehicle v;
    const RadiusModel m = RadiusModel::planeDependent(v);
    const Configuration a({1460.8878976061158, 399.66302079911981, 779.57272588662408},
                          {0.4581596820571075, -0.57523070570510682, 0.67764248756356404});
    const Configuration b({1258.5339974526089, 681.74242423427552, 476.80013609053873},
                          {-0.043334228929477289, 0.9431762137770886, -0.32945526914621209});
    const std::vector<double> roots = csc3d_test::referenceRoots(m, a, b, CSCVariant::LongShort, 200);
    ASSERT_FALSE(roots.empty());
    const double best = *std::min_element(roots.begin(), roots.end());
    const CSCPath p = CSCSolver(m).solve(a, b, CSCVariant::LongShort);
    ASSERT_TRUE(p.ok());
    EXPECT_LE(p.length(), best + 1e-6 * best);
}
