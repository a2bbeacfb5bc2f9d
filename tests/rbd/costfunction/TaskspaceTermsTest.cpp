// Task-space cost terms: values from forward kinematics, exact gradients, the Gauss-Newton
// Hessian, and the generated derivatives of CostFunctionAD agreeing with them.
#include <gtest/gtest.h>

#include <ct/optcon/costfunction/CostFunctionAD.h>
#include <ct/optcon/costfunction/CostFunctionAnalytical.h>
#include <ct/rbd/costfunction/TermTaskspacePose.h>
#include <ct/rbd/costfunction/TermTaskspacePosition.h>

#include "../RbdTestUtils.h"

using namespace ct::rbd;
using rbd_test::randomVector;

namespace {
constexpr int N = Eigen::Dynamic, M = Eigen::Dynamic;

Eigen::VectorXd numericGradient(const std::function<double(const Eigen::VectorXd&)>& f,
                                const Eigen::VectorXd& x) {
    Eigen::VectorXd g(x.size());
    const double h = 1e-6;
    for (int i = 0; i < x.size(); ++i) {
        Eigen::VectorXd xp = x, xm = x;
        xp(i) += h;
        xm(i) -= h;
        g(i) = (f(xp) - f(xm)) / (2 * h);
    }
    return g;
}

class Taskspace : public ::testing::TestWithParam<BaseType> {
protected:
    Taskspace()
        : model(RigidBodyModel<>::fromUrdfFile(rbd_test::urdf("arm6.urdf"), GetParam())),
          stateDim(GetParam() == BaseType::Fixed ? 12 : 24) {}
    RigidBodyModel<> model;
    int stateDim;
};
}  // namespace

TEST_P(Taskspace, PositionTermValueGradientAndGaussNewtonHessian) {
    Eigen::Matrix3d Q;
    Q << 2.0, 0.3, 0.0, 0.3, 1.0, 0.1, 0.0, 0.1, 3.0;
    const Eigen::Vector3d target(0.4, -0.2, 0.6);
    TermTaskspacePosition<N, M> term(model, "ee", Q, target, stateDim, 6);
    RigidBodyData<> data(model);
    std::mt19937 rng(61);
    const Eigen::VectorXd x = randomVector(stateDim, rng, 1.0), u = Eigen::VectorXd::Zero(6);
    const TaskspaceKinematics kin(model, "ee");
    const Eigen::Vector3d e = kin.pose(x).translation() - target;
    EXPECT_NEAR(term.evaluateLocal(x, u, 0.0), e.dot(Q * e), 1e-14);

    ct::optcon::QuadraticApproximation<N, M> a;
    a.setZero(stateDim, 6);
    term.addQuadraticApproximation(x, u, 0.0, 1.0, a);
    const Eigen::VectorXd g =
        numericGradient([&](const Eigen::VectorXd& y) { return term.evaluateLocal(y, u, 0.0); }, x);
    EXPECT_LT((a.lx - g).norm(), 1e-6 * (1 + g.norm()));
    const Eigen::MatrixXd Jp = kin.jacobianInState(x).bottomRows<3>();
    const int c = kin.configurationDim();
    EXPECT_LT((a.lxx.topLeftCorner(c, c) - 2.0 * Jp.transpose() * Q * Jp).norm(), 1e-12);

    // Generated code: the same gradient, and the exact Hessian.
    ct::optcon::CostFunctionAD<N, M> cost(stateDim, 6);
    cost.addIntermediateTerm(std::make_shared<TermTaskspacePosition<N, M>>(term));
    cost.compileJIT("ct_test_taskspace_position_" + std::to_string(int(GetParam())));
    cost.setCurrentStateAndControl(x, u, 0.0);
    EXPECT_NEAR(cost.evaluateIntermediate(), e.dot(Q * e), 1e-12);
    EXPECT_LT((cost.stateDerivativeIntermediate() - a.lx).norm(), 1e-10 * (1 + a.lx.norm()));
    Eigen::MatrixXd H(stateDim, stateDim);
    for (int i = 0; i < stateDim; ++i) {
        Eigen::VectorXd xp = x, xm = x;
        xp(i) += 1e-6;
        xm(i) -= 1e-6;
        ct::optcon::QuadraticApproximation<N, M> ap, am;
        ap.setZero(stateDim, 6);
        am.setZero(stateDim, 6);
        term.addQuadraticApproximation(xp, u, 0.0, 1.0, ap);
        term.addQuadraticApproximation(xm, u, 0.0, 1.0, am);
        H.col(i) = (ap.lx - am.lx) / 2e-6;
    }
    EXPECT_LT((cost.stateSecondDerivativeIntermediate() - H).norm(), 1e-5 * (1 + H.norm()));

    // A new target needs no recompilation: it is a parameter.
    auto moved = std::make_shared<TermTaskspacePosition<N, M>>(term);
    moved->setReference(Eigen::Vector3d(0, 0, 0));
    ct::optcon::CostFunctionAD<N, M> cost2(stateDim, 6);
    cost2.addIntermediateTerm(moved);
    cost2.compileJIT("ct_test_taskspace_position_" + std::to_string(int(GetParam())));
    cost2.setCurrentStateAndControl(x, u, 0.0);
    const Eigen::Vector3d p = kin.pose(x).translation();
    EXPECT_NEAR(cost2.evaluateIntermediate(), p.dot(Q * p), 1e-12);
}

