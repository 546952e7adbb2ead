// Fuzz target: the command line of "csc3d solve" (and the parser of "csc3d plan").
//
// The bytes are split on NUL and space into words, the arguments after the subcommand. They go
// to parseSolveArguments(); arguments it accepts are run through runSolve() (the table or the
// JSON object, and the samples; --samples is capped so that one input stays fast). The same
// words go to parsePlanArguments() (parsed only: running a plan reads and writes files). Each
// word also goes to parseNumber(), parseNumberList() and parseSampleCount().
//
// Checked, with abort() on a violation (an escaping exception other than ArgumentError is
// reported by libFuzzer as a crash too):
//  - the only exception of either parser is csc3d::cli::ArgumentError, with a non-empty
//    message;
//  - an accepted command line has finite unit directions, a valid vehicle and a radius model
//    that radiusModel() builds without throwing;
//  - runSolve() does not throw and its JSON output parses;
//  - parseNumber() returns only finite numbers, parseSampleCount() only counts in [2, maxSamples].
#include "FuzzCommon.h"

#include "Arguments.h"
#include "Solve.h"
#include "Plan.h"
#include "Solve.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

namespace
{
    using csc3d::cli::ArgumentError;

    std::vector<std::string> splitWords(const std::uint8_t *data, std::size_t size)
    {
        std::vector<std::string> words;
        std::string cur;
        bool any = false;
        for (std::size_t i = 0; i < size; ++i)
        {
            const char c = static_cast<char>(data[i]);
            if (c == '\0' || c == ' ')
            {
                // NUL ends a word even when it is empty (an empty argument is possible), a
                // space only a non-empty one
                if (c == '\0' || any)
                    words.push_back(cur);
                cur.clear();
                any = false;
                continue;
            }
            cur.push_back(c);
            any = true;
        }
        if (any)
            words.push_back(cur);
        return words;
    }

    void checkError(const ArgumentError &e, const char *where)
    {
        FUZZ_CHECK(!e.message().empty(), "%s: ArgumentError with an empty message (argument '%s')", where,
                   e.argument().c_str());
    }

    void parseWord(const std::string &w)
    {
        try
        {
            const double v = csc3d::cli::parseNumber(w, "--x");
            FUZZ_CHECK(std::isfinite(v), "parseNumber('%s') returned %g", w.c_str(), v);
        }
        catch (const ArgumentError &e)
        {
            checkError(e, "parseNumber");
        }
        try
        {
            const std::vector<double> v = csc3d::cli::parseNumberList(w, 3, "--x", "A,B,C");
            FUZZ_CHECK(v.size() == 3, "parseNumberList('%s') returned %zu numbers", w.c_str(), v.size());
            for (double x : v)
                FUZZ_CHECK(std::isfinite(x), "parseNumberList('%s') returned %g", w.c_str(), x);
        }
        catch (const ArgumentError &e)
        {
            checkError(e, "parseNumberList");
        }
        try
        {
            const std::size_t n = csc3d::cli::parseSampleCount(w, "--samples");
            FUZZ_CHECK(n >= 2 && n <= csc3d::cli::maxSamples, "parseSampleCount('%s') returned %zu", w.c_str(), n);
        }
        catch (const ArgumentError &e)
        {
            checkError(e, "parseSampleCount");
        }
    }

    bool unit(const Eigen::Vector3d &v) { return v.allFinite() && std::abs(v.norm() - 1.0) < 1e-12; }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::vector<std::string> args = splitWords(data, size);
    for (const std::string &w : args)
        parseWord(w);

    try
    {
        const csc3d::cli::PlanArguments plan = csc3d::cli::parsePlanArguments(args);
        (void)plan.plannerOptions();
    }
    catch (const ArgumentError &e)
    {
        checkError(e, "parsePlanArguments");
    }

    csc3d::cli::SolveArguments parsed;
    try
    {
        parsed = csc3d::cli::parseSolveArguments(args);
    }
    catch (const ArgumentError &e)
    {
        checkError(e, "parseSolveArguments");
        return 0;
    }
    if (parsed.help)
        return 0;
    FUZZ_CHECK(parsed.start.position.allFinite() && parsed.goal.position.allFinite(), "accepted a non-finite position");
    FUZZ_CHECK(unit(parsed.start.direction) && unit(parsed.goal.direction), "accepted a direction that is not unit");
    FUZZ_CHECK(parsed.vehicle.airspeed() > 0 && parsed.vehicle.loadFactor() > 1 && parsed.vehicle.gravity() > 0 &&
                   std::isfinite(parsed.vehicle.rv()),
               "accepted a bad vehicle");
    (void)parsed.radiusModel();  // documented not to throw for accepted arguments
    if (parsed.samples)
        parsed.samples = std::min<std::size_t>(*parsed.samples, 1000);

    std::ostringstream out;
    csc3d::cli::runSolve(parsed, out);  // any exception here is an internal error
    const std::string text = out.str();
    FUZZ_CHECK(!text.empty(), "runSolve wrote nothing");
    if (parsed.json)
    {
        const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
        FUZZ_CHECK(!j.is_discarded(), "runSolve --json wrote output that does not parse");
        FUZZ_CHECK(j.contains("variants") && j["variants"].size() == 4, "the JSON object lacks its four variants");
    }
    else
    {
        FUZZ_CHECK(text.find("nan") == std::string::npos, "the table shows a NaN");
    }
    return 0;
}
