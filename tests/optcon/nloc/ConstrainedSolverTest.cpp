// Constrained iLQR / GNMS / GNMS(M) with the interior-point LQ solver: the pendulum swing-up with a
// torque limit that binds and a velocity box (the original's NLOC_boxConstrained setting), with a
// general linear path constraint (NLOC_generalConstrained), bounds that never bind (the
// unconstrained iterates), threads, and an unmeetable bound.
#include <gtest/gtest.h>

#include "FullSpaceNewton.h"
#include "TestProblems.h"

using namespace ct::optcon;

namespace {
constexpr double kDt = 0.05;
constexpr int kK = 40;  // 2 s
using Problem = ContinuousOptConProblem<2, 1>;
using Container = ConstraintContainerAnalytical<2, 1>;

NLOptConSettings settingsFor(NLOptConSettings::NLOCP_ALGORITHM algorithm, int K_shot) {
    NLOptConSettings s = ct_test::tightSettings(algorithm, K_shot, kDt);
    s.min_cost_improvement = 1e-9;
    s.maxDefectSum = 1e-8;
    s.maxConstraintViolation = 1e-7;
    s.meritFunctionRho = 0.0;  // the weight comes from the rule alone
    return s;
}

std::shared_ptr<Container> torqueLimit(double limit) {
    auto c = std::make_shared<Container>();
    c->addIntermediateConstraint(
        std::make_shared<ControlInputConstraint<2, 1>>(Eigen::Matrix<double, 1, 1>(-limit),
                                                       Eigen::Matrix<double, 1, 1>(limit)),
        false);
    return c;
}

//! |theta'| <= limit (the sparsity vector selects the velocity), also at the end.
std::shared_ptr<Container> velocityLimit(double limit) {
    auto term = std::make_shared<StateConstraint<2, 1>>(Eigen::Matrix<double, 1, 1>(-limit),
                                                        Eigen::Matrix<double, 1, 1>(limit),
                                                        Eigen::Vector2i(0, 1));
    auto c = std::make_shared<Container>();
    c->addIntermediateConstraint(term, false);
    c->addTerminalConstraint(term, false);
    return c;
}

double maxAbsControl(const NLOptConSolver<2, 1>& s) {
    double m = 0.0;
    for (const auto& u : s.getControls())
        m = std::max(m, std::abs(u(0)));
    return m;
}

double maxAbsVelocity(const NLOptConSolver<2, 1>& s) {
    double m = 0.0;
    for (std::size_t k = 1; k < s.getStates().size(); ++k)
        m = std::max(m, std::abs(s.getStates()[k](1)));
    return m;
}

double unconstrainedPeakTorque() {
    NLOptConSolver<2, 1> solver(ct_test::pendulumProblem(kK * kDt),
                                settingsFor(NLOptConSettings::GNMS, 1));
    solver.setInitialGuess(ct_test::pendulumGuess(kK, kDt, false));
    EXPECT_TRUE(solver.solve()) << solver.summary();
    return maxAbsControl(solver);
}
}  // namespace

TEST(ConstrainedSolver, BoxConstrainedSwingUpMeetsEveryBound) {
    const double peak = unconstrainedPeakTorque();
    ASSERT_GT(peak, 2.0);
    const double limit = 0.6 * peak;
    struct Variant {
        NLOptConSettings::NLOCP_ALGORITHM algorithm;
        int K_shot;
        bool gaps;
    };
    std::vector<double> costs;
    for (const Variant v :
         {Variant{NLOptConSettings::ILQR, 1, false}, Variant{NLOptConSettings::GNMS, 1, true},
          Variant{NLOptConSettings::GNMS, 5, true}}) {
        Problem problem = ct_test::pendulumProblem(kK * kDt);
        problem.setInputBoxConstraints(torqueLimit(limit));
        problem.setStateBoxConstraints(velocityLimit(6.0));
        NLOptConSolver<2, 1> solver(problem, settingsFor(v.algorithm, v.K_shot));
        using Ipm = RiccatiIPMSolver<2, 1>;
        EXPECT_NE(std::dynamic_pointer_cast<Ipm>(solver.getLQSolver()),
                  nullptr);  // constraints take the interior point
        solver.setInitialGuess(ct_test::pendulumGuess(kK, kDt, v.gaps));
        EXPECT_TRUE(solver.solve()) << toString(solver.getStatus()) << "\n" << solver.summary();
        EXPECT_LT(solver.getDefectNorm(), 1e-8);
        EXPECT_LT(solver.getConstraintViolation(), 1e-6);
        EXPECT_LE(maxAbsControl(solver), limit + 1e-6);
        EXPECT_GT(maxAbsControl(solver), limit - 1e-6);  // the limit binds
        EXPECT_LE(maxAbsVelocity(solver), 6.0 + 1e-6);
        // Still a swing-up: near upright at the end.
        EXPECT_NEAR(solver.getStates().back()(0), M_PI, 0.2);
        costs.push_back(solver.getCost());
    }
    // All variants reach the same constrained optimum.
    for (double c : costs)
        EXPECT_NEAR(c, costs.front(), 1e-5 * costs.front());
}

