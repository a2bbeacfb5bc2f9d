// Soft general constraints of an optimal control problem (setSoftGeneralConstraints): the
// pendulum swing-up with a soft torque limit u <= limit. Its optimum lies between the unconstrained
// one and the hard-limited one in cost, approaches the hard one as the penalty grows, pays exactly
// its penalty in the reported cost, and the hard-violation measure leaves its rows out.
#include <gtest/gtest.h>

#include "TestProblems.h"

using namespace ct::optcon;

namespace {
constexpr double kDt = 0.05;
constexpr int kK = 40;
using Problem = ContinuousOptConProblem<2, 1>;
using Container = ConstraintContainerAnalytical<2, 1>;

NLOptConSettings settings() {
    NLOptConSettings s = ct_test::tightSettings(NLOptConSettings::GNMS, 1, kDt);
    s.min_cost_improvement = 1e-10;
    s.maxDefectSum = 1e-9;
    s.maxConstraintViolation = 1e-7;
    s.meritFunctionRho = 0.0;
    return s;
}

//! u <= limit as a general (LinearConstraint) row.
std::shared_ptr<Container> upperTorqueLimit(double limit) {
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(1, 2), D = Eigen::MatrixXd::Ones(1, 1);
    auto c = std::make_shared<Container>();
    c->addIntermediateConstraint(
        std::make_shared<LinearConstraint<2, 1>>(
            C, D, Eigen::Matrix<double, 1, 1>(-std::numeric_limits<double>::infinity()),
            Eigen::Matrix<double, 1, 1>(limit)),
        false);
    return c;
}

struct Outcome {
    double cost = 0.0, trackingCost = 0.0, violationSquares = 0.0, violationSum = 0.0;
    double maxControl = 0.0, reportedViolation = 0.0;
};

//! Solves with the limit hard (Z < 0), soft (Z >= 0, z) or absent (limit infinite).
Outcome solve(double limit, double Z, double z) {
    Problem problem = ct_test::pendulumProblem(kK * kDt);
    if (std::isfinite(limit)) {
        problem.setGeneralConstraints(upperTorqueLimit(limit));
        if (Z >= 0.0)
            problem.setSoftGeneralConstraints(Eigen::VectorXd::Constant(1, Z),
                                              Eigen::VectorXd::Constant(1, z), Eigen::VectorXd(0),
                                              Eigen::VectorXd(0));
    }
    NLOptConSolver<2, 1> solver(problem, settings());
    solver.setInitialGuess(ct_test::pendulumGuess(kK, kDt, true));
    EXPECT_TRUE(solver.solve()) << toString(solver.getStatus()) << "\n" << solver.summary();
    Outcome o;
    o.cost = solver.getCost();
    o.reportedViolation = solver.getConstraintViolation();
    // The tracking cost recomputed independently of the solver: dt sum L(x_k, u_k) + Phi(x_K).
    std::unique_ptr<CostFunctionQuadratic<2, 1>> cost(problem.getCostFunction()->clone());
    for (int k = 0; k < kK; ++k) {
        const double u = solver.getControls()[k](0);
        cost->setCurrentStateAndControl(solver.getStates()[k], solver.getControls()[k], k * kDt);
        o.trackingCost += kDt * cost->evaluateIntermediate();
        const double v = std::isfinite(limit) ? std::max(0.0, u - limit) : 0.0;
        o.violationSquares += v * v;
        o.violationSum += v;
        o.maxControl = std::max(o.maxControl, u);
    }
    cost->setCurrentStateAndControl(solver.getStates()[kK], Eigen::Matrix<double, 1, 1>::Zero(),
                                    kK * kDt);
    o.trackingCost += cost->evaluateTerminal();
    return o;
}
}  // namespace

TEST(SoftConstraint, LiesBetweenFreeAndHardAndPaysItsPenalty) {
    const Outcome free = solve(std::numeric_limits<double>::infinity(), -1.0, 0.0);
    ASSERT_GT(free.maxControl, 2.0);
    const double limit = 0.6 * free.maxControl;
    const Outcome hard = solve(limit, -1.0, 0.0);
    EXPECT_LE(hard.maxControl, limit + 1e-6);
    EXPECT_GT(hard.cost, free.cost);

    const double Z = 2.0, z = 0.01;
    const Outcome soft = solve(limit, Z, z);
    // The limit is exceeded (softly) and the hard-violation measure does not count it.
    EXPECT_GT(soft.maxControl, limit + 1e-3);
    EXPECT_LT(soft.reportedViolation, 1e-9);
    // The reported objective is the tracking cost plus exactly z v + Z v^2 / 2 per stage.
    EXPECT_NEAR(soft.cost,
                soft.trackingCost + z * soft.violationSum + 0.5 * Z * soft.violationSquares,
                1e-9 * soft.cost);
    // The hard optimum is feasible for the soft problem and pays no penalty; the free optimum
    // ignores the penalty: so free < soft < hard.
    EXPECT_LT(soft.cost, hard.cost);
    EXPECT_GT(soft.cost, free.cost);
}

TEST(SoftConstraint, LargePenaltyApproachesTheHardLimit) {
    const Outcome free = solve(std::numeric_limits<double>::infinity(), -1.0, 0.0);
    const double limit = 0.6 * free.maxControl;
    const Outcome hard = solve(limit, -1.0, 0.0);
    const Outcome weak = solve(limit, 1.0, 0.0), strong = solve(limit, 1e4, 0.0);
    EXPECT_LT(strong.maxControl - limit, 0.1 * (weak.maxControl - limit));
    EXPECT_LT(strong.maxControl, limit + 1e-2);
    EXPECT_NEAR(strong.cost, hard.cost, 1e-3 * hard.cost);
    EXPECT_LT(weak.cost, strong.cost);
}

TEST(SoftConstraint, BadWeightsAreReported) {
    Problem problem = ct_test::pendulumProblem(kK * kDt);
    const Eigen::VectorXd one = Eigen::VectorXd::Ones(1), none(0);
    // Before the general constraints exist.
    EXPECT_THROW(problem.setSoftGeneralConstraints(one, one, none, none), ct::Error);
    problem.setGeneralConstraints(upperTorqueLimit(1.0));
    try {
        problem.setSoftGeneralConstraints(Eigen::VectorXd::Ones(2), one, none, none);
        ADD_FAILURE() << "a weight vector of the wrong size was taken";
    } catch (const ct::Error& e) {
        EXPECT_NE(std::string(e.what()).find("Z has 2 entries"), std::string::npos) << e.what();
    }
    EXPECT_THROW(problem.setSoftGeneralConstraints(one, -one, none, none), ct::Error);
    EXPECT_THROW(problem.setSoftGeneralConstraints(
                     Eigen::VectorXd::Constant(1, std::numeric_limits<double>::quiet_NaN()), one,
                     none, none),
                 ct::Error);
    EXPECT_THROW(problem.setSoftGeneralConstraints(one, one, one, none),
                 ct::Error);                            // no terminal rows
    EXPECT_FALSE(problem.hasSoftGeneralConstraints());  // nothing was taken
    problem.setSoftGeneralConstraints(one, one, none, none);
    EXPECT_TRUE(problem.hasSoftGeneralConstraints());
    // New general constraints start hard.
    problem.setGeneralConstraints(upperTorqueLimit(2.0));
    EXPECT_FALSE(problem.hasSoftGeneralConstraints());
}
