#pragma once

#include <ct/rbd/systems/FixBaseFDSystem.h>
#include <memory>

#include "ModelPaths.h"

namespace ct {
namespace models {

/**
 * @brief An inverted pendulum from URDF: one revolute joint (a 1 kg, 1 m rod) with second-order
 * actuator dynamics, as a fixed-base ct_rbd system.
 *
 * x = (q, v, tau, tau'), u = commanded torque; q = 0 hangs down, q = pi is upright.
 * Usage: `auto pendulum = ct::models::InvertedPendulum::system();`
 */
struct InvertedPendulum {
    static constexpr int STATE_DIM = 4, CONTROL_DIM = 1;
    template <typename S = double>
    using SystemT = rbd::FixBaseFDSystem<STATE_DIM, CONTROL_DIM, S>;

    static std::string urdfPath() { return urdfFile("inverted_pendulum.urdf"); }
    static const char* jointName() { return "pendulum_joint"; }
    static const char* tipFrame() { return "tip"; }
    static rbd::RigidBodyModel<double> model() {
        return rbd::RigidBodyModel<double>::fromUrdfFile(urdfPath(), rbd::BaseType::Fixed);
    }
    //! The actuator: natural frequency 60 rad/s, damping ratio 1.
    static rbd::FDSystemOptions options() {
        rbd::FDSystemOptions o;
        o.actuatorDynamics = true;
        o.actuatorFrequency = 60.0;
        o.actuatorDamping = 1.0;
        return o;
    }
    template <typename S = double>
    static std::shared_ptr<SystemT<S>> system() {
        return std::make_shared<SystemT<S>>(model().template cast<S>(), options());
    }
};

}  // namespace models
}  // namespace ct
