#pragma once

// A constrained LQOCProblem written out as one dense QP over w = [dx_0..dx_K, du_0..du_{K-1},
// soft violations], and the optimality certificate of a candidate active set: the dense
// equality-constrained KKT solve with the active bounds held as equalities, whose solution is the
// optimum iff its multipliers are >= 0 and the inactive bounds hold (convex QP). Independent of
// the Riccati code: an oracle for RiccatiIPMSolver.

#include <ct/optcon/problem/LQOCProblem.h>
#include <Eigen/Dense>
#include <cmath>
#include <vector>

namespace ct_test {

struct DenseQP {
    Eigen::MatrixXd H, E;  // cost Hessian; equality rows (x_0 = dx0, dynamics)
    Eigen::VectorXd g, e;  // cost gradient; E w = e
    Eigen::MatrixXd G;     // inequality rows: G w >= h
    Eigen::VectorXd h;
    std::vector<int> stage, row, side;  // for each inequality: stage, row in stage, 0 lower/1 upper
    int numPrimal = 0;                  // the dx, du part of w
};

//! The rows of stage k in RiccatiIPMSolver's order: [n state, m input (k < K), general].
template <int N, int M>
DenseQP buildDenseQP(const ct::optcon::LQOCProblem<N, M>& p) {
    const int n = p.stateDim(), m = p.controlDim(), K = p.getNumberOfStages();
    const int np = (K + 1) * n + K * m;
    auto xi = [&](int k) { return k * n; };
    auto ui = [&](int k) { return (K + 1) * n + k * m; };
    struct Bound {
        Eigen::VectorXd row;  // coefficients on the primal part
        double lo, hi, Z, z;
        int stage, index;
    };
    std::vector<Bound> bounds;
    for (int k = 0; k <= K; ++k) {
        const std::size_t i = static_cast<std::size_t>(k);
        int r = 0;
        for (int j = 0; j < n; ++j, ++r)
            if (p.isBoxConstrained() && k > 0) {
                Eigen::VectorXd a = Eigen::VectorXd::Zero(np);
                a(xi(k) + j) = 1.0;
                bounds.push_back({a, p.x_lb_[i](j), p.x_ub_[i](j),
                                  p.hasSoftBoxConstraints() ? p.x_soft_Z_[i](j) : 0.0,
                                  p.hasSoftBoxConstraints() ? p.x_soft_z_[i](j) : 0.0, k, r});
            }
        if (k < K)
            for (int j = 0; j < m; ++j, ++r)
                if (p.isBoxConstrained()) {
                    Eigen::VectorXd a = Eigen::VectorXd::Zero(np);
                    a(ui(k) + j) = 1.0;
                    bounds.push_back({a, p.u_lb_[i](j), p.u_ub_[i](j),
                                      p.hasSoftBoxConstraints() ? p.u_soft_Z_[i](j) : 0.0,
                                      p.hasSoftBoxConstraints() ? p.u_soft_z_[i](j) : 0.0, k, r});
                }
        for (int l = 0; l < p.getNumberOfGeneralConstraints(k); ++l, ++r) {
            Eigen::VectorXd a = Eigen::VectorXd::Zero(np);
            a.segment(xi(k), n) = p.C_[i].row(l).transpose();
            if (k < K)
                a.segment(ui(k), m) = p.D_[i].row(l).transpose();
            bounds.push_back({a, p.d_lb_[i](l), p.d_ub_[i](l),
                              p.hasSoftGeneralConstraints() ? p.d_soft_Z_[i](l) : 0.0,
                              p.hasSoftGeneralConstraints() ? p.d_soft_z_[i](l) : 0.0, k, r});
        }
    }
    // One violation variable per finite side of a soft bound.
    int numSoft = 0;
    for (const auto& b : bounds)
        if (b.Z > 0 || b.z > 0)
            numSoft += int(std::isfinite(b.lo)) + int(std::isfinite(b.hi));
    const int nw = np + numSoft;
    DenseQP qp;
    qp.numPrimal = np;
    qp.H = Eigen::MatrixXd::Zero(nw, nw);
    qp.g = Eigen::VectorXd::Zero(nw);
    for (int k = 0; k <= K; ++k) {
        qp.H.block(xi(k), xi(k), n, n) = p.Q_[k];
        qp.g.segment(xi(k), n) = p.qv_[k];
        if (k == K)
            break;
        qp.H.block(ui(k), ui(k), m, m) = p.R_[k];
        qp.H.block(ui(k), xi(k), m, n) = p.P_[k];
        qp.H.block(xi(k), ui(k), n, m) = p.P_[k].transpose();
        qp.g.segment(ui(k), m) = p.rv_[k];
    }
    qp.E = Eigen::MatrixXd::Zero((K + 1) * n, nw);
    qp.e = Eigen::VectorXd::Zero((K + 1) * n);
    qp.E.block(0, 0, n, n).setIdentity();
    qp.e.head(n) = p.dx0_;
    for (int k = 0; k < K; ++k) {
        const int r = (k + 1) * n;
        qp.E.block(r, xi(k + 1), n, n).setIdentity();
        qp.E.block(r, xi(k), n, n) = -p.A_[k];
        qp.E.block(r, ui(k), n, m) = -p.B_[k];
        qp.e.segment(r, n) = p.b_[k];
    }
    std::vector<Eigen::VectorXd> rows;
    std::vector<double> rhs;
    int v = np;
    for (const auto& b : bounds) {
        const bool soft = b.Z > 0 || b.z > 0;
        for (int side = 0; side < 2; ++side) {
            const double bound = side == 0 ? b.lo : b.hi;
            if (!std::isfinite(bound))
                continue;
            const double sign = side == 0 ? 1.0 : -1.0;
            Eigen::VectorXd a = Eigen::VectorXd::Zero(nw);
            a.head(np) = sign * b.row;
            if (soft) {
                a(v) = 1.0;  // a'w + violation >= sign * bound
                qp.H(v, v) = b.Z;
                qp.g(v) = b.z;
                Eigen::VectorXd pos = Eigen::VectorXd::Zero(nw);
                pos(v) = 1.0;  // violation >= 0
                rows.push_back(pos);
                rhs.push_back(0.0);
                qp.stage.push_back(b.stage);
                qp.row.push_back(b.index);
                qp.side.push_back(side + 2);  // 2, 3: the violation's own bound
                ++v;
            }
            rows.push_back(a);
            rhs.push_back(sign * bound);
            qp.stage.push_back(b.stage);
            qp.row.push_back(b.index);
            qp.side.push_back(side);
        }
    }
    qp.G = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(rows.size()), nw);
    qp.h = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(rows.size()));
    for (std::size_t r = 0; r < rows.size(); ++r) {
        qp.G.row(static_cast<Eigen::Index>(r)) = rows[r].transpose();
        qp.h(static_cast<Eigen::Index>(r)) = rhs[r];
    }
    return qp;
}

