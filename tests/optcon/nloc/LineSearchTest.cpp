// The line search of the shooting solvers (NONE, SIMPLE, ARMIJO, GOLDSTEIN) and the convergence
// check after it, on scripted merit values, independent of any solver.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <ct/optcon/nloc/ConvergenceCheck.h>
#include <ct/optcon/nloc/LineSearch.h>

using namespace ct::optcon;

namespace {
using TYPE = LineSearchSettings::TYPE;

// A trial that returns phi(alpha) of a function and records the step sizes it was asked for.
struct Trial {
    std::function<double(double)> phi;
    std::vector<double> alphas;
    bool operator()(double alpha, int i, double& value) {
        EXPECT_EQ(i, static_cast<int>(alphas.size()));
        alphas.push_back(alpha);
        value = phi(alpha);
        return std::isfinite(value);
    }
};

LineSearchSettings settings(TYPE type) {
    LineSearchSettings s;
    s.type = type;
    s.alpha_0 = 1.0;
    s.n_alpha = 0.5;
    s.maxIterations = 8;
    s.armijo_parameter = 0.1;
    return s;
}
}  // namespace

TEST(LineSearch, NoneTakesTheFirstStepEvenUphill) {
    const auto s = settings(TYPE::NONE);
    Trial t{[](double a) { return 1.0 + a; }, {}};
    const LineSearchResult r = LineSearch(s).run(1.0, -1.0, t);
    EXPECT_TRUE(r.accepted);
    EXPECT_EQ(r.alpha, 1.0);
    EXPECT_EQ(r.trials, 1);
    EXPECT_EQ(r.merit, 2.0);
    EXPECT_EQ(t.alphas.size(), 1u);
}

TEST(LineSearch, SimpleTakesTheFirstDecrease) {
    // phi(alpha) = (alpha - 0.2)^2 from phi(0) = 0.04: alpha = 1 and 0.5 do not decrease it.
    const auto s = settings(TYPE::SIMPLE);
    Trial t{[](double a) { return (a - 0.2) * (a - 0.2); }, {}};
    const LineSearchResult r = LineSearch(s).run(0.04, -0.4, t);
    EXPECT_TRUE(r.accepted);
    EXPECT_EQ(r.alpha, 0.25);
    EXPECT_EQ(r.trials, 3);
    EXPECT_EQ(t.alphas, (std::vector<double>{1.0, 0.5, 0.25}));
    EXPECT_NEAR(r.firstMerit, 0.64, 1e-15);
}

TEST(LineSearch, ArmijoWantsASufficientDecrease) {
    // phi(alpha) = 1 - alpha + 0.95 alpha^2: at alpha = 1 it decreases by 0.05 only, less than
    // c alpha |dphi| = 0.1; at alpha = 0.5 by 0.2625 >= 0.05.
    const auto armijo = settings(TYPE::ARMIJO);
    Trial t{[](double a) { return 1.0 - a + 0.95 * a * a; }, {}};
    const LineSearchResult r = LineSearch(armijo).run(1.0, -1.0, t);
    EXPECT_EQ(r.alpha, 0.5);
    EXPECT_EQ(r.trials, 2);
    // SIMPLE takes alpha = 1 there.
    Trial u{t.phi, {}};
    EXPECT_EQ(LineSearch(settings(TYPE::SIMPLE)).run(1.0, -1.0, u).alpha, 1.0);
    // Without a descent direction (dphi >= 0) Armijo is a plain decrease.
    EXPECT_TRUE(LineSearch(armijo).accepts(0.99, 1.0, 0.5, 1.0, 0));
    EXPECT_FALSE(LineSearch(armijo).accepts(1.0, 1.0, 0.5, 1.0, 0));
}

