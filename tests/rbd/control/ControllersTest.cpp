// Computed torque makes the joint error follow e'' + Kd e' + Kp e = 0 exactly; joint PID holds a
// pendulum against gravity at its set point.
#include <gtest/gtest.h>

#include <ct/core/integration/Integrator.h>
#include <ct/rbd/control/InverseDynamicsController.h>
#include <ct/rbd/control/JointPositionPIDController.h>
#include <ct/rbd/systems/FixBaseFDSystem.h>

#include "../RbdTestUtils.h"

using namespace ct::rbd;

TEST(InverseDynamicsController, ErrorFollowsTheCriticallyDampedSolution) {
    const auto model = RigidBodyModel<>::fromUrdfFile(rbd_test::urdf("arm6.urdf"), BaseType::Fixed);
    auto sys = std::make_shared<FixBaseFDSystem<>>(model);
    // Kp = w^2, Kd = 2 w with w = 10: e(t) = e0 (1 + w t) exp(-w t) from rest.
    const double w = 10.0;
    auto controller = std::make_shared<InverseDynamicsController<>>(
        model, Eigen::VectorXd::Constant(6, w * w), Eigen::VectorXd::Constant(6, 2 * w));
    Eigen::VectorXd qDes(6);
    qDes << 0.5, -0.3, 0.8, 0.05, 1.0, -0.7;
    controller->setReference(qDes);
    sys->setController(controller);
    ct::core::Integrator<Eigen::Dynamic> integrator(sys, ct::core::RK4);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(12);
    const double T = 0.3;
    integrator.integrate_n_steps(x, 0.0, 3000, T / 3000);
    const Eigen::VectorXd e0 = qDes, e = qDes - x.head(6);
    const Eigen::VectorXd expected = e0 * (1 + w * T) * std::exp(-w * T);
    EXPECT_LT((e - expected).norm(), 1e-8);
    // e' = -e0 w^2 t exp(-w t).
    EXPECT_LT((-x.tail(6) - (-e0 * w * w * T * std::exp(-w * T))).norm(), 1e-7);
}

TEST(InverseDynamicsController, RejectsBadGains) {
    const auto model = RigidBodyModel<>::fromUrdfFile(rbd_test::urdf("arm6.urdf"), BaseType::Fixed);
    EXPECT_THROW(InverseDynamicsController<>(model, Eigen::VectorXd::Constant(6, -1.0),
                                             Eigen::VectorXd::Constant(6, 1.0)),
                 ct::Error);
    EXPECT_THROW(InverseDynamicsController<>(model, Eigen::VectorXd::Constant(5, 1.0),
                                             Eigen::VectorXd::Constant(6, 1.0)),
                 ct::Error);
}

TEST(JointPositionPIDController, HoldsAPendulumAgainstGravity) {
    // A 1 kg point pendulum on a 0.5 m arm about y.
    const std::string urdf = R"(<robot name="p"><link name="base"/>
      <joint name="hinge" type="continuous"><parent link="base"/><child link="bob"/>
        <axis xyz="0 1 0"/></joint>
      <link name="bob"><inertial><origin xyz="0 0 -0.5"/><mass value="1"/>
        <inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial></link>
    </robot>)";
    const auto model = RigidBodyModel<>::fromUrdfString(urdf, BaseType::Fixed);
    auto sys = std::make_shared<FixBaseFDSystem<2, 1>>(model);
    ct::core::PIDController<>::parameters_t p;
    p.k_p = 40.0;
    p.k_i = 40.0;
    p.k_d = 8.0;
    p.dt = 1e-3;
    auto pid = std::make_shared<JointPositionPIDController<2, 1>>(
        1, 0, 1, 1, Eigen::VectorXd::Constant(1, 0.8), p);
    sys->setController(pid);
    // Sampled at the PID's dt: one RK4 step per sample with the input held.
    Eigen::Vector2d x = Eigen::Vector2d::Zero();
    Eigen::Matrix<double, 1, 1> u;
    for (int k = 0; k < 10000; ++k) {
        pid->computeControl(x, k * 1e-3, u);
        auto f = [&](const Eigen::Vector2d& s) {
            Eigen::Vector2d d;
            sys->computeControlledDynamics(s, 0.0, u, d);
            return d;
        };
        const Eigen::Vector2d k1 = f(x), k2 = f(x + 0.5e-3 * k1), k3 = f(x + 0.5e-3 * k2),
                              k4 = f(x + 1e-3 * k3);
        x += 1e-3 / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    EXPECT_NEAR(x(0), 0.8, 1e-4);
    EXPECT_NEAR(x(1), 0.0, 1e-4);
    // At rest the torque balances gravity: m g l sin(q).
    pid->computeControl(x, 10.0, u);
    EXPECT_NEAR(u(0), 9.81 * 0.5 * std::sin(0.8), 1e-2);
}
