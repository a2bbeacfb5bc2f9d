// ct_models: each model's sizes, names and masses, and its dynamics against a closed form or a
// physical identity (the KDL oracle covers the URDF models in tests/rbd).
#include <gtest/gtest.h>

#include <ct/models/models.h>
#include <random>

using namespace ct::models;

TEST(InvertedPendulum, MatchesTheRodEquation) {
    auto sys = InvertedPendulum::system();
    ASSERT_EQ(sys->stateDim(), InvertedPendulum::STATE_DIM);
    ASSERT_EQ(sys->controlDim(), InvertedPendulum::CONTROL_DIM);
    EXPECT_NEAR(sys->model().totalMass(), 1.0, 1e-12);
    // Rod of 1 kg and 1 m about its end: (m L^2 / 3) q'' = tau - m g (L / 2) sin q.
    for (double q : {0.0, 0.4, 2.0, M_PI}) {
        Eigen::Vector4d x(q, 0.3, 1.5, -2.0);
        Eigen::Matrix<double, 1, 1> u(0.7);
        Eigen::Vector4d dx;
        sys->computeControlledDynamics(x, 0.0, u, dx);
        EXPECT_NEAR(dx(0), 0.3, 1e-15);
        EXPECT_NEAR(dx(1), 3.0 * (1.5 - 9.81 * 0.5 * std::sin(q)), 1e-9) << q;
        EXPECT_NEAR(dx(2), -2.0, 1e-15);
        EXPECT_NEAR(dx(3), 3600.0 * (0.7 - 1.5) - 2.0 * 60.0 * -2.0, 1e-9);
    }
}

TEST(HyA, SizesNamesAndMass) {
    auto sys = HyA::system();
    EXPECT_EQ(sys->stateDim(), 12);
    EXPECT_EQ(sys->controlDim(), 6);
    const auto model = HyA::model();
    for (int j = 0; j < HyA::NJOINTS; ++j)
        EXPECT_EQ(model.jointNames()[j], HyA::jointNames()[j]);
    EXPECT_NEAR(model.totalMass(), 18.0, 1e-12);
    EXPECT_NO_THROW(model.frameId(HyA::eeFrame()));
    // Stretched out along x at q = 0: the end effector is 0.45 + 0.4 + 0.06 + 0.06 + 0.08 out.
    ct::rbd::RigidBodyData<> data(model);
    ct::rbd::forwardKinematics(model, data, Eigen::VectorXd(Eigen::VectorXd::Zero(6)));
    const Eigen::Vector3d p =
        ct::rbd::framePose(model, data, model.frameId(HyA::eeFrame())).translation();
    EXPECT_LT((p - Eigen::Vector3d(1.05, 0.0, 0.4)).norm(), 1e-12);
}

TEST(HyQ, SizesNamesMassAndStance) {
    auto sys = HyQ::system();
    EXPECT_EQ(sys->stateDim(), 36);
    EXPECT_EQ(sys->controlDim(), 12);
    EXPECT_TRUE(sys->hasContacts());
    const auto model = HyQ::model();
    EXPECT_NEAR(model.totalMass(), 60.0 + 4 * (2.93 + 2.638 + 0.881), 1e-9);
    EXPECT_EQ(model.jointNames()[0], "lf_haa_joint");
    EXPECT_EQ(model.jointNames()[3], "lh_haa_joint");
    EXPECT_EQ(model.jointNames()[11], "rh_kfe_joint");
    // In the nominal stance the feet are under the hips and on the ground.
    const auto x = HyQ::standingState();
    ct::rbd::RigidBodyData<> data(model);
    ct::rbd::forwardKinematics(model, data, sys->basePose(x), Eigen::VectorXd(x.segment<12>(6)));
    for (const char* foot : HyQ::footFrames()) {
        const Eigen::Vector3d p =
            ct::rbd::framePose(model, data, model.frameId(foot)).translation();
        EXPECT_NEAR(p(2), 0.0, 0.005) << foot;
        EXPECT_NEAR(std::abs(p(0)), 0.3735, 0.02) << foot;
        EXPECT_NEAR(std::abs(p(1)), 0.287, 1e-9) << foot;
    }
}

TEST(Quadrotor, HoverFreeFallAndRates) {
    Quadrotor quad;
    Eigen::Matrix<double, 12, 1> x = Eigen::Matrix<double, 12, 1>::Zero(), dx;
    quad.computeControlledDynamics(x, 0.0, Eigen::Vector4d(Quadrotor::hoverThrust(), 0, 0, 0), dx);
    EXPECT_LT(dx.norm(), 1e-15);
    quad.computeControlledDynamics(x, 0.0, Eigen::Vector4d::Zero(), dx);
    EXPECT_NEAR(dx(8), -9.81, 1e-15);
    // Tilted by roll a: the thrust's world direction is R e_z = (0, -sin a, cos a).
    x(3) = 0.3;
    x.tail<3>() << 0.5, -0.2, 0.1;
    quad.computeControlledDynamics(x, 0.0, Eigen::Vector4d(2.0, 0.01, 0.02, 0.003), dx);
    EXPECT_NEAR(dx(7), -std::sin(0.3) * 2.0 / 0.5, 1e-14);
    EXPECT_NEAR(dx(8), std::cos(0.3) * 2.0 / 0.5 - 9.81, 1e-14);
    // Euler's equations: J w' = tau - w x J w.
    EXPECT_NEAR(dx(9), (0.01 - (0.004 - 0.00232) * -0.2 * 0.1) / 0.00232, 1e-10);
    EXPECT_NEAR(dx(11), (0.003 - 0.0) / 0.004, 1e-12);
}

TEST(QuadrotorWithLoad, HoversAndFallsTogether) {
    auto sys = QuadrotorWithLoad::system();
    ASSERT_EQ(sys->stateDim(), 16);
    ASSERT_EQ(sys->controlDim(), 4);
    Eigen::Matrix<double, 16, 1> x = Eigen::Matrix<double, 16, 1>::Zero(), dx;
    x(5) = 2.0;
    sys->computeControlledDynamics(x, 0.0,
                                   Eigen::Vector4d(QuadrotorWithLoad::hoverThrust(), 0, 0, 0), dx);
    EXPECT_LT(dx.norm(), 1e-12);
    // Without thrust, quadrotor and load fall together: no swing starts, the base falls at g.
    x(6) = 0.4;  // cable swung out about x
    sys->computeControlledDynamics(x, 0.0, Eigen::Vector4d::Zero(), dx);
    EXPECT_LT(dx.segment<2>(14).norm(), 1e-10);
    EXPECT_LT((dx.segment<3>(11) - Eigen::Vector3d(0, 0, -9.81)).norm(), 1e-10);
    // With thrust, the swinging load pulls the quadrotor sideways.
    sys->computeControlledDynamics(x, 0.0,
                                   Eigen::Vector4d(QuadrotorWithLoad::hoverThrust(), 0, 0, 0), dx);
    EXPECT_GT(std::abs(dx(12)), 0.1);
    EXPECT_LT(dx(14), 0.0);  // the cable swings back
}

TEST(ModelPaths, MissingFilesAreNamed) {
    try {
        urdfFile("no_such_robot.urdf");
        FAIL() << "no exception";
    } catch (const ct::Error& e) {
        EXPECT_NE(std::string(e.what()).find("'no_such_robot.urdf' not found"), std::string::npos);
    }
}
