#pragma once

#include <memory>
#include <sstream>

#include "../derivatives/ADScalar.h"
#include "../systems/ControlledSystem.h"
#include "../systems/LinearSystem.h"

namespace ct {
namespace core {

/**
 * @brief Linearises a ControlledSystem written on an AD scalar: A = df/dx and B = df/du, exact to
 * rounding, from one forward-mode pass with n + m directions.
 *
 * The system is the user's template instantiated on AD_SCALAR: ADScalar (any size) or, faster,
 * ADScalarN<n + m>. A and B of the same (x, u, t) come from one pass.
 * Usage: `AutoDiffLinearizer<2, 1> lin(std::make_shared<Pendulum<ADScalar>>());
 * lin.getDerivativeState(x, u);`
 */
template <int STATE_DIM, int CONTROL_DIM, typename AD_SCALAR = ADScalar>
class AutoDiffLinearizer : public LinearSystem<STATE_DIM, CONTROL_DIM, double> {
public:
    using Base = LinearSystem<STATE_DIM, CONTROL_DIM, double>;
    using typename Base::ControlVectorT;
    using typename Base::StateControlMatrixT;
    using typename Base::StateMatrixT;
    using typename Base::StateVectorT;
    using typename Base::time_t;
    using ADSystemT = ControlledSystem<STATE_DIM, CONTROL_DIM, AD_SCALAR>;
    using DerivativeT = typename AD_SCALAR::DerType;

    explicit AutoDiffLinearizer(const std::shared_ptr<ADSystemT>& system)
        : Base(nonNull(system).stateDim(), nonNull(system).controlDim()), system_(system->clone()) {
        const int n = this->stateDim(), m = this->controlDim();
        constexpr int K = DerivativeT::RowsAtCompileTime;
        if (K != Eigen::Dynamic && K != n + m) {
            std::ostringstream os;
            os << "AutoDiffLinearizer: the AD scalar carries " << K
               << " directions, the system needs " << n + m << " (state + control); use ADScalarN<"
               << n + m << "> or ADScalar";
            throw ct::Error(os.str());
        }
        xAD_.resize(n);
        uAD_.resize(m);
        dxAD_.resize(n);
        A_.setZero(n, n);
        B_.setZero(n, m);
    }
    AutoDiffLinearizer(const AutoDiffLinearizer& other)
        : Base(other),
          system_(other.system_->clone()),
          xAD_(other.xAD_),
          dxAD_(other.dxAD_),
          uAD_(other.uAD_),
          A_(other.A_),
          B_(other.B_) {}
    AutoDiffLinearizer* clone() const override { return new AutoDiffLinearizer(*this); }

    const StateMatrixT& getDerivativeState(const StateVectorT& x, const ControlVectorT& u,
                                           const time_t t = time_t(0)) override {
        linearize(x, u, t);
        return A_;
    }
    const StateControlMatrixT& getDerivativeControl(const StateVectorT& x, const ControlVectorT& u,
                                                    const time_t t = time_t(0)) override {
        linearize(x, u, t);
        return B_;
    }
    void getDerivatives(StateMatrixT& A, StateControlMatrixT& B, const StateVectorT& x,
                        const ControlVectorT& u, const time_t t = time_t(0)) override {
        linearize(x, u, t);
        A = A_;
        B = B_;
    }

    //! The nonlinear dynamics f(x, u, t) (one AD pass without directions).
    void computeControlledDynamics(const StateVectorT& x, const time_t& t, const ControlVectorT& u,
                                   StateVectorT& dx) override {
        for (Eigen::Index i = 0; i < x.size(); ++i)
            xAD_(i) = AD_SCALAR(x(i));
        for (Eigen::Index j = 0; j < u.size(); ++j)
            uAD_(j) = AD_SCALAR(u(j));
        system_->computeControlledDynamics(xAD_, AD_SCALAR(t), uAD_, dxAD_);
        dx.resize(x.size());
        for (Eigen::Index i = 0; i < x.size(); ++i)
            dx(i) = dxAD_(i).value();
    }

private:
    static const ADSystemT& nonNull(const std::shared_ptr<ADSystemT>& system) {
        if (!system)
            throw ct::Error("AutoDiffLinearizer: the system is null");
        return *system;
    }

    void linearize(const StateVectorT& x, const ControlVectorT& u, const time_t& t) {
        const char* where = "AutoDiffLinearizer";
        checkSize(x, this->stateDim(), where, "state x");
        checkSize(u, this->controlDim(), where, "control u");
        checkFinite(x, where, "state x");
        checkFinite(u, where, "control u");
        const Eigen::Index n = x.size(), m = u.size();
        for (Eigen::Index i = 0; i < n; ++i) {
            xAD_(i).value() = x(i);
            xAD_(i).derivatives() = DerivativeT::Unit(n + m, i);
        }
        for (Eigen::Index j = 0; j < m; ++j) {
            uAD_(j).value() = u(j);
            uAD_(j).derivatives() = DerivativeT::Unit(n + m, n + j);
        }
        const AD_SCALAR tAD(t, DerivativeT::Zero(n + m));
        system_->computeControlledDynamics(xAD_, tAD, uAD_, dxAD_);
        for (Eigen::Index k = 0; k < n; ++k) {
            const auto& d = dxAD_(k).derivatives();
            if (d.size() == n + m) {
                A_.row(k) = d.head(n).transpose();
                B_.row(k) = d.tail(m).transpose();
            } else {  // this output does not depend on x or u
                A_.row(k).setZero();
                B_.row(k).setZero();
            }
        }
    }

    std::shared_ptr<ADSystemT> system_;
    StateVector<STATE_DIM, AD_SCALAR> xAD_, dxAD_;
    ControlVector<CONTROL_DIM, AD_SCALAR> uAD_;
    StateMatrixT A_;
    StateControlMatrixT B_;
};

}  // namespace core
}  // namespace ct
