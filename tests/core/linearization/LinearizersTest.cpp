// SystemLinearizer (numerical) and AutoDiffLinearizer (AD) against the analytic A and B.
#include <ct/core/core.h>
#include <gtest/gtest.h>

#include "../derivatives/JitTestSettings.h"

using namespace ct::core;

namespace {
// A cart-pendulum-like system written once for any scalar:
// x = [theta, omega, s], u = [torque, force]
// theta' = omega, omega' = -9.81 sin(theta) - 0.2 omega + u0 cos(theta), s' = u1 s + omega^2.
template <typename S, int N = 3, int M = 2>
class TestPlant : public ControlledSystem<N, M, S> {
public:
    TestPlant() : ControlledSystem<N, M, S>(3, 2, GENERAL) {}
    TestPlant* clone() const override { return new TestPlant(*this); }
    void computeControlledDynamics(const StateVector<N, S>& x, const S& t,
                                   const ControlVector<M, S>& u, StateVector<N, S>& dx) override {
        using std::cos;
        using std::sin;
        dx.resize(3);
        dx(0) = x(1);
        dx(1) = -9.81 * sin(x(0)) - 0.2 * x(1) + u(0) * cos(x(0)) + 0.0 * t;
        dx(2) = u(1) * x(2) + x(1) * x(1);
    }
};

void analytic(const Eigen::Vector3d& x, const Eigen::Vector2d& u, Eigen::Matrix3d& A,
              Eigen::Matrix<double, 3, 2>& B) {
    A << 0, 1, 0,                                       //
        -9.81 * cos(x(0)) - u(0) * sin(x(0)), -0.2, 0,  //
        0, 2 * x(1), u(1);
    B << 0, 0,         //
        cos(x(0)), 0,  //
        0, x(2);
}

const Eigen::Vector3d kX(0.4, -1.1, 2.0);
const Eigen::Vector2d kU(0.3, -0.7);
}  // namespace

TEST(SystemLinearizer, ForwardAndCentralDifferences) {
    Eigen::Matrix3d A;
    Eigen::Matrix<double, 3, 2> B;
    analytic(kX, kU, A, B);
    for (bool central : {false, true}) {
        SystemLinearizer<3, 2> lin(std::make_shared<TestPlant<double>>(), central);
        const double tol = central ? 1e-9 : 1e-6;
        EXPECT_LT((lin.getDerivativeState(kX, kU) - A).cwiseAbs().maxCoeff(), tol) << central;
        EXPECT_LT((lin.getDerivativeControl(kX, kU) - B).cwiseAbs().maxCoeff(), tol) << central;
    }
}

TEST(AutoDiffLinearizer, ExactWithDynamicAndFixedDirectionCounts) {
    Eigen::Matrix3d A;
    Eigen::Matrix<double, 3, 2> B;
    analytic(kX, kU, A, B);
    AutoDiffLinearizer<3, 2> dynamicDirections(std::make_shared<TestPlant<ADScalar>>());
    AutoDiffLinearizer<3, 2, ADScalarN<5>> fixedDirections(
        std::make_shared<TestPlant<ADScalarN<5>>>());
    for (LinearSystem<3, 2>* lin :
         std::initializer_list<LinearSystem<3, 2>*>{&dynamicDirections, &fixedDirections}) {
        Eigen::Matrix3d Aout;
        Eigen::Matrix<double, 3, 2> Bout;
        lin->getDerivatives(Aout, Bout, kX, kU, 0.0);
        EXPECT_LT((Aout - A).cwiseAbs().maxCoeff(), 1e-14);
        EXPECT_LT((Bout - B).cwiseAbs().maxCoeff(), 1e-14);
        // The linearizer still evaluates the nonlinear dynamics.
        Eigen::Vector3d dx, dxRef;
        TestPlant<double>().computeControlledDynamics(kX, 0.0, kU, dxRef);
        lin->computeControlledDynamics(kX, 0.0, kU, dx);
        EXPECT_LT((dx - dxRef).norm(), 1e-15);
    }
    // A clone computes the same, independently.
    std::unique_ptr<AutoDiffLinearizer<3, 2, ADScalarN<5>>> copy(fixedDirections.clone());
    EXPECT_EQ(copy->getDerivativeState(kX, kU), fixedDirections.getDerivativeState(kX, kU));
}

