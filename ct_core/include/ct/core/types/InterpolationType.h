#pragma once

namespace ct {
namespace core {

/**
 * @brief How a trajectory is evaluated between its samples.
 *
 * ZOH: zero-order hold, x(t) = x_k for t_k <= t < t_{k+1}. LIN: linear,
 * x(t) = x_k + (t - t_k)/(t_{k+1} - t_k) (x_{k+1} - x_k). Usage: `traj.setInterpolationType(LIN);`
 */
enum InterpolationType { ZOH = 0, LIN = 1 };

}  // namespace core
}  // namespace ct
