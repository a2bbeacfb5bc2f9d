#pragma once

#include <sstream>

#include "ControlledSystem.h"

namespace ct {
namespace core {

/**
 * @brief The damped oscillator x'' + 2 zeta w_n x' + w_n^2 x = g_dc u, state [x, x'].
 *
 * The same equation and parameter names as the original Control Toolbox, so results compare
 * one to one (the steady state for a constant u is g_dc u / w_n^2).
 * As in the original, the template on the scalar is tpl::SecondOrderSystem and SecondOrderSystem
 * is the double one (so `SecondOrderSystem::STATE_DIM` compiles).
 * Usage: `auto osc = std::make_shared<SecondOrderSystem>(10.0, 0.1);  // w_n, zeta`
 */
namespace tpl {
template <typename SCALAR = double>
class SecondOrderSystem : public ControlledSystem<2, 1, SCALAR> {
public:
    static constexpr int STATE_DIM = 2, CONTROL_DIM = 1;
    using Base = ControlledSystem<2, 1, SCALAR>;
    using typename Base::ControllerT;
    using typename Base::ControlVectorT;
    using typename Base::StateVectorT;
    using typename Base::time_t;

    //! Throws unless w_n > 0 and zeta >= 0 are finite.
    SecondOrderSystem(SCALAR w_n, SCALAR zeta = SCALAR(1), SCALAR g_dc = SCALAR(1),
                      std::shared_ptr<ControllerT> controller = nullptr)
        : Base(std::move(controller), SECOND_ORDER) {
        setDynamics(w_n, zeta, g_dc);
    }

    SecondOrderSystem* clone() const override { return new SecondOrderSystem(*this); }

    void setDynamics(SCALAR w_n, SCALAR zeta = SCALAR(1), SCALAR g_dc = SCALAR(1)) {
        checkPositiveFinite(w_n, "SecondOrderSystem", "w_n");
        if (!ScalarTraits<SCALAR>::isFinite(zeta) || zeta < SCALAR(0)) {
            std::ostringstream os;
            os << "SecondOrderSystem: zeta must be finite and >= 0, got "
               << ScalarTraits<SCALAR>::toDouble(zeta);
            throw ct::Error(os.str());
        }
        if (!ScalarTraits<SCALAR>::isFinite(g_dc))
            throw ct::Error("SecondOrderSystem: g_dc must be finite");
        w_n_ = w_n;
        w_n_square_ = w_n * w_n;
        zeta_ = zeta;
        g_dc_ = g_dc;
    }

    void computeControlledDynamics(const StateVectorT& x, const time_t& /*t*/,
                                   const ControlVectorT& u, StateVectorT& dx) override {
        dx(0) = x(1);
        dx(1) = g_dc_ * u(0) - SCALAR(2) * zeta_ * w_n_ * x(1) - w_n_square_ * x(0);
    }

    SCALAR w_n() const { return w_n_; }
    SCALAR zeta() const { return zeta_; }
    SCALAR g_dc() const { return g_dc_; }

private:
    SCALAR w_n_, w_n_square_, zeta_, g_dc_;
};
}  // namespace tpl

//! The oscillator on double, under the original toolbox's plain name.
using SecondOrderSystem = tpl::SecondOrderSystem<double>;

}  // namespace core
}  // namespace ct
