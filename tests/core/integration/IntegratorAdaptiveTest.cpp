// Error-controlled integrators reach the tolerance that is set; integrate_adaptive/_times.
#include <gtest/gtest.h>

#include "../TestSystems.h"

using namespace ct::core;

namespace {
constexpr double kW = 3.0, kZeta = 0.2, kT = 2.0;

std::shared_ptr<SecondOrderSystem> makeOscillator() {
    return std::make_shared<SecondOrderSystem>(kW, kZeta);
}

double adaptiveError(IntegrationType type, double tol, std::size_t* steps = nullptr) {
    Integrator<2> integrator(makeOscillator(), type);
    integrator.setTolerances(tol, tol);
    const StateVector<2> x0(1.0, 0.0);
    StateVector<2> x = x0;
    StateVectorArray<2> xs;
    TimeArray ts;
    integrator.integrate_adaptive(x, 0.0, kT, xs, ts, 0.1);
    EXPECT_DOUBLE_EQ(ts.back(), kT);
    if (steps)
        *steps = ts.size() - 1;
    return (x - test::dampedOscillatorSolution(kW, kZeta, 1.0, 0.0, x0, kT)).norm();
}
}  // namespace

class AdaptiveTolerance : public ::testing::TestWithParam<IntegrationType> {};

TEST_P(AdaptiveTolerance, GlobalErrorFollowsTheTolerance) {
    const IntegrationType type = GetParam();
    std::size_t coarseSteps = 0, fineSteps = 0;
    const double coarse = adaptiveError(type, 1e-6, &coarseSteps);
    const double fine = adaptiveError(type, 1e-10, &fineSteps);
    // The local error per step is held below tol; over this horizon the global error stays
    // within 10 x tol (measured: well inside).
    EXPECT_LT(coarse, 1e-5) << toString(type);
    EXPECT_LT(fine, 1e-9) << toString(type);
    EXPECT_LT(fine, coarse) << toString(type);
    // Runge-Kutta pairs need more steps for a tighter tolerance; Bulirsch-Stoer raises its order.
    if (type != BULIRSCHSTOER) {
        EXPECT_GT(fineSteps, coarseSteps) << toString(type);
    }
}

INSTANTIATE_TEST_SUITE_P(Core, AdaptiveTolerance,
                         ::testing::Values(ODE45, RK5VARIABLE, RK78, BULIRSCHSTOER),
                         [](const auto& p) { return toString(p.param); });

TEST(IntegratorAdaptive, IntegrateConstWithAnAdaptiveSchemeLandsOnTheGrid) {
    Integrator<2> integrator(makeOscillator(), ODE45);
    integrator.setTolerances(1e-10, 1e-10);
    const StateVector<2> x0(1.0, 0.0);
    StateVector<2> x = x0;
    StateVectorArray<2> xs;
    TimeArray ts;
    integrator.integrate_const(x, 0.0, 1.0, 0.25, xs, ts);
    ASSERT_EQ(ts.size(), 5u);
    for (std::size_t k = 0; k < ts.size(); ++k) {
        EXPECT_NEAR(ts[k], 0.25 * k, 1e-15);
        EXPECT_LT((xs[k] - test::dampedOscillatorSolution(kW, kZeta, 1.0, 0.0, x0, ts[k])).norm(),
                  1e-8);
    }
}

TEST(IntegratorAdaptive, IntegrateTimesHitsTheRequestedTimes) {
    for (IntegrationType type : {RK4, ODE45, RK78}) {
        Integrator<2> integrator(makeOscillator(), type);
        integrator.setTolerances(1e-10, 1e-10);
        const StateVector<2> x0(0.0, 1.0);
        StateVector<2> x = x0;
        TimeArray times{0.0, 0.13, 0.5, 0.51, 1.7};
        StateVectorArray<2> xs;
        integrator.integrate_times(x, times, xs, 1e-3);
        ASSERT_EQ(xs.size(), times.size());
        for (std::size_t k = 0; k < times.size(); ++k) {
            const auto exact = test::dampedOscillatorSolution(kW, kZeta, 1.0, 0.0, x0, times[k]);
            EXPECT_LT((xs[k] - exact).norm(), 1e-8) << toString(type) << " t = " << times[k];
        }
    }
}

TEST(IntegratorAdaptive, FixedStepSchemeInIntegrateAdaptiveShortensTheLastStep) {
    Integrator<2> integrator(makeOscillator(), RK4);
    StateVector<2> x(1.0, 0.0);
    StateVectorArray<2> xs;
    TimeArray ts;
    integrator.integrate_adaptive(x, 0.0, 0.105, xs, ts, 0.01);
    ASSERT_EQ(ts.size(), 12u);
    EXPECT_NEAR(ts[10], 0.1, 1e-15);
    EXPECT_DOUBLE_EQ(ts.back(), 0.105);
}

TEST(IntegratorAdaptive, EventHandlerStopsTheIntegration) {
    // Stop when the oscillator first crosses x = 0 going down: t = pi / (2 w) for zeta = 0.
    struct ZeroCrossing : EventHandler<2> {
        bool checkEvent(const StateVector<2>& x, const double&) override { return x(0) < 0.0; }
        void handleEvent(const StateVector<2>&, const double& t) override { firedAt = t; }
        double firedAt = -1.0;
    };
    auto event = std::make_shared<ZeroCrossing>();
    auto osc = std::make_shared<SecondOrderSystem>(2.0, 0.0);
    Integrator<2> integrator(osc, RK4, {event});
    StateVector<2> x(1.0, 0.0);
    StateVectorArray<2> xs;
    TimeArray ts;
    integrator.integrate_const(x, 0.0, 10.0, 1e-3, xs, ts);
    EXPECT_TRUE(integrator.stoppedByEvent());
    EXPECT_NEAR(event->firedAt, M_PI / 4, 1.1e-3);
    EXPECT_DOUBLE_EQ(ts.back(), event->firedAt);
    EXPECT_LT(x(0), 0.0);

    auto kill = std::make_shared<KillIntegrationEventHandler<2>>();
    Integrator<2> killable(osc, ODE45, {kill});
    kill->kill();
    x << 1.0, 0.0;
    killable.integrate_adaptive(x, 0.0, 10.0, xs, ts);
    EXPECT_TRUE(killable.stoppedByEvent());
    EXPECT_EQ(ts.size(), 2u);
}
