// Fixed-step integrators against closed-form solutions, and their measured convergence order.
#include <gtest/gtest.h>
#include <unsupported/Eigen/MatrixFunctions>

#include "../TestSystems.h"

using namespace ct::core;

namespace {
constexpr double kW = 3.0, kZeta = 0.2, kG = 2.0, kU = 0.5, kT = 2.0;

double oscillatorError(IntegrationType type, double dt) {
    auto osc = std::make_shared<SecondOrderSystem<>>(
        kW, kZeta, kG, std::make_shared<ConstantController<2, 1>>(ControlVector<1>::Constant(kU)));
    Integrator<2> integrator(osc, type);
    const StateVector<2> x0(1.0, 0.0);
    StateVector<2> x = x0;
    const auto steps = static_cast<std::size_t>(std::llround(kT / dt));
    integrator.integrate_n_steps(x, 0.0, steps, dt);
    return (x - test::dampedOscillatorSolution(kW, kZeta, kG, kU, x0, kT)).norm();
}

struct OrderCase {
    IntegrationType type;
    double dt;
    double expectedRatio;  // error(dt) / error(dt / 2) = 2^order
    double maxError;       // at dt, a sanity bound
};

class FixedStepOrder : public ::testing::TestWithParam<OrderCase> {};
}  // namespace

TEST_P(FixedStepOrder, HalvingDtDividesTheErrorBy2ToTheOrder) {
    const OrderCase c = GetParam();
    const double e1 = oscillatorError(c.type, c.dt);
    const double e2 = oscillatorError(c.type, c.dt / 2);
    const double ratio = e1 / e2;
    EXPECT_LT(e1, c.maxError) << toString(c.type);
    EXPECT_NEAR(ratio, c.expectedRatio, 0.12 * c.expectedRatio)
        << toString(c.type) << ": e(dt) = " << e1 << ", e(dt/2) = " << e2;
}

INSTANTIATE_TEST_SUITE_P(Core, FixedStepOrder,
                         ::testing::Values(OrderCase{EULER, 1e-3, 2.0, 1e-2},
                                           OrderCase{EULERCT, 1e-3, 2.0, 1e-2},
                                           OrderCase{MODIFIED_MIDPOINT, 1e-2, 4.0, 1e-3},
                                           OrderCase{RK4, 2e-2, 16.0, 1e-5},
                                           OrderCase{RK4CT, 2e-2, 16.0, 1e-5}),
                         [](const auto& p) { return toString(p.param.type); });

TEST(Integrator, RK4MatchesTheMatrixExponentialOfALinearSystem) {
    // A 4-state LTI system with complex and real modes; x(T) = expm(A T) x0.
    StateMatrix<4> A;
    A << 0, 1, 0, 0,       //
        -2, -0.3, 0.5, 0,  //
        0, 0, 0, 1,        //
        0.4, 0, -5, -0.1;
    auto lti = std::make_shared<LTISystem<4, 1>>(A, StateControlMatrix<4, 1>::Zero());
    const StateVector<4> x0(1.0, -0.5, 0.3, 0.2);
    const double T = 3.0;
    const StateVector<4> exact = (A * T).exp() * x0;
    for (IntegrationType type : {RK4, RK4CT}) {
        Integrator<4> integrator(lti, type);
        StateVector<4> x = x0;
        integrator.integrate_n_steps(x, 0.0, 3000, T / 3000);
        EXPECT_LT((x - exact).norm(), 1e-11) << toString(type);
    }
}

TEST(Integrator, RecordsTheTrajectoryItPasses) {
    auto osc = std::make_shared<SecondOrderSystem<>>(kW, kZeta);
    Integrator<2> integrator(osc, RK4);
    StateVector<2> x(1.0, 0.0);
    StateVectorArray<2> xs;
    TimeArray ts;
    integrator.integrate_const(x, 0.5, 1.5, 0.01, xs, ts);
    ASSERT_EQ(xs.size(), 101u);
    ASSERT_EQ(ts.size(), 101u);
    EXPECT_DOUBLE_EQ(ts.front(), 0.5);
    EXPECT_NEAR(ts.back(), 1.5, 1e-12);
    EXPECT_EQ(xs.back(), x);
    const StateVector<2> exact =
        test::dampedOscillatorSolution(kW, kZeta, 1.0, 0.0, StateVector<2>(1.0, 0.0), 0.5);
    EXPECT_LT((xs[50] - exact).norm(), 1e-7);
}

TEST(Integrator, IntegrateConstStopsAtTheLastGridPointNotAfterTf) {
    auto osc = std::make_shared<SecondOrderSystem<>>(1.0);
    Integrator<2> integrator(osc, EULERCT);
    StateVector<2> x(1.0, 0.0);
    StateVectorArray<2> xs;
    TimeArray ts;
    integrator.integrate_const(x, 0.0, 0.105, 0.01, xs, ts);
    EXPECT_EQ(ts.size(), 11u);
    EXPECT_NEAR(ts.back(), 0.1, 1e-15);
}
