#pragma once

#include "DiscreteTrajectoryBase.h"
#include "FeedbackMatrix.h"

namespace ct {
namespace core {

/**
 * @brief A feedback-gain trajectory K(t): a DiscreteTrajectoryBase of FeedbackMatrix<STATE_DIM,
 * CONTROL_DIM, SCALAR>.
 *
 * Usage: `FeedbackTrajectory<2, 1> Ks(gains, 0.01);`
 */
template <int STATE_DIM, int CONTROL_DIM, typename SCALAR = double>
using FeedbackTrajectory =
    DiscreteTrajectoryBase<FeedbackMatrix<STATE_DIM, CONTROL_DIM, SCALAR>, SCALAR>;

}  // namespace core
}  // namespace ct
