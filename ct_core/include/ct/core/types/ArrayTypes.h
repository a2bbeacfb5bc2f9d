#pragma once

#include "ControlMatrix.h"
#include "ControlVector.h"
#include "DiscreteArray.h"
#include "FeedbackMatrix.h"
#include "StateControlMatrix.h"
#include "StateMatrix.h"
#include "StateVector.h"

namespace ct {
namespace core {

/**
 * @brief Arrays of the core vector and matrix types over the stages of a trajectory.
 *
 * Usage: `StateVectorArray<2> xs(K + 1, StateVector<2>::Zero());`
 */
template <int STATE_DIM, typename SCALAR = double>
using StateVectorArray = DiscreteArray<StateVector<STATE_DIM, SCALAR>>;

template <int CONTROL_DIM, typename SCALAR = double>
using ControlVectorArray = DiscreteArray<ControlVector<CONTROL_DIM, SCALAR>>;

template <int STATE_DIM, typename SCALAR = double>
using StateMatrixArray = DiscreteArray<StateMatrix<STATE_DIM, SCALAR>>;

template <int CONTROL_DIM, typename SCALAR = double>
using ControlMatrixArray = DiscreteArray<ControlMatrix<CONTROL_DIM, SCALAR>>;

template <int STATE_DIM, int CONTROL_DIM, typename SCALAR = double>
using StateControlMatrixArray = DiscreteArray<StateControlMatrix<STATE_DIM, CONTROL_DIM, SCALAR>>;

template <int STATE_DIM, int CONTROL_DIM, typename SCALAR = double>
using FeedbackArray = DiscreteArray<FeedbackMatrix<STATE_DIM, CONTROL_DIM, SCALAR>>;

}  // namespace core
}  // namespace ct
