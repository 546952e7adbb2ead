// Shared by the fuzz harnesses: a check that stops the run (libFuzzer reports abort() as a
// crash and saves the input), and a decoder of fuzzer bytes into the hostile numbers the
// harnesses feed the library.
#ifndef CSC3D_TESTS_FUZZ_COMMON_H
#define CSC3D_TESTS_FUZZ_COMMON_H

#include "csc3d/core/Units.h"
#include <fuzzer/FuzzedDataProvider.h>

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>

/** The body of FUZZ_CHECK and FUZZ_EXPECT: when \e cond is false, prints where and what failed
    and the message, then calls \e onFailure. */
#define CSC3D_FUZZ_FAILED_CHECK_(cond, onFailure, ...)                                             \
    do                                                                                             \
    {                                                                                              \
        if (!(cond))                                                                               \
        {                                                                                          \
            std::fprintf(stderr, "FUZZ_CHECK failed at %s:%d: %s\n  ", __FILE__, __LINE__, #cond); \
            std::fprintf(stderr, __VA_ARGS__);                                                     \
            onFailure;                                                                             \
        }                                                                                          \
    } while (false)

/** Stops the run with a message when \e cond is false. */
#define FUZZ_CHECK(cond, ...) CSC3D_FUZZ_FAILED_CHECK_(cond, csc3d_fuzz::stopWithContext(), __VA_ARGS__)

/** Reports a failed check and goes on, so that one input shows all that is wrong with it;
    csc3d_fuzz::finishInput() then stops the run. */
#define FUZZ_EXPECT(cond, ...) CSC3D_FUZZ_FAILED_CHECK_(cond, csc3d_fuzz::markFailed(), __VA_ARGS__)

namespace csc3d_fuzz
{
    /** What the harness is working on, printed when a check fails (set it per input). */
    inline std::string &context()
    {
        static std::string c;
        return c;
    }

    /** Whether a FUZZ_EXPECT failed on this input. */
    inline bool &failed()
    {
        static bool f = false;
        return f;
    }

    /** Ends a failed FUZZ_CHECK's message with the context and stops the run. */
    [[noreturn]] inline void stopWithContext()
    {
        std::fprintf(stderr, "\n%s\n", context().c_str());
        std::abort();
    }

    /** Ends a failed FUZZ_EXPECT's message and marks the input as failed. */
    inline void markFailed()
    {
        std::fprintf(stderr, "\n");
        failed() = true;
    }

    /** Stops the run (printing the context) when a FUZZ_EXPECT failed on this input. With
        CSC3D_FUZZ_SHOW set, prints the context of every input (what an input decodes to). */
    inline void finishInput()
    {
        static const bool show = std::getenv("CSC3D_FUZZ_SHOW") != nullptr;
        if (show && !failed())
            std::fprintf(stderr, "%s\n", context().c_str());
        if (failed())
        {
            std::fprintf(stderr, "%s\n", context().c_str());
            std::abort();
        }
    }

    /** True when the known bug \e issue is to be stepped over: CSC3D_FUZZ_TOLERATE holds a
        comma-separated list of such names. A fuzzing run that keeps finding a bug it already
        knows finds nothing else; scripts/fuzz.sh tolerates the known ones while it explores and
        replays their reproducers (tests/fuzz/regressions/) without tolerance. */
    inline bool tolerated(const char *issue)
    {
        static const std::string list = [] {
            const char *e = std::getenv("CSC3D_FUZZ_TOLERATE");
            return "," + std::string(e ? e : "") + ",";
        }();
        return list.find("," + std::string(issue) + ",") != std::string::npos;
    }

    /** Turns fuzzer bytes into numbers, vectors and choices. Every read works on an exhausted
        input too (it then yields zeros), so every input decodes to something. */
    class Decoder
    {
    public:
        Decoder(const std::uint8_t *data, std::size_t size) : fdp_(data, size) {}

        /** A byte. */
        std::uint8_t byte() { return fdp_.ConsumeIntegral<std::uint8_t>(); }
        /** A choice in [0, n). */
        unsigned choice(unsigned n) { return byte() % n; }
        /** True with probability about k / 256. */
        bool rarely(unsigned k) { return byte() < k; }

        /** A hostile double: raw bits, a special value (NaN, infinities, zeros, huge, tiny,
            subnormal, the largest and smallest doubles) or, most often, a moderate value of
            any magnitude from 1e-4 to 1e4. */
        double number()
        {
            const unsigned sel = choice(32);
            switch (sel)
            {
                case 0:
                {
                    const std::uint64_t bits = fdp_.ConsumeIntegral<std::uint64_t>();
                    double d;
                    std::memcpy(&d, &bits, sizeof d);
                    return d;
                }
                case 1:
                    return std::numeric_limits<double>::quiet_NaN();
                case 2:
                    return std::numeric_limits<double>::infinity();
                case 3:
                    return -std::numeric_limits<double>::infinity();
                case 4:
                    return 0.0;
                case 5:
                    return -0.0;
                case 6:
                    return 1e300;
                case 7:
                    return -1e300;
                case 8:
                    return 1e-300;
                case 9:
                    return std::numeric_limits<double>::min();
                case 10:
                    return std::numeric_limits<double>::denorm_min();
                case 11:
                    return std::numeric_limits<double>::max();
                case 12:
                    return std::numeric_limits<double>::lowest();
                case 13:
                    return std::numeric_limits<double>::epsilon();
                case 14:
                    return 1.0;
                case 15:
                    return -1.0;
                case 16:
                    return 1e15;
                case 17:
                    return 1e-15;
                default:
                    return moderate();
            }
        }

        /** A moderate value: a 16-bit integer times a power of ten from 1e-4 to 1. */
        double moderate()
        {
            const double m = fdp_.ConsumeIntegral<std::int16_t>();
            const int e = static_cast<int>(choice(5));
            static const double pow10[5] = {1e-4, 1e-3, 1e-2, 1e-1, 1.0};
            return m * pow10[e];
        }

        /** A value in [lo, hi]. */
        double inRange(double lo, double hi)
        {
            return lo + (hi - lo) * (fdp_.ConsumeIntegral<std::uint16_t>() / 65535.0);
        }

        /** Three hostile numbers. */
        Eigen::Vector3d vector() { return {number(), number(), number()}; }

        /** A moderate vector. */
        Eigen::Vector3d moderateVector() { return {moderate(), moderate(), moderate()}; }

        /** A unit vector from heading and pitch over the whole sphere. */
        Eigen::Vector3d unitFromAngles()
        {
            const double chi = inRange(-csc3d::pi, csc3d::pi);
            const double gamma = inRange(-csc3d::halfPi, csc3d::halfPi);
            return {std::cos(gamma) * std::cos(chi), std::cos(gamma) * std::sin(chi), std::sin(gamma)};
        }

        /** A power of ten 10^k with k in [lo, hi]. */
        double powerOfTen(int lo, int hi) { return std::pow(10.0, lo + static_cast<int>(choice(hi - lo + 1))); }

        /** Remaining bytes. */
        std::size_t remaining() { return fdp_.remaining_bytes(); }

    private:
        FuzzedDataProvider fdp_;
    };
}  // namespace csc3d_fuzz

#endif
