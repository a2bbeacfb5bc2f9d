// iLQR, GNMS and GNMS(10) reach the same optimum of a 12-state quadrotor point-to-point problem,
// the one an independent full-space Newton solve finds, and the solution flies to the target.
#include <gtest/gtest.h>

#include "FullSpaceNewton.h"
#include "QuadrotorProblem.h"
#include "TestProblems.h"

using namespace ct::optcon;

TEST(NLOptConSolverQuadrotor, AllVariantsReachTheSameOptimum) {
    constexpr double dt = 0.02;
    constexpr int K = 100;
    const auto problem = ct_test::quadrotorProblem(K * dt, "ct_test_quadrotor");
    // The reference: Newton's method on the full-space KKT system, from hover.
    const ct_test::QuadrotorWeights weights;
    using Newton = ct_test::FullSpaceNewton<12, 4, ct_test::Quadrotor>;
    Newton::Weights w;
    w.q = weights.q;
    w.qf = weights.qf;
    w.r = weights.r;
    w.xTarget = weights.xTarget;
    w.uTarget = weights.uTarget;
    const Newton newton(ct_test::Quadrotor{}, dt, K, Eigen::Matrix<double, 12, 1>::Zero(), w);
    Eigen::VectorXd wStar = Eigen::VectorXd::Zero(newton.numVariables());
    for (int k = 0; k < K; ++k)
        wStar.segment<4>(newton.uIndex(k)) = weights.uTarget;
    EXPECT_GT(newton.solve(wStar, 1e-10), 1);
    const double optimum = newton.cost(wStar);

    std::vector<double> costs;
    std::vector<ct::core::ControlVectorArray<ct_test::kDyn>> controls;
    for (const auto& variant :
         {std::make_pair(NLOptConSettings::ILQR, 1), std::make_pair(NLOptConSettings::GNMS, 1),
          std::make_pair(NLOptConSettings::GNMS, 10)}) {
        auto settings = ct_test::tightSettings(variant.first, variant.second, dt);
        settings.nThreads = 2;
        NLOptConSolver<ct_test::kDyn, ct_test::kDyn> solver(problem, settings);
        solver.setInitialGuess(ct_test::hoverGuess(K, dt));
        EXPECT_TRUE(solver.solve()) << toString(solver.getStatus()) << "\n" << solver.summary();
        std::cout << solver.summary();
        EXPECT_LT(solver.getDefectNorm(), 1e-10);
        const Eigen::Vector3d p = solver.getStates().back().head<3>();
        EXPECT_LT((p - Eigen::Vector3d(1.0, 0.5, 0.3)).norm(), 0.05);
        costs.push_back(solver.getCost());
        controls.push_back(solver.getControls());
        Eigen::VectorXd z(newton.numVariables());
        for (int k = 0; k <= K; ++k)
            z.segment<12>(newton.xIndex(k)) = solver.getStates()[k];
        for (int k = 0; k < K; ++k)
            z.segment<4>(newton.uIndex(k)) = solver.getControls()[k];
        EXPECT_LT(newton.defects(z).cwiseAbs().maxCoeff(), 1e-10);
        EXPECT_NEAR(solver.getCost(), newton.cost(z), 1e-10 * optimum);
        EXPECT_LT(newton.reducedGradientNorm(z), 1e-6) << "stalled short of the optimum";
        EXPECT_NEAR(solver.getCost(), optimum, 1e-6 * optimum);
        EXPECT_LT((z - wStar).cwiseAbs().maxCoeff(), 1e-5);
    }
    for (std::size_t i = 1; i < costs.size(); ++i) {
        EXPECT_NEAR(costs[i], costs[0], 1e-8 * costs[0]) << "variant " << i;
        double du = 0.0;
        for (int k = 0; k < K; ++k)
            du = std::max(du, (controls[i][k] - controls[0][k]).cwiseAbs().maxCoeff());
        EXPECT_LT(du, 1e-5) << "variant " << i;
    }
}
