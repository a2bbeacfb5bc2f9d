// The forward-dynamics systems: state layout and derivative against the algorithms, end-effector
// forces as J^T f, actuator dynamics, the floating base's kinematic rows and free fall.
#include <gtest/gtest.h>

#include <ct/rbd/systems/FixBaseFDSystem.h>
#include <ct/rbd/systems/FloatingBaseFDSystem.h>

#include "../RbdTestUtils.h"

using namespace ct::rbd;
using rbd_test::randomVector;

namespace {
RigidBodyModel<> arm(BaseType base = BaseType::Fixed) {
    return RigidBodyModel<>::fromUrdfFile(rbd_test::urdf("arm6.urdf"), base);
}
}  // namespace

TEST(FixBaseFDSystem, DerivativeIsVelocityAndAba) {
    const auto model = arm();
    FixBaseFDSystem<> sys(model);
    EXPECT_EQ(sys.stateDim(), 12);
    EXPECT_EQ(sys.controlDim(), 6);
    RigidBodyData<> data(model);
    std::mt19937 rng(41);
    const Eigen::VectorXd x = randomVector(12, rng, 2.0), u = randomVector(6, rng, 10.0);
    Eigen::VectorXd dx(12);
    sys.computeControlledDynamics(x, 0.0, u, dx);
    EXPECT_LT((dx.head(6) - x.tail(6)).norm(), 1e-15);
    EXPECT_LT(
        (dx.tail(6) - aba(model, data, Eigen::VectorXd(x.head(6)), Eigen::VectorXd(x.tail(6)), u))
            .norm(),
        1e-12);
}

TEST(FixBaseFDSystem, EndEffectorForcesActThroughTheJacobianTranspose) {
    const auto model = arm();
    FDSystemOptions options;
    options.eeForceFrames = {"ee"};
    FixBaseFDSystem<> sys(model, options);
    ASSERT_EQ(sys.controlDim(), 9);
    RigidBodyData<> data(model);
    std::mt19937 rng(42);
    const Eigen::VectorXd x = randomVector(12, rng, 2.0), tau = randomVector(6, rng, 10.0),
                          f = randomVector(3, rng, 20.0);
    Eigen::VectorXd u(9), dx(12);
    u << tau, f;
    sys.computeControlledDynamics(x, 0.0, u, dx);
    const Eigen::VectorXd q = x.head(6), v = x.tail(6);
    const Eigen::MatrixXd J = frameJacobian(model, data, q, model.frameId("ee"));
    const Eigen::VectorXd expected =
        aba(model, data, q, v, Eigen::VectorXd(tau + J.bottomRows<3>().transpose() * f));
    EXPECT_LT((dx.tail(6) - expected).norm(), 1e-10);
}

TEST(FixBaseFDSystem, SecondOrderActuators) {
    const auto model = arm();
    FDSystemOptions options;
    options.actuatorDynamics = true;
    options.actuatorFrequency = 40.0;
    options.actuatorDamping = 0.7;
    FixBaseFDSystem<> sys(model, options);
    ASSERT_EQ(sys.stateDim(), 24);
    RigidBodyData<> data(model);
    std::mt19937 rng(43);
    const Eigen::VectorXd x = randomVector(24, rng, 2.0), u = randomVector(6, rng, 10.0);
    Eigen::VectorXd dx(24);
    sys.computeControlledDynamics(x, 0.0, u, dx);
    const Eigen::VectorXd tau = x.segment(12, 6), dtau = x.segment(18, 6);
    // The joints feel the actuator output, not the command.
    EXPECT_LT((dx.segment(6, 6) -
               aba(model, data, Eigen::VectorXd(x.head(6)), Eigen::VectorXd(x.segment(6, 6)), tau))
                  .norm(),
              1e-12);
    EXPECT_LT((dx.segment(12, 6) - dtau).norm(), 1e-15);
    const Eigen::VectorXd ddtau = 1600.0 * (u - tau) - 2.0 * 0.7 * 40.0 * dtau;
    EXPECT_LT((dx.segment(18, 6) - ddtau).norm(), 1e-10);
}

