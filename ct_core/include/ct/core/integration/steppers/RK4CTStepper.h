#pragma once

#include "StepperBase.h"

namespace ct {
namespace core {

/**
 * @brief ct's classical 4th-order Runge-Kutta step, for any scalar type (AD too).
 *
 * x_{k+1} = x_k + dt/6 (k1 + 2 k2 + 2 k3 + k4), stages at t, t + dt/2, t + dt/2, t + dt.
 * Usage: `Integrator<2> integ(sys, RK4CT);`
 */
template <int STATE_DIM, typename SCALAR>
class RK4CTStepper final : public FixedStepper<RK4CTStepper<STATE_DIM, SCALAR>, STATE_DIM, SCALAR> {
public:
    using StateVectorT = StateVector<STATE_DIM, SCALAR>;

    void initialize(const StateVectorT& x) override {
        k1_.resizeLike(x);
        k2_.resizeLike(x);
        k3_.resizeLike(x);
        k4_.resizeLike(x);
        xTmp_.resizeLike(x);
    }
    void step(System<STATE_DIM, SCALAR>& system, StateVectorT& x, const SCALAR& t,
              const SCALAR& dt) {
        // Local copies: the references could alias the stage vectors the system writes.
        const SCALAR h = dt;
        const SCALAR t0 = t;
        const SCALAR halfDt = h * SCALAR(0.5);
        const SCALAR tHalf = t0 + halfDt;
        const SCALAR tEnd = t0 + h;
        system.computeDynamics(x, t0, k1_);
        xTmp_ = x + halfDt * k1_;
        system.computeDynamics(xTmp_, tHalf, k2_);
        xTmp_ = x + halfDt * k2_;
        system.computeDynamics(xTmp_, tHalf, k3_);
        xTmp_ = x + h * k3_;
        system.computeDynamics(xTmp_, tEnd, k4_);
        x += (h / SCALAR(6)) * (k1_ + SCALAR(2) * (k2_ + k3_) + k4_);
    }

private:
    StateVectorT k1_, k2_, k3_, k4_, xTmp_;
};

}  // namespace core
}  // namespace ct
