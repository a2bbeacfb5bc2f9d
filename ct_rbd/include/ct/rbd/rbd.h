#pragma once

// Umbrella header of ct_rbd: spatial algebra, rigid-body models from URDF, the Featherstone
// algorithms (forward kinematics, frame Jacobians, RNEA, CRBA, ABA) on any scalar, the
// forward-dynamics systems with soft contacts, controllers, task-space cost terms and generated
// robot code.

#include <ct/core/core.h>

#include "algorithm/Aba.h"
#include "algorithm/Crba.h"
#include "algorithm/Kinematics.h"
#include "algorithm/Rnea.h"
#include "codegen/GeneratedDynamics.h"
#include "contact/EEContactModel.h"
#include "control/InverseDynamicsController.h"
#include "control/JointPositionPIDController.h"
#include "costfunction/TermTaskspacePose.h"
#include "costfunction/TermTaskspacePosition.h"
#include "model/RigidBodyData.h"
#include "model/RigidBodyModel.h"
#include "spatial/Rotations.h"
#include "spatial/SpatialInertia.h"
#include "spatial/SpatialTransform.h"
#include "spatial/SpatialTypes.h"
#include "systems/FixBaseFDSystem.h"
#include "systems/FloatingBaseFDSystem.h"
