#ifndef CSC3D_WORLD_MISSION_H
#define CSC3D_WORLD_MISSION_H

// Forwarding header for one release: the mission file is in the mission layer now (link
// csc3d::mission). Include "csc3d/mission/Mission.h".
#include "csc3d/mission/Mission.h"

#endif