TEST(ConstrainedSolver, GeneralConstraintIsMet) {
    // -2.5 <= theta' + 0.3 u <= 2.5 along the path (a LinearConstraint), GNMS from gaps.
    Eigen::MatrixXd C(1, 2), D(1, 1);
    C << 0.0, 1.0;
    D << 0.3;
    auto general = std::make_shared<Container>();
    general->addIntermediateConstraint(
        std::make_shared<LinearConstraint<2, 1>>(C, D, Eigen::Matrix<double, 1, 1>(-2.5),
                                                 Eigen::Matrix<double, 1, 1>(2.5)),
        false);
    Problem problem = ct_test::pendulumProblem(kK * kDt);
    problem.setGeneralConstraints(general);
    NLOptConSolver<2, 1> solver(problem, settingsFor(NLOptConSettings::GNMS, 1));
    solver.setInitialGuess(ct_test::pendulumGuess(kK, kDt, true));
    EXPECT_TRUE(solver.solve()) << toString(solver.getStatus()) << "\n" << solver.summary();
    double worst = -1e9;
    for (int k = 0; k < kK; ++k) {
        const double g = solver.getStates()[k](1) + 0.3 * solver.getControls()[k](0);
        EXPECT_LE(std::abs(g), 2.5 + 1e-6) << k;
        worst = std::max(worst, std::abs(g));
    }
    EXPECT_GT(worst, 2.5 - 1e-6);  // it binds
    EXPECT_LT(solver.getDefectNorm(), 1e-8);
}

TEST(ConstrainedSolver, InactiveBoundsGiveTheUnconstrainedIterates) {
    for (auto algorithm : {NLOptConSettings::ILQR, NLOptConSettings::GNMS}) {
        NLOptConSolver<2, 1> free(ct_test::pendulumProblem(kK * kDt), settingsFor(algorithm, 1));
        Problem problem = ct_test::pendulumProblem(kK * kDt);
        problem.setInputBoxConstraints(torqueLimit(1e3));
        problem.setStateBoxConstraints(velocityLimit(1e3));
        NLOptConSolver<2, 1> bounded(problem, settingsFor(algorithm, 1));
        const bool gaps = algorithm == NLOptConSettings::GNMS;
        free.setInitialGuess(ct_test::pendulumGuess(kK, kDt, gaps));
        bounded.setInitialGuess(ct_test::pendulumGuess(kK, kDt, gaps));
        EXPECT_TRUE(free.solve());
        EXPECT_TRUE(bounded.solve());
        const auto& a = free.getIterationRecords();
        const auto& b = bounded.getIterationRecords();
        ASSERT_EQ(a.size(), b.size());
        for (std::size_t i = 0; i < a.size(); ++i)
            EXPECT_NEAR(a[i].cost, b[i].cost, 1e-7 * std::abs(a[i].cost))
                << i << "\n"
                << free.summary() << bounded.summary();
        EXPECT_EQ(bounded.getConstraintViolation(), 0.0);
    }
}

