// HyQ's constraints: the generated foot contact forces against the templated model (values) and
// central differences (Jacobian), the friction-cone pyramid built from them, the constrained
// NMPC's containers from the settings and the URDF, and the squat jump under a torque limit below
// the unconstrained jump's peak, which the closed loop keeps.
#include <gtest/gtest.h>

#include <ct/models/HyQ.h>
#include <ct/models/HyQClosedLoop.h>
#include <ct/models/HyQFrictionCone.h>
#include <random>

#include "RandomNear.h"

using namespace ct::models;

namespace {
using ct_test::randomNear;

//! d f / d x by central differences.
template <typename F>
Eigen::MatrixXd differences(F f, const Eigen::VectorXd& x, int rows) {
    Eigen::MatrixXd J(rows, x.size());
    for (int j = 0; j < x.size(); ++j) {
        const double h = 1e-6 * (1.0 + std::abs(x(j)));
        Eigen::VectorXd xp = x, xm = x;
        xp(j) += h;
        xm(j) -= h;
        J.col(j) = (f(xp) - f(xm)) / (2 * h);
    }
    return J;
}

HyQScenario limitedJump() {
    HyQScenario sc;
    sc.duration = 1.6;
    sc.pushTime = -1.0;
    sc.squatStart = 0.1;
    sc.squatEnd = sc.jumpTime = 0.7;
    sc.squatDepth = 0.1;
    return sc;
}
}  // namespace

TEST(HyQContactForces, EqualTheTemplatedModel) {
    HyQContactForces generated;
    auto plain = HyQ::system();
    std::mt19937 rng(5);
    for (int trial = 0; trial < 5; ++trial) {
        // Near the stance (the feet in contact), moving.
        Eigen::Matrix<double, 36, 1> x = randomNear(HyQ::standingState(0.55), 0.05, rng);
        x.tail<18>() += randomNear(Eigen::VectorXd::Zero(18), 0.3, rng);
        Eigen::Matrix<double, 36, 1> dx;
        plain->computeControlledDynamics(x, 0.0, Eigen::Matrix<double, 12, 1>::Zero(), dx);
        const HyQContactForces::Forces f = generated.forces(x);
        double normal = 0.0;
        for (int i = 0; i < 4; ++i) {
            const Eigen::Vector3d expected = plain->contactForces()[static_cast<std::size_t>(i)];
            EXPECT_LT((f.segment<3>(3 * i) - expected).norm(), 1e-10 * (1 + expected.norm()));
            normal += expected(2);
        }
        EXPECT_GT(normal, 100.0);
        const Eigen::MatrixXd J = generated.jacobian(x);
        const Eigen::MatrixXd Jfd = differences(
            [&](const Eigen::VectorXd& y) { return Eigen::VectorXd(generated.forces(y)); },
            Eigen::VectorXd(x), 12);
        EXPECT_LT((J - Jfd).cwiseAbs().maxCoeff(), 1e-5 * (1 + Jfd.cwiseAbs().maxCoeff()));
        for (int r = 0; r < 12; ++r)
            for (int c = 0; c < 36; ++c)
                if (!generated.sparsity()(r, c)) {
                    EXPECT_EQ(J(r, c), 0.0);
                }
    }
    // A foot's force depends on its own leg, not on another's (LF: joints 6 - 8; LH: 9 - 11).
    EXPECT_TRUE(generated.sparsity()(2, 7));
    EXPECT_FALSE(generated.sparsity()(2, 10));
    EXPECT_THROW(generated.forces(Eigen::VectorXd::Zero(35)), ct::Error);
    Eigen::VectorXd bad = HyQ::standingState();
    bad(4) = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(generated.jacobian(bad), ct::Error);
}

