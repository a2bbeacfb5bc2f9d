#pragma once

#include "../../types/Dimensions.h"
#include "StepperBase.h"

namespace ct {
namespace core {

template <int POS_DIM, int VEL_DIM, int CONTROL_DIM, typename SCALAR>
class SymplecticSystem;

/**
 * @brief Semi-implicit (symplectic) Euler for a SymplecticSystem, any scalar type.
 *
 * v_{k+1} = v_k + dt g(p_k, v_k, u_k), then p_{k+1} = p_k + dt h(p_k, v_{k+1}, u_k); u_k is held
 * over the step. Energy errors stay bounded on Hamiltonian systems where explicit Euler drifts.
 * Usage: `Integrator<2> integ(pendulum, EULER_SYM);`
 */
template <int POS_DIM, int VEL_DIM, int CONTROL_DIM, typename SCALAR>
class SymplecticEulerStepper final
    : public FixedStepper<SymplecticEulerStepper<POS_DIM, VEL_DIM, CONTROL_DIM, SCALAR>,
                          addDimensions(POS_DIM, VEL_DIM), SCALAR> {
public:
    using SystemT = SymplecticSystem<POS_DIM, VEL_DIM, CONTROL_DIM, SCALAR>;
    static constexpr int N = addDimensions(POS_DIM, VEL_DIM);
    using StateVectorT = StateVector<N, SCALAR>;

    void initialize(const StateVectorT& x) override { xTmp_.resizeLike(x); }

    void step(System<N, SCALAR>& base, StateVectorT& x, const SCALAR& t, const SCALAR& dt) {
        // Integrator creates this stepper only through the system's own factory.
        auto& sys = static_cast<SystemT&>(base);
        const int np = sys.positionDim();
        const int nv = sys.velocityDim();
        sys.computeControlAction(x, t, u_);
        p_ = x.head(np);
        v_ = x.tail(nv);
        sys.computeVdot(x, p_, u_, vDot_);
        v_ += dt * vDot_;
        xTmp_.head(np) = p_;
        xTmp_.tail(nv) = v_;
        sys.computePdot(xTmp_, v_, u_, pDot_);
        x.head(np) = p_ + dt * pDot_;
        x.tail(nv) = v_;
    }

private:
    typename SystemT::PositionVectorT p_, pDot_;
    typename SystemT::VelocityVectorT v_, vDot_;
    typename SystemT::ControlVectorT u_;
    StateVectorT xTmp_;
};

}  // namespace core
}  // namespace ct
