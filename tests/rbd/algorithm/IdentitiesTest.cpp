// Fixed-base identities: ABA undoes RNEA, M from CRBA equals RNEA's columns, Jacobians are the
// derivatives of forward kinematics, AD through RNEA gives M, and a passive robot conserves
// energy.
#include <gtest/gtest.h>

#include <ct/core/derivatives/ADScalar.h>

#include "../RbdTestUtils.h"

using namespace ct::rbd;
using rbd_test::randomVector;

namespace {
class Identities : public ::testing::TestWithParam<const char*> {
protected:
    Identities()
        : model(RigidBodyModel<>::fromUrdfFile(rbd_test::urdf(GetParam()), BaseType::Fixed)),
          data(model),
          n(model.nJoints()) {}
    RigidBodyModel<> model;
    RigidBodyData<> data;
    int n;
};
}  // namespace

TEST_P(Identities, AbaUndoesRnea) {
    std::mt19937 rng(11);
    for (int trial = 0; trial < 50; ++trial) {
        const Eigen::VectorXd q = randomVector(n, rng, 3.0), v = randomVector(n, rng, 4.0),
                              a = randomVector(n, rng, 10.0);
        const Eigen::VectorXd tau = rnea(model, data, q, v, a);
        EXPECT_LT((aba(model, data, q, v, tau) - a).norm(), 1e-9 * (1 + a.norm()));
    }
}

TEST_P(Identities, CrbaEqualsRneaColumns) {
    std::mt19937 rng(12);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    for (int trial = 0; trial < 20; ++trial) {
        const Eigen::VectorXd q = randomVector(n, rng, 3.0);
        const Eigen::MatrixXd M = crba(model, data, q);
        const Eigen::VectorXd g = computeGravityTerms(model, data, q);
        for (int j = 0; j < n; ++j) {
            const Eigen::VectorXd col =
                rnea(model, data, q, zero, Eigen::VectorXd(Eigen::VectorXd::Unit(n, j))) - g;
            EXPECT_LT((M.col(j) - col).norm(), 1e-12);
        }
        EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues().minCoeff(), 0);
    }
}

TEST_P(Identities, JacobianIsTheDerivativeOfTheFramePose) {
    std::mt19937 rng(13);
    const double h = 1e-6;
    for (const auto& name : model.frameNames()) {
        const int id = model.frameId(name);
        const Eigen::VectorXd q = randomVector(n, rng, 2.0);
        const Eigen::MatrixXd J = frameJacobian(model, data, q, id);
        for (int j = 0; j < n; ++j) {
            Eigen::VectorXd qp = q, qm = q;
            qp(j) += h;
            qm(j) -= h;
            forwardKinematics(model, data, qp);
            const Isometry3<double> Tp = framePose(model, data, id);
            forwardKinematics(model, data, qm);
            const Isometry3<double> Tm = framePose(model, data, id);
            const Eigen::Vector3d dp = (Tp.translation() - Tm.translation()) / (2 * h);
            const Eigen::Matrix3d W = (Tp.linear() - Tm.linear()) / (2 * h) *
                                      (0.5 * (Tp.linear() + Tm.linear())).transpose();
            const Eigen::Vector3d w(W(2, 1), W(0, 2), W(1, 0));
            EXPECT_LT((J.col(j).tail<3>() - dp).norm(), 1e-8) << name << " joint " << j;
            EXPECT_LT((J.col(j).head<3>() - w).norm(), 1e-8) << name << " joint " << j;
        }
    }
}

TEST_P(Identities, FrameVelocityIsJacobianTimesV) {
    std::mt19937 rng(14);
    for (const auto& name : model.frameNames()) {
        const int id = model.frameId(name);
        const Eigen::VectorXd q = randomVector(n, rng, 2.0), v = randomVector(n, rng, 3.0);
        const Eigen::MatrixXd J = frameJacobian(model, data, q, id);
        forwardKinematics(model, data, q, v);
        EXPECT_LT((frameVelocity(model, data, id) - J * v).norm(), 1e-12) << name;
    }
}

TEST_P(Identities, AutoDiffThroughRneaGivesTheMassMatrix) {
    using AD = ct::core::ADScalar;
    const RigidBodyModel<AD> adModel = model.cast<AD>();
    RigidBodyData<AD> adData(adModel);
    std::mt19937 rng(15);
    const Eigen::VectorXd q = randomVector(n, rng, 2.0), v = randomVector(n, rng, 3.0),
                          a = randomVector(n, rng, 5.0);
    VectorX<AD> qa(n), va(n), aa(n);
    for (int i = 0; i < n; ++i) {
        qa(i) = AD(q(i), Eigen::VectorXd::Zero(n));
        va(i) = AD(v(i), Eigen::VectorXd::Zero(n));
        aa(i) = AD(a(i), Eigen::VectorXd::Unit(n, i));
    }
    const VectorX<AD>& tau = rnea(adModel, adData, qa, va, aa);
    const Eigen::VectorXd tauDouble = rnea(model, data, q, v, a);
    const Eigen::MatrixXd M = crba(model, data, q);
    for (int i = 0; i < n; ++i) {
        EXPECT_NEAR(tau(i).value(), tauDouble(i), 1e-12);
        EXPECT_LT((tau(i).derivatives().transpose() - M.row(i)).norm(), 1e-12);
    }
}

// With gravity and no torques, T + V stays constant along an accurate integration of ABA.
TEST_P(Identities, PassiveMotionConservesEnergy) {
    std::mt19937 rng(16);
    Eigen::VectorXd q = randomVector(n, rng, 1.0), v = randomVector(n, rng, 1.0);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    const auto energy = [&](const Eigen::VectorXd& qq, const Eigen::VectorXd& vv) {
        const double T = 0.5 * vv.dot(crba(model, data, qq) * vv);
        forwardKinematics(model, data, qq);
        double V = 0;
        for (int i = 0; i < model.nBodies(); ++i)
            V -= model.inertia(i).mass() * model.gravity().dot(rbd_test::comWorld(model, data, i));
        return T + V;
    };
    const auto accel = [&](const Eigen::VectorXd& qq, const Eigen::VectorXd& vv) {
        return Eigen::VectorXd(aba(model, data, qq, vv, zero));
    };
    const double E0 = energy(q, v);
    const double dt = 2e-4;
    for (int k = 0; k < 2500; ++k) {
        const Eigen::VectorXd k1q = v, k1v = accel(q, v);
        const Eigen::VectorXd k2q = v + 0.5 * dt * k1v, k2v = accel(q + 0.5 * dt * k1q, k2q);
        const Eigen::VectorXd k3q = v + 0.5 * dt * k2v, k3v = accel(q + 0.5 * dt * k2q, k3q);
        const Eigen::VectorXd k4q = v + dt * k3v, k4v = accel(q + dt * k3q, k4q);
        q += dt / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
        v += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    }
    // The robot moved: energy is exchanged between T and V, but their sum is not.
    EXPECT_GT(v.norm(), 0.1);
    EXPECT_NEAR(energy(q, v), E0, 1e-7 * (1 + std::abs(E0)));
}

INSTANTIATE_TEST_SUITE_P(Robots, Identities,
                         ::testing::Values("arm6.urdf", "tree.urdf", "models/hya.urdf",
                                           "models/hyq.urdf"));