TEST(FixBaseFDSystem, RejectsBadConstruction) {
    EXPECT_THROW(FixBaseFDSystem<>(arm(BaseType::Floating)), ct::Error);
    FDSystemOptions bad;
    bad.actuatorDynamics = true;
    bad.actuatorFrequency = -1.0;
    EXPECT_THROW(FixBaseFDSystem<>(arm(), bad), ct::Error);
    FDSystemOptions missing;
    missing.eeForceFrames = {"gripper"};
    EXPECT_THROW(FixBaseFDSystem<>(arm(), missing), ct::Error);
    // Fixed sizes must match the model.
    EXPECT_THROW((FixBaseFDSystem<10, 6>(arm())), ct::Error);
    EXPECT_NO_THROW((FixBaseFDSystem<12, 6>(arm())));
}

TEST(FloatingBaseFDSystem, StateLayoutAndKinematicRows) {
    const auto model = arm(BaseType::Floating);
    FloatingBaseFDSystem<> sys(model);
    ASSERT_EQ(sys.stateDim(), 24);
    ASSERT_EQ(sys.controlDim(), 6);
    RigidBodyData<> data(model);
    std::mt19937 rng(44);
    const Eigen::VectorXd x = randomVector(24, rng, 1.0), u = randomVector(6, rng, 10.0);
    Eigen::VectorXd dx(24);
    sys.computeControlledDynamics(x, 0.0, u, dx);
    const Eigen::Vector3d euler = x.head<3>();
    const Eigen::Matrix3d R = rotationFromEulerXYZ(Vector3<double>(euler));
    const Vector6<double> twist = x.segment<6>(12);
    // e' maps back to the body rates, p' = R v_B, q' = v.
    EXPECT_LT((bodyRatesFromEulerRatesXYZ(Vector3<double>(euler)) * dx.head<3>() - twist.head<3>())
                  .norm(),
              1e-12);
    EXPECT_LT((dx.segment<3>(3) - R * twist.tail<3>()).norm(), 1e-14);
    EXPECT_LT((dx.segment(6, 6) - x.tail(6)).norm(), 1e-15);
    const Eigen::VectorXd acc =
        aba(model, data, sys.basePose(x), twist, Eigen::VectorXd(x.segment(6, 6)),
            Eigen::VectorXd(x.tail(6)), u);
    EXPECT_LT((dx.tail(12) - acc).norm(), 1e-12);
    // makeState puts the parts back where they came from.
    EXPECT_LT((sys.makeState(euler, x.segment<3>(3), x.segment(6, 6), twist, x.tail(6)) - x).norm(),
              1e-15);
}

TEST(FloatingBaseFDSystem, ARobotAtRestFallsAtG) {
    const auto model = arm(BaseType::Floating);
    FloatingBaseFDSystem<24, 6> sys(model);
    Eigen::Matrix<double, 24, 1> x = Eigen::Matrix<double, 24, 1>::Zero();
    x.head<3>() << 0.3, -0.4, 1.0;
    x.segment<6>(6) << 0.1, 0.2, 0.3, 0.0, 0.5, -0.2;
    Eigen::Matrix<double, 24, 1> dx;
    sys.computeControlledDynamics(x, 0.0, Eigen::Matrix<double, 6, 1>::Zero(), dx);
    const Eigen::Matrix3d R = rotationFromEulerXYZ(Vector3<double>(x.head<3>()));
    EXPECT_LT(dx.head(12).norm(), 1e-15);
    EXPECT_LT(dx.segment<3>(12).norm(), 1e-10);
    EXPECT_LT((dx.segment<3>(15) - R.transpose() * Eigen::Vector3d(0, 0, -9.81)).norm(), 1e-10);
    EXPECT_LT(dx.tail(6).norm(), 1e-10);
}
