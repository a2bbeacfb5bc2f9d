#pragma once

#include <memory>
#include <sstream>

#include "../../control/DiscreteController.h"
#include "../../types/ControlVector.h"
#include "DiscreteSystem.h"

namespace ct {
namespace core {

/**
 * @brief A discrete-time controlled system x_{n+1} = f(x_n, u_n, n) with an optional
 * DiscreteController u_n = pi(x_n, n).
 *
 * Usage: `sys.propagateControlledDynamics(x, n, u, xNext);`
 */
template <int STATE_DIM, int CONTROL_DIM, typename SCALAR = double>
class DiscreteControlledSystem : public DiscreteSystem<STATE_DIM, SCALAR> {
public:
    using Base = DiscreteSystem<STATE_DIM, SCALAR>;
    using typename Base::StateVectorT;
    using ControlVectorT = ControlVector<CONTROL_DIM, SCALAR>;
    using ControllerT = DiscreteController<STATE_DIM, CONTROL_DIM, SCALAR>;

    //! Fixed sizes only.
    explicit DiscreteControlledSystem(SYSTEM_TYPE type = GENERAL)
        : Base(type), controlDim_(CONTROL_DIM), controlAction_(ControlVectorT::Zero(CONTROL_DIM)) {
        static_assert(CONTROL_DIM != Eigen::Dynamic,
                      "a dynamic-size DiscreteControlledSystem needs (stateDim, controlDim, type)");
    }
    DiscreteControlledSystem(int stateDim, int controlDim, SYSTEM_TYPE type = GENERAL)
        : Base(stateDim, type), controlDim_(controlDim) {
        checkDimensionArgument(CONTROL_DIM, controlDim, "DiscreteControlledSystem",
                               "control dimension");
        controlAction_ = ControlVectorT::Zero(controlDim);
    }
    //! Deep copy: the copy gets a clone of the controller.
    DiscreteControlledSystem(const DiscreteControlledSystem& other)
        : Base(other),
          controlDim_(other.controlDim_),
          controller_(other.controller_ ? std::shared_ptr<ControllerT>(other.controller_->clone())
                                        : nullptr),
          controlAction_(other.controlAction_) {}
    ~DiscreteControlledSystem() override = default;

    DiscreteControlledSystem* clone() const override = 0;

    void setController(const std::shared_ptr<ControllerT>& controller) { controller_ = controller; }
    std::shared_ptr<ControllerT> getController() const { return controller_; }

    //! u_n from the controller (zero without one), then x_{n+1} = f(x_n, u_n, n).
    void propagateDynamics(const StateVectorT& state, const int n,
                           StateVectorT& stateNext) override {
        if (controller_) {
            controller_->computeControl(state, n, controlAction_);
            checkControllerOutput(controlAction_, controlDim_,
                                  "DiscreteControlledSystem::propagateDynamics");
        } else {
            controlAction_.setZero(controlDim_);
        }
        propagateControlledDynamics(state, n, controlAction_, stateNext);
    }

    //! Writes x_{n+1} = f(x_n, u_n, n).
    virtual void propagateControlledDynamics(const StateVectorT& state, const int n,
                                             const ControlVectorT& control,
                                             StateVectorT& stateNext) = 0;

    const ControlVectorT& getLastControlAction() const { return controlAction_; }
    int controlDim() const { return controlDim_; }

protected:
    int controlDim_;
    std::shared_ptr<ControllerT> controller_;
    ControlVectorT controlAction_;
};

}  // namespace core
}  // namespace ct
