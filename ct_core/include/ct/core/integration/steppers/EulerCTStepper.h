#pragma once

#include "StepperBase.h"

namespace ct {
namespace core {

/**
 * @brief ct's explicit Euler step x_{k+1} = x_k + dt f(x_k, t_k), for any scalar type (AD too).
 *
 * Usage: `Integrator<2> integ(sys, EULERCT);`
 */
template <int STATE_DIM, typename SCALAR>
class EulerCTStepper final : public StepperBase<STATE_DIM, SCALAR> {
  public:
    using typename StepperBase<STATE_DIM, SCALAR>::StateVectorT;

    std::unique_ptr<StepperBase<STATE_DIM, SCALAR>> clone() const override {
        return std::make_unique<EulerCTStepper>(*this);
    }
    void initialize(const StateVectorT& x) override { dx_.resizeLike(x); }
    void doStep(System<STATE_DIM, SCALAR>& system, StateVectorT& x, const SCALAR& t,
                const SCALAR& dt) override {
        system.computeDynamics(x, t, dx_);
        x += dt * dx_;
    }

  private:
    StateVectorT dx_;
};

}  // namespace core
}  // namespace ct
