#include "csc3d/core/PathCheck.h"

#include <cstddef>

namespace csc3d
{
    const char *hitKindName(HitKind kind)
    {
        // in the order of HitKind
        static const char *const names[] = {"none",   "obstacle",      "ground",         "min_altitude",
                                            "bounds", "unsolved path", "non-finite path"};
        const auto i = static_cast<std::size_t>(kind);
        return i < sizeof(names) / sizeof(names[0]) ? names[i] : "non-finite path";
    }
}  // namespace csc3d
