#pragma once

#include <memory>
#include <sstream>

#include "../control/Controller.h"
#include "../types/ControlVector.h"
#include "System.h"

namespace ct {
namespace core {

/**
 * @brief A continuous-time controlled system x' = f(x, u, t) that can close a loop u = pi(x, t).
 *
 * Implement computeControlledDynamics(). computeDynamics() first asks the controller for u
 * (zero input when none is set), then evaluates f; getLastControlAction() returns that u.
 * Usage: `sys->setController(pid); Integrator<2> integ(sys, RK4); integ.integrate_const(...);`
 */
template <int STATE_DIM, int CONTROL_DIM, typename SCALAR = double>
class ControlledSystem : public System<STATE_DIM, SCALAR> {
public:
    using Base = System<STATE_DIM, SCALAR>;
    using typename Base::StateVectorT;
    using typename Base::time_t;
    using ControlVectorT = ControlVector<CONTROL_DIM, SCALAR>;
    using ControllerT = Controller<STATE_DIM, CONTROL_DIM, SCALAR>;
    static constexpr int CONTROL_DIM_ = CONTROL_DIM;

    //! Fixed sizes only.
    explicit ControlledSystem(SYSTEM_TYPE type = GENERAL)
        : Base(type), controlDim_(CONTROL_DIM), controlAction_(ControlVectorT::Zero(CONTROL_DIM)) {
        static_assert(CONTROL_DIM != Eigen::Dynamic,
                      "a dynamic-size ControlledSystem needs (stateDim, controlDim, type)");
    }
    //! Fixed sizes only, with a controller.
    explicit ControlledSystem(std::shared_ptr<ControllerT> controller, SYSTEM_TYPE type = GENERAL)
        : ControlledSystem(type) {
        controller_ = std::move(controller);
    }
    //! Any size; for fixed sizes the dimensions must equal the template arguments.
    ControlledSystem(int stateDim, int controlDim, SYSTEM_TYPE type,
                     std::shared_ptr<ControllerT> controller = nullptr)
        : Base(stateDim, type), controlDim_(controlDim), controller_(std::move(controller)) {
        checkDimensionArgument(CONTROL_DIM, controlDim, "ControlledSystem", "control dimension");
        controlAction_ = ControlVectorT::Zero(controlDim);
    }
    //! Copies deep: the copy gets a clone of the controller, so threads do not share one.
    ControlledSystem(const ControlledSystem& other)
        : Base(other),
          controlDim_(other.controlDim_),
          controller_(other.controller_ ? std::shared_ptr<ControllerT>(other.controller_->clone())
                                        : nullptr),
          controlAction_(other.controlAction_) {}
    ~ControlledSystem() override = default;

    ControlledSystem* clone() const override = 0;

    void setController(const std::shared_ptr<ControllerT>& controller) { controller_ = controller; }
    std::shared_ptr<ControllerT> getController() const { return controller_; }
    void getController(std::shared_ptr<ControllerT>& controller) const { controller = controller_; }

    //! u = pi(x, t) from the controller (zero without one), then dx = f(x, u, t).
    void computeDynamics(const StateVectorT& state, const time_t& t,
                         StateVectorT& derivative) override {
        computeControlAction(state, t, controlAction_);
        computeControlledDynamics(state, t, controlAction_, derivative);
    }

    //! Writes dx = f(x, u, t).
    virtual void computeControlledDynamics(const StateVectorT& state, const time_t& t,
                                           const ControlVectorT& control,
                                           StateVectorT& derivative) = 0;

    //! The input used by the last computeDynamics() call.
    const ControlVectorT& getLastControlAction() const { return controlAction_; }
    int controlDim() const { return controlDim_; }

    //! u = pi(x, t), or zero without a controller; checks the controller's output size.
    void computeControlAction(const StateVectorT& state, const time_t& t, ControlVectorT& u) {
        if (controller_) {
            controller_->computeControl(state, t, u);
            checkControllerOutput(u, controlDim_, "ControlledSystem::computeDynamics");
        } else {
            u.setZero(controlDim_);
        }
    }

protected:
    int controlDim_;
    std::shared_ptr<ControllerT> controller_;
    ControlVectorT controlAction_;
};

}  // namespace core
}  // namespace ct
