// Bad input to an Integrator gives a ct::Error that says what was wrong.
#include <gtest/gtest.h>

#include <limits>

#include "../TestSystems.h"

using namespace ct::core;

namespace {
// x' = sqrt(1 - t): finite until t = 1, NaN after, so the state turns NaN at a known step.
struct SqrtDecay : System<1> {
    SqrtDecay* clone() const override { return new SqrtDecay(*this); }
    void computeDynamics(const StateVector<1>&, const double& t, StateVector<1>& dx) override {
        dx(0) = std::sqrt(1.0 - t);
    }
};

template <typename F>
std::string messageOf(F&& f) {
    try {
        f();
    } catch (const ct::Error& e) {
        return e.what();
    }
    return "(no exception)";
}

bool contains(const std::string& s, const std::string& part) {
    return s.find(part) != std::string::npos;
}
}  // namespace

TEST(IntegratorInput, RejectsNonPositiveOrNonFiniteDt) {
    Integrator<2> integrator(std::make_shared<SecondOrderSystem>(1.0), RK4);
    StateVector<2> x(1.0, 0.0);
    for (double dt : {0.0, -0.01, std::nan(""), std::numeric_limits<double>::infinity()}) {
        EXPECT_THROW(integrator.integrate_const(x, 0.0, 1.0, dt), ct::Error) << dt;
        EXPECT_THROW(integrator.integrate_n_steps(x, 0.0, 10, dt), ct::Error) << dt;
        EXPECT_THROW(integrator.integrate_adaptive(x, 0.0, 1.0, dt), ct::Error) << dt;
    }
    EXPECT_TRUE(contains(messageOf([&] { integrator.integrate_const(x, 0.0, 1.0, -0.5); }),
                         "dt must be finite and > 0, got -0.5"));
    EXPECT_THROW(integrator.integrate_const(x, 1.0, 0.0, 0.1), ct::Error);
    EXPECT_THROW(integrator.setTolerances(0.0, 1e-6), ct::Error);
}

TEST(IntegratorInput, RejectsDynamicStatesOfTheWrongLength) {
    auto system = std::make_shared<test::NonlinearTestSystem<Eigen::Dynamic>>();
    Integrator<Eigen::Dynamic> integrator(system, RK4);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(2);
    const std::string msg = messageOf([&] { integrator.integrate_n_steps(x, 0.0, 10, 0.01); });
    EXPECT_TRUE(contains(msg, "state has size 2x1, expected 3x1")) << msg;
}

TEST(IntegratorInput, RejectsNonFiniteInitialState) {
    Integrator<2> integrator(std::make_shared<SecondOrderSystem>(1.0), RK4);
    StateVector<2> x(std::nan(""), 0.0);
    EXPECT_THROW(integrator.integrate_n_steps(x, 0.0, 10, 0.01), ct::Error);
}

TEST(IntegratorInput, NonFiniteStateNamesTheStepAndTime) {
    for (IntegrationType type : {EULER, EULERCT, RK4CT, ODE45}) {
        Integrator<1> integrator(std::make_shared<SqrtDecay>(), type);
        StateVector<1> x = StateVector<1>::Zero();
        const std::string msg = messageOf([&] { integrator.integrate_const(x, 0.0, 2.0, 0.1); });
        EXPECT_TRUE(contains(msg, "non-finite")) << toString(type) << ": " << msg;
        EXPECT_TRUE(std::isfinite(x(0))) << toString(type);
        if (type == EULER || type == EULERCT) {
            // The step from t = 1.1 evaluates sqrt(-0.1): the 12th step, ending at t = 1.2.
            EXPECT_TRUE(contains(msg, "at step 12 (t = 1.2)")) << msg;
        }
    }
}

TEST(IntegratorInput, NullSystemAndNullHandlers) {
    EXPECT_THROW((Integrator<2>(nullptr, RK4)), ct::Error);
    EXPECT_THROW((Integrator<2>(std::make_shared<SecondOrderSystem>(1.0), RK4, {nullptr})),
                 ct::Error);
}

TEST(IntegratorInput, MaxStepsGuardsAgainstRunaways) {
    Integrator<2> integrator(std::make_shared<SecondOrderSystem>(1.0), RK4);
    integrator.setMaxNumSteps(50);
    StateVector<2> x(1.0, 0.0);
    EXPECT_THROW(integrator.integrate_const(x, 0.0, 1.0, 0.01), ct::Error);
}
