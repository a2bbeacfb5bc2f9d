#pragma once

#include <memory>

#include "../systems/discrete/DiscreteControlledSystem.h"
#include "../systems/discrete/DiscreteLinearSystem.h"
#include "FiniteDifferenceJacobians.h"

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
        fd_.compute(
            [&](const StateVectorT& xx, const ControlVectorT& uu, StateVectorT& xNext) {
                system_->propagateControlledDynamics(xx, n, uu, xNext);
            },
            x, u, central_, A, B);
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
    FiniteDifferenceJacobians<STATE_DIM, CONTROL_DIM, SCALAR> fd_;
};

}  // namespace core
}  // namespace ct
