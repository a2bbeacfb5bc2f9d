#pragma once

#include <iostream>
#include <sstream>

#include "CARE-impl.h"

namespace ct {
namespace optcon {

template <int N, int M>
typename DARE<N, M>::StateMatrixT DARE<N, M>::computeSteadyStateRiccatiMatrix(
    const StateMatrixT& Q, const ControlMatrixT& R, const StateMatrixT& A,
    const StateControlMatrixT& B, FeedbackMatrixT& K, bool verbose, double eps, int maxIter) const {
    return computeSteadyStateRiccatiMatrix(Q, R, A, B, Q, K, verbose, eps, maxIter);
}

template <int N, int M>
typename DARE<N, M>::StateMatrixT DARE<N, M>::computeSteadyStateRiccatiMatrix(
    const StateMatrixT& Q, const ControlMatrixT& R, const StateMatrixT& A,
    const StateControlMatrixT& B, StateMatrixT P, FeedbackMatrixT& K, bool verbose, double eps,
    int maxIter) const {
    lqr_detail::checkRiccatiInput(Q, R, A, B, "DARE::computeSteadyStateRiccatiMatrix");
    core::checkShape(P, A.rows(), A.rows(), "DARE::computeSteadyStateRiccatiMatrix", "initial P");
    double change = 0.0;
    for (int iter = 1; iter <= maxIter; ++iter) {
        K = gain(R, A, B, P);
        StateMatrixT Pnext = Q + A.transpose() * P * (A + B * K);
        Pnext = (0.5 * (Pnext + Pnext.transpose())).eval();
        change = (Pnext - P).cwiseAbs().maxCoeff();
        P = Pnext;
        if (!P.allFinite())
            throw ct::Error("DARE: the Riccati iteration diverged (is (A, B) stabilisable?)");
        if (change < eps) {
            K = gain(R, A, B, P);
            if (verbose)
                std::cout << "DARE: converged after " << iter << " iterations\n";
            return P;
        }
    }
    std::ostringstream os;
    os << "DARE: no convergence in " << maxIter << " iterations (last change " << change << ", eps "
       << eps << "); is (A, B) stabilisable?";
    throw ct::Error(os.str());
}

template <int N, int M>
typename DARE<N, M>::StateMatrixT DARE<N, M>::solveDoubling(
    const StateMatrixT& Q, const ControlMatrixT& R, const StateMatrixT& A,
    const StateControlMatrixT& B, FeedbackMatrixT& K, double eps, int maxIter) const {
    lqr_detail::checkRiccatiInput(Q, R, A, B, "DARE::solveDoubling");
    const Eigen::Index n = A.rows();
    // SDA: A_{k+1} = A_k W A_k, G_{k+1} = G_k + A_k W G_k A_k', H_{k+1} = H_k + A_k' H_k W A_k,
    // with W = (I + G_k H_k)^-1; H_k converges to P.
    StateMatrixT Ak = A, Gk = B * R.llt().solve(B.transpose()), Hk = Q;
    const StateMatrixT I = StateMatrixT::Identity(n, n);
    for (int iter = 1; iter <= maxIter; ++iter) {
        Eigen::PartialPivLU<StateMatrixT> W(I + Gk * Hk);
        const StateMatrixT WA = W.solve(Ak);
        const StateMatrixT WG = W.solve(Gk);
        const StateMatrixT Hnext = Hk + Ak.transpose() * Hk * WA;
        const StateMatrixT Gnext = Gk + Ak * WG * Ak.transpose();
        const StateMatrixT Anext = Ak * WA;
        const double change = (Hnext - Hk).cwiseAbs().maxCoeff();
        Hk = 0.5 * (Hnext + Hnext.transpose());
        Gk = 0.5 * (Gnext + Gnext.transpose());
        Ak = Anext;
        if (!Hk.allFinite())
            throw ct::Error("DARE::solveDoubling: diverged (is (A, B) stabilisable?)");
        if (change <= eps * std::max(1.0, Hk.cwiseAbs().maxCoeff())) {
            K = gain(R, A, B, Hk);
            return Hk;
        }
    }
    std::ostringstream os;
    os << "DARE::solveDoubling: no convergence in " << maxIter << " iterations";
    throw ct::Error(os.str());
}

template <int N, int M>
double DARE<N, M>::residual(const StateMatrixT& Q, const ControlMatrixT& R, const StateMatrixT& A,
                            const StateControlMatrixT& B, const StateMatrixT& P) {
    const StateMatrixT res = Q + A.transpose() * P * (A + B * gain(R, A, B, P)) - P;
    return res.cwiseAbs().maxCoeff();
}

template <int N, int M>
typename DARE<N, M>::FeedbackMatrixT DARE<N, M>::gain(const ControlMatrixT& R,
                                                      const StateMatrixT& A,
                                                      const StateControlMatrixT& B,
                                                      const StateMatrixT& P) {
    const ControlMatrixT H = R + B.transpose() * P * B;
    return -H.llt().solve(B.transpose() * P * A);
}

}  // namespace optcon
}  // namespace ct
