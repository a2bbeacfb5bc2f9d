// iLQR, GNMS and GNMS(10) reach the same optimum of a 12-state quadrotor point-to-point problem,
// and the solution flies to the target.
#include <gtest/gtest.h>

#include "TestProblems.h"

using namespace ct::optcon;

TEST(NLOptConSolverQuadrotor, AllVariantsReachTheSameOptimum) {
    constexpr double dt = 0.02;
    constexpr int K = 100;
    const auto problem = ct_test::quadrotorProblem(K * dt, "ct_test_quadrotor");
    std::vector<double> costs;
    std::vector<ct::core::ControlVectorArray<4>> controls;
    for (const auto& variant :
         {std::make_pair(NLOptConSettings::ILQR, 1), std::make_pair(NLOptConSettings::GNMS, 1),
          std::make_pair(NLOptConSettings::GNMS, 10)}) {
        auto settings = ct_test::tightSettings(variant.first, variant.second, dt);
        settings.nThreads = 2;
        NLOptConSolver<12, 4> solver(problem, settings);
        solver.setInitialGuess(ct_test::hoverGuess(K, dt));
        EXPECT_TRUE(solver.solve()) << toString(solver.getStatus()) << "\n" << solver.summary();
        std::cout << solver.summary();
        EXPECT_LT(solver.getDefectNorm(), 1e-10);
        const Eigen::Vector3d p = solver.getStates().back().head<3>();
        EXPECT_LT((p - Eigen::Vector3d(1.0, 0.5, 0.3)).norm(), 0.05);
        costs.push_back(solver.getCost());
        controls.push_back(solver.getControls());
    }
    for (std::size_t i = 1; i < costs.size(); ++i) {
        EXPECT_NEAR(costs[i], costs[0], 1e-8 * costs[0]) << "variant " << i;
        double du = 0.0;
        for (int k = 0; k < K; ++k)
            du = std::max(du, (controls[i][k] - controls[0][k]).cwiseAbs().maxCoeff());
        EXPECT_LT(du, 1e-5) << "variant " << i;
    }
}
