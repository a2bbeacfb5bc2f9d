#include <ct/core/core.h>
#include <gtest/gtest.h>
#include <unsupported/Eigen/MatrixFunctions>

using namespace ct::core;

namespace {
// Exact zero-order-hold discretisation: exp([[A, B], [0, 0]] dt) = [[Ad, Bd], [0, I]].
void exactZOH(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt, Eigen::MatrixXd& Ad,
              Eigen::MatrixXd& Bd) {
    const Eigen::Index n = A.rows(), m = B.cols();
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + m, n + m);
    M.topLeftCorner(n, n) = A * dt;
    M.topRightCorner(n, m) = B * dt;
    const Eigen::MatrixXd E = M.exp();
    Ad = E.topLeftCorner(n, n);
    Bd = E.topRightCorner(n, m);
}
}  // namespace

TEST(SystemDiscretizer, MatchesExactZeroOrderHoldOfAnLTISystem) {
    StateMatrix<2> A;
    A << 0, 1, -4, -0.4;
    StateControlMatrix<2, 1> B(0, 1);
    auto lti = std::make_shared<LTISystem<2, 1>>(A, B);
    const double dt = 0.05;
    SystemDiscretizer<2, 1> discretizer(lti, dt, RK4, 10);

    Eigen::MatrixXd Ad, Bd;
    exactZOH(A, B, dt, Ad, Bd);
    StateVector<2> x(1.0, -0.5), xNext;
    ControlVector<1> u = ControlVector<1>::Constant(0.7);
    discretizer.propagateControlledDynamics(x, 3, u, xNext);
    const Eigen::VectorXd expected = Ad * x + Bd * u;
    EXPECT_NEAR((xNext - expected).norm(), 0.0, 1e-10);

    // A clone is independent and gives the same map.
    std::unique_ptr<SystemDiscretizer<2, 1>> copy(discretizer.clone());
    StateVector<2> xNext2;
    copy->propagateControlledDynamics(x, 3, u, xNext2);
    EXPECT_EQ(xNext, xNext2);
}

TEST(SystemDiscretizer, UsesTheStageTimeForTimeVaryingSystems) {
    // x' = t: from t_n = n dt over dt, x grows by ((n+1)^2 - n^2) dt^2 / 2.
    struct Ramp : ControlledSystem<1, 1> {
        Ramp* clone() const override { return new Ramp(*this); }
        void computeControlledDynamics(const StateVector<1>&, const double& t,
                                       const ControlVector<1>&, StateVector<1>& dx) override {
            dx(0) = t;
        }
    };
    SystemDiscretizer<1, 1> d(std::make_shared<Ramp>(), 0.1, RK4, 1);
    StateVector<1> x = StateVector<1>::Zero(), xNext;
    d.propagateControlledDynamics(x, 4, ControlVector<1>::Zero(), xNext);
    EXPECT_NEAR(xNext(0), (25.0 - 16.0) * 0.01 / 2.0, 1e-14);
}

TEST(SystemDiscretizer, DynamicSize) {
    Eigen::MatrixXd A(1, 1), B(1, 1);
    A << -2.0;
    B << 1.0;
    auto lti = std::make_shared<LTISystem<Eigen::Dynamic, Eigen::Dynamic>>(A, B);
    SystemDiscretizer<Eigen::Dynamic, Eigen::Dynamic> d(lti, 0.1, RK4, 20);
    Eigen::VectorXd x = Eigen::VectorXd::Ones(1), xNext, u = Eigen::VectorXd::Zero(1);
    d.propagateControlledDynamics(x, 0, u, xNext);
    EXPECT_NEAR(xNext(0), std::exp(-0.2), 1e-10);
    Eigen::VectorXd wrongU = Eigen::VectorXd::Zero(2);
    EXPECT_THROW(d.propagateControlledDynamics(x, 0, wrongU, xNext), ct::Error);
    Eigen::VectorXd wrongX = Eigen::VectorXd::Zero(3);
    EXPECT_THROW(d.propagateControlledDynamics(wrongX, 0, u, xNext), ct::Error);
}

TEST(SystemDiscretizer, RejectsBadSettings) {
    auto osc = std::make_shared<SecondOrderSystem>(1.0);
    EXPECT_THROW((SystemDiscretizer<2, 1>(osc, 0.0)), ct::Error);
    EXPECT_THROW((SystemDiscretizer<2, 1>(osc, -0.1)), ct::Error);
    EXPECT_THROW((SystemDiscretizer<2, 1>(osc, std::nan(""))), ct::Error);
    EXPECT_THROW((SystemDiscretizer<2, 1>(osc, 0.1, RK4, 0)), ct::Error);
    EXPECT_THROW((SystemDiscretizer<2, 1>(nullptr, 0.1)), ct::Error);
}
