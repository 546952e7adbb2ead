// The report of the soak: its counts and failures, how a pair is described in a failure, and
// the summary printed at the end.
#ifndef CSC3D_TESTS_SOAK_SOAK_REPORT_H
#define CSC3D_TESTS_SOAK_SOAK_REPORT_H

#include "SoakPairs.h"

#include "csc3d/core/Configuration.h"

#include <Eigen/Dense>
#include <array>
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>

namespace csc3d_soak
{
    /** \e v as "(x, y, z)", to 17 digits. */
    std::string vec(const Eigen::Vector3d &v);

    struct Report
    {
        std::uint64_t pairs{0}, variants{0}, okVariants{0}, pairsWithPath{0};
        std::map<std::string, std::uint64_t> refusedVariants;  // by status
        std::array<std::uint64_t, kPairKinds> pairsByKind{}, pairsWithoutPath{};
        std::map<std::string, std::uint64_t> failures, known;  // by kind
        std::uint64_t omplPairs{0}, omplPath{0}, omplIdentical{0}, omplNoPath{0}, omplInterpolations{0};
        std::uint64_t omplBounded{0}, boundedSolves{0}, scaledSolves{0}, nnQueries{0}, plannerRuns{0};
        /** Pairs solved by the flyable families, and those of them with level ends held to the scan. */
        std::uint64_t familySolves{0}, levelScans{0};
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

    std::string describePair(std::uint64_t index, PairKind kind, const csc3d::Configuration &a,
                             const csc3d::Configuration &b, const std::string &model);

    /** The counts of \e report after \e seconds of soaking, the OMPL ones when \e withOmpl, and
        the failures by kind. */
    void printSummary(const Report &report, double seconds, bool withOmpl);
}  // namespace csc3d_soak

#endif
