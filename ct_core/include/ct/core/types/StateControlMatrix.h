#pragma once

#include <Eigen/Core>

namespace ct {
namespace core {

/**
 * @brief An n x m matrix, e.g. the input Jacobian B = df/du.
 *
 * An alias of the Eigen matrix type, so all of Eigen's API applies and `Eigen::Dynamic` gives a
 * run-time size. Usage: `StateControlMatrix<2, 1> B; B << 0, 1;`
 */
template <int STATE_DIM, int CONTROL_DIM, typename SCALAR = double>
using StateControlMatrix = Eigen::Matrix<SCALAR, STATE_DIM, CONTROL_DIM>;

}  // namespace core
}  // namespace ct
