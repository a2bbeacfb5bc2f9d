#pragma once

#include <ct/rbd/systems/FloatingBaseFDSystem.h>
#include <memory>

#include "ModelPaths.h"

namespace ct {
namespace models {

/**
 * @brief A quadrotor with a load slung on a cable, modelled with ct_rbd: a floating-base system
 * whose inputs are not joint torques but the rotors' thrust and moments on the base.
 *
 * x = (euler XYZ, p, cable angles (x, y), w_B, v_B, cable rates): 16 states; u = (thrust,
 * tau_x, tau_y, tau_z) in body axes. mapControl() turns u into the base wrench
 * (tau_x, tau_y, tau_z, 0, 0, thrust) and leaves the cable joints passive (a little damping).
 * Usage: `auto sys = ct::models::QuadrotorWithLoad::system();`
 */
template <typename SCALAR = double>
class QuadrotorWithLoadSystem : public rbd::FloatingBaseFDSystem<16, 4, SCALAR> {
public:
    using Base = rbd::FloatingBaseFDSystem<16, 4, SCALAR>;
    using typename Base::ControlVectorT;
    using typename Base::StateVectorT;

    QuadrotorWithLoadSystem(const rbd::RigidBodyModel<SCALAR>& model, double cableDamping)
        : Base(model, nullptr, rbd::FDSystemOptions(), 4), cableDamping_(cableDamping) {
        if (model.nJoints() != 2)
            throw ct::Error("QuadrotorWithLoadSystem: the model must have the two cable joints");
    }
    QuadrotorWithLoadSystem* clone() const override { return new QuadrotorWithLoadSystem(*this); }

protected:
    void mapControl(const StateVectorT& x, const ControlVectorT& u) override {
        // The cable joints carry no motor, only a little viscous damping.
        this->tau_ = -SCALAR(cableDamping_) * x.template segment<2>(14);
        this->baseWrench_ << u(1), u(2), u(3), SCALAR(0), SCALAR(0), u(0);
    }

private:
    double cableDamping_;
};

struct QuadrotorWithLoad {
    static constexpr int STATE_DIM = 16, CONTROL_DIM = 4;
    template <typename S = double>
    using SystemT = QuadrotorWithLoadSystem<S>;

    static std::string urdfPath() { return urdfFile("quadrotor_with_load.urdf"); }
    static const char* loadFrame() { return "load"; }
    static rbd::RigidBodyModel<double> model() {
        return rbd::RigidBodyModel<double>::fromUrdfFile(urdfPath(), rbd::BaseType::Floating);
    }
    //! The thrust that holds quadrotor and load still: (0.5 + 0.1) kg g.
    static double hoverThrust() { return 0.6 * 9.81; }
    template <typename S = double>
    static std::shared_ptr<SystemT<S>> system(double cableDamping = 0.01) {
        return std::make_shared<SystemT<S>>(model().template cast<S>(), cableDamping);
    }
};

}  // namespace models
}  // namespace ct
