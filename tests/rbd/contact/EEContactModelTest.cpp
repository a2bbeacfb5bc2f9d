// The soft contact: spring law deep in the ground, nothing far above it, never pulling, damping
// against the motion, smooth (AD equals central differences), and forces reaching the dynamics.
#include <gtest/gtest.h>

#include <ct/core/derivatives/ADScalar.h>
#include <ct/rbd/contact/EEContactModel.h>

#include "../RbdTestUtils.h"

using namespace ct::rbd;

namespace {
EEContactModel<>::Parameters params() {
    EEContactModel<>::Parameters p;
    p.stiffness = 10000.0;
    p.damping = 200.0;
    p.alpha = 400.0;
    p.forceScale = 2.0;
    p.tangentialDamping = 100.0;
    p.velocityScale = 0.1;
    return p;
}
}  // namespace

TEST(EEContactModel, SpringLawDeepInTheGround) {
    const EEContactModel<> c({0}, params());
    // 5 cm deep at rest: softplus(alpha d)/alpha = d + log(1 + e^-20)/alpha ~ d, gate ~ 1.
    const Eigen::Vector3d f = c.force(Eigen::Vector3d(0.3, -0.2, -0.05), Eigen::Vector3d::Zero());
    EXPECT_NEAR(f(2), 10000.0 * 0.05, 1e-3);
    EXPECT_NEAR(f(0), 0.0, 1e-15);
    // Pressing in adds damping: f = k d + c |z'|.
    const Eigen::Vector3d g = c.force(Eigen::Vector3d(0, 0, -0.05), Eigen::Vector3d(0, 0, -0.1));
    EXPECT_NEAR(g(2), 500.0 + 200.0 * 0.1, 1e-3);
}

TEST(EEContactModel, NothingFarAboveTheGround) {
    const EEContactModel<> c({0}, params());
    const Eigen::Vector3d f = c.force(Eigen::Vector3d(0, 0, 0.1), Eigen::Vector3d(1.0, -1.0, -2.0));
    EXPECT_LT(f.norm(), 1e-12);
}

TEST(EEContactModel, NeverPullsAndDampsSliding) {
    const EEContactModel<> c({0}, params());
    std::mt19937 rng(51);
    for (int trial = 0; trial < 200; ++trial) {
        const Eigen::Vector3d p = rbd_test::randomVector(3, rng, 0.05);
        const Eigen::Vector3d v = rbd_test::randomVector(3, rng, 3.0);
        const Eigen::Vector3d f = c.force(p, v);
        EXPECT_GE(f(2), 0.0);
        // Tangential force opposes the sliding velocity and is bounded by c_t v0.
        EXPECT_LE(f(0) * v(0), 0.0);
        EXPECT_LE(f(1) * v(1), 0.0);
        EXPECT_LE(std::abs(f(0)), 100.0 * 0.1 + 1e-12);
    }
}

TEST(EEContactModel, IsSmoothForAutoDiff) {
    using AD = ct::core::ADScalar;
    for (auto smoothing :
         {EEContactModel<>::VelocitySmoothing::Tanh, EEContactModel<>::VelocitySmoothing::Sigmoid,
          EEContactModel<>::VelocitySmoothing::None}) {
        auto p = params();
        p.smoothing = smoothing;
        const EEContactModel<> c({0}, p);
        const EEContactModel<AD> cad = c.cast<AD>();
        for (double z : {-0.01, -0.002, 0.0, 0.003}) {
            const Eigen::Matrix<double, 6, 1> y0 =
                (Eigen::Matrix<double, 6, 1>() << 0.1, 0.2, z, 0.05, -0.02, -0.3).finished();
            Vector3<AD> pa, va;
            for (int i = 0; i < 3; ++i) {
                pa(i) = AD(y0(i), Eigen::VectorXd::Unit(6, i));
                va(i) = AD(y0(3 + i), Eigen::VectorXd::Unit(6, 3 + i));
            }
            const Vector3<AD> fa = cad.force(pa, va);
            const double h = 1e-7;
            for (int j = 0; j < 6; ++j) {
                Eigen::Matrix<double, 6, 1> yp = y0, ym = y0;
                yp(j) += h;
                ym(j) -= h;
                const Eigen::Vector3d d =
                    (c.force(Eigen::Vector3d(yp.head<3>()), Eigen::Vector3d(yp.tail<3>())) -
                     c.force(Eigen::Vector3d(ym.head<3>()), Eigen::Vector3d(ym.tail<3>()))) /
                    (2 * h);
                for (int i = 0; i < 3; ++i)
                    EXPECT_NEAR(fa(i).derivatives()(j), d(i), 1e-4 * (1 + std::abs(d(i))))
                        << "z " << z << " input " << j;
            }
        }
    }
}

TEST(EEContactModel, ForcesReachTheBodies) {
    const auto model = RigidBodyModel<>::fromUrdfFile(rbd_test::urdf("arm6.urdf"), BaseType::Fixed);
    RigidBodyData<> data(model);
    const int ee = model.frameId("ee");
    const EEContactModel<> c({ee}, params());
    std::mt19937 rng(52);
    const Eigen::VectorXd q = rbd_test::randomVector(6, rng, 1.0),
                          v = rbd_test::randomVector(6, rng, 1.0);
    forwardKinematics(model, data, q, v);
    // Lower the ground to just below the end effector so that it is in contact.
    auto p = params();
    p.groundHeight = framePose(model, data, ee).translation()(2) + 0.01;
    const EEContactModel<> touching({ee}, p);
    data.clearExternalForces();
    std::vector<Vector3<double>> forces;
    touching.apply(model, data, &forces);
    ASSERT_EQ(forces.size(), 1u);
    EXPECT_GT(forces[0](2), 50.0);
    const Eigen::Vector3d expected =
        touching.force(Eigen::Vector3d(framePose(model, data, ee).translation()),
                       Eigen::Vector3d(frameVelocity(model, data, ee).tail<3>()));
    EXPECT_LT((forces[0] - expected).norm(), 1e-12);
    // As joint torques: RNEA with the force equals RNEA without it minus J^T f.
    const Eigen::VectorXd a = Eigen::VectorXd::Zero(6);
    const Eigen::VectorXd withForce = rnea(model, data, q, v, a);
    data.clearExternalForces();
    const Eigen::VectorXd without = rnea(model, data, q, v, a);
    const Eigen::MatrixXd J = frameJacobian(model, data, q, ee);
    EXPECT_LT((withForce - (without - J.bottomRows<3>().transpose() * forces[0])).norm(), 1e-9);
    EXPECT_THROW(EEContactModel<>({ee},
                                  [] {
                                      auto b = params();
                                      b.stiffness = 0.0;
                                      return b;
                                  }()),
                 ct::Error);
}