TEST(HyQFrictionCone, IsThePyramidOfTheFootForces) {
    const double mu = 0.6;
    HyQFrictionCone cone(mu);
    HyQContactForces forces;
    ASSERT_EQ(cone.getConstraintSize(), 16u);
    EXPECT_TRUE((cone.getUpperBound().array() == 0.0).all());
    EXPECT_TRUE((cone.getLowerBound().array() == -std::numeric_limits<double>::infinity()).all());
    // Standing still: vertical forces, every row inside by mu f_z.
    const HyQNmpc::Equilibrium stand = HyQNmpc::standingEquilibrium();
    const Eigen::VectorXd u = stand.u;
    Eigen::VectorXd g = cone.evaluate(stand.x, u, 0.0);
    const auto f0 = forces.forces(stand.x);
    for (int i = 0; i < 4; ++i)
        for (int s = 0; s < 4; ++s)
            EXPECT_NEAR(g(4 * i + s), -mu * f0(3 * i + 2), 1e-6) << i << " " << s;
    EXPECT_LT(g.maxCoeff(), -50.0);
    // Sliding sideways fast on lightly loaded feet: the tangential force leaves the cone.
    Eigen::VectorXd x = stand.x;
    x(5) += 0.012;  // the trunk raised: the springs nearly unloaded
    x(22) = 1.5;    // v_y of the trunk (body frame), the feet slide with it
    g = cone.evaluate(x, u, 0.0);
    const auto f = forces.forces(x);
    for (int i = 0; i < 4; ++i) {
        EXPECT_NEAR(g(4 * i + 0), f(3 * i) - mu * f(3 * i + 2), 1e-9);
        EXPECT_NEAR(g(4 * i + 1), -f(3 * i) - mu * f(3 * i + 2), 1e-9);
        EXPECT_NEAR(g(4 * i + 2), f(3 * i + 1) - mu * f(3 * i + 2), 1e-9);
        EXPECT_NEAR(g(4 * i + 3), -f(3 * i + 1) - mu * f(3 * i + 2), 1e-9);
        EXPECT_GT(g(4 * i + 3), 0.0) << "foot " << i;  // -f_y > mu f_z: outside
    }
    // Jacobians: the state's by central differences, nothing on the input.
    const Eigen::MatrixXd J = cone.jacobianState(x, u, 0.0);
    const Eigen::MatrixXd Jfd =
        differences([&](const Eigen::VectorXd& y) { return cone.evaluate(y, u, 0.0); }, x, 16);
    EXPECT_LT((J - Jfd).cwiseAbs().maxCoeff(), 1e-5 * (1 + Jfd.cwiseAbs().maxCoeff()));
    EXPECT_EQ(cone.jacobianInput(x, u, 0.0), Eigen::MatrixXd::Zero(16, 12));
    Eigen::VectorXi rows, cols;
    cone.sparsityPatternState(rows, cols);
    EXPECT_EQ(static_cast<std::size_t>(rows.size()), cone.getNumNonZerosJacobianState());
    EXPECT_LT(rows.size(), 16 * 36);
    double outside = 0.0, total = J.cwiseAbs().sum();
    Eigen::MatrixXd masked = J;
    for (Eigen::Index e = 0; e < rows.size(); ++e)
        masked(rows(e), cols(e)) = 0.0;
    outside = masked.cwiseAbs().sum();
    EXPECT_EQ(outside, 0.0);
    EXPECT_GT(total, 0.0);
    EXPECT_THROW(HyQFrictionCone(0.0), ct::Error);
    EXPECT_THROW(HyQFrictionCone{std::numeric_limits<double>::infinity()}, ct::Error);
}

