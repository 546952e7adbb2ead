#ifndef CSC3D_VEHICLE_H
#define CSC3D_VEHICLE_H

// Forwarding header for one release: the core's headers are in include/csc3d/core/ now.
// Include "csc3d/core/Vehicle.h".
#include "csc3d/core/Vehicle.h"

#endif
