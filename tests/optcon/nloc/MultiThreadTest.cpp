// Solver iterations on two or three threads, with the backward pass pipelined behind the
// linearisation or after it, give exactly the single-thread numbers (the per-stage work is
// independent), constrained or not; failures are reported alike. Also run under ThreadSanitizer.
// ParallelFor rethrows a task's exception.
#include <gtest/gtest.h>

#include <stdexcept>

#include "TestProblems.h"

using namespace ct::optcon;

namespace {
struct Result {
    SolverStatus status;
    std::size_t iterations;
    double cost;
    ct::core::ControlVectorArray<1> u;
};

//! |u| <= 3 (box) and |theta' + 0.3 u| <= 1000 (a general row that never binds; tighter ones
//! make the first QP from the gapped guess infeasible, ConstrainedSolverTest): the interior
//! point's path.
void constrain(ContinuousOptConProblem<2, 1>& problem) {
    auto box = std::make_shared<ConstraintContainerAnalytical<2, 1>>();
    box->addIntermediateConstraint(
        std::make_shared<ControlInputConstraint<2, 1>>(Eigen::Matrix<double, 1, 1>(-3.0),
                                                       Eigen::Matrix<double, 1, 1>(3.0)),
        false);
    Eigen::MatrixXd C(1, 2), D(1, 1);
    C << 0.0, 1.0;
    D << 0.3;
    auto general = std::make_shared<ConstraintContainerAnalytical<2, 1>>();
    general->addIntermediateConstraint(
        std::make_shared<LinearConstraint<2, 1>>(C, D, Eigen::Matrix<double, 1, 1>(-1000.0),
                                                 Eigen::Matrix<double, 1, 1>(1000.0)),
        false);
    problem.setInputBoxConstraints(box);
    problem.setGeneralConstraints(general);
}

Result solveWithThreads(int threads, NLOptConSettings::NLOCP_ALGORITHM algorithm,
                        bool pipelined = true, bool constrained = false) {
    constexpr double dt = 0.05;
    constexpr int K = 40;
    auto problem = ct_test::pendulumProblem(K * dt);
    if (constrained)
        constrain(problem);
    auto settings = ct_test::tightSettings(algorithm, 4, dt);
    settings.nThreads = threads;
    settings.pipelineBackwardPass = pipelined;
    settings.max_iterations = 30;
    NLOptConSolver<2, 1> solver(problem, settings);
    solver.setInitialGuess(ct_test::pendulumGuess(K, dt, true));
    solver.solve();
    return {solver.getStatus(), solver.getIterationRecords().size(), solver.getCost(),
            solver.getControls()};
}
}  // namespace

TEST(MultiThread, TwoThreadsGiveTheSingleThreadNumbers) {
    // Unconstrained (the Riccati pass) and constrained (the interior point, stage-wise behind
    // the linearisation when pipelined).
    for (bool constrained : {false, true})
        for (auto algorithm : {NLOptConSettings::GNMS, NLOptConSettings::ILQR}) {
            const auto one = solveWithThreads(1, algorithm, true, constrained);
            EXPECT_EQ(one.status, SolverStatus::CONVERGED);
            for (const auto& [threads, pipelined] :
                 {std::pair<int, bool>{2, true}, {2, false}, {3, true}}) {
                const auto many = solveWithThreads(threads, algorithm, pipelined, constrained);
                ASSERT_EQ(one.iterations, many.iterations) << threads << pipelined;
                EXPECT_EQ(one.cost, many.cost);
                for (std::size_t k = 0; k < one.u.size(); ++k)
                    EXPECT_EQ(one.u[k](0), many.u[k](0));
            }
        }
}