TEST(AutoDiffLinearizer, DynamicSizeSystem) {
    using DynPlant = TestPlant<ADScalar, Eigen::Dynamic, Eigen::Dynamic>;
    AutoDiffLinearizer<Eigen::Dynamic, Eigen::Dynamic> lin(std::make_shared<DynPlant>());
    Eigen::Matrix3d A;
    Eigen::Matrix<double, 3, 2> B;
    analytic(kX, kU, A, B);
    const Eigen::VectorXd x = kX, u = kU;
    EXPECT_LT((lin.getDerivativeState(x, u) - A).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LT((lin.getDerivativeControl(x, u) - B).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_THROW(lin.getDerivativeState(Eigen::VectorXd::Zero(2), u), ct::Error);
    SystemLinearizer<Eigen::Dynamic, Eigen::Dynamic> numeric(
        std::make_shared<TestPlant<double, Eigen::Dynamic, Eigen::Dynamic>>(), true);
    EXPECT_LT((numeric.getDerivativeState(x, u) - A).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(AutoDiffLinearizer, RejectsAWrongNumberOfDirections) {
    EXPECT_THROW(
        (AutoDiffLinearizer<3, 2, ADScalarN<4>>(std::make_shared<TestPlant<ADScalarN<4>>>())),
        ct::Error);
    EXPECT_THROW((AutoDiffLinearizer<3, 2>(nullptr)), ct::Error);
    EXPECT_THROW((SystemLinearizer<3, 2>(nullptr)), ct::Error);
}

namespace {
// x_{n+1} = [x0 + 0.1 x1, x1 - 0.1 sin(x0) + 0.1 u0 x0]
template <typename S>
class TestMap : public DiscreteControlledSystem<2, 1, S> {
public:
    TestMap* clone() const override { return new TestMap(*this); }
    void propagateControlledDynamics(const StateVector<2, S>& x, const int,
                                     const ControlVector<1, S>& u,
                                     StateVector<2, S>& xNext) override {
        using std::sin;
        xNext(0) = x(0) + 0.1 * x(1);
        xNext(1) = x(1) - 0.1 * sin(x(0)) + 0.1 * u(0) * x(0);
    }
};
}  // namespace

TEST(DiscreteLinearizers, NumericalAndADMatchTheAnalyticMap) {
    const Eigen::Vector2d x(0.5, -0.2);
    const Eigen::Matrix<double, 1, 1> u = Eigen::Matrix<double, 1, 1>::Constant(0.8);
    Eigen::Matrix2d A;
    A << 1, 0.1, -0.1 * std::cos(0.5) + 0.1 * 0.8, 1;
    Eigen::Vector2d B(0, 0.1 * 0.5);
    DiscreteSystemLinearizer<2, 1> numeric(std::make_shared<TestMap<double>>(), true);
    DiscreteSystemLinearizerAD<2, 1> ad(std::make_shared<TestMap<ADScalar>>());
    Eigen::Matrix2d An, Aa;
    Eigen::Vector2d Bn, Ba;
    numeric.getAandB(x, u, 0, An, Bn);
    ad.getAandB(x, u, 0, Aa, Ba);
    EXPECT_LT((An - A).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((Bn - B).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((Aa - A).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LT((Ba - B).cwiseAbs().maxCoeff(), 1e-15);
    Eigen::Vector2d next, nextRef;
    TestMap<double>().propagateControlledDynamics(x, 0, u, nextRef);
    ad.propagateControlledDynamics(x, 0, u, next);
    EXPECT_LT((next - nextRef).norm(), 1e-15);
}

TEST(ADCodegenLinearizer, InterpretedAndCompiledMatchTheAnalyticJacobians) {
    Eigen::Matrix3d A;
    Eigen::Matrix<double, 3, 2> B;
    analytic(kX, kU, A, B);
    ADCodegenLinearizer<3, 2> lin(std::make_shared<TestPlant<ADCGScalar>>());
    EXPECT_LT((lin.getDerivativeState(kX, kU) - A).cwiseAbs().maxCoeff(), 1e-14);
    const codegen::JitSettings settings = ct_test::jitTestSettings();
    lin.compileJIT("ct_test_plant_linearizer", settings);
    ASSERT_TRUE(lin.isCompiled());
    Eigen::Matrix3d Aout;
    Eigen::Matrix<double, 3, 2> Bout;
    lin.getDerivatives(Aout, Bout, kX, kU, 0.0);
    EXPECT_LT((Aout - A).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LT((Bout - B).cwiseAbs().maxCoeff(), 1e-14);
    Eigen::Vector3d dx, dxRef;
    TestPlant<double>().computeControlledDynamics(kX, 0.0, kU, dxRef);
    lin.computeControlledDynamics(kX, 0.0, kU, dx);
    EXPECT_LT((dx - dxRef).norm(), 1e-15);
    std::unique_ptr<ADCodegenLinearizer<3, 2>> copy(lin.clone());
    EXPECT_TRUE(copy->isCompiled());
    EXPECT_EQ(copy->getDerivativeControl(kX, kU), lin.getDerivativeControl(kX, kU));
}

TEST(DiscreteLinearizers, GeneratedCodeMatchesAD) {
    const Eigen::Vector2d x(0.5, -0.2);
    const Eigen::Matrix<double, 1, 1> u = Eigen::Matrix<double, 1, 1>::Constant(0.8);
    DiscreteSystemLinearizerAD<2, 1> ad(std::make_shared<TestMap<ADScalar>>());
    DiscreteSystemLinearizerADCG<2, 1> cg(std::make_shared<TestMap<ADCGScalar>>());
    const codegen::JitSettings settings = ct_test::jitTestSettings();
    cg.compileJIT("ct_test_discrete_map", settings);
    Eigen::Matrix2d Aa, Ac;
    Eigen::Vector2d Ba, Bc;
    ad.getAandB(x, u, 2, Aa, Ba);
    cg.getAandB(x, u, 2, Ac, Bc);
    EXPECT_LT((Ac - Aa).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LT((Bc - Ba).cwiseAbs().maxCoeff(), 1e-15);
    Eigen::Vector2d next, nextRef;
    TestMap<double>().propagateControlledDynamics(x, 0, u, nextRef);
    cg.propagateControlledDynamics(x, 0, u, next);
    EXPECT_LT((next - nextRef).norm(), 1e-15);
}

namespace {
// A map that depends on the stage index, which one generated function cannot follow.
template <typename S>
class StageDependentMap : public DiscreteControlledSystem<1, 1, S> {
public:
    StageDependentMap* clone() const override { return new StageDependentMap(*this); }
    void propagateControlledDynamics(const StateVector<1, S>& x, const int n,
                                     const ControlVector<1, S>& u,
                                     StateVector<1, S>& xNext) override {
        xNext(0) = x(0) * double(n + 1) + u(0);
    }
};
}  // namespace

TEST(DiscreteLinearizers, GeneratedCodeRefusesStageDependentMaps) {
    EXPECT_THROW(
        (DiscreteSystemLinearizerADCG<1, 1>(std::make_shared<StageDependentMap<ADCGScalar>>())),
        ct::Error);
}

TEST(ADCodegenLinearizer, ClonesShareTheCompiledCodeWithoutCompilingAgain) {
    Eigen::Matrix3d A;
    Eigen::Matrix<double, 3, 2> B;
    analytic(kX, kU, A, B);
    const codegen::JitSettings settings = ct_test::jitTestSettings();
    ADCodegenLinearizer<3, 2> lin(std::make_shared<TestPlant<ADCGScalar>>());
    std::unique_ptr<ADCodegenLinearizer<3, 2>> early(lin.clone());
    lin.compileJIT("ct_test_plant_linearizer_clones", settings);
    const std::size_t compiles = codegen::JitCompiler::compilerInvocations();
    std::unique_ptr<ADCodegenLinearizer<3, 2>> late(lin.clone());
    EXPECT_EQ(codegen::JitCompiler::compilerInvocations(), compiles);
    Eigen::Matrix3d A0, A1;
    Eigen::Matrix<double, 3, 2> B0, B1;
    lin.getDerivatives(A0, B0, kX, kU, 0.0);
    EXPECT_LT((A0 - A).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LT((B0 - B).cwiseAbs().maxCoeff(), 1e-14);
    for (ADCodegenLinearizer<3, 2>* copy : {early.get(), late.get()}) {
        EXPECT_TRUE(copy->isCompiled());
        copy->getDerivatives(A1, B1, kX, kU, 0.0);
        EXPECT_EQ(A1, A0);
        EXPECT_EQ(B1, B0);
    }
    EXPECT_EQ(codegen::JitCompiler::compilerInvocations(), compiles);
}

TEST(DiscreteLinearizers, GeneratedCodeClonesShareTheCompiledCode) {
    const Eigen::Vector2d x(0.5, -0.2);
    const Eigen::Matrix<double, 1, 1> u = Eigen::Matrix<double, 1, 1>::Constant(0.8);
    Eigen::Matrix2d A;
    A << 1, 0.1, -0.1 * std::cos(0.5) + 0.1 * 0.8, 1;
    const Eigen::Vector2d B(0, 0.1 * 0.5);
    const codegen::JitSettings settings = ct_test::jitTestSettings();
    DiscreteSystemLinearizerADCG<2, 1> cg(std::make_shared<TestMap<ADCGScalar>>());
    std::unique_ptr<DiscreteSystemLinearizerADCG<2, 1>> early(cg.clone());
    cg.compileJIT("ct_test_discrete_map_clones", settings);
    const std::size_t compiles = codegen::JitCompiler::compilerInvocations();
    std::unique_ptr<DiscreteSystemLinearizerADCG<2, 1>> late(cg.clone());
    EXPECT_EQ(codegen::JitCompiler::compilerInvocations(), compiles);
    Eigen::Matrix2d A0, A1;
    Eigen::Vector2d B0, B1;
    cg.getAandB(x, u, 0, A0, B0);
    EXPECT_LT((A0 - A).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LT((B0 - B).cwiseAbs().maxCoeff(), 1e-15);
    for (DiscreteSystemLinearizerADCG<2, 1>* copy : {early.get(), late.get()}) {
        EXPECT_TRUE(copy->isCompiled());
        copy->getAandB(x, u, 3, A1, B1);
        EXPECT_EQ(A1, A0);
        EXPECT_EQ(B1, B0);
    }
    EXPECT_EQ(codegen::JitCompiler::compilerInvocations(), compiles);
}
