#ifndef CSC3D_OMPL_PLUGIN_H
#define CSC3D_OMPL_PLUGIN_H

/** \file
    \brief Everything of the OMPL plugin csc3d::ompl (link csc3d::ompl): the CSC state space, its
    motion validator, the path-length objective, the setup helpers and the planner BoundedRRTstar. */

#include "csc3d/ompl/BoundedRRTstar.h"
#include "csc3d/ompl/CSCMotionValidator.h"
#include "csc3d/ompl/CSCPathLengthObjective.h"
#include "csc3d/ompl/CSCPathValidityChecker.h"
#include "csc3d/ompl/CSCStateSpace.h"
#include "csc3d/ompl/Compat.h"
#include "csc3d/ompl/Setup.h"

#endif
