#pragma once

#include <Eigen/Core>

namespace ct {
namespace core {

/**
 * @brief An n x n matrix, e.g. the state Jacobian A = df/dx.
 *
 * An alias of the Eigen matrix type, so all of Eigen's API applies and `Eigen::Dynamic` gives a
 * run-time size. Usage: `StateMatrix<2> A = StateMatrix<2>::Identity();`
 */
template <int STATE_DIM, typename SCALAR = double>
using StateMatrix = Eigen::Matrix<SCALAR, STATE_DIM, STATE_DIM>;

}  // namespace core
}  // namespace ct
