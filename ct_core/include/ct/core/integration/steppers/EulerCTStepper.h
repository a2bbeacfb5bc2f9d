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
class EulerCTStepper final
    : public FixedStepper<EulerCTStepper<STATE_DIM, SCALAR>, STATE_DIM, SCALAR> {
public:
    using StateVectorT = StateVector<STATE_DIM, SCALAR>;

    void initialize(const StateVectorT& x) override { dx_.resizeLike(x); }
    void step(System<STATE_DIM, SCALAR>& system, StateVectorT& x, const SCALAR& t,
              const SCALAR& dt) {
        system.computeDynamics(x, t, dx_);
        x += dt * dx_;
    }

private:
    StateVectorT dx_;
};

}  // namespace core
}  // namespace ct
