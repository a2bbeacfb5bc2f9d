#pragma once

#include <Eigen/Core>

namespace ct {
namespace core {

/**
 * @brief An m x n feedback gain K, as in u = K x.
 *
 * An alias of the Eigen matrix type, so all of Eigen's API applies and `Eigen::Dynamic` gives a
 * run-time size. Usage: `FeedbackMatrix<2, 1> K; K << -1, -2;`
 */
template <int STATE_DIM, int CONTROL_DIM, typename SCALAR = double>
using FeedbackMatrix = Eigen::Matrix<SCALAR, CONTROL_DIM, STATE_DIM>;

}  // namespace core
}  // namespace ct
