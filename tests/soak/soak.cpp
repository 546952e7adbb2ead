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
// scaled radii. Every fourth pair of a plane-dependent model through the flyable families
// (SoakFamilies.h): the Dubins-airplane and shortest flyable paths closed and flyable, and with
// level ends the Dubins-airplane path against the scan.
//
//   csc3d_soak [--pairs N] [--seed S] [--no-ompl] [--fast] [--examples K] [--tolerate NAME[,NAME]]
//
// --fast solves with the solver's fast mode (SolverOptions::exactShortest false) and holds its
// paths to the same checks.
// Prints the counts (pairs, ok variants, refused variants by reason, pairs with no ok variant
// by kind of pair, failures by kind, with the first K failures in full) and exits 1 when there
// is any failure. --tolerate counts the failures of a named known bug (arc-plane-noise: see
// tests/fuzz/regressions/README.md) apart, as known, instead of as failures.
#include "SoakChecks.h"
#include "SoakFamilies.h"
#include "SoakPairs.h"
#include "SoakReport.h"
#ifdef CSC3D_SOAK_WITH_OMPL
#include "SoakOmpl.h"
#endif

#include "csc3d/core/CSCSolver.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

namespace
{
    using namespace csc3d_soak;

    // ------------------------------------------------------------------ options

    struct Options
    {
        std::uint64_t pairs{1000000};
        std::uint64_t seed{20180};
        bool ompl{true};
        bool fast{false};
        int examples{10};
        std::string tolerate;
    };

    [[noreturn]] void usage(const char *why)
    {
        std::fprintf(stderr,
                     "csc3d_soak: %s\nusage: csc3d_soak [--pairs N] [--seed S] [--no-ompl] [--fast] [--examples K] "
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
            else if (a == "--fast")
                o.fast = true;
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

    // ------------------------------------------------------------------ the soak

#ifdef CSC3D_SOAK_WITH_OMPL
    using OmplPart = OmplSoak;
#else
    struct OmplPart;  // without the OMPL plugin the soak has no OMPL part
#endif

    /** Pair \e i of the soak: its model and its configurations from \e source, through the
        solver's checks and, when \e ompl is given, through the OMPL part's. */
    void soakPair(std::uint64_t i, PairSource &source, Report &report, OmplPart *ompl, bool fast)
    {
        const PairKind kind = static_cast<PairKind>(i % kPairKinds);
        const ModelChoice mc = source.model();
        csc3d::SolverOptions options;
        options.exactShortest = !fast;
        const csc3d::CSCSolver solver(mc.model, options);
        const auto pr = source.pair(kind, mc.model.maxRadius());
        const csc3d::Configuration &a = pr.first, &b = pr.second;
        ++report.pairs;
        ++report.pairsByKind[kind];
        report.currentKind = kind;
        soakSolver({i, kind, a, b, mc}, solver, source, report);
        soakFamilies({i, kind, a, b, mc}, options, report);
#ifdef CSC3D_SOAK_WITH_OMPL
        if (ompl)
        {
            ompl->run(i, kind, a, b, report);
            ompl->remember(i, a, b, report);
        }
#else
        (void)ompl;
#endif
    }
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
        ompl = std::make_unique<OmplSoak>(opt.fast);
    const bool withOmpl = opt.ompl;
    OmplPart *const omplPart = ompl.get();
#else
    const bool withOmpl = false;
    OmplPart *const omplPart = nullptr;
#endif
    std::printf("csc3d soak: %llu pairs, seed %llu, %s mode, OMPL space %s\n",
                static_cast<unsigned long long>(opt.pairs), static_cast<unsigned long long>(opt.seed),
                opt.fast ? "fast" : "exact",
                withOmpl ? "on" : (opt.ompl ? "off (not built with the OMPL plugin)" : "off (--no-ompl)"));
    std::fflush(stdout);

    const auto t0 = std::chrono::steady_clock::now();
    for (std::uint64_t i = 0; i < opt.pairs; ++i)
        soakPair(i, source, report, omplPart, opt.fast);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    printSummary(report, seconds, withOmpl);
    return report.failureCount() == 0 ? 0 : 1;
}