TEST(ConstrainedSolver, TwoThreadsEqualOne) {
    // One thread; two with the interior point's stage-wise pass behind the linearisation
    // (the pipeline); two without it.
    std::vector<double> costs;
    std::vector<ct::core::ControlVectorArray<1>> controls;
    for (int variant = 0; variant < 3; ++variant) {
        Problem problem = ct_test::pendulumProblem(kK * kDt);
        problem.setInputBoxConstraints(torqueLimit(3.0));
        NLOptConSettings s = settingsFor(NLOptConSettings::GNMS, 1);
        s.nThreads = variant == 0 ? 1 : 2;
        s.pipelineBackwardPass = variant == 1;
        NLOptConSolver<2, 1> solver(problem, s);
        solver.setInitialGuess(ct_test::pendulumGuess(kK, kDt, true));
        EXPECT_TRUE(solver.solve()) << solver.summary();
        costs.push_back(solver.getCost());
        controls.push_back(solver.getControls());
    }
    for (int variant = 1; variant < 3; ++variant) {
        EXPECT_NEAR(costs[variant], costs[0], 1e-10 * costs[0]) << variant;
        for (int k = 0; k < kK; ++k)
            EXPECT_NEAR(controls[variant][k](0), controls[0][k](0), 1e-9) << variant << " " << k;
    }
}

TEST(ConstrainedSolver, SettingsSelectTheLQSolver) {
    NLOptConSettings s = settingsFor(NLOptConSettings::GNMS, 1);
    NLOptConSolver<2, 1> plain(ct_test::pendulumProblem(kK * kDt), s);
    using Riccati = GNRiccatiSolver<2, 1>;
    EXPECT_NE(std::dynamic_pointer_cast<Riccati>(plain.getLQSolver()), nullptr);
    for (auto choice : {NLOptConSettings::HPIPM_SOLVER, NLOptConSettings::IPM_SOLVER}) {
        s.lqocp_solver = choice;
        s.lqoc_solver_settings.num_lqoc_iterations = 7;
        NLOptConSolver<2, 1> solver(ct_test::pendulumProblem(kK * kDt), s);
        const auto ipm = std::dynamic_pointer_cast<RiccatiIPMSolver<2, 1>>(solver.getLQSolver());
        ASSERT_NE(ipm, nullptr);
        EXPECT_EQ(ipm->getSettings().maxIterations, 7);
    }
    s.lqoc_solver_settings.num_lqoc_iterations = 0;
    EXPECT_THROW(s.validate(), ct::Error);
}

TEST(ConstrainedSolver, UnmeetableBoundIsReported) {
    // The pendulum hangs at rest; |u| <= 1 cannot hold it at theta' >= 1 from the first stage.
    Problem problem = ct_test::pendulumProblem(kK * kDt);
    problem.setInputBoxConstraints(torqueLimit(1.0));
    auto term = std::make_shared<StateConstraint<2, 1>>(
        Eigen::Matrix<double, 1, 1>(1.0), Eigen::Matrix<double, 1, 1>(2.0), Eigen::Vector2i(0, 1));
    auto box = std::make_shared<Container>();
    box->addIntermediateConstraint(term, false);
    problem.setStateBoxConstraints(box);
    NLOptConSolver<2, 1> solver(problem, settingsFor(NLOptConSettings::GNMS, 1));
    solver.setInitialGuess(ct_test::pendulumGuess(kK, kDt, false));
    EXPECT_FALSE(solver.solve());
    EXPECT_EQ(solver.getStatus(), SolverStatus::INFEASIBLE) << solver.getLastError();
    EXPECT_NE(solver.getLastError().find("RiccatiIPMSolver"), std::string::npos);
}

TEST(ConstrainedSolver, InfeasibleFirstSubproblemIsReported) {
    // From the gapped guess (angles interpolated to pi, no velocity) the dynamics linearised
    // near upright are unstable, and |u| <= 3 cannot keep |theta' + 0.3 u| <= 20 in the first
    // QP: the slacks take up the bounds and the dynamics stay unmet while the multipliers
    // diverge, which is infeasibility, not a numerical failure.
    Problem problem = ct_test::pendulumProblem(kK * kDt);
    problem.setInputBoxConstraints(torqueLimit(3.0));
    Eigen::MatrixXd C(1, 2), D(1, 1);
    C << 0.0, 1.0;
    D << 0.3;
    auto general = std::make_shared<Container>();
    general->addIntermediateConstraint(
        std::make_shared<LinearConstraint<2, 1>>(C, D, Eigen::Matrix<double, 1, 1>(-20.0),
                                                 Eigen::Matrix<double, 1, 1>(20.0)),
        false);
    problem.setGeneralConstraints(general);
    NLOptConSolver<2, 1> solver(problem, ct_test::tightSettings(NLOptConSettings::GNMS, 1, kDt));
    solver.setInitialGuess(ct_test::pendulumGuess(kK, kDt, true));
    EXPECT_FALSE(solver.solve());
    EXPECT_EQ(solver.getStatus(), SolverStatus::INFEASIBLE) << solver.getLastError();
    // From the rollout of zero torque (no gaps) the same bounds are met.
    NLOptConSolver<2, 1> fromRest(problem, settingsFor(NLOptConSettings::GNMS, 1));
    fromRest.setInitialGuess(ct_test::pendulumGuess(kK, kDt, false));
    EXPECT_TRUE(fromRest.solve()) << fromRest.summary();
    EXPECT_LE(maxAbsControl(fromRest), 3.0 + 1e-6);
}