TEST_P(Taskspace, PoseTermIsZeroAtTheReferenceAndDifferentiates) {
    const TaskspaceKinematics kin(model, "ee");
    std::mt19937 rng(62);
    const Eigen::VectorXd x = randomVector(stateDim, rng, 1.0), u = Eigen::VectorXd::Zero(6);
    const Isometry3<double> T = kin.pose(x);
    const Eigen::Matrix3d Qp = Eigen::Vector3d(1, 2, 3).asDiagonal();
    const Eigen::Matrix3d QR = Eigen::Vector3d(0.5, 0.5, 1).asDiagonal();
    TermTaskspacePose<N, M> term(model, "ee", Qp, QR, T, stateDim, 6);
    EXPECT_NEAR(term.evaluateLocal(x, u, 0.0), 0.0, 1e-24);
    // A rotation by 0.3 rad about z of the reference: e_R = (0, 0, sin 0.3).
    Isometry3<double> turned = T;
    turned.linear() =
        T.linear() * Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    term.setReference(turned);
    EXPECT_NEAR(term.evaluateLocal(x, u, 0.0), 1.0 * std::pow(std::sin(0.3), 2), 1e-12);

    ct::optcon::CostFunctionAD<N, M> cost(stateDim, 6);
    cost.addIntermediateTerm(std::make_shared<TermTaskspacePose<N, M>>(term));
    cost.compileJIT("ct_test_taskspace_pose_" + std::to_string(int(GetParam())));
    cost.setCurrentStateAndControl(x, u, 0.0);
    const Eigen::VectorXd g =
        numericGradient([&](const Eigen::VectorXd& y) { return term.evaluateLocal(y, u, 0.0); }, x);
    EXPECT_LT((cost.stateDerivativeIntermediate() - g).norm(), 1e-6 * (1 + g.norm()));
    EXPECT_THROW(term.setReference(Isometry3<double>(Eigen::Matrix4d::Constant(2.0))), ct::Error);
}

TEST_P(Taskspace, RejectsBadInput) {
    EXPECT_THROW((TermTaskspacePosition<N, M>(model, "ee", -Eigen::Matrix3d::Identity(),
                                              Eigen::Vector3d::Zero(), stateDim, 6)),
                 ct::Error);
    EXPECT_THROW((TermTaskspacePosition<N, M>(model, "nowhere", Eigen::Matrix3d::Identity(),
                                              Eigen::Vector3d::Zero(), stateDim, 6)),
                 ct::Error);
    EXPECT_THROW((TermTaskspacePosition<N, M>(model, "ee", Eigen::Matrix3d::Identity(),
                                              Eigen::Vector3d::Zero(), 3, 6)),
                 ct::Error);
}

INSTANTIATE_TEST_SUITE_P(Bases, Taskspace, ::testing::Values(BaseType::Fixed, BaseType::Floating));
