#pragma once

// Umbrella header of ct_rbd: spatial algebra, rigid-body models from URDF and the Featherstone
// algorithms (forward kinematics, frame Jacobians, RNEA, CRBA, ABA) on any scalar.

#include <ct/core/core.h>

#include "Instantiations.h"
#include "model/RigidBodyData.h"
#include "model/RigidBodyModel.h"
#include "spatial/Rotations.h"
#include "spatial/SpatialInertia.h"
#include "spatial/SpatialTransform.h"
#include "spatial/SpatialTypes.h"
