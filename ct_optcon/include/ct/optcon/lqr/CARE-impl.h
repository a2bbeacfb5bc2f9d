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
    const Eigen::Index n = A.rows();
    if (RisDiagonal) {
        if (!R.isDiagonal())
            throw ct::Error("CARE::solve: RisDiagonal is set but R is not diagonal");
        R_inverse = R.diagonal().cwiseInverse().asDiagonal();
    } else {
        R_inverse = R.llt().solve(ControlMatrixT::Identity(R.rows(), R.cols()));
    }
    Eigen::MatrixXd H(2 * n, 2 * n);
    H << A, -B * R_inverse * B.transpose(), -Q, -A.transpose();

    Eigen::MatrixXd X;  // P X1 = X2 with [X1; X2] spanning the stable subspace
    Eigen::MatrixXd X1, X2;
    if (!useIterativeSolver) {
        Eigen::MatrixXd U;
        const int numStable = orderedRealSchur(H, U);
        if (numStable != n) {
            std::ostringstream os;
            os << "CARE::solve: the Hamiltonian has " << numStable << " stable eigenvalues, not "
               << n
               << ": no stabilising solution ((A, B) not stabilisable or (A, Q) with "
                  "unobservable modes on the imaginary axis)";
            throw ct::Error(os.str());
        }
        X1 = U.topLeftCorner(n, n);
        X2 = U.bottomLeftCorner(n, n);
        Eigen::FullPivLU<Eigen::MatrixXd> lu(X1.transpose());
        if (!lu.isInvertible())
            throw ct::Error(
                "CARE::solve: no stabilising solution: the stable subspace of the Hamiltonian is "
                "not "
                "a graph (U11 singular; is (A, B) stabilisable?)");
        P = lu.solve(X2.transpose()).transpose();
    } else {
        Eigen::MatrixXd Z = H, Znext;
        const double dim = static_cast<double>(2 * n);
        bool converged = false;
        for (int iter = 0; iter < 100 && !converged; ++iter) {
            Eigen::PartialPivLU<Eigen::MatrixXd> lu(Z);
            const double det = std::abs(lu.determinant());
            if (!(det > 0.0) || !std::isfinite(det))
                throw ct::Error(
                    "CARE::solve (iterative): the Hamiltonian has eigenvalues on the imaginary "
                    "axis; no stabilising solution");
            const double c = std::pow(det, 1.0 / dim);
            Znext = 0.5 * (Z / c + c * lu.inverse());
            const double change = (Znext - Z).cwiseAbs().colwise().sum().maxCoeff();
            converged = change <= 1e-13 * Znext.cwiseAbs().colwise().sum().maxCoeff();
            Z.swap(Znext);
        }
        if (!converged)
            throw ct::Error(
                "CARE::solve (iterative): the sign iteration did not converge in 100 "
                "iterations");
        const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
        Eigen::MatrixXd lhs(2 * n, n), rhs(2 * n, n);
        lhs << Z.topRightCorner(n, n), Z.bottomRightCorner(n, n) + I;
        rhs << -(Z.topLeftCorner(n, n) + I), -Z.bottomLeftCorner(n, n);
        P = lhs.colPivHouseholderQr().solve(rhs);
    }
    P = (0.5 * (P + P.transpose())).eval();
    if (!P.allFinite())
        throw ct::Error("CARE::solve: the solution is not finite");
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
