#pragma once

#include "../common/Checks.h"
#include "Controller.h"
#include "DiscreteController.h"

namespace ct {
namespace core {

/**
 * @brief The constant control law u(x, t) = u_0, for both continuous and discrete time.
 *
 * Usage: `auto c = std::make_shared<ConstantController<2, 1>>(ControlVector<1>::Constant(0.5));`
 */
template <int STATE_DIM, int CONTROL_DIM, typename SCALAR = double>
class ConstantController : public Controller<STATE_DIM, CONTROL_DIM, SCALAR>,
                           public DiscreteController<STATE_DIM, CONTROL_DIM, SCALAR> {
public:
    using StateVectorT = StateVector<STATE_DIM, SCALAR>;
    using ControlVectorT = ControlVector<CONTROL_DIM, SCALAR>;

    //! u_0 = 0 (fixed sizes only; a dynamic size needs the vector).
    ConstantController()
        : u_(ControlVectorT::Zero(CONTROL_DIM == Eigen::Dynamic ? 0 : CONTROL_DIM)) {}
    explicit ConstantController(const ControlVectorT& u) { setControl(u); }

    ConstantController* clone() const override { return new ConstantController(*this); }

    void computeControl(const StateVectorT&, const SCALAR&, ControlVectorT& u) override { u = u_; }
    void computeControl(const StateVectorT&, const int, ControlVectorT& u) override { u = u_; }

    void setControl(const ControlVectorT& u) {
        checkFinite(u, "ConstantController::setControl", "u");
        u_ = u;
    }
    const ControlVectorT& getControl() const { return u_; }

private:
    ControlVectorT u_;
};

}  // namespace core
}  // namespace ct
