// Generated robot code: JIT ABA and RNEA equal the templated double code to 1e-12, their
// Jacobians equal AD to 1e-10, and the generated linearisation of a floating-base system with
// contacts equals AD's.
#include <gtest/gtest.h>

#include <ct/core/derivatives/ADScalar.h>
#include <ct/core/linearization/ADCodegenLinearizer.h>
#include <ct/core/linearization/AutoDiffLinearizer.h>
#include <ct/rbd/codegen/GeneratedDynamics.h>
#include <ct/rbd/systems/FloatingBaseFDSystem.h>

#include "../RbdTestUtils.h"

using namespace ct::rbd;
using rbd_test::randomVector;
using AD = ct::core::ADScalar;

namespace {
// The reference: the templated code on double (value) and on AD (Jacobian), same input layout.
template <typename S>
VectorX<S> reference(const RigidBodyModel<S>& m, GeneratedDynamics::Function f,
                     const VectorX<S>& in) {
    RigidBodyData<S> data(m);
    const int n = m.nJoints();
    if (!m.floatingBase()) {
        const VectorX<S> q = in.head(n), v = in.segment(n, n), w = in.segment(2 * n, n);
        return f == GeneratedDynamics::ForwardDynamics ? aba(m, data, q, v, w)
                                                       : rnea(m, data, q, v, w);
    }
    Isometry3<S> pose = Isometry3<S>::Identity();
    pose.linear() = rotationFromEulerXYZ(Vector3<S>(in.template head<3>()));
    pose.translation() = in.template segment<3>(3);
    const VectorX<S> q = in.segment(6, n), v = in.segment(12 + n, n);
    const MotionVector<S> twist = in.template segment<6>(6 + n);
    if (f == GeneratedDynamics::ForwardDynamics)
        return aba(m, data, pose, twist, q, v, VectorX<S>(in.segment(12 + 2 * n, n)));
    return rnea(m, data, pose, twist, MotionVector<S>(in.template segment<6>(12 + 2 * n)), q, v,
                VectorX<S>(in.segment(18 + 2 * n, n)));
}

struct Case {
    const char* file;
    BaseType base;
    GeneratedDynamics::Function function;
    const char* name;
};

class Generated : public ::testing::TestWithParam<Case> {};
}  // namespace

TEST_P(Generated, EqualsTemplatedCodeAndAD) {
    const Case c = GetParam();
    const auto model = RigidBodyModel<>::fromUrdfFile(rbd_test::urdf(c.file), c.base);
    GeneratedDynamics gen(model, c.function);
    gen.compileJIT(c.name);
    ASSERT_TRUE(gen.isCompiled());
    const RigidBodyModel<AD> adModel = model.cast<AD>();
    std::mt19937 rng(71);
    const int dim = gen.inputDim();
    for (int trial = 0; trial < 10; ++trial) {
        const Eigen::VectorXd in = randomVector(dim, rng, 1.5);
        const Eigen::VectorXd expected = reference(model, c.function, in);
        EXPECT_LT((gen.evaluate(in) - expected).norm(), 1e-12 * (1 + expected.norm()));
        VectorX<AD> inAD(dim);
        for (int i = 0; i < dim; ++i)
            inAD(i) = AD(in(i), Eigen::VectorXd::Unit(dim, i));
        const VectorX<AD> outAD = reference(adModel, c.function, inAD);
        Eigen::MatrixXd J(outAD.size(), dim);
        for (int r = 0; r < outAD.size(); ++r)
            J.row(r) = outAD(r).derivatives().transpose();
        EXPECT_LT((gen.jacobian(in) - J).norm(), 1e-10 * (1 + J.norm()));
    }
}

INSTANTIATE_TEST_SUITE_P(
    Robots, Generated,
    ::testing::Values(
        Case{"arm6.urdf", BaseType::Fixed, GeneratedDynamics::ForwardDynamics, "ct_test_arm6_aba"},
        Case{"arm6.urdf", BaseType::Fixed, GeneratedDynamics::InverseDynamics, "ct_test_arm6_rnea"},
        Case{"tree.urdf", BaseType::Floating, GeneratedDynamics::ForwardDynamics,
             "ct_test_tree_fb_aba"},
        Case{"tree.urdf", BaseType::Floating, GeneratedDynamics::InverseDynamics,
             "ct_test_tree_fb_rnea"}),
    [](const ::testing::TestParamInfo<Case>& p) { return std::string(p.param.name); });

TEST(GeneratedLinearization, FloatingBaseWithContactsEqualsAD) {
    const auto model =
        RigidBodyModel<>::fromUrdfFile(rbd_test::urdf("tree.urdf"), BaseType::Floating);
    const std::vector<int> feet{model.frameId("a_foot"), model.frameId("b_foot")};
    EEContactModel<>::Parameters p;
    p.groundHeight = -0.5;
    using CG = ct::core::ADCGScalar;
    auto traced = std::make_shared<FloatingBaseFDSystem<Eigen::Dynamic, Eigen::Dynamic, CG>>(
        model.cast<CG>(), EEContactModel<CG>(feet, p));
    auto ad = std::make_shared<FloatingBaseFDSystem<Eigen::Dynamic, Eigen::Dynamic, AD>>(
        model.cast<AD>(), EEContactModel<AD>(feet, p));
    ct::core::ADCodegenLinearizer<Eigen::Dynamic, Eigen::Dynamic> generated(traced);
    generated.compileJIT("ct_test_tree_contact_linearization");
    ct::core::AutoDiffLinearizer<Eigen::Dynamic, Eigen::Dynamic> reference(ad);
    FloatingBaseFDSystem<> plain(model, EEContactModel<>(feet, p));
    std::mt19937 rng(72);
    const int nx = plain.stateDim(), nu = plain.controlDim();
    for (int trial = 0; trial < 5; ++trial) {
        Eigen::VectorXd x = randomVector(nx, rng, 0.5);
        x(5) = 0.05;  // low enough for the feet to be in contact in some trials
        const Eigen::VectorXd u = randomVector(nu, rng, 10.0);
        Eigen::VectorXd dx(nx), dxGen(nx);
        plain.computeControlledDynamics(x, 0.0, u, dx);
        generated.computeControlledDynamics(x, 0.0, u, dxGen);
        EXPECT_LT((dxGen - dx).norm(), 1e-12 * (1 + dx.norm()));
        const Eigen::MatrixXd A = generated.getDerivativeState(x, u, 0.0);
        const Eigen::MatrixXd B = generated.getDerivativeControl(x, u, 0.0);
        const Eigen::MatrixXd Aref = reference.getDerivativeState(x, u, 0.0);
        const Eigen::MatrixXd Bref = reference.getDerivativeControl(x, u, 0.0);
        EXPECT_LT((A - Aref).norm(), 1e-10 * (1 + Aref.norm()));
        EXPECT_LT((B - Bref).norm(), 1e-10 * (1 + Bref.norm()));
    }
    // Some contact force was active in the trials: the contact rows matter.
    EXPECT_GT(plain.contactForces()[0].norm() + plain.contactForces()[1].norm(), 0.0);
}
