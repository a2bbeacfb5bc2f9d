#pragma once

#include "../../common/MatrixChecks.h"
#include "../TermBase.h"

namespace ct {
namespace optcon {

/**
 * @brief The multiplicative quadratic term l = [(x - x_ref)' Q (x - x_ref)] [(u - u_ref)' R
 * (u - u_ref)], the original toolbox's "quadratic-multiplicative" kind; Q, R symmetric PSD.
 * Usage: `auto term = std::make_shared<TermQuadMult<2, 1>>(Q, R, x_ref, u_ref);`
 */
template <int STATE_DIM, int CONTROL_DIM>
class TermQuadMult : public TermBase<STATE_DIM, CONTROL_DIM> {
public:
    using Base = TermBase<STATE_DIM, CONTROL_DIM>;
    using typename Base::ApproximationT;
    using typename Base::ControlVectorT;
    using typename Base::StateVectorT;
    using typename Base::TracedControl;
    using typename Base::TracedState;
    using typename Base::TracedVector;
    using StateMatrixT = Eigen::Matrix<double, STATE_DIM, STATE_DIM>;
    using ControlMatrixT = Eigen::Matrix<double, CONTROL_DIM, CONTROL_DIM>;

    TermQuadMult(const StateMatrixT& Q, const ControlMatrixT& R, const StateVectorT& x_ref,
                 const ControlVectorT& u_ref, const std::string& name = "quadratic-multiplicative")
        : Base(static_cast<int>(Q.rows()), static_cast<int>(R.rows()), name),
          Q_(Q),
          R_(R),
          x_ref_(x_ref),
          u_ref_(u_ref) {
        const std::string where = "TermQuadMult '" + name + "'";
        checkWeight(Q, 0.0, where, "Q");
        checkWeight(R, 0.0, where, "R");
        core::checkSize(x_ref, Q.rows(), where.c_str(), "x_ref");
        core::checkSize(u_ref, R.rows(), where.c_str(), "u_ref");
        core::checkFinite(x_ref, where.c_str(), "x_ref");
        core::checkFinite(u_ref, where.c_str(), "u_ref");
    }
    TermQuadMult* clone() const override { return new TermQuadMult(*this); }

    double evaluateLocal(const StateVectorT& x, const ControlVectorT& u, double) override {
        dx_ = x - x_ref_;
        du_ = u - u_ref_;
        return dx_.dot(Q_ * dx_) * du_.dot(R_ * du_);
    }
    void addQuadraticApproximation(const StateVectorT& x, const ControlVectorT& u, double,
                                   double weight, ApproximationT& a) override {
        dx_ = x - x_ref_;
        du_ = u - u_ref_;
        Qdx_.noalias() = Q_ * dx_;
        Rdu_.noalias() = R_ * du_;
        const double qx = dx_.dot(Qdx_), ru = du_.dot(Rdu_);
        a.value += weight * qx * ru;
        a.lx += (2.0 * weight * ru) * Qdx_;
        a.lu += (2.0 * weight * qx) * Rdu_;
        a.lxx += (2.0 * weight * ru) * Q_;
        a.luu += (2.0 * weight * qx) * R_;
        a.lux.noalias() += (4.0 * weight) * Rdu_ * Qdx_.transpose();
    }
    bool hasAnalyticDerivatives() const override { return true; }

    core::ADCGScalar evaluateTraced(const TracedState& x, const TracedControl& u,
                                    const TracedVector&) const override {
        using T = core::ADCGScalar;
        T qx(0.0), ru(0.0);
        for (int i = 0; i < Q_.rows(); ++i)
            for (int j = 0; j < Q_.cols(); ++j)
                if (Q_(i, j) != 0.0)
                    qx += (x(i) - T(x_ref_(i))) * T(Q_(i, j)) * (x(j) - T(x_ref_(j)));
        for (int i = 0; i < R_.rows(); ++i)
            for (int j = 0; j < R_.cols(); ++j)
                if (R_(i, j) != 0.0)
                    ru += (u(i) - T(u_ref_(i))) * T(R_(i, j)) * (u(j) - T(u_ref_(j)));
        return qx * ru;
    }
    bool isTraceable() const override { return true; }

private:
    StateMatrixT Q_;
    ControlMatrixT R_;
    StateVectorT x_ref_, dx_, Qdx_;
    ControlVectorT u_ref_, du_, Rdu_;
};

}  // namespace optcon
}  // namespace ct
