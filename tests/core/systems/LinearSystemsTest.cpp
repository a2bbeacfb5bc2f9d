#include <ct/core/core.h>
#include <gtest/gtest.h>

using namespace ct::core;

TEST(LTISystem, DynamicsAndJacobians) {
    StateMatrix<2> A;
    A << 0, 1, -2, -3;
    StateControlMatrix<2, 1> B(0, 1);
    LTISystem<2, 1> lti(A, B);
    StateVector<2> x(1, 2), dx;
    ControlVector<1> u = ControlVector<1>::Constant(4);
    lti.computeControlledDynamics(x, 0.0, u, dx);
    EXPECT_DOUBLE_EQ(dx(0), 2.0);
    EXPECT_DOUBLE_EQ(dx(1), -2.0 - 6.0 + 4.0);
    EXPECT_EQ(lti.getDerivativeState(x, u), A);
    EXPECT_EQ(lti.getDerivativeControl(x, u), B);
}

TEST(LTISystem, DynamicSizeChecksShapesAndValues) {
    Eigen::MatrixXd A = Eigen::MatrixXd::Identity(3, 3), B = Eigen::MatrixXd::Ones(3, 2);
    LTISystem<Eigen::Dynamic, Eigen::Dynamic> lti(A, B);
    EXPECT_EQ(lti.stateDim(), 3);
    EXPECT_EQ(lti.controlDim(), 2);
    Eigen::MatrixXd notSquare = Eigen::MatrixXd::Ones(3, 2);
    EXPECT_THROW((LTISystem<Eigen::Dynamic, Eigen::Dynamic>(notSquare, B)), ct::Error);
    Eigen::MatrixXd wrongRows = Eigen::MatrixXd::Ones(2, 2);
    EXPECT_THROW((LTISystem<Eigen::Dynamic, Eigen::Dynamic>(A, wrongRows)), ct::Error);
    A(1, 1) = std::nan("");
    EXPECT_THROW((LTISystem<Eigen::Dynamic, Eigen::Dynamic>(A, B)), ct::Error);
}

TEST(ControlledSystem, ControllerWithWrongOutputSizeIsReported) {
    Eigen::MatrixXd A = Eigen::MatrixXd::Identity(2, 2), B = Eigen::MatrixXd::Ones(2, 1);
    LTISystem<Eigen::Dynamic, Eigen::Dynamic> lti(A, B);
    lti.setController(std::make_shared<ConstantController<Eigen::Dynamic, Eigen::Dynamic>>(
        Eigen::VectorXd::Ones(3)));
    Eigen::VectorXd x = Eigen::VectorXd::Zero(2), dx(2);
    EXPECT_THROW(lti.computeDynamics(x, 0.0, dx), ct::Error);
}

TEST(ControlledSystem, DimensionArgumentsMustMatchFixedSizes) {
    StateMatrix<2> A = StateMatrix<2>::Identity();
    StateControlMatrix<2, 1> B = StateControlMatrix<2, 1>::Zero();
    EXPECT_NO_THROW((LTISystem<2, 1>(A, B)));
    EXPECT_THROW(checkDimensionArgument(2, 3, "test", "state dimension"), ct::Error);
    EXPECT_THROW(checkDimensionArgument(Eigen::Dynamic, -1, "test", "state dimension"), ct::Error);
}

TEST(DiscreteLTISystem, PropagatesAndReportsAandB) {
    StateMatrix<2> A;
    A << 1, 0.1, 0, 1;
    StateControlMatrix<2, 1> B(0.005, 0.1);
    DiscreteLTISystem<2, 1> sys(A, B);
    StateVector<2> x(1, 0), xNext;
    ControlVector<1> u = ControlVector<1>::Constant(2);
    sys.propagateControlledDynamics(x, 0, u, xNext);
    EXPECT_DOUBLE_EQ(xNext(0), 1.01);
    EXPECT_DOUBLE_EQ(xNext(1), 0.2);
    StateMatrix<2> Aout;
    StateControlMatrix<2, 1> Bout;
    sys.getAandB(x, u, 3, Aout, Bout);
    EXPECT_EQ(Aout, A);
    EXPECT_EQ(Bout, B);

    // With a discrete controller, propagateDynamics closes the loop.
    sys.setController(std::make_shared<ConstantController<2, 1>>(u));
    sys.propagateDynamics(x, 0, xNext);
    EXPECT_DOUBLE_EQ(xNext(1), 0.2);
    EXPECT_DOUBLE_EQ(sys.getLastControlAction()(0), 2.0);
}