namespace {
// The pendulum's Jacobians, refused past 1 rad: a linearisation that fails part-way.
class RefusingLinear : public ct_test::PendulumLinear<> {
public:
    RefusingLinear* clone() const override { return new RefusingLinear(*this); }
    const StateMatrixT& getDerivativeState(const StateVectorT& x, const ControlVectorT& u,
                                           const double t = 0.0) override {
        if (x(0) > 1.0)
            throw ct::Error("RefusingLinear: angle beyond 1 rad");
        return ct_test::PendulumLinear<>::getDerivativeState(x, u, t);
    }
};
// The same, failing with an exception that is not a ct::Error (as user code may).
class ForeignRefusingLinear : public ct_test::PendulumLinear<> {
public:
    ForeignRefusingLinear* clone() const override { return new ForeignRefusingLinear(*this); }
    const StateMatrixT& getDerivativeState(const StateVectorT& x, const ControlVectorT& u,
                                           const double t = 0.0) override {
        if (x(0) > 1.0)
            throw std::runtime_error("foreign failure");
        return ct_test::PendulumLinear<>::getDerivativeState(x, u, t);
    }
};
}  // namespace

TEST(MultiThread, PreparationFailuresAreReportedWithAnyThreading) {
    constexpr double dt = 0.05;
    constexpr int K = 40;
    for (const auto& [threads, pipelined] :
         {std::pair<int, bool>{1, true}, {2, false}, {2, true}}) {
        auto settings = ct_test::tightSettings(NLOptConSettings::GNMS, 1, dt);
        settings.nThreads = threads;
        settings.pipelineBackwardPass = pipelined;
        // The linearisation throws at the stages past 1 rad of the guess (0 to pi).
        ContinuousOptConProblem<2, 1> refusing(
            K * dt, Eigen::Vector2d::Zero(), std::make_shared<ct_test::Pendulum<>>(),
            ct_test::pendulumCost<2, 1>(), std::make_shared<RefusingLinear>());
        NLOptConSolver<2, 1> a(refusing, settings);
        a.setInitialGuess(ct_test::pendulumGuess(K, dt, true));
        EXPECT_THROW(a.prepareIteration(), ct::Error);
        EXPECT_EQ(a.getStatus(), SolverStatus::NON_FINITE) << threads << pipelined;
        EXPECT_NE(a.getLastError().find("angle beyond 1 rad"), std::string::npos)
            << a.getLastError();
        // No control weight and no final cost: the backward pass finds R + B'SB = 0 at the last
        // stage.
        auto cost = std::make_shared<CostFunctionAnalytical<2, 1>>();
        cost->addIntermediateTerm(std::make_shared<TermQuadratic<2, 1>>(
            Eigen::Matrix2d::Identity(), Eigen::Matrix<double, 1, 1>::Zero()));
        ContinuousOptConProblem<2, 1> indefinite(K * dt, Eigen::Vector2d::Zero(),
                                                 std::make_shared<ct_test::Pendulum<>>(), cost,
                                                 std::make_shared<ct_test::PendulumLinear<>>());
        NLOptConSolver<2, 1> b(indefinite, settings);
        b.setInitialGuess(ct_test::pendulumGuess(K, dt, false));
        EXPECT_THROW(b.prepareIteration(), ct::Error);
        EXPECT_EQ(b.getStatus(), SolverStatus::DIVERGED) << threads << pipelined;
        EXPECT_NE(b.getLastError().find("not positive definite"), std::string::npos)
            << b.getLastError();
        // Any other exception comes out as it is (and the pipelined pass does not wait forever
        // for the stage that failed).
        ContinuousOptConProblem<2, 1> foreign(
            K * dt, Eigen::Vector2d::Zero(), std::make_shared<ct_test::Pendulum<>>(),
            ct_test::pendulumCost<2, 1>(), std::make_shared<ForeignRefusingLinear>());
        NLOptConSolver<2, 1> c(foreign, settings);
        c.setInitialGuess(ct_test::pendulumGuess(K, dt, true));
        EXPECT_THROW(c.prepareIteration(), std::runtime_error);
    }
}

TEST(MultiThread, ParallelForRunsEveryIndexOnceAndRethrows) {
    ParallelFor pool(2);
    std::vector<int> hits(1000, 0);
    auto mark = [&](int i, int) { ++hits[static_cast<std::size_t>(i)]; };
    pool.run(1000, mark);
    for (int h : hits)
        EXPECT_EQ(h, 1);
    auto failing = [](int i, int) {
        if (i == 17)
            throw ct::Error("task 17 failed");
    };
    EXPECT_THROW(pool.run(100, failing), ct::Error);
    pool.run(1000, mark);  // still usable after a failure
    for (int h : hits)
        EXPECT_EQ(h, 2);
}
