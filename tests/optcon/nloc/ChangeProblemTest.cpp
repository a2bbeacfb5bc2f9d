// Changing the problem under a running solver (what MPC does): a new initial state, a new cost
// and an invalid horizon leave the solver consistent; the in-place warm start (shiftIterate)
// equals a rollout of the shifted guess.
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

TEST(ChangeProblem, ShiftIterateEqualsTheRolloutOfTheShiftedGuess) {
    const NLOptConSettings settings = ct_test::tightSettings(NLOptConSettings::GNMS, 1, kDt);
    NLOptConSolver<2, 1> a(ct_test::pendulumProblem(kK * kDt), settings);
    EXPECT_FALSE(a.shiftIterate(1));  // no iterate yet
    a.setInitialGuess(ct_test::pendulumGuess(kK, kDt, true));
    a.runIteration();  // an iterate with defects (GNMS with gaps, one step)
    ASSERT_GT(a.getDefectNorm(), 1e-6);
    const auto x = a.getStates();
    const auto u = a.getControls();
    EXPECT_FALSE(a.shiftIterate(0));
    EXPECT_FALSE(a.shiftIterate(kK));
    EXPECT_EQ(a.getStates()[0], x[0]);  // unchanged by the refusals
    const int s = 3;
    ASSERT_TRUE(a.shiftIterate(s));

    // The same by hand: the guess shifted by s stages, the last values held, rolled out from the
    // shifted first state.
    ct::core::StateVectorArray<2> xs;
    ct::core::ControlVectorArray<1> us;
    for (int k = 0; k <= kK; ++k)
        xs.push_back(x[static_cast<std::size_t>(std::min(k + s, kK))]);
    for (int k = 0; k < kK; ++k)
        us.push_back(u[static_cast<std::size_t>(std::min(k + s, kK - 1))]);
    NLOptConSolver<2, 1> b(ct_test::pendulumProblem(kK * kDt), settings);
    b.changeInitialState(xs[0]);
    b.setInitialGuess(ct::core::StateFeedbackController<2, 1>(
        xs, us, ct::core::FeedbackArray<2, 1>(kK, Eigen::Matrix<double, 1, 2>::Zero()), kDt));
    for (int k = 0; k <= kK; ++k)
        EXPECT_LT((a.getStates()[k] - b.getStates()[k]).cwiseAbs().maxCoeff(), 1e-12) << k;
    for (int k = 0; k < kK; ++k)
        EXPECT_LT(std::abs(a.getControls()[k](0) - b.getControls()[k](0)), 1e-12) << k;
    EXPECT_NEAR(a.getCost(), b.getCost(), 1e-12 * b.getCost());
    EXPECT_NEAR(a.getDefectNorm(), b.getDefectNorm(), 1e-12 * b.getDefectNorm());
    EXPECT_GT(a.getDefectNorm(), 1e-6);  // the overlap kept its gaps
    // And both iterate on identically from the same initial state (a's problem still starts at
    // the old x0: its next step would move x_0 there).
    a.changeInitialState(xs[0]);
    a.runIteration();
    b.runIteration();
    EXPECT_NEAR(a.getCost(), b.getCost(), 1e-9 * b.getCost());
}

TEST(ChangeProblem, ANewSystemIsLinearisedWhenTheProblemMadeItsLinearizer) {
    // The pendulum without Jacobians: the problem differentiates it numerically. After
    // setNonlinearSystem, those Jacobians must be the new system's (a heavier, damped pendulum
    // written as an LTI around hanging: here simply x'' = -4 x - x' + 2 u).
    Eigen::Matrix2d A;
    A << 0, 1, -4, -1;
    const Eigen::Vector2d B(0, 2);
    auto lti = std::make_shared<ct::core::LTISystem<2, 1>>(A, B);
    ContinuousOptConProblem<2, 1> problem(kK * kDt, Eigen::Vector2d::Zero(),
                                          std::make_shared<ct_test::Pendulum<>>(),
                                          ct_test::pendulumCost<2, 1>());
    problem.setNonlinearSystem(lti);
    const Eigen::Vector2d x(0.3, -0.2);
    const Eigen::Matrix<double, 1, 1> u(0.5);
    EXPECT_LT((problem.getLinearSystem()->getDerivativeState(x, u) - A).cwiseAbs().maxCoeff(),
              1e-6);
    EXPECT_LT((problem.getLinearSystem()->getDerivativeControl(x, u) - B).cwiseAbs().maxCoeff(),
              1e-6);
    // A linear system the user gave stays, whatever the nonlinear system.
    ContinuousOptConProblem<2, 1> given = ct_test::pendulumProblem(kK * kDt);
    const auto linear = given.getLinearSystem();
    given.setNonlinearSystem(lti);
    EXPECT_EQ(given.getLinearSystem(), linear);

    // The solver: after changeNonlinearSystem it solves the new problem, as a fresh solver does.
    NLOptConSettings s = ct_test::tightSettings(NLOptConSettings::GNMS, 1, kDt);
    NLOptConSolver<2, 1> changed(
        ContinuousOptConProblem<2, 1>(kK * kDt, Eigen::Vector2d::Zero(),
                                      std::make_shared<ct_test::Pendulum<>>(),
                                      ct_test::pendulumCost<2, 1>()),
        s);
    changed.setInitialGuess(ct_test::pendulumGuess(kK, kDt, true));
    changed.changeNonlinearSystem(lti);
    ASSERT_TRUE(changed.solve()) << changed.summary();
    NLOptConSolver<2, 1> fresh(ContinuousOptConProblem<2, 1>(kK * kDt, Eigen::Vector2d::Zero(), lti,
                                                             ct_test::pendulumCost<2, 1>()),
                               s);
    fresh.setInitialGuess(ct_test::pendulumGuess(kK, kDt, true));
    ASSERT_TRUE(fresh.solve());
    EXPECT_NEAR(changed.getCost(), fresh.getCost(), 1e-8 * fresh.getCost());
}
