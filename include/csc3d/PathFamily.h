#ifndef CSC3D_PATH_FAMILY_H
#define CSC3D_PATH_FAMILY_H

// Forwarding header for one release: the core's headers are in include/csc3d/core/ now.
// Include "csc3d/core/PathFamily.h".
#include "csc3d/core/PathFamily.h"

#endif
