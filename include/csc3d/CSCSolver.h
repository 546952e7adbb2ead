#ifndef CSC3D_CSC_SOLVER_H
#define CSC3D_CSC_SOLVER_H

// Forwarding header for one release: the core's headers are in include/csc3d/core/ now.
// Include "csc3d/core/CSCSolver.h".
#include "csc3d/core/CSCSolver.h"

#endif
