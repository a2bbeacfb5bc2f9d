#pragma once

#include <Eigen/Core>

namespace ct {
namespace core {

/**
 * @brief A state x in R^n (column vector).
 *
 * An alias of the Eigen matrix type, so all of Eigen's API applies and `Eigen::Dynamic` gives a
 * run-time size. Usage: `StateVector<4> x = StateVector<4>::Zero();`
 */
template <int STATE_DIM, typename SCALAR = double>
using StateVector = Eigen::Matrix<SCALAR, STATE_DIM, 1>;

}  // namespace core
}  // namespace ct