TEST(LineSearch, GoldsteinRejectsStepsThatAreTooShortExceptTheFirst) {
    // A linear phi = 1 - alpha: the first trial passes Armijo (Goldstein's second bound is not
    // applied to the first trial).
    const auto g = settings(TYPE::GOLDSTEIN);
    Trial t{[](double a) { return 1.0 - a; }, {}};
    EXPECT_EQ(LineSearch(g).run(1.0, -1.0, t).alpha, 1.0);
    // A decrease far beyond the linear model (phi = 1 - 3 alpha) is too good for Goldstein after
    // the first trial: phi < phi0 + (1 - c) alpha dphi.
    EXPECT_TRUE(LineSearch(g).accepts(1.0 - 3 * 0.5, 1.0, -1.0, 0.5, 0));
    EXPECT_FALSE(LineSearch(g).accepts(1.0 - 3 * 0.5, 1.0, -1.0, 0.5, 1));
    EXPECT_TRUE(LineSearch(g).accepts(1.0 - 0.5 * 0.5, 1.0, -1.0, 0.5, 1));
    // Armijo's side still applies.
    EXPECT_FALSE(LineSearch(g).accepts(1.0, 1.0, -1.0, 0.5, 1));
}

TEST(LineSearch, NonFiniteTrialsAreSkippedAndCounted) {
    const auto s = settings(TYPE::ARMIJO);
    Trial t{[](double a) { return a > 0.3 ? std::numeric_limits<double>::quiet_NaN() : 1.0 - a; },
            {}};
    const LineSearchResult r = LineSearch(s).run(1.0, -1.0, t);
    EXPECT_TRUE(r.accepted);
    EXPECT_TRUE(r.anyFinite);
    EXPECT_EQ(r.alpha, 0.25);
    EXPECT_TRUE(std::isinf(r.firstMerit));
    Trial never{[](double) { return std::numeric_limits<double>::infinity(); }, {}};
    const LineSearchResult n = LineSearch(s).run(1.0, -1.0, never);
    EXPECT_FALSE(n.accepted);
    EXPECT_FALSE(n.anyFinite);
    EXPECT_EQ(n.trials, s.maxIterations);
    EXPECT_EQ(n.alpha, 0.0);
}

TEST(ConvergenceCheck, StatusFromTheLineSearch) {
    NLOptConSettings s;
    s.min_cost_improvement = 1e-4;
    s.maxDefectSum = 1e-5;
    const ConvergenceCheck check(s);
    MeritTerms feasible, gapped;
    feasible.cost = gapped.cost = 2.0;
    feasible.defectNorm = 1e-6;
    gapped.defectNorm = 1e-3;
    LineSearchResult accepted;
    accepted.accepted = accepted.anyFinite = true;
    accepted.alpha = 1.0;
    accepted.merit = 2.0 - 1e-5;
    const char* why = nullptr;
    EXPECT_EQ(check.evaluate(accepted, 2.0, -1e-5, feasible, why), SolverStatus::CONVERGED);
    EXPECT_EQ(check.evaluate(accepted, 2.0, -1e-5, gapped, why), SolverStatus::ITERATING);
    accepted.merit = 1.5;
    EXPECT_EQ(check.evaluate(accepted, 2.0, -0.5, feasible, why), SolverStatus::ITERATING);
    EXPECT_EQ(why, nullptr);
    // A constraint violation counts like the defects.
    MeritTerms violated = feasible;
    violated.constraintViolation = 1e-3;
    accepted.merit = 2.0 - 1e-5;
    EXPECT_FALSE(check.feasible(violated));
    EXPECT_EQ(check.evaluate(accepted, 2.0, -1e-5, violated, why), SolverStatus::ITERATING);

    // Nothing accepted: at the optimum (no decrease possible beyond the tolerance) that is
    // convergence, else a failed line search.
    LineSearchResult none;
    none.anyFinite = true;
    none.firstMerit = 2.0 + 1e-6;
    EXPECT_EQ(check.evaluate(none, 2.0, -1e-6, feasible, why), SolverStatus::CONVERGED);
    none.firstMerit = 2.5;
    EXPECT_EQ(check.evaluate(none, 2.0, -1e-6, feasible, why), SolverStatus::LINE_SEARCH_FAILED);
    ASSERT_NE(why, nullptr);
    EXPECT_NE(std::string(why).find("no step size"), std::string::npos);
    none.anyFinite = false;
    EXPECT_EQ(check.evaluate(none, 2.0, -1e-6, feasible, why), SolverStatus::NON_FINITE);
}
