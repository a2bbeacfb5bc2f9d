#pragma once

#include <vector>

#include "../problem/LQOCProblem.h"

namespace ct {
namespace optcon {

//! The quadratic model of the cost along an LQ step; see lqStepModel().
struct LQStepModel {
    double slope = 0.0;      //!< grad J'p
    double curvature = 0.0;  //!< p'Hp (0 unless asked for)
    bool finite = true;      //!< every dx_k, du_k is finite
};

/**
 * @brief The slope and curvature of the cost of an LQOCProblem along its step p = (dx, du):
 * grad J'p = sum_k q_k'dx_k + r_k'du_k and p'Hp = sum_k dx_k'Q_k dx_k + 2 du_k'P_k dx_k +
 * du_k'R_k du_k (k = K: dx_K'Q_K dx_K only), the terms of the merit function's directional
 * derivative and penalty rule (MeritFunction). Soft general rows that the linearisation point
 * violates add their penalty's slope +-(z + Z v)(C dx + D du) and curvature Z (C dx + D du)^2
 * (the merit function contains the penalty too).
 *
 * With fixedInitialState the step's dx_0 is left out (treated as 0): a new initial state is taken
 * in full at every step size, so it is not part of the derivative along the step. Without
 * withCurvature only the slope is formed (p'Hp costs O(K n^2), the slope O(K n)). Allocates
 * nothing. Usage: `LQStepModel m = lqStepModel(lq, solver.getSolutionState(),
 * solver.getSolutionControl(), false);`
 */
template <int STATE_DIM, int CONTROL_DIM>
LQStepModel lqStepModel(const LQOCProblem<STATE_DIM, CONTROL_DIM>& lq,
                        const std::vector<Eigen::Matrix<double, STATE_DIM, 1>>& dx,
                        const std::vector<Eigen::Matrix<double, CONTROL_DIM, 1>>& du,
                        bool fixedInitialState, bool withCurvature = true);

}  // namespace optcon
}  // namespace ct

#include "LQStepModel-impl.h"
