// HyQ's ahead-of-time generated code (compiled into ct_models while ct builds): the dynamics equal
// the templated double code to 1e-12 and the linearisation with contacts equals AD to 1e-10.
#include <gtest/gtest.h>

#include <ct/core/linearization/AutoDiffLinearizer.h>
#include <ct/models/HyQ.h>
#include <ct/models/HyQGenerated.h>
#include <random>

#include "RandomNear.h"

using namespace ct::models;

namespace {
using ct_test::randomNear;
}  // namespace

TEST(HyQGenerated, LinearizationWithContactsEqualsAD) {
    HyQLinearizer generated;
    ct::core::AutoDiffLinearizer<36, 12> reference(HyQ::system<ct::core::ADScalar>());
    auto plain = HyQ::system();
    std::mt19937 rng(81);
    for (int trial = 0; trial < 5; ++trial) {
        // Near the stance, so that the feet are in contact.
        const Eigen::Matrix<double, 36, 1> x = randomNear(HyQ::standingState(0.55), 0.05, rng);
        const Eigen::Matrix<double, 12, 1> u = randomNear(Eigen::VectorXd::Zero(12), 20.0, rng);
        Eigen::Matrix<double, 36, 1> dx, dxGen;
        plain->computeControlledDynamics(x, 0.0, u, dx);
        generated.computeControlledDynamics(x, 0.0, u, dxGen);
        EXPECT_LT((dxGen - dx).norm(), 1e-12 * (1 + dx.norm()));
        const auto& A = generated.getDerivativeState(x, u, 0.0);
        const auto& B = generated.getDerivativeControl(x, u, 0.0);
        const auto& Aref = reference.getDerivativeState(x, u, 0.0);
        const auto& Bref = reference.getDerivativeControl(x, u, 0.0);
        EXPECT_LT((A - Aref).norm(), 1e-10 * (1 + Aref.norm()));
        EXPECT_LT((B - Bref).norm(), 1e-10 * (1 + Bref.norm()));
    }
    double contact = 0;
    for (const auto& f : plain->contactForces())
        contact += f(2);
    EXPECT_GT(contact, 100.0);
}

TEST(HyQGenerated, DynamicsEqualTheTemplatedCode) {
    HyQGeneratedDynamics generated;
    const auto model = HyQ::model();
    ct::rbd::RigidBodyData<> data(model);
    std::mt19937 rng(82);
    for (int trial = 0; trial < 10; ++trial) {
        const Eigen::Matrix<double, 54, 1> in = randomNear(Eigen::VectorXd::Zero(54), 1.0, rng);
        ct::rbd::Isometry3<double> pose = ct::rbd::Isometry3<double>::Identity();
        pose.linear() = ct::rbd::rotationFromEulerXYZ(ct::rbd::Vector3<double>(in.head<3>()));
        pose.translation() = in.segment<3>(3);
        const Eigen::VectorXd q = in.segment<12>(6), v = in.segment<12>(24);
        const ct::rbd::Vector6<double> twist = in.segment<6>(18);
        Eigen::Matrix<double, 18, 1> out;
        generated.forwardDynamics(Eigen::Matrix<double, 48, 1>(in.head<48>()), out);
        const Eigen::VectorXd acc =
            ct::rbd::aba(model, data, pose, twist, q, v, Eigen::VectorXd(in.segment<12>(36)));
        EXPECT_LT((out - acc).norm(), 1e-12 * (1 + acc.norm()));
        generated.inverseDynamics(in, out);
        const Eigen::VectorXd tau =
            ct::rbd::rnea(model, data, pose, twist, ct::rbd::Vector6<double>(in.segment<6>(36)), q,
                          v, Eigen::VectorXd(in.segment<12>(42)));
        EXPECT_LT((out - tau).norm(), 1e-12 * (1 + tau.norm()));
    }
}
