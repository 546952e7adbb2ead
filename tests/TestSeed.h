// The seed of the randomised tests: fixed by default, so every run is the same; CSC3D_TEST_SEED
// replaces it, so a failure seen with another seed can be replayed.
#ifndef CSC3D_TESTS_TEST_SEED_H
#define CSC3D_TESTS_TEST_SEED_H

#include <cstdint>

namespace csc3d_test
{
    /** CSC3D_TEST_SEED if it is set (a decimal integer), else 0: the run's seed, printed by
        the test main. */
    std::uint64_t runSeed();

    /** The seed of one generator: \e fixed itself in a default run, so that each test keeps the
        cases it always had, and \e fixed mixed with CSC3D_TEST_SEED when that is set. */
    std::uint64_t seedFor(std::uint64_t fixed);
}  // namespace csc3d_test

#endif
