#pragma once

// Random, well-posed LQ problems for the LQ solver tests: Q, R positive definite, A near I.

#include <ct/optcon/problem/LQOCProblem.h>
#include <memory>
#include <random>

namespace ct_test {

template <int N, int M>
std::shared_ptr<ct::optcon::LQOCProblem<N, M>> randomProblem(int K, int n, int m, unsigned seed) {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> d(-1.0, 1.0);
    auto rnd = [&](int r, int c) {
        return Eigen::MatrixXd::NullaryExpr(r, c, [&] { return d(gen); }).eval();
    };
    auto p = std::make_shared<ct::optcon::LQOCProblem<N, M>>(K, n, m);
    for (int k = 0; k <= K; ++k) {
        const Eigen::MatrixXd Lq = rnd(n, n);
        p->Q_[k] = Lq * Lq.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
        p->qv_[k] = rnd(n, 1);
        if (k == K)
            break;
        p->A_[k] = Eigen::MatrixXd::Identity(n, n) + 0.3 * rnd(n, n);
        p->B_[k] = rnd(n, m);
        p->b_[k] = 0.1 * rnd(n, 1);
        const Eigen::MatrixXd Lr = rnd(m, m);
        p->R_[k] = Lr * Lr.transpose() + Eigen::MatrixXd::Identity(m, m);
        p->P_[k] = 0.1 * rnd(m, n);
        p->rv_[k] = rnd(m, 1);
    }
    p->dx0_ = rnd(n, 1);
    return p;
}

}  // namespace ct_test
