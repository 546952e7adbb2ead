#ifndef CSC3D_CONFIGURATION_H
#define CSC3D_CONFIGURATION_H

// Forwarding header for one release: the core's headers are in include/csc3d/core/ now.
// Include "csc3d/core/Configuration.h".
#include "csc3d/core/Configuration.h"

#endif
