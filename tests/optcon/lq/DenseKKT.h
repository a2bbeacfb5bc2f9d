#pragma once

// The dense KKT solve of an LQOCProblem: an independent reference for the Riccati solver.

#include <ct/optcon/problem/LQOCProblem.h>
#include <Eigen/Dense>

namespace ct_test {

//! Returns z = [dx_0 .. dx_K, du_0 .. du_{K-1}] minimising the LQ cost subject to the dynamics
//! and dx_0 = dx0, from one dense symmetric-indefinite solve of the KKT system.
template <int N, int M>
Eigen::VectorXd denseKKT(const ct::optcon::LQOCProblem<N, M>& p) {
    const int n = p.stateDim(), m = p.controlDim(), K = p.getNumberOfStages();
    const int nz = (K + 1) * n + K * m, nc = (K + 1) * n;
    auto xi = [&](int k) { return k * n; };
    auto ui = [&](int k) { return (K + 1) * n + k * m; };
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(nz, nz), C = Eigen::MatrixXd::Zero(nc, nz);
    Eigen::VectorXd g = Eigen::VectorXd::Zero(nz), c = Eigen::VectorXd::Zero(nc);
    for (int k = 0; k <= K; ++k) {
        H.block(xi(k), xi(k), n, n) = p.Q_[k];
        g.segment(xi(k), n) = p.qv_[k];
    }
    for (int k = 0; k < K; ++k) {
        H.block(ui(k), ui(k), m, m) = p.R_[k];
        H.block(ui(k), xi(k), m, n) = p.P_[k];
        H.block(xi(k), ui(k), n, m) = p.P_[k].transpose();
        g.segment(ui(k), m) = p.rv_[k];
    }
    C.block(0, 0, n, n).setIdentity();
    c.head(n) = p.dx0_;
    for (int k = 0; k < K; ++k) {
        const int row = (k + 1) * n;
        C.block(row, xi(k + 1), n, n).setIdentity();
        C.block(row, xi(k), n, n) = -p.A_[k];
        C.block(row, ui(k), n, m) = -p.B_[k];
        c.segment(row, n) = p.b_[k];
    }
    Eigen::MatrixXd KKT = Eigen::MatrixXd::Zero(nz + nc, nz + nc);
    KKT.topLeftCorner(nz, nz) = H;
    KKT.topRightCorner(nz, nc) = C.transpose();
    KKT.bottomLeftCorner(nc, nz) = C;
    Eigen::VectorXd rhs(nz + nc);
    rhs << -g, c;
    const Eigen::VectorXd sol = KKT.fullPivLu().solve(rhs);
    return sol.head(nz);
}

}  // namespace ct_test
