#ifndef CSC3D_FLYABILITY_H
#define CSC3D_FLYABILITY_H

// Forwarding header for one release: the core's headers are in include/csc3d/core/ now.
// Include "csc3d/core/Flyability.h".
#include "csc3d/core/Flyability.h"

#endif
