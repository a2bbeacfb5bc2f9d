#pragma once

// Umbrella header of ct_models: the robots and systems of the toolbox, with their URDF files.

#include <ct/rbd/rbd.h>

#include "HyA.h"
#include "HyQ.h"
#include "HyQClosedLoop.h"
#include "HyQGenerated.h"
#include "HyQNmpc.h"
#include "InvertedPendulum.h"
#include "ModelPaths.h"
#include "Quadrotor.h"
#include "QuadrotorWithLoad.h"
