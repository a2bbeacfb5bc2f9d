#pragma once

#include <ct/rbd/systems/FloatingBaseFDSystem.h>
#include <array>
#include <memory>

#include "ModelPaths.h"

namespace ct {
namespace models {

/**
 * @brief HyQ, a hydraulic quadruped of about 86 kg with a floating base and 12 joints, from URDF,
 * standing on soft ground contacts at its four feet.
 *
 * x = (euler XYZ, p, q, w_B, v_B, v): 36 states; u = 12 joint torques. Joints are ordered
 * LF, LH, RF, RH (urdfdom sorts siblings by name), each HAA, HFE, KFE.
 * Usage: `auto hyq = ct::models::HyQ::system(); auto x0 = ct::models::HyQ::standingState();`
 */
struct HyQ {
    static constexpr int NJOINTS = 12, STATE_DIM = 36, CONTROL_DIM = 12;
    template <typename S = double>
    using SystemT = rbd::FloatingBaseFDSystem<STATE_DIM, CONTROL_DIM, S>;

    static std::string urdfPath() { return urdfFile("hyq.urdf"); }
    static const std::array<const char*, 4>& footFrames() {
        static const std::array<const char*, 4> feet{"lf_foot", "lh_foot", "rf_foot", "rh_foot"};
        return feet;
    }
    static rbd::RigidBodyModel<double> model() {
        return rbd::RigidBodyModel<double>::fromUrdfFile(urdfPath(), rbd::BaseType::Floating);
    }
    /**
     * Ground contacts: 15 kN/m (about 1.4 cm of compression per foot in stance), 100 N s/m of
     * normal and tangential damping, 2 mm of smoothing (alpha = 500 / m). The damping is low on
     * purpose: acting on the light lower leg (0.022 kg m^2 about the knee, 0.33 m lever) it adds
     * c l^2 / I = 500 / s, which keeps explicit RK4 stable at the 5 ms step of NMPC. The
     * tangential velocity is smoothed on v0 = 1 m/s: the tangential force saturates at c_t v0,
     * and with a smaller v0 (5 cm/s gives 5 N per foot) the feet stand on ice and no controller
     * can stop a push.
     */
    static rbd::EEContactModel<double>::Parameters contactParameters() {
        rbd::EEContactModel<double>::Parameters p;
        p.stiffness = 15000.0;
        p.damping = 100.0;
        p.alpha = 500.0;
        p.forceScale = 5.0;
        p.tangentialDamping = 100.0;
        p.velocityScale = 1.0;
        return p;
    }
    template <typename S = double>
    static std::shared_ptr<SystemT<S>> system(
        const rbd::EEContactModel<double>::Parameters& contact = contactParameters()) {
        const rbd::RigidBodyModel<S> m = model().template cast<S>();
        std::vector<int> feet;
        for (const char* f : footFrames())
            feet.push_back(m.frameId(f));
        return std::make_shared<SystemT<S>>(m, rbd::EEContactModel<S>(feet, contact));
    }
    //! Joint angles of the nominal stance: HFE +-0.6, KFE -+1.2 (knees "><"), feet under the hips.
    static Eigen::Matrix<double, NJOINTS, 1> standingJoints() {
        Eigen::Matrix<double, NJOINTS, 1> q;
        q << 0, 0.6, -1.2,  // LF
            0, -0.6, 1.2,   // LH
            0, 0.6, -1.2,   // RF
            0, -0.6, 1.2;   // RH
        return q;
    }
    //! At rest on the ground in the nominal stance, at the trunk height where the feet touch.
    static Eigen::Matrix<double, STATE_DIM, 1> standingState(double baseHeight = 0.56) {
        Eigen::Matrix<double, STATE_DIM, 1> x = Eigen::Matrix<double, STATE_DIM, 1>::Zero();
        x(5) = baseHeight;
        x.segment<NJOINTS>(6) = standingJoints();
        return x;
    }
};

}  // namespace models
}  // namespace ct
