#pragma once

// Newton's method on the KKT conditions of the full-space discretised optimal control problem,
//   min dt sum_{k<K} (x_k - x*)'Q(x_k - x*) + (u_k - u*)'R(u_k - u*) + (x_K - x*)'Q_f(x_K - x*)
//   s.t. x_0 = x0, x_{k+1} = F(x_k, u_k)  (F: one classical RK4 step of x' = f(x, u) over dt),
// written here independently of ct's integrators, linearizers and solvers: the reference optimum
// that the Gauss-Newton shooting solvers must reach. Jacobians of F by Eigen's forward AD, the
// Hessians of lambda'F by central differences of the AD gradient (they only steer Newton's
// steps; the converged point is set by the exact defects and AD Jacobians), one sparse LU solve
// of the whole KKT system per step.

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <unsupported/Eigen/AutoDiff>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace ct_test {

//! Dynamics: `template <class T> void operator()(const Eigen::Matrix<T, N + M, 1>& z,
//! Eigen::Matrix<T, N, 1>& dx) const` with z = [x; u].
template <int N, int M, class Dynamics>
class FullSpaceNewton {
public:
    static constexpr int NZ = N + M;
    using StateT = Eigen::Matrix<double, N, 1>;
    using ControlT = Eigen::Matrix<double, M, 1>;
    using StageT = Eigen::Matrix<double, NZ, 1>;

    struct Weights {
        StateT q, qf, xTarget;  // diagonals of Q and Q_f
        ControlT r, uTarget;    // diagonal of R
    };

    FullSpaceNewton(Dynamics f, double dt, int K, const StateT& x0, const Weights& w)
        : f_(f), dt_(dt), K_(K), x0_(x0), w_(w) {}

    int numVariables() const { return (K_ + 1) * N + K_ * M; }
    // w = [x_0 .. x_K, u_0 .. u_{K-1}]
    int xIndex(int k) const { return k * N; }
    int uIndex(int k) const { return (K_ + 1) * N + k * M; }

    //! One RK4 step from z = [x; u], scalar statements only (Eigen's AutoDiffScalar inside
    //! vector expressions can keep references to temporaries).
    template <class T>
    Eigen::Matrix<T, N, 1> step(const Eigen::Matrix<T, NZ, 1>& z) const {
        using XT = Eigen::Matrix<T, N, 1>;
        using ZT = Eigen::Matrix<T, NZ, 1>;
        auto rate = [&](const XT& x) {
            ZT zz = z;
            for (int i = 0; i < N; ++i)
                zz(i) = x(i);
            XT dx;
            f_(zz, dx);
            return dx;
        };
        auto axpy = [](const XT& a, double h, const XT& b) {
            XT out;
            for (int i = 0; i < N; ++i)
                out(i) = a(i) + T(h) * b(i);
            return out;
        };
        XT x;
        for (int i = 0; i < N; ++i)
            x(i) = z(i);
        const XT k1 = rate(x);
        const XT k2 = rate(axpy(x, dt_ / 2, k1));
        const XT k3 = rate(axpy(x, dt_ / 2, k2));
        const XT k4 = rate(axpy(x, dt_, k3));
        XT next;
        for (int i = 0; i < N; ++i)
            next(i) = x(i) + T(dt_ / 6) * (k1(i) + T(2.0) * k2(i) + T(2.0) * k3(i) + k4(i));
        return next;
    }

    //! [A B] = dF/d[x; u] by forward AD.
    Eigen::Matrix<double, N, NZ> stepJacobian(const StageT& z) const {
        using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, NZ, 1>>;
        Eigen::Matrix<AD, NZ, 1> za;
        for (int i = 0; i < NZ; ++i)
            za(i) = AD(z(i), NZ, i);
        const Eigen::Matrix<AD, N, 1> y = step(za);
        Eigen::Matrix<double, N, NZ> J;
        for (int i = 0; i < N; ++i)
            J.row(i) = y(i).derivatives().transpose();
        return J;
    }

    //! The Hessian of lambda'F at z, central differences of the AD gradient J'lambda.
    Eigen::Matrix<double, NZ, NZ> weightedHessian(const StageT& z, const StateT& lambda) const {
        Eigen::Matrix<double, NZ, NZ> H;
        for (int j = 0; j < NZ; ++j) {
            const double h = 1e-5 * std::max(1.0, std::abs(z(j)));
            StageT zp = z, zm = z;
            zp(j) += h;
            zm(j) -= h;
            H.col(j) =
                (stepJacobian(zp).transpose() * lambda - stepJacobian(zm).transpose() * lambda) /
                (2 * h);
        }
        return 0.5 * (H + H.transpose());
    }

    StageT stage(const Eigen::VectorXd& w, int k) const {
        StageT z;
        z << w.segment<N>(xIndex(k)), w.segment<M>(uIndex(k));
        return z;
    }

    double cost(const Eigen::VectorXd& w) const {
        double J = 0.0;
        for (int k = 0; k < K_; ++k) {
            const StateT dx = w.segment<N>(xIndex(k)) - w_.xTarget;
            const ControlT du = w.segment<M>(uIndex(k)) - w_.uTarget;
            J += dt_ * (dx.cwiseProduct(w_.q).dot(dx) + du.cwiseProduct(w_.r).dot(du));
        }
        const StateT dx = w.segment<N>(xIndex(K_)) - w_.xTarget;
        return J + dx.cwiseProduct(w_.qf).dot(dx);
    }

    Eigen::VectorXd costGradient(const Eigen::VectorXd& w) const {
        Eigen::VectorXd g(numVariables());
        for (int k = 0; k <= K_; ++k) {
            const StateT& q = k < K_ ? w_.q : w_.qf;
            const double s = k < K_ ? 2 * dt_ : 2.0;
            g.segment<N>(xIndex(k)) = s * q.cwiseProduct(w.segment<N>(xIndex(k)) - w_.xTarget);
        }
        for (int k = 0; k < K_; ++k)
            g.segment<M>(uIndex(k)) =
                2 * dt_ * w_.r.cwiseProduct(w.segment<M>(uIndex(k)) - w_.uTarget);
        return g;
    }

    //! c_0 = x_0 - x0, c_{k+1} = x_{k+1} - F(x_k, u_k).
    Eigen::VectorXd defects(const Eigen::VectorXd& w) const {
        Eigen::VectorXd c((K_ + 1) * N);
        c.head<N>() = w.segment<N>(0) - x0_;
        for (int k = 0; k < K_; ++k)
            c.segment<N>((k + 1) * N) = w.segment<N>(xIndex(k + 1)) - step(stage(w, k));
        return c;
    }

    /**
     * First-order optimality at w without multipliers: lambda from the state rows of the
     * Lagrangian's gradient (lambda_K = -g_{x_K}, lambda_k = -g_{x_k} + A_k'lambda_{k+1}), then
     * the control rows g_{u_k} - B_k'lambda_{k+1} (entry k M + i), which vanish at a stationary
     * point; at a control held at a bound they are that bound's multiplier.
     */
    Eigen::VectorXd reducedGradient(const Eigen::VectorXd& w) const {
        const Eigen::VectorXd g = costGradient(w);
        Eigen::VectorXd r(K_ * M);
        StateT lambda = -g.segment<N>(xIndex(K_));
        for (int k = K_ - 1; k >= 0; --k) {
            const Eigen::Matrix<double, N, NZ> J = stepJacobian(stage(w, k));
            r.segment<M>(k * M) =
                g.segment<M>(uIndex(k)) - J.template rightCols<M>().transpose() * lambda;
            lambda = -g.segment<N>(xIndex(k)) + J.template leftCols<N>().transpose() * lambda;
        }
        return r;
    }
    //! The largest reduced-gradient entry of the controls that are not held (fixControl).
    double reducedGradientNorm(const Eigen::VectorXd& w) const {
        Eigen::VectorXd r = reducedGradient(w);
        for (const auto& f : fixed_)
            r(f.k * M + f.i) = 0.0;
        return r.cwiseAbs().maxCoeff();
    }

    //! Holds control i of stage k at `value` in solve() (an active bound of a constrained NLP).
    void fixControl(int k, int i, double value) { fixed_.push_back({k, i, value}); }

    /**
     * Full Newton steps on the KKT system from w (multipliers from zero) until the defects are
     * below 1e-12 and the reduced gradient below `tolerance`; returns the number of steps.
     * Throws if it does not converge in maxSteps, so a reference that is not an optimum cannot
     * pass a test.
     */
    int solve(Eigen::VectorXd& w, double tolerance, int maxSteps = 50) const {
        const int nw = numVariables(), nd = (K_ + 1) * N;
        const int nc = nd + static_cast<int>(fixed_.size());
        Eigen::VectorXd lambda = Eigen::VectorXd::Zero(nc);
        for (int it = 0; it <= maxSteps; ++it) {
            Eigen::VectorXd c(nc);
            c.head(nd) = defects(w);
            for (std::size_t f = 0; f < fixed_.size(); ++f)
                c(nd + static_cast<int>(f)) =
                    w(uIndex(fixed_[f].k) + fixed_[f].i) - fixed_[f].value;
            if (c.cwiseAbs().maxCoeff() < 1e-12 && reducedGradientNorm(w) < tolerance)
                return it;
            if (it == maxSteps)
                break;
            std::vector<Eigen::Triplet<double>> t;
            for (int k = 0; k <= K_; ++k) {  // cost Hessian (diagonal)
                const StateT& q = k < K_ ? w_.q : w_.qf;
                const double s = k < K_ ? 2 * dt_ : 2.0;
                for (int i = 0; i < N; ++i)
                    t.emplace_back(xIndex(k) + i, xIndex(k) + i, s * q(i));
            }
            for (int k = 0; k < K_; ++k)
                for (int i = 0; i < M; ++i)
                    t.emplace_back(uIndex(k) + i, uIndex(k) + i, 2 * dt_ * w_.r(i));
            for (int i = 0; i < N; ++i) {  // x_0 = x0
                t.emplace_back(nw + i, i, 1.0);
                t.emplace_back(i, nw + i, 1.0);
            }
            for (int k = 0; k < K_; ++k) {
                const StageT z = stage(w, k);
                const Eigen::Matrix<double, N, NZ> J = stepJacobian(z);
                const StateT lk = lambda.segment<N>((k + 1) * N);
                // The constraint x_{k+1} - F(z_k) contributes -lambda'F's Hessian.
                const Eigen::Matrix<double, NZ, NZ> Hc = -weightedHessian(z, lk);
                auto idx = [&](int j) { return j < N ? xIndex(k) + j : uIndex(k) + j - N; };
                for (int a = 0; a < NZ; ++a)
                    for (int b = 0; b < NZ; ++b)
                        t.emplace_back(idx(a), idx(b), Hc(a, b));
                const int row = nw + (k + 1) * N;
                for (int i = 0; i < N; ++i) {
                    t.emplace_back(row + i, xIndex(k + 1) + i, 1.0);
                    t.emplace_back(xIndex(k + 1) + i, row + i, 1.0);
                    for (int j = 0; j < NZ; ++j) {
                        t.emplace_back(row + i, idx(j), -J(i, j));
                        t.emplace_back(idx(j), row + i, -J(i, j));
                    }
                }
            }
            for (std::size_t f = 0; f < fixed_.size(); ++f) {  // u_{k,i} = value
                const int row = nw + nd + static_cast<int>(f);
                const int col = uIndex(fixed_[f].k) + fixed_[f].i;
                t.emplace_back(row, col, 1.0);
                t.emplace_back(col, row, 1.0);
            }
            Eigen::SparseMatrix<double> KKT(nw + nc, nw + nc);
            KKT.setFromTriplets(t.begin(), t.end());
            Eigen::VectorXd rhs(nw + nc);
            rhs << -costGradient(w), -c;
            Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
            lu.compute(KKT);
            if (lu.info() != Eigen::Success)
                throw std::runtime_error("FullSpaceNewton: the KKT matrix is singular");
            const Eigen::VectorXd sol = lu.solve(rhs);
            w += sol.head(nw);
            lambda = sol.tail(nc);
        }
        throw std::runtime_error("FullSpaceNewton: no convergence in " + std::to_string(maxSteps) +
                                 " steps (reduced gradient " +
                                 std::to_string(reducedGradientNorm(w)) + ")");
    }

private:
    struct Fixed {
        int k, i;
        double value;
    };
    std::vector<Fixed> fixed_;
    Dynamics f_;
    double dt_;
    int K_;
    StateT x0_;
    Weights w_;
};

}  // namespace ct_test
