// The main of every test binary: prints the run's seed before the tests, and seeds OMPL's random
// generator with it where the binary uses OMPL (CSC3D_TEST_OMPL), so that runs are repeatable.
#include "TestSeed.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#ifdef CSC3D_TEST_OMPL
#include <ompl/util/RandomNumbers.h>
#endif

namespace csc3d_test
{
    std::uint64_t runSeed()
    {
        static const std::uint64_t seed = []
        {
            const char *text = std::getenv("CSC3D_TEST_SEED");
            if (text == nullptr || *text == '\0')
                return std::uint64_t{0};
            std::size_t used = 0;
            const unsigned long long v = std::stoull(text, &used, 10);
            if (text[used] != '\0')
                throw std::invalid_argument("CSC3D_TEST_SEED: expected a decimal integer, got '" + std::string(text) + "'");
            return static_cast<std::uint64_t>(v);
        }();
        return seed;
    }

    std::uint64_t seedFor(std::uint64_t fixed)
    {
        const std::uint64_t run = runSeed();
        if (run == 0)
            return fixed;
        // splitmix64 of the pair: distinct generators stay distinct
        std::uint64_t z = fixed + 0x9E3779B97F4A7C15ULL * (run + 1);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
        return z ^ (z >> 31);
    }
}  // namespace csc3d_test

int main(int argc, char **argv)
{
    ::testing::InitGoogleTest(&argc, argv);
    const std::uint64_t run = csc3d_test::runSeed();
#ifdef CSC3D_TEST_OMPL
    // OMPL derives every generator's seed from this one; it must be set before the first is made.
    const auto omplSeed = static_cast<std::uint_fast32_t>(csc3d_test::seedFor(1));
    ompl::RNG::setSeed(omplSeed == 0 ? 1 : omplSeed);
    std::printf("test seed %llu (OMPL seed %llu); replay with CSC3D_TEST_SEED=%llu\n",
                static_cast<unsigned long long>(run), static_cast<unsigned long long>(ompl::RNG::getSeed()),
                static_cast<unsigned long long>(run));
#else
    std::printf("test seed %llu; replay with CSC3D_TEST_SEED=%llu\n", static_cast<unsigned long long>(run),
                static_cast<unsigned long long>(run));
#endif
    return RUN_ALL_TESTS();
}
