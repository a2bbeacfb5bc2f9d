#pragma once

#include <memory>

#include "../derivatives/NumDiffStep.h"
#include "../systems/discrete/DiscreteControlledSystem.h"
#include "../systems/discrete/DiscreteLinearSystem.h"

namespace ct {
namespace core {

/**
 * @brief Linearises a DiscreteControlledSystem by finite differences: A_n = df/dx_n and
 * B_n = df/du_n of x_{n+1} = f(x_n, u_n, n).
 *
 * Usage: `DiscreteSystemLinearizer<2, 1> lin(discreteSystem, true); lin.getAandB(x, u, n, A, B);`
 */
template <int STATE_DIM, int CONTROL_DIM, typename SCALAR = double>
class DiscreteSystemLinearizer : public DiscreteLinearSystem<STATE_DIM, CONTROL_DIM, SCALAR> {
public:
    using Base = DiscreteLinearSystem<STATE_DIM, CONTROL_DIM, SCALAR>;
    using typename Base::ControlVectorT;
    using typename Base::StateControlMatrixT;
    using typename Base::StateMatrixT;
    using typename Base::StateVectorT;
    using SystemT = DiscreteControlledSystem<STATE_DIM, CONTROL_DIM, SCALAR>;

    explicit DiscreteSystemLinearizer(const std::shared_ptr<SystemT>& system, bool central = false)
        : Base(nonNull(system).stateDim(), nonNull(system).controlDim()),
          system_(system->clone()),
          central_(central) {}
    DiscreteSystemLinearizer(const DiscreteSystemLinearizer& other)
        : Base(other), system_(other.system_->clone()), central_(other.central_) {}
    DiscreteSystemLinearizer* clone() const override { return new DiscreteSystemLinearizer(*this); }

    void getAandB(const StateVectorT& x, const ControlVectorT& u, const int n, StateMatrixT& A,
                  StateControlMatrixT& B) override {
        const char* where = "DiscreteSystemLinearizer::getAandB";
        checkSize(x, this->stateDim(), where, "state x");
        checkSize(u, this->controlDim(), where, "control u");
        checkFinite(x, where, "state x");
        checkFinite(u, where, "control u");
        A.resize(x.size(), x.size());
        B.resize(x.size(), u.size());
        if (!central_)
            system_->propagateControlledDynamics(x, n, u, f0_);
        xTmp_ = x;
        uTmp_ = u;
        for (Eigen::Index i = 0; i < x.size(); ++i) {
            const SCALAR h = numDiffStep(x(i), central_);
            xTmp_(i) = x(i) + h;
            system_->propagateControlledDynamics(xTmp_, n, u, fPlus_);
            if (central_) {
                xTmp_(i) = x(i) - h;
                system_->propagateControlledDynamics(xTmp_, n, u, fMinus_);
                A.col(i) = (fPlus_ - fMinus_) / (SCALAR(2) * h);
            } else {
                A.col(i) = (fPlus_ - f0_) / h;
            }
            xTmp_(i) = x(i);
        }
        for (Eigen::Index j = 0; j < u.size(); ++j) {
            const SCALAR h = numDiffStep(u(j), central_);
            uTmp_(j) = u(j) + h;
            system_->propagateControlledDynamics(x, n, uTmp_, fPlus_);
            if (central_) {
                uTmp_(j) = u(j) - h;
                system_->propagateControlledDynamics(x, n, uTmp_, fMinus_);
                B.col(j) = (fPlus_ - fMinus_) / (SCALAR(2) * h);
            } else {
                B.col(j) = (fPlus_ - f0_) / h;
            }
            uTmp_(j) = u(j);
        }
    }

    //! The nonlinear map itself, so the linearizer can stand in for the system.
    void propagateControlledDynamics(const StateVectorT& x, const int n, const ControlVectorT& u,
                                     StateVectorT& xNext) override {
        system_->propagateControlledDynamics(x, n, u, xNext);
    }

private:
    static const SystemT& nonNull(const std::shared_ptr<SystemT>& system) {
        if (!system)
            throw ct::Error("DiscreteSystemLinearizer: the system is null");
        return *system;
    }

    std::shared_ptr<SystemT> system_;
    bool central_;
    StateVectorT xTmp_, f0_, fPlus_, fMinus_;
    ControlVectorT uTmp_;
};

}  // namespace core
}  // namespace ct
