// The checks of the soak on the CSC solver: each ok variant re-verified from its public fields,
// the known bug arc-plane-noise told apart, and the solver's answers for one pair (the four
// variants, the lower bounds, the bounded solve, the scaled pair solver) checked against each
// other.
#ifndef CSC3D_TESTS_SOAK_SOAK_CHECKS_H
#define CSC3D_TESTS_SOAK_SOAK_CHECKS_H

#include "SoakPairs.h"
#include "SoakReport.h"

#include "csc3d/core/CSCPath.h"
#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/Configuration.h"
#include "csc3d/core/RadiusModel.h"

#include <cstdint>
#include <string>

namespace csc3d_soak
{
    /** Whether the reasons checkPath() gives are all of the known bug arc-plane-noise: where x is
        within rounding of +-v (sin theta tiny) the arc's radial vector and its radius come from
        rounding noise, so the arc's radius is not its plane's, its normal is not unit, its
        points leave the circle and the sampled length differs. */
    bool onlyArcPlaneNoise(const csc3d::CSCPath &p, const std::string &why);

    /** The checks of an ok solver variant, as a list of reasons ("" when it passes). Far from
        the origin a position carries a rounding error of its own (1.9e-9 m at 1e7 m, in the
        goal, the arc centres, the tangent points), which the absolute tolerances of checkPath()
        (1e-9 m) do not allow for: there the geometry is checked on the path moved next to the
        origin, the continuity at the tangent points with a tolerance of a few rounding errors
        of the coordinates, and the closure of the path itself relative to their size. */
    std::string checkVariant(const csc3d::CSCPath &p, const csc3d::RadiusModel &model);

    /** How the known bug arc-plane-noise shows on \e p: the longest arc whose x is within
        rounding of +-v is a full loop (a long arc, x = v), a half turn (x = -v) or of length
        about 0 (a short arc, x = v). */
    std::string arcPlaneNoiseShape(const csc3d::CSCPath &p);

    /** One pair of the soak: its number, its kind, its configurations and its radius model. */
    struct SoakedPair
    {
        std::uint64_t index;
        PairKind kind;
        const csc3d::Configuration &a, &b;
        const ModelChoice &model;

        /** The pair as a failure describes it (describePair()). */
        std::string describe() const;
    };

    /** The solver's checks of \e pair, with \e solver the solver of its model: every variant free
        of NaN and, when ok, valid; the lower bounds and the bounded solve against the variants;
        on every fourth pair the scaled pair solver at two scales drawn from \e source; the
        shortest index; an ok variant wherever the pair is more than 4 rmax apart. */
    void soakSolver(const SoakedPair &pair, const csc3d::CSCSolver &solver, PairSource &source, Report &report);
}  // namespace csc3d_soak

#endif
