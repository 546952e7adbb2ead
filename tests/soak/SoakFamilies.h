// The checks of the soak on the flyable families (docs/dubins-airplane.md): the Dubins-airplane
// path and the shorter flyable path of the two families, for the pairs of a plane-dependent model.
#ifndef CSC3D_TESTS_SOAK_SOAK_FAMILIES_H
#define CSC3D_TESTS_SOAK_SOAK_FAMILIES_H

#include "SoakChecks.h"
#include "SoakReport.h"

namespace csc3d_soak
{
    /** On every fourth pair of a plane-dependent model (offset from the scaled solves): the
        Dubins-airplane path and the shortest flyable path, each, when solved, closed on the goal and flyable (checkFlyability()); the shortest flyable
        path no longer than either family's; with level ends, the Dubins-airplane path no longer
        than the scan's (DubinsAirplaneOptions::scanLevelEnds) and solved wherever it is. The
        CSC half of the shortest flyable path is solved with \e solver (the soak's mode). */
    void soakFamilies(const SoakedPair &pair, const csc3d::SolverOptions &solver, Report &report);
}  // namespace csc3d_soak

#endif
