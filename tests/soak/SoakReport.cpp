// The report of the soak: the description of a pair and the summary of the counts.
#include "SoakReport.h"

#include <algorithm>
#include <sstream>

namespace csc3d_soak
{
    std::string vec(const Eigen::Vector3d &v)
    {
        std::ostringstream s;
        s.precision(17);
        s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
        return s.str();
    }

    std::string describePair(std::uint64_t index, PairKind kind, const csc3d::Configuration &a,
                             const csc3d::Configuration &b, const std::string &model)
    {
        std::ostringstream s;
        s << "  pair " << index << " (" << kPairKindNames[kind] << "), model " << model << "\n  start "
          << vec(a.position) << " direction " << vec(a.direction) << "\n  goal  " << vec(b.position) << " direction "
          << vec(b.direction);
        return s.str();
    }

    namespace
    {
        /** The counts of the OMPL part. */
        void printOmplCounts(const Report &report)
        {
            std::printf("OMPL space: %llu pairs (%llu paths, %llu identical, %llu with no path), %llu interpolations\n",
                        static_cast<unsigned long long>(report.omplPairs),
                        static_cast<unsigned long long>(report.omplPath),
                        static_cast<unsigned long long>(report.omplIdentical),
                        static_cast<unsigned long long>(report.omplNoPath),
                        static_cast<unsigned long long>(report.omplInterpolations));
            std::printf("OMPL space: %llu bounded distances (distanceWithin) checked against distance\n",
                        static_cast<unsigned long long>(report.omplBounded));
            std::printf("OMPL space: %llu nearest-neighbour queries (nearest, 5 nearest, within a radius) checked "
                        "against a brute force\n",
                        static_cast<unsigned long long>(report.nnQueries));
            std::printf(
                "OMPL space: BoundedRRTstar trees checked against the exhaustive search and edge by edge: %llu\n",
                static_cast<unsigned long long>(report.plannerRuns));
        }

        /** The failures, the known bug's apart. */
        void printFailures(const Report &report)
        {
            if (!report.known.empty())
            {
                std::printf("known bug (--tolerate %s), not counted as failures:\n", report.tolerate.c_str());
                for (const auto &f : report.known)
                    std::printf("  %-90s %llu\n", f.first.c_str(), static_cast<unsigned long long>(f.second));
            }
            std::printf("failures: %llu\n", static_cast<unsigned long long>(report.failureCount()));
            for (const auto &f : report.failures)
                std::printf("  %-90s %llu\n", f.first.c_str(), static_cast<unsigned long long>(f.second));
        }
    }  // namespace

    void printSummary(const Report &report, double seconds, bool withOmpl)
    {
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
            std::printf("  %-28s %llu of %llu\n", kPairKindNames[k],
                        static_cast<unsigned long long>(report.pairsWithoutPath[k]),
                        static_cast<unsigned long long>(report.pairsByKind[k]));
        if (withOmpl)
            printOmplCounts(report);
        std::printf("bounded solves (solveShortest with a bound) checked: %llu\n",
                    static_cast<unsigned long long>(report.boundedSolves));
        std::printf("scaled pair solves (ScaledPairSolver) checked: %llu\n",
                    static_cast<unsigned long long>(report.scaledSolves));
        std::printf("flyable families (Dubins airplane, shortest flyable) checked: %llu pairs, %llu with level ends "
                    "against the scan\n",
                    static_cast<unsigned long long>(report.familySolves),
                    static_cast<unsigned long long>(report.levelScans));
        printFailures(report);
    }
}  // namespace csc3d_soak
