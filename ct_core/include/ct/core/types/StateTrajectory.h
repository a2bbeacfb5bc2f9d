#pragma once

#include "DiscreteTrajectoryBase.h"
#include "StateVector.h"

namespace ct {
namespace core {

/**
 * @brief A state trajectory x(t): a DiscreteTrajectoryBase of StateVector<STATE_DIM, SCALAR>.
 *
 * Usage: `StateTrajectory<2> xs(ts, states, LIN);`
 */
template <int STATE_DIM, typename SCALAR = double>
using StateTrajectory = DiscreteTrajectoryBase<StateVector<STATE_DIM, SCALAR>, SCALAR>;

}  // namespace core
}  // namespace ct