namespace {
//! The pendulum of TestProblems.h in FullSpaceNewton's form, z = [x; u].
struct PendulumZ {
    template <typename T>
    void operator()(const Eigen::Matrix<T, 3, 1>& z, Eigen::Matrix<T, 2, 1>& dx) const {
        Eigen::Matrix<T, 2, 1> x;
        x << z(0), z(1);
        Eigen::Matrix<T, 1, 1> u;
        u << z(2);
        ct_test::PendulumDynamics<T>::f(x, u, dx);
    }
};
}  // namespace

// The torque-limited swing-up's optimum, certified by an independent method: FullSpaceNewton (its
// own RK4 and AD, Newton on the full-space KKT system) with the controls that GNMS left at the
// limit held there reaches the same cost to 1e-5, its reduced gradient at those controls has the
// sign of an active bound's multiplier, and its other controls stay within the limit: the KKT
// conditions of the constrained NLP.
TEST(ConstrainedSolver, TorqueLimitedOptimumMatchesFullSpaceKKT) {
    const double limit = 0.6 * unconstrainedPeakTorque();
    Problem problem = ct_test::pendulumProblem(kK * kDt);
    problem.setInputBoxConstraints(torqueLimit(limit));
    NLOptConSettings s = settingsFor(NLOptConSettings::GNMS, 1);
    s.lqoc_solver_settings.ipm.tolComplementarity = 1e-10;
    NLOptConSolver<2, 1> solver(problem, s);
    solver.setInitialGuess(ct_test::pendulumGuess(kK, kDt, true));
    ASSERT_TRUE(solver.solve()) << solver.summary();

    using Newton = ct_test::FullSpaceNewton<2, 1, PendulumZ>;
    Newton::Weights w;
    w.q << 0.5, 0.05;  // pendulumCost()
    w.qf << 200.0, 20.0;
    w.r << 0.02;
    w.xTarget << M_PI, 0.0;
    w.uTarget << 0.0;
    Newton newton(PendulumZ{}, kDt, kK, Eigen::Vector2d::Zero(), w);
    Eigen::VectorXd z(newton.numVariables());
    for (int k = 0; k <= kK; ++k)
        z.segment<2>(newton.xIndex(k)) = solver.getStates()[k];
    std::vector<int> atUpper, atLower;
    for (int k = 0; k < kK; ++k) {
        const double u = solver.getControls()[k](0);
        z(newton.uIndex(k)) = u;
        if (u > limit - 1e-5) {
            atUpper.push_back(k);
            newton.fixControl(k, 0, limit);
        } else if (u < -limit + 1e-5) {
            atLower.push_back(k);
            newton.fixControl(k, 0, -limit);
        }
    }
    ASSERT_FALSE(atUpper.empty() && atLower.empty());
    newton.solve(z, 1e-10);
    EXPECT_NEAR(newton.cost(z), solver.getCost(), 1e-5 * solver.getCost());
    const Eigen::VectorXd r = newton.reducedGradient(z);
    for (int k : atUpper)
        EXPECT_LE(r(k), 1e-6) << k;  // raising u would lower the cost: the upper bound holds it
    for (int k : atLower)
        EXPECT_GE(r(k), -1e-6) << k;
    for (int k = 0; k < kK; ++k)
        EXPECT_LE(std::abs(z(newton.uIndex(k))), limit + 1e-8) << k;
}
