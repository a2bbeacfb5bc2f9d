// The solver never hands out non-finite numbers: with dynamics that return NaN beyond an angle,
// candidates that reach it are rejected, the status says so, and the solution stays finite.
#include <gtest/gtest.h>

#include "TestProblems.h"

using namespace ct::optcon;

namespace {
// The pendulum, but its acceleration is NaN once the angle exceeds 1 rad (the swing-up needs pi).
class PoisonedPendulum : public ct_test::Pendulum<> {
public:
    PoisonedPendulum* clone() const override { return new PoisonedPendulum(*this); }
    void computeControlledDynamics(const StateVectorT& x, const double& t, const ControlVectorT& u,
                                   StateVectorT& dx) override {
        ct_test::Pendulum<>::computeControlledDynamics(x, t, u, dx);
        if (x(0) > 1.0)
            dx(1) = std::numeric_limits<double>::quiet_NaN();
    }
};

template <typename Array>
bool everyEntryFinite(const Array& a) {
    for (const auto& v : a)
        if (!v.allFinite())
            return false;
    return true;
}
}  // namespace

TEST(SolverFailures, NonFiniteRolloutsAreRejectedAndReported) {
    constexpr double dt = 0.05;
    constexpr int K = 40;
    ContinuousOptConProblem<2, 1> problem(
        K * dt, Eigen::Vector2d::Zero(), std::make_shared<PoisonedPendulum>(),
        ct_test::pendulumCost<2, 1>(), std::make_shared<ct_test::PendulumLinear<>>());
    for (auto algorithm : {NLOptConSettings::ILQR, NLOptConSettings::GNMS}) {
        auto settings = ct_test::tightSettings(algorithm, 1, dt);
        settings.max_iterations = 20;
        NLOptConSolver<2, 1> solver(problem, settings);
        solver.setInitialGuess(ct_test::pendulumGuess(K, dt, false));
        EXPECT_FALSE(solver.solve());
        const SolverStatus status = solver.getStatus();
        EXPECT_TRUE(status == SolverStatus::LINE_SEARCH_FAILED ||
                    status == SolverStatus::NON_FINITE || status == SolverStatus::MAX_ITERATIONS)
            << toString(status);
        EXPECT_TRUE(everyEntryFinite(solver.getStates()));
        EXPECT_TRUE(everyEntryFinite(solver.getControls()));
        EXPECT_TRUE(std::isfinite(solver.getCost()));
        const auto& policy = solver.getSolution();
        EXPECT_TRUE(everyEntryFinite(policy.K()));
        // It cannot reach the swing-up optimum of the unpoisoned problem (cost 4.3230, see
        // GoldenLogTest), which needs the angle to pass 1 rad.
        EXPECT_GT(solver.getCost(), 4.4);
    }
}

TEST(SolverFailures, AnInitialGuessThatRollsOutToNaNIsAnError) {
    constexpr double dt = 0.05;
    constexpr int K = 40;
    ContinuousOptConProblem<2, 1> problem(
        K * dt, Eigen::Vector2d(1.5, 0.0), std::make_shared<PoisonedPendulum>(),
        ct_test::pendulumCost<2, 1>(), std::make_shared<ct_test::PendulumLinear<>>());
    NLOptConSolver<2, 1> solver(problem, ct_test::tightSettings(NLOptConSettings::ILQR, 1, dt));
    EXPECT_THROW(solver.setInitialGuess(ct_test::pendulumGuess(K, dt, false)), ct::Error);
}
