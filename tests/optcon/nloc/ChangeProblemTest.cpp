// Changing the problem under a running solver (what MPC does): a new initial state, a new cost
// and an invalid horizon leave the solver consistent.
#include <gtest/gtest.h>

#include "TestProblems.h"

using namespace ct::optcon;

namespace {
constexpr double kDt = 0.05;
constexpr int kK = 40;

std::unique_ptr<NLOptConSolver<2, 1>> convergedSolver() {
    auto solver = std::make_unique<NLOptConSolver<2, 1>>(
        ct_test::pendulumProblem(kK * kDt), ct_test::tightSettings(NLOptConSettings::GNMS, 1, kDt));
    solver->setInitialGuess(ct_test::pendulumGuess(kK, kDt, true));
    EXPECT_TRUE(solver->solve());
    return solver;
}
}  // namespace

TEST(ChangeProblem, NewInitialStateIsReachedAndSolvedAgain) {
    auto owner = convergedSolver();
    auto& solver = *owner;
    const Eigen::Vector2d x0(0.4, -1.0);  // a push: far from the old start
    solver.changeInitialState(x0);
    int iterations = 0;
    do {
        solver.runIteration();
    } while (++iterations < 100 && solver.getStatus() != SolverStatus::CONVERGED);
    EXPECT_GT(iterations, 1);
    EXPECT_EQ(solver.getStatus(), SolverStatus::CONVERGED) << solver.summary();
    EXPECT_LT((solver.getStates()[0] - x0).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT(solver.getDefectNorm(), 1e-9);
}

TEST(ChangeProblem, NewCostRescoresTheIterate) {
    auto owner = convergedSolver();
    auto& solver = *owner;
    const double before = solver.getCost();
    auto heavier = ct_test::pendulumCost<2, 1>();
    auto term = std::make_shared<TermQuadratic<2, 1>>(Eigen::Matrix2d::Identity(),
                                                      Eigen::Matrix<double, 1, 1>::Constant(1.0));
    heavier->addIntermediateTerm(term);
    solver.changeCostFunction(heavier);
    // The reported cost is the new cost of the same trajectory: dt sum (x'x + u^2) more.
    double extra = 0.0;
    for (int k = 0; k < kK; ++k)
        extra +=
            kDt * (solver.getStates()[k].squaredNorm() + solver.getControls()[k].squaredNorm());
    EXPECT_NEAR(solver.getCost(), before + extra, 1e-9 * (before + extra));
    EXPECT_TRUE(solver.solve());
    EXPECT_LT(solver.getCost(), before + extra);
}

TEST(ChangeProblem, AnInvalidHorizonChangesNothing) {
    auto owner = convergedSolver();
    auto& solver = *owner;
    const double cost = solver.getCost();
    EXPECT_THROW(solver.changeTimeHorizon(kK * kDt + 0.01), ct::Error);  // not a multiple of dt
    EXPECT_THROW(solver.changeTimeHorizon(-1.0), ct::Error);
    EXPECT_EQ(solver.getNumStages(), kK);
    EXPECT_EQ(solver.getCost(), cost);
    EXPECT_TRUE(solver.runIteration() || solver.getStatus() == SolverStatus::CONVERGED);
}
