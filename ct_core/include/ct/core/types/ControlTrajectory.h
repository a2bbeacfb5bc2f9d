#pragma once

#include "ControlVector.h"
#include "DiscreteTrajectoryBase.h"

namespace ct {
namespace core {

/**
 * @brief A control trajectory u(t): a DiscreteTrajectoryBase of ControlVector<CONTROL_DIM, SCALAR>.
 *
 * Usage: `ControlTrajectory<1> us(controls, 0.01);`
 */
template <int CONTROL_DIM, typename SCALAR = double>
using ControlTrajectory = DiscreteTrajectoryBase<ControlVector<CONTROL_DIM, SCALAR>, SCALAR>;

}  // namespace core
}  // namespace ct
