#ifndef CSC3D_RADIUS_MODEL_H
#define CSC3D_RADIUS_MODEL_H

// Forwarding header for one release: the core's headers are in include/csc3d/core/ now.
// Include "csc3d/core/RadiusModel.h".
#include "csc3d/core/RadiusModel.h"

#endif