TEST(HyQNmpc, ConstraintsComeFromTheSettingsAndTheUrdf) {
    HyQNmpcSettings s;
    {
        const HyQNmpc free(s);
        EXPECT_FALSE(free.constrained());
        const auto p = free.problem(free.equilibrium().x);
        EXPECT_FALSE(p.hasInputBoxConstraints() || p.hasStateBoxConstraints() ||
                     p.hasGeneralConstraints());
        EXPECT_EQ(free.solverSettings().lqocp_solver,
                  ct::optcon::NLOptConSettings::GNRICCATI_SOLVER);
    }
    s.torqueLimits = s.jointLimits = s.frictionCone = true;
    s.ipmIterations = 3;
    const HyQNmpc nmpc(s);
    ASSERT_TRUE(nmpc.constrained());
    // URDF effort limits: 150 Nm (HAA), 180 Nm (HFE, KFE).
    const Eigen::VectorXd tau = nmpc.jointTorqueLimits();
    for (int leg = 0; leg < 4; ++leg) {
        EXPECT_EQ(tau(3 * leg), 150.0);
        EXPECT_EQ(tau(3 * leg + 1), 180.0);
        EXPECT_EQ(tau(3 * leg + 2), 180.0);
    }
    const auto p = nmpc.problem(nmpc.equilibrium().x);
    ASSERT_TRUE(p.hasInputBoxConstraints() && p.hasStateBoxConstraints() &&
                p.hasGeneralConstraints() && p.hasSoftGeneralConstraints());
    auto& box = *p.getInputBoxConstraints();
    box.initialize();
    EXPECT_EQ(box.getIntermediateConstraintsCount(), 12u);
    EXPECT_EQ(box.getUpperBoundsIntermediate(), tau);
    auto& joints = *p.getStateBoxConstraints();
    joints.initialize();
    ASSERT_EQ(joints.getIntermediateConstraintsCount(), 12u);
    EXPECT_EQ(joints.getTerminalConstraintsCount(), 12u);
    // LF KFE and RH KFE (URDF: [-2.4, -0.2] and [0.2, 2.4]); the standing joints are inside.
    EXPECT_EQ(joints.getLowerBoundsIntermediate()(2), -2.4);
    EXPECT_EQ(joints.getUpperBoundsIntermediate()(2), -0.2);
    EXPECT_EQ(joints.getLowerBoundsIntermediate()(11), 0.2);
    joints.setCurrentStateAndControl(nmpc.equilibrium().x, nmpc.equilibrium().u, 0.0);
    EXPECT_EQ(joints.evaluateIntermediate(), nmpc.equilibrium().x.segment<12>(6));
    auto& cone = *p.getGeneralConstraints();
    cone.initialize();
    EXPECT_EQ(cone.getIntermediateConstraintsCount(), 16u);
    EXPECT_EQ(cone.getTerminalConstraintsCount(), 0u);
    EXPECT_EQ(p.getSoftGeneralConstraints().z,
              Eigen::VectorXd::Constant(16, s.frictionConeLinearPenalty));
    const auto settings = nmpc.solverSettings();
    EXPECT_EQ(settings.lqocp_solver, ct::optcon::NLOptConSettings::IPM_SOLVER);
    EXPECT_EQ(settings.lqoc_solver_settings.num_lqoc_iterations, 3);
    // An override of the torque limit.
    s.torqueLimit = 60.0;
    EXPECT_EQ(HyQNmpc(s).jointTorqueLimits(), Eigen::VectorXd::Constant(12, 60.0));
}

TEST(HyQNmpc, RejectsBadConstraintSettings) {
    auto expectError = [](HyQNmpcSettings s, const char* name) {
        try {
            s.validate();
            ADD_FAILURE() << name << " was accepted";
        } catch (const ct::Error& e) {
            EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
        }
    };
    HyQNmpcSettings s;
    s.torqueLimit = -1.0;
    expectError(s, "torqueLimit");
    s = HyQNmpcSettings();
    s.frictionCoefficient = 0.0;
    expectError(s, "frictionCoefficient");
    s = HyQNmpcSettings();
    s.frictionConeLinearPenalty = s.frictionConeQuadraticPenalty = 0.0;
    expectError(s, "penalties");
    s = HyQNmpcSettings();
    s.ipmIterations = 0;
    expectError(s, "ipmIterations");
}

TEST(HyQNmpc, SquatJumpKeepsATorqueLimitThatBinds) {
    const HyQScenario sc = limitedJump();
    HyQClosedLoop free(HyQNmpc(), sc);
    const auto unconstrained = free.run();
    const double limit = 75.0;
    ASSERT_GT(unconstrained.maxTorque, limit + 10.0);  // the limit would bind

    HyQNmpcSettings s;
    s.torqueLimits = s.jointLimits = s.frictionCone = true;
    s.torqueLimit = limit;
    HyQClosedLoop loop(HyQNmpc(s), sc);
    const auto r = loop.run();
    EXPECT_EQ(r.failures, 0);
    // The commanded torque (feedforward and feedback, at every plant step) stays at the limit
    // up to what the policy's feedback adds between two cycles (0.33 Nm here, 0.4 % of it).
    EXPECT_LT(r.maxTorqueViolation, 1.0);
    EXPECT_GT(r.maxTorque, limit - 1.0);  // and uses it
    EXPECT_GT(r.longestFlight, 0.1);      // still a jump
    EXPECT_LT(r.maxBaseError, 0.1);
    EXPECT_LT(r.finalBaseError, 0.02);
    // Measured against the URDF's 150 / 180 Nm, which the unconstrained jump stays below.
    EXPECT_EQ(unconstrained.maxTorqueViolation, 0.0);
}
