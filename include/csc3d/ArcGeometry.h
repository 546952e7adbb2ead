#ifndef CSC3D_ARC_GEOMETRY_H
#define CSC3D_ARC_GEOMETRY_H

// Forwarding header for one release: the core's headers are in include/csc3d/core/ now.
// Include "csc3d/core/ArcGeometry.h".
#include "csc3d/core/ArcGeometry.h"

#endif
