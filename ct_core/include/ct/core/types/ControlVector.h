#pragma once

#include <Eigen/Core>

namespace ct {
namespace core {

/**
 * @brief A control input u in R^m (column vector).
 *
 * An alias of the Eigen matrix type, so all of Eigen's API applies and `Eigen::Dynamic` gives a
 * run-time size. Usage: `ControlVector<1> u; u << 0.5;`
 */
template <int CONTROL_DIM, typename SCALAR = double>
using ControlVector = Eigen::Matrix<SCALAR, CONTROL_DIM, 1>;

}  // namespace core
}  // namespace ct
