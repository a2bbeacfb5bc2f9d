#pragma once

#include <memory>

#include "../systems/ControlledSystem.h"
#include "FiniteDifferenceJacobians.h"
#include "LinearizerBase.h"

namespace ct {
namespace core {

/**
 * @brief Linearises a ControlledSystem by finite differences: A = df/dx, B = df/du at (x, u, t).
 *
 * Forward differences by default (n + m + 1 evaluations), central ones on request (2(n + m),
 * error O(h^2)). It works on its own clone of the system, so clones of the linearizer can run in
 * parallel. Usage: `SystemLinearizer<2, 1> lin(system, true); const auto& A =
 * lin.getDerivativeState(x, u);`
 */
template <int STATE_DIM, int CONTROL_DIM, typename SCALAR = double>
class SystemLinearizer : public LinearizerBase<STATE_DIM, CONTROL_DIM, SCALAR> {
public:
    using Base = LinearizerBase<STATE_DIM, CONTROL_DIM, SCALAR>;
    using typename Base::ControlVectorT;
    using typename Base::StateControlMatrixT;
    using typename Base::StateMatrixT;
    using typename Base::StateVectorT;
    using typename Base::time_t;
    using SystemT = ControlledSystem<STATE_DIM, CONTROL_DIM, SCALAR>;

    explicit SystemLinearizer(const std::shared_ptr<SystemT>& system, bool central = false)
        : Base(nonNull(system).stateDim(), nonNull(system).controlDim(), "SystemLinearizer"),
          system_(system->clone()),
          central_(central) {}
    SystemLinearizer(const SystemLinearizer& other)
        : Base(other), system_(other.system_->clone()), central_(other.central_) {}
    SystemLinearizer* clone() const override { return new SystemLinearizer(*this); }

    //! The nonlinear dynamics f(x, u, t) of the wrapped system.
    void computeControlledDynamics(const StateVectorT& x, const time_t& t, const ControlVectorT& u,
                                   StateVectorT& dx) override {
        system_->computeControlledDynamics(x, t, u, dx);
    }

private:
    static const SystemT& nonNull(const std::shared_ptr<SystemT>& system) {
        if (!system)
            throw ct::Error("SystemLinearizer: the system is null");
        return *system;
    }

    void linearize(const StateVectorT& x, const ControlVectorT& u, const time_t& t) override {
        fd_.compute([&](const StateVectorT& xx, const ControlVectorT& uu,
                        StateVectorT& dx) { system_->computeControlledDynamics(xx, t, uu, dx); },
                    x, u, central_, this->A_, this->B_);
    }

    std::shared_ptr<SystemT> system_;
    bool central_;
    FiniteDifferenceJacobians<STATE_DIM, CONTROL_DIM, SCALAR> fd_;
};

}  // namespace core
}  // namespace ct
