// Fixed-step integrators against closed-form solutions, and their measured convergence order.
#include <gtest/gtest.h>
#include <unsupported/Eigen/MatrixFunctions>

#include "../TestSystems.h"

using namespace ct::core;

namespace {
constexpr double kW = 3.0, kZeta = 0.2, kG = 2.0, kU = 0.5, kT = 2.0;

double oscillatorError(IntegrationType type, double dt) {
    auto osc = std::make_shared<SecondOrderSystem>(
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

void PrintTo(const OrderCase& c, std::ostream* os) {
    *os << toString(c.type) << " dt=" << c.dt;
}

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

namespace {
struct ExpmCase {
    IntegrationType type;
    std::size_t steps;  // over T = 3 s
    double tolerance;   // on |x(T) - expm(A T) x0|
};
void PrintTo(const ExpmCase& c, std::ostream* os) {
    *os << toString(c.type) << " steps=" << c.steps;
}
class MatrixExponential : public ::testing::TestWithParam<ExpmCase> {};
}  // namespace

TEST_P(MatrixExponential, LinearSystemMatchesExpmAt) {
    // A 4-state LTI system with two lightly damped coupled modes; x(T) = expm(A T) x0, computed by
    // Eigen's MatrixFunctions module (Pade approximation with scaling and squaring).
    StateMatrix<4> A;
    A << 0, 1, 0, 0,       //
        -2, -0.3, 0.5, 0,  //
        0, 0, 0, 1,        //
        0.4, 0, -5, -0.1;
    auto lti = std::make_shared<LTISystem<4, 1>>(A, StateControlMatrix<4, 1>::Zero());
    const StateVector<4> x0(1.0, -0.5, 0.3, 0.2);
    const double T = 3.0;
    const StateVector<4> exact = (A * T).exp() * x0;
    const ExpmCase c = GetParam();
    Integrator<4> integrator(lti, c.type);
    integrator.setTolerances(1e-10, 1e-10);
    StateVector<4> x = x0;
    integrator.integrate_n_steps(x, 0.0, c.steps, T / double(c.steps));
    EXPECT_LT((x - exact).norm(), c.tolerance) << toString(c.type);
}

// Tolerances: Euler's global error is O(dt) (about 2e-3 at dt = 3e-5 here), the midpoint rule's
// O(dt^2), RK4's O(dt^4); the adaptive schemes hold 1e-10 per step.
INSTANTIATE_TEST_SUITE_P(
    Core, MatrixExponential,
    ::testing::Values(ExpmCase{EULER, 100000, 5e-3}, ExpmCase{EULERCT, 100000, 5e-3},
                      ExpmCase{MODIFIED_MIDPOINT, 3000, 1e-5}, ExpmCase{RK4, 3000, 1e-11},
                      ExpmCase{RK4CT, 3000, 1e-11}, ExpmCase{ODE45, 30, 1e-8},
                      ExpmCase{RK5VARIABLE, 30, 1e-8}, ExpmCase{RK78, 30, 1e-8},
                      ExpmCase{BULIRSCHSTOER, 30, 1e-8}),
    [](const auto& p) { return toString(p.param.type); });

TEST(Integrator, RecordsTheTrajectoryItPasses) {
    auto osc = std::make_shared<SecondOrderSystem>(kW, kZeta);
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
    auto osc = std::make_shared<SecondOrderSystem>(1.0);
    Integrator<2> integrator(osc, EULERCT);
    StateVector<2> x(1.0, 0.0);
    StateVectorArray<2> xs;
    TimeArray ts;
    integrator.integrate_const(x, 0.0, 0.105, 0.01, xs, ts);
    EXPECT_EQ(ts.size(), 11u);
    EXPECT_NEAR(ts.back(), 0.1, 1e-15);
}