struct Certificate {
    Eigen::VectorXd w;           // the solution with the active set held
    double minMultiplier = 0.0;  // of the active bounds (>= 0 at the optimum)
    double maxViolation = 0.0;   // of the inactive bounds (<= 0 at the optimum)
    double objective = 0.0;
};

//! The dense KKT solve with the inequalities `active` held as equalities.
inline Certificate certify(const DenseQP& qp, const std::vector<bool>& active) {
    const Eigen::Index nw = qp.H.rows(), ne = qp.E.rows();
    int na = 0;
    for (bool a : active)
        na += a ? 1 : 0;
    const Eigen::Index nc = ne + na;
    Eigen::MatrixXd A(nc, nw);
    Eigen::VectorXd b(nc);
    A.topRows(ne) = qp.E;
    b.head(ne) = qp.e;
    Eigen::Index r = ne;
    for (std::size_t i = 0; i < active.size(); ++i)
        if (active[i]) {
            A.row(r) = qp.G.row(static_cast<Eigen::Index>(i));
            b(r++) = qp.h(static_cast<Eigen::Index>(i));
        }
    Eigen::MatrixXd KKT = Eigen::MatrixXd::Zero(nw + nc, nw + nc);
    KKT.topLeftCorner(nw, nw) = qp.H;
    KKT.topRightCorner(nw, nc) = -A.transpose();
    KKT.bottomLeftCorner(nc, nw) = A;
    Eigen::VectorXd rhs(nw + nc);
    rhs << -qp.g, b;
    const Eigen::VectorXd sol = KKT.fullPivLu().solve(rhs);
    Certificate c;
    c.w = sol.head(nw);
    // H w + g - A' nu = 0: nu of an active inequality must be >= 0.
    c.minMultiplier = na > 0 ? sol.tail(na).minCoeff() : 0.0;
    c.maxViolation = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < active.size(); ++i)
        if (!active[i])
            c.maxViolation =
                std::max(c.maxViolation, qp.h(static_cast<Eigen::Index>(i)) -
                                             qp.G.row(static_cast<Eigen::Index>(i)).dot(c.w));
    c.objective = 0.5 * c.w.dot(qp.H * c.w) + qp.g.dot(c.w);
    return c;
}

}  // namespace ct_test
