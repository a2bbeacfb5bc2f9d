// DynamicSizeSystem and DynamicSizeLinearizer: the wrapped fixed-size system's f, A and B at
// dynamic size, deep copies, and size checks.
#include <gtest/gtest.h>

#include <ct/core/core.h>

using namespace ct::core;

TEST(DynamicSizeSystem, EvaluatesTheWrappedSystem) {
    auto oscillator = std::make_shared<SecondOrderSystem>(3.0, 0.2, 2.0);  // w_n, zeta, g_dc
    DynamicSizeSystem<2, 1> sys(oscillator);
    EXPECT_EQ(sys.stateDim(), 2);
    EXPECT_EQ(sys.controlDim(), 1);
    const Eigen::VectorXd x = Eigen::Vector2d(0.3, -1.2), u = Eigen::VectorXd::Constant(1, 0.7);
    Eigen::VectorXd dx;
    sys.computeControlledDynamics(x, 0.0, u, dx);
    // x'' = g_dc u - 2 zeta w_n x' - w_n^2 x
    EXPECT_DOUBLE_EQ(dx(0), -1.2);
    EXPECT_NEAR(dx(1), 2.0 * 0.7 - 2 * 0.2 * 3.0 * (-1.2) - 9.0 * 0.3, 1e-12);

    // Integrates like the wrapped system.
    Integrator<Eigen::Dynamic> dynamic(std::make_shared<DynamicSizeSystem<2, 1>>(oscillator), RK4);
    Integrator<2> fixed(oscillator, RK4);
    Eigen::VectorXd xd = x;
    Eigen::Vector2d xf = x;
    dynamic.integrate_n_steps(xd, 0.0, 100, 0.01);
    fixed.integrate_n_steps(xf, 0.0, 100, 0.01);
    EXPECT_EQ((xd - xf).cwiseAbs().maxCoeff(), 0.0);
}

TEST(DynamicSizeSystem, CopiesCloneTheWrappedSystemAndSizesAreChecked) {
    auto oscillator = std::make_shared<SecondOrderSystem>(3.0);
    DynamicSizeSystem<2, 1> sys(oscillator);
    std::unique_ptr<DynamicSizeSystem<2, 1>> copy(sys.clone());
    EXPECT_NE(&copy->wrapped(), &sys.wrapped());
    EXPECT_EQ(&sys.wrapped(), oscillator.get());
    Eigen::VectorXd dx;
    EXPECT_THROW(
        sys.computeControlledDynamics(Eigen::VectorXd::Zero(3), 0.0, Eigen::VectorXd::Zero(1), dx),
        ct::Error);
    EXPECT_THROW(
        sys.computeControlledDynamics(Eigen::VectorXd::Zero(2), 0.0, Eigen::VectorXd::Zero(2), dx),
        ct::Error);
    EXPECT_THROW((DynamicSizeSystem<2, 1>(nullptr)), ct::Error);
}

TEST(DynamicSizeLinearizer, ReturnsTheWrappedJacobians) {
    auto oscillator = std::make_shared<SecondOrderSystem>(3.0, 0.2, 2.0);
    auto numeric = std::make_shared<SystemLinearizer<2, 1>>(oscillator, true);
    DynamicSizeLinearizer<2, 1> lin(numeric);
    const Eigen::VectorXd x = Eigen::Vector2d(0.3, -1.2), u = Eigen::VectorXd::Constant(1, 0.7);
    const Eigen::MatrixXd A = lin.getDerivativeState(x, u);
    const Eigen::MatrixXd B = lin.getDerivativeControl(x, u);
    ASSERT_EQ(A.rows(), 2);
    ASSERT_EQ(B.cols(), 1);
    // The oscillator's exact Jacobians: [[0, 1], [-w_n^2, -2 zeta w_n]] and [0, g_dc].
    EXPECT_NEAR(A(0, 0), 0.0, 1e-7);
    EXPECT_NEAR(A(0, 1), 1.0, 1e-7);
    EXPECT_NEAR(A(1, 0), -9.0, 1e-6);
    EXPECT_NEAR(A(1, 1), -1.2, 1e-6);
    EXPECT_NEAR(B(0, 0), 0.0, 1e-7);
    EXPECT_NEAR(B(1, 0), 2.0, 1e-6);
    std::unique_ptr<DynamicSizeLinearizer<2, 1>> copy(lin.clone());
    EXPECT_EQ((copy->getDerivativeState(x, u) - A).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_THROW(lin.getDerivativeState(Eigen::VectorXd::Zero(3), u), ct::Error);
    EXPECT_THROW(lin.getDerivativeControl(x, Eigen::VectorXd::Constant(1, std::nan(""))),
                 ct::Error);
    EXPECT_THROW((DynamicSizeLinearizer<2, 1>(nullptr)), ct::Error);
}
