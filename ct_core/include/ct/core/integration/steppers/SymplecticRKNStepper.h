#pragma once

#include <boost/numeric/odeint/algebra/default_operations.hpp>
#include <boost/numeric/odeint/algebra/range_algebra.hpp>
#include <boost/numeric/odeint/external/eigen/eigen_resize.hpp>
#include <boost/numeric/odeint/stepper/symplectic_rkn_sb3a_mclachlan.hpp>
#include <functional>
#include <utility>

#include "../../types/Dimensions.h"
#include "StepperBase.h"

namespace ct {
namespace core {

template <int POS_DIM, int VEL_DIM, int CONTROL_DIM, typename SCALAR>
class SymplecticSystem;

/**
 * @brief McLachlan's 4th-order symplectic Runge-Kutta-Nystroem step (Boost.Odeint) for a
 * SymplecticSystem; floating-point scalars only.
 *
 * The input u_k = pi(x_k, t_k) is held over the step. Usage: `Integrator<2> i(pendulum, RK_SYM);`
 */
template <int POS_DIM, int VEL_DIM, int CONTROL_DIM, typename SCALAR>
class SymplecticRKNStepper final
    : public FixedStepper<SymplecticRKNStepper<POS_DIM, VEL_DIM, CONTROL_DIM, SCALAR>,
                          addDimensions(POS_DIM, VEL_DIM), SCALAR> {
public:
    using SystemT = SymplecticSystem<POS_DIM, VEL_DIM, CONTROL_DIM, SCALAR>;
    static constexpr int N = addDimensions(POS_DIM, VEL_DIM);
    using StateVectorT = StateVector<N, SCALAR>;
    using PosT = typename SystemT::PositionVectorT;
    using VelT = typename SystemT::VelocityVectorT;
    using OdeintStepper = boost::numeric::odeint::symplectic_rkn_sb3a_mclachlan<
        PosT, VelT, SCALAR, PosT, VelT, SCALAR, boost::numeric::odeint::range_algebra>;

    void initialize(const StateVectorT& x) override { xTmp_.resizeLike(x); }

    void step(System<N, SCALAR>& base, StateVectorT& x, const SCALAR& t, const SCALAR& dt) {
        auto& sys = static_cast<SystemT&>(base);
        const int np = sys.positionDim();
        const int nv = sys.velocityDim();
        sys.computeControlAction(x, t, u_);
        p_ = x.head(np);
        v_ = x.tail(nv);
        // odeint updates p_ and v_ in place between stages; xTmp_ carries the current pair.
        auto pDot = [&](const VelT& v, PosT& dpdt) {
            xTmp_.head(np) = p_;
            xTmp_.tail(nv) = v;
            sys.computePdot(xTmp_, v, u_, dpdt);
        };
        auto vDot = [&](const PosT& p, VelT& dvdt) {
            xTmp_.head(np) = p;
            xTmp_.tail(nv) = v_;
            sys.computeVdot(xTmp_, p, u_, dvdt);
        };
        stepper_.do_step(std::make_pair(pDot, vDot), std::make_pair(std::ref(p_), std::ref(v_)), t,
                         dt);
        x.head(np) = p_;
        x.tail(nv) = v_;
    }

private:
    OdeintStepper stepper_;
    PosT p_;
    VelT v_;
    typename SystemT::ControlVectorT u_;
    StateVectorT xTmp_;
};

}  // namespace core
}  // namespace ct
