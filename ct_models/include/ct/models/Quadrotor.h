#pragma once

#include <ct/core/systems/ControlledSystem.h>
#include <ct/rbd/spatial/Rotations.h>

namespace ct {
namespace models {

/**
 * @brief A quadrotor written directly as a ControlledSystem (no ct_rbd), on any scalar.
 *
 * x = (p, euler XYZ, v, w_B): position and velocity in the world, body rates; u = (thrust f,
 * moments tau_x, tau_y, tau_z) in body axes. p' = v, e' = T(e)^-1 w_B, v' = R e_z f / m + g,
 * w_B' = J^-1 (tau - w_B x J w_B). Parameters: m = 0.5 kg, J = diag(2.32e-3, 2.32e-3, 4e-3)
 * kg m^2 (plausible values for a 0.5 kg quadrotor, not from a datasheet).
 * The template is QuadrotorT (QuadrotorT<ADCGScalar> for generated derivatives); Quadrotor is the
 * double one, a plain class name as in the original toolbox (`Quadrotor::STATE_DIM` compiles).
 * Usage: `auto quad = std::make_shared<Quadrotor>(); Integrator<12> integ(quad, RK4);`
 */
template <typename SCALAR = double>
class QuadrotorT : public core::ControlledSystem<12, 4, SCALAR> {
public:
    static constexpr int STATE_DIM = 12, CONTROL_DIM = 4;
    static constexpr double mass = 0.5, Jxx = 0.00232, Jyy = 0.00232, Jzz = 0.004, g = 9.81;
    using Base = core::ControlledSystem<12, 4, SCALAR>;
    using typename Base::ControlVectorT;
    using typename Base::StateVectorT;
    using typename Base::time_t;

    QuadrotorT* clone() const override { return new QuadrotorT(*this); }

    //! The thrust that holds the quadrotor still.
    static constexpr double hoverThrust() { return mass * g; }

    void computeControlledDynamics(const StateVectorT& x, const time_t&, const ControlVectorT& u,
                                   StateVectorT& dx) override {
        using S = SCALAR;
        const rbd::Vector3<S> euler = x.template segment<3>(3);
        const rbd::Vector3<S> w = x.template segment<3>(9);
        const rbd::Matrix3<S> R = rbd::rotationFromEulerXYZ(euler);
        dx.template head<3>() = x.template segment<3>(6);
        dx.template segment<3>(3) = rbd::eulerRatesFromBodyRatesXYZ(euler, w);
        dx.template segment<3>(6) = R.col(2) * (u(0) / S(mass));
        dx(8) -= S(g);
        const rbd::Vector3<S> Jw(S(Jxx) * w(0), S(Jyy) * w(1), S(Jzz) * w(2));
        const rbd::Vector3<S> rhs = u.template tail<3>() - w.cross(Jw);
        dx(9) = rhs(0) / S(Jxx);
        dx(10) = rhs(1) / S(Jyy);
        dx(11) = rhs(2) / S(Jzz);
    }
};

//! The quadrotor on double, under the original toolbox's plain class name.
using Quadrotor = QuadrotorT<double>;

}  // namespace models
}  // namespace ct
