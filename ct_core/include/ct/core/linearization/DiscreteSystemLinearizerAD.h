#pragma once

#include <memory>
#include <sstream>

#include "../derivatives/ADScalar.h"
#include "../systems/discrete/DiscreteControlledSystem.h"
#include "../systems/discrete/DiscreteLinearSystem.h"

namespace ct {
namespace core {

/**
 * @brief Linearises a DiscreteControlledSystem written on an AD scalar: A_n = df/dx_n and
 * B_n = df/du_n, exact to rounding, from one forward-mode pass with n + m directions.
 *
 * Usage: `DiscreteSystemLinearizerAD<2, 1> lin(std::make_shared<MyMap<ADScalar>>());
 * lin.getAandB(...);`
 */
template <int STATE_DIM, int CONTROL_DIM, typename AD_SCALAR = ADScalar>
class DiscreteSystemLinearizerAD : public DiscreteLinearSystem<STATE_DIM, CONTROL_DIM, double> {
public:
    using Base = DiscreteLinearSystem<STATE_DIM, CONTROL_DIM, double>;
    using typename Base::ControlVectorT;
    using typename Base::StateControlMatrixT;
    using typename Base::StateMatrixT;
    using typename Base::StateVectorT;
    using ADSystemT = DiscreteControlledSystem<STATE_DIM, CONTROL_DIM, AD_SCALAR>;
    using DerivativeT = typename AD_SCALAR::DerType;

    explicit DiscreteSystemLinearizerAD(const std::shared_ptr<ADSystemT>& system)
        : Base(nonNull(system).stateDim(), nonNull(system).controlDim()), system_(system->clone()) {
        const int n = this->stateDim(), m = this->controlDim();
        constexpr int K = DerivativeT::RowsAtCompileTime;
        if (K != Eigen::Dynamic && K != n + m) {
            std::ostringstream os;
            os << "DiscreteSystemLinearizerAD: the AD scalar carries " << K
               << " directions, the system needs " << n + m << " (state + control)";
            throw ct::Error(os.str());
        }
        xAD_.resize(n);
        xNextAD_.resize(n);
        uAD_.resize(m);
    }
    DiscreteSystemLinearizerAD(const DiscreteSystemLinearizerAD& other)
        : Base(other),
          system_(other.system_->clone()),
          xAD_(other.xAD_),
          xNextAD_(other.xNextAD_),
          uAD_(other.uAD_) {}
    DiscreteSystemLinearizerAD* clone() const override {
        return new DiscreteSystemLinearizerAD(*this);
    }

    void getAandB(const StateVectorT& x, const ControlVectorT& u, const int n, StateMatrixT& A,
                  StateControlMatrixT& B) override {
        const char* where = "DiscreteSystemLinearizerAD::getAandB";
        checkSize(x, this->stateDim(), where, "state x");
        checkSize(u, this->controlDim(), where, "control u");
        checkFinite(x, where, "state x");
        checkFinite(u, where, "control u");
        const Eigen::Index nx = x.size(), nu = u.size();
        for (Eigen::Index i = 0; i < nx; ++i) {
            xAD_(i).value() = x(i);
            xAD_(i).derivatives() = DerivativeT::Unit(nx + nu, i);
        }
        for (Eigen::Index j = 0; j < nu; ++j) {
            uAD_(j).value() = u(j);
            uAD_(j).derivatives() = DerivativeT::Unit(nx + nu, nx + j);
        }
        system_->propagateControlledDynamics(xAD_, n, uAD_, xNextAD_);
        A.resize(nx, nx);
        B.resize(nx, nu);
        for (Eigen::Index k = 0; k < nx; ++k) {
            const auto& d = xNextAD_(k).derivatives();
            if (d.size() == nx + nu) {
                A.row(k) = d.head(nx).transpose();
                B.row(k) = d.tail(nu).transpose();
            } else {
                A.row(k).setZero();
                B.row(k).setZero();
            }
        }
    }

    //! The nonlinear map itself (one AD pass without directions).
    void propagateControlledDynamics(const StateVectorT& x, const int n, const ControlVectorT& u,
                                     StateVectorT& xNext) override {
        for (Eigen::Index i = 0; i < x.size(); ++i)
            xAD_(i) = AD_SCALAR(x(i));
        for (Eigen::Index j = 0; j < u.size(); ++j)
            uAD_(j) = AD_SCALAR(u(j));
        system_->propagateControlledDynamics(xAD_, n, uAD_, xNextAD_);
        xNext.resize(x.size());
        for (Eigen::Index i = 0; i < x.size(); ++i)
            xNext(i) = xNextAD_(i).value();
    }

private:
    static const ADSystemT& nonNull(const std::shared_ptr<ADSystemT>& system) {
        if (!system)
            throw ct::Error("DiscreteSystemLinearizerAD: the system is null");
        return *system;
    }

    std::shared_ptr<ADSystemT> system_;
    StateVector<STATE_DIM, AD_SCALAR> xAD_, xNextAD_;
    ControlVector<CONTROL_DIM, AD_SCALAR> uAD_;
};

}  // namespace core
}  // namespace ct
