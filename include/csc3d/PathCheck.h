#ifndef CSC3D_PATH_CHECK_H
#define CSC3D_PATH_CHECK_H

// Forwarding header for one release: the core's headers are in include/csc3d/core/ now.
// Include "csc3d/core/PathCheck.h".
#include "csc3d/core/PathCheck.h"

#endif
