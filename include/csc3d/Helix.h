#ifndef CSC3D_HELIX_H
#define CSC3D_HELIX_H

// Forwarding header for one release: the core's headers are in include/csc3d/core/ now.
// Include "csc3d/core/Helix.h".
#include "csc3d/core/Helix.h"

#endif
