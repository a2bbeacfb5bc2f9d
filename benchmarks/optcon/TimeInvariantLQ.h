#pragma once

// The stage data shared by the LQ benchmarks' problems.

#include <ct/optcon/problem/LQOCProblem.h>

namespace ct_bench {

//! Every stage of p: Q = I, R = I, the given A and B, and q, r, 0.01 b drawn from rnd(rows, cols)
//! (in the order q_k, b_k, r_k for k = 0..K-1, then q_K).
template <typename Problem, typename Random>
void fillTimeInvariant(Problem& p, const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                       Random& rnd) {
    const int K = p.getNumberOfStages(), n = p.stateDim(), m = p.controlDim();
    for (int k = 0; k <= K; ++k) {
        p.Q_[k] = Eigen::MatrixXd::Identity(n, n);
        p.qv_[k] = rnd(n, 1);
        if (k == K)
            break;
        p.A_[k] = A;
        p.B_[k] = B;
        p.b_[k] = 0.01 * rnd(n, 1);
        p.R_[k] = Eigen::MatrixXd::Identity(m, m);
        p.rv_[k] = rnd(m, 1);
    }
}

}  // namespace ct_bench
