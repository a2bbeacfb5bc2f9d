#pragma once

#include <Eigen/Core>

namespace ct {
namespace core {

/**
 * @brief An m x m matrix, e.g. the control weight R.
 *
 * An alias of the Eigen matrix type, so all of Eigen's API applies and `Eigen::Dynamic` gives a
 * run-time size. Usage: `ControlMatrix<1> R = ControlMatrix<1>::Identity();`
 */
template <int CONTROL_DIM, typename SCALAR = double>
using ControlMatrix = Eigen::Matrix<SCALAR, CONTROL_DIM, CONTROL_DIM>;

}  // namespace core
}  // namespace ct
