#pragma once

// Umbrella header of ct_core: types, systems, controllers, integrators and simulation.

#include "common/Checks.h"
#include "common/Error.h"
#include "common/ScalarTraits.h"

#include "types/ArrayTypes.h"
#include "types/ControlMatrix.h"
#include "types/ControlTrajectory.h"
#include "types/ControlVector.h"
#include "types/DiscreteArray.h"
#include "types/DiscreteTrajectoryBase.h"
#include "types/FeedbackMatrix.h"
#include "types/FeedbackTrajectory.h"
#include "types/InterpolationType.h"
#include "types/StateControlMatrix.h"
#include "types/StateMatrix.h"
#include "types/StateTrajectory.h"
#include "types/StateVector.h"
#include "types/TimeArray.h"
#include "types/TrajectoryCsvWriter.h"

#include "control/ConstantController.h"
#include "control/Controller.h"
#include "control/DiscreteController.h"
#include "control/PIDController.h"
#include "control/StateFeedbackController.h"

#include "systems/ControlledSystem.h"
#include "systems/LTISystem.h"
#include "systems/LinearSystem.h"
#include "systems/SecondOrderSystem.h"
#include "systems/SymplecticSystem.h"
#include "systems/System.h"
#include "systems/SystemType.h"
#include "systems/discrete/DiscreteControlledSystem.h"
#include "systems/discrete/DiscreteLTISystem.h"
#include "systems/discrete/DiscreteLinearSystem.h"
#include "systems/discrete/DiscreteSystem.h"
#include "systems/discrete/SystemDiscretizer.h"

#include "integration/EventHandler.h"
#include "integration/IntegrationType.h"
#include "integration/Integrator.h"
#include "integration/KillIntegrationEventHandler.h"

#include "simulation/ControlSimulator.h"
