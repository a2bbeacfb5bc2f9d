#pragma once

#include <cmath>
#include <sstream>

#include <ct/core/common/Checks.h>

#include "../common/MatrixChecks.h"
#include "OrderedSchur.h"

namespace ct {
namespace optcon {

namespace lqr_detail {
template <typename QT, typename RT, typename AT, typename BT>
void checkRiccatiInput(const QT& Q, const RT& R, const AT& A, const BT& B, const char* where) {
    const Eigen::Index n = A.rows(), m = B.cols();
    core::checkShape(A, n, n, where, "A");
    core::checkShape(B, n, m, where, "B");
    core::checkShape(Q, n, n, where, "Q");
    core::checkShape(R, m, m, where, "R");
    core::checkFinite(A, where, "A");
    core::checkFinite(B, where, "B");
    checkWeight(Q, 0.0, where, "Q");
    checkWeight(R, 1e-300, where, "R");
}
}  // namespace lqr_detail

template <int N, int M>
bool CARE<N, M>::solve(const StateMatrixT& Q, const ControlMatrixT& R, const StateMatrixT& A,
                       const StateControlMatrixT& B, StateMatrixT& P, bool RisDiagonal,
                       ControlMatrixT& R_inverse, bool useIterativeSolver) const {
    const char* where = "CARE::solve";
    lqr_detail::checkRiccatiInput(Q, R, A, B, where);
    if (RisDiagonal) {
        if (!R.isDiagonal())
            throw ct::Error("CARE::solve: RisDiagonal is set but R is not diagonal");
        R_inverse = R.diagonal().cwiseInverse().asDiagonal();
    } else {
        R_inverse = R.llt().solve(ControlMatrixT::Identity(R.rows(), R.cols()));
    }
    // The factorisations run on dynamic matrices in libct_optcon, compiled once for all sizes.
    Eigen::MatrixXd Pd;
    solveCAREHamiltonian(A, B * R_inverse * B.transpose(), Q, useIterativeSolver, Pd);
    P = Pd;
    return true;
}

template <int N, int M>
typename CARE<N, M>::StateMatrixT CARE<N, M>::computeSteadyStateRiccatiMatrix(
    const StateMatrixT& Q, const ControlMatrixT& R, const StateMatrixT& A,
    const StateControlMatrixT& B, bool RisDiagonal, bool useIterativeSolver) const {
    StateMatrixT P;
    ControlMatrixT Rinv;
    solve(Q, R, A, B, P, RisDiagonal, Rinv, useIterativeSolver);
    return P;
}

template <int N, int M>
double CARE<N, M>::residual(const StateMatrixT& Q, const ControlMatrixT& R, const StateMatrixT& A,
                            const StateControlMatrixT& B, const StateMatrixT& P) {
    const StateMatrixT res =
        A.transpose() * P + P * A - P * B * R.llt().solve(B.transpose() * P) + Q;
    return res.cwiseAbs().maxCoeff();
}

}  // namespace optcon
}  // namespace ct
