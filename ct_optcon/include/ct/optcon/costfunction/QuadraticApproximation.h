#pragma once

#include <Eigen/Core>

namespace ct {
namespace optcon {

/**
 * @brief The second-order expansion of a scalar cost L(x, u) at a point:
 * L(x + dx, u + du) ~ value + lx' dx + lu' du + 1/2 dx' lxx dx + du' lux dx + 1/2 du' luu du.
 * Usage: `approx.setZero(n, m); term.addQuadraticApproximation(x, u, t, 1.0, approx);`
 */
template <int STATE_DIM, int CONTROL_DIM>
struct QuadraticApproximation {
    double value = 0.0;
    Eigen::Matrix<double, STATE_DIM, 1> lx;
    Eigen::Matrix<double, CONTROL_DIM, 1> lu;
    Eigen::Matrix<double, STATE_DIM, STATE_DIM> lxx;
    Eigen::Matrix<double, CONTROL_DIM, CONTROL_DIM> luu;
    Eigen::Matrix<double, CONTROL_DIM, STATE_DIM> lux;

    void setZero(int stateDim, int controlDim) {
        value = 0.0;
        lx.setZero(stateDim);
        lu.setZero(controlDim);
        lxx.setZero(stateDim, stateDim);
        luu.setZero(controlDim, controlDim);
        lux.setZero(controlDim, stateDim);
    }
};

}  // namespace optcon
}  // namespace ct
