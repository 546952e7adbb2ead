#ifndef CSC3D_UNITS_H
#define CSC3D_UNITS_H

// Forwarding header for one release: the core's headers are in include/csc3d/core/ now.
// Include "csc3d/core/Units.h".
#include "csc3d/core/Units.h"

#endif
