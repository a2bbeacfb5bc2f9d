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
class RK4CTStepper final : public StepperBase<STATE_DIM, SCALAR> {
  public:
    using typename StepperBase<STATE_DIM, SCALAR>::StateVectorT;

    std::unique_ptr<StepperBase<STATE_DIM, SCALAR>> clone() const override {
        return std::make_unique<RK4CTStepper>(*this);
    }
    void initialize(const StateVectorT& x) override {
        k1_.resizeLike(x);
        k2_.resizeLike(x);
        k3_.resizeLike(x);
        k4_.resizeLike(x);
        xTmp_.resizeLike(x);
    }
    void doStep(System<STATE_DIM, SCALAR>& system, StateVectorT& x, const SCALAR& t,
                const SCALAR& dt) override {
        const SCALAR halfDt = dt * SCALAR(0.5);
        const SCALAR tHalf = t + halfDt;
        system.computeDynamics(x, t, k1_);
        xTmp_ = x + halfDt * k1_;
        system.computeDynamics(xTmp_, tHalf, k2_);
        xTmp_ = x + halfDt * k2_;
        system.computeDynamics(xTmp_, tHalf, k3_);
        xTmp_ = x + dt * k3_;
        system.computeDynamics(xTmp_, t + dt, k4_);
        x += (dt / SCALAR(6)) * (k1_ + SCALAR(2) * (k2_ + k3_) + k4_);
    }

  private:
    StateVectorT k1_, k2_, k3_, k4_, xTmp_;
};

}  // namespace core
}  // namespace ct
