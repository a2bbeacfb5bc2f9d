#pragma once

#include "CARE.h"

namespace ct {
namespace optcon {

/**
 * @brief Continuous-time infinite-horizon LQR: min integral x'Qx + u'Ru dt for x' = Ax + Bu,
 * with the optimal law u = -K x, K = R^-1 B' P and P from the CARE.
 * Usage: `LQR<2, 1> lqr; lqr.compute(Q, R, A, B, K);`
 */
template <int STATE_DIM, int CONTROL_DIM>
class LQR {
public:
    using StateMatrixT = Eigen::Matrix<double, STATE_DIM, STATE_DIM>;
    using ControlMatrixT = Eigen::Matrix<double, CONTROL_DIM, CONTROL_DIM>;
    using StateControlMatrixT = Eigen::Matrix<double, STATE_DIM, CONTROL_DIM>;
    using FeedbackMatrixT = Eigen::Matrix<double, CONTROL_DIM, STATE_DIM>;

    //! Writes K (u = -K x); returns true on success, throws on invalid input or no solution.
    bool compute(const StateMatrixT& Q, const ControlMatrixT& R, const StateMatrixT& A,
                 const StateControlMatrixT& B, FeedbackMatrixT& K, bool RisDiagonal = false,
                 bool solveRiccatiIteratively = false) {
        ControlMatrixT Rinv;
        care_.solve(Q, R, A, B, P_, RisDiagonal, Rinv, solveRiccatiIteratively);
        K = Rinv * (B.transpose() * P_);
        return true;
    }
    //! The Riccati matrix P of the last compute().
    const StateMatrixT& riccatiMatrix() const { return P_; }

private:
    CARE<STATE_DIM, CONTROL_DIM> care_;
    StateMatrixT P_;
};

}  // namespace optcon
}  // namespace ct
