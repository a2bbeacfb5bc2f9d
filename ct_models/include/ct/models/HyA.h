#pragma once

#include <ct/rbd/systems/FixBaseFDSystem.h>
#include <array>
#include <memory>

#include "ModelPaths.h"

namespace ct {
namespace models {

/**
 * @brief HyA, a 6-DoF hydraulic arm with a fixed base, from URDF.
 *
 * x = (q, v) with 6 joints, u = joint torques; the end-effector frame is "ee".
 * Usage: `auto arm = ct::models::HyA::system(); auto model = ct::models::HyA::model();`
 */
struct HyA {
    static constexpr int NJOINTS = 6, STATE_DIM = 12, CONTROL_DIM = 6;
    template <typename S = double>
    using SystemT = rbd::FixBaseFDSystem<STATE_DIM, CONTROL_DIM, S>;

    static std::string urdfPath() { return urdfFile("hya.urdf"); }
    static const std::array<const char*, NJOINTS>& jointNames() {
        static const std::array<const char*, NJOINTS> names{
            "shoulder_aa", "shoulder_fe", "elbow_fe", "wrist_r", "wrist_fe", "wrist_r2"};
        return names;
    }
    static const char* eeFrame() { return "ee"; }
    static rbd::RigidBodyModel<double> model() {
        return rbd::RigidBodyModel<double>::fromUrdfFile(urdfPath(), rbd::BaseType::Fixed);
    }
    template <typename S = double>
    static std::shared_ptr<SystemT<S>> system() {
        return std::make_shared<SystemT<S>>(model().template cast<S>());
    }
};

}  // namespace models
}  // namespace ct
