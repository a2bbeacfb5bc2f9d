// On a linear-quadratic problem every Gauss-Newton shooting variant is exact: one iteration
// reaches the optimum, here computed by a dense KKT solve and by FHDTLQR.
#include <gtest/gtest.h>

#include <ct/core/systems/LTISystem.h>

#include "../lq/DenseKKT.h"
#include "TestProblems.h"

using namespace ct::optcon;

namespace {
constexpr double kDt = 0.05;
constexpr int kK = 40;

struct OscillatorLQ {
    Eigen::Matrix2d A, Q, Qf;
    Eigen::Vector2d B, x0;
    Eigen::Matrix<double, 1, 1> R;
    OscillatorLQ() {
        A << 0, 1, -4, -0.2;  // lightly damped, 2 rad/s
        B << 0, 1;
        Q = Eigen::Vector2d(1.0, 0.1).asDiagonal();
        Qf = Eigen::Vector2d(10.0, 1.0).asDiagonal();
        R << 0.05;
        x0 << 1.0, 0.0;
    }
    ContinuousOptConProblem<2, 1> problem() const {
        auto system = std::make_shared<ct::core::LTISystem<2, 1>>(A, B);
        auto cost = std::make_shared<CostFunctionAnalytical<2, 1>>();
        cost->addIntermediateTerm(std::make_shared<TermQuadratic<2, 1>>(Q, R));
        cost->addFinalTerm(
            std::make_shared<TermQuadratic<2, 1>>(Qf, Eigen::Matrix<double, 1, 1>::Zero()));
        return ContinuousOptConProblem<2, 1>(kK * kDt, x0, system, cost, system);
    }
    // The discretised problem (explicit Euler: A_d = I + dt A) in absolute coordinates; the
    // cost has no factor 1/2, so its Hessians are 2 dt Q, 2 dt R and 2 Q_f.
    Eigen::VectorXd denseOptimum() const {
        LQOCProblem<2, 1> lq(kK);
        const Eigen::Matrix2d Ad = Eigen::Matrix2d::Identity() + kDt * A;
        lq.setFromTimeInvariantLinearQuadraticProblem(
            Ad, kDt * B, Eigen::Vector2d::Zero(), 2 * kDt * Q, Eigen::Matrix<double, 1, 2>::Zero(),
            2 * kDt * R, Eigen::Vector2d::Zero(), Eigen::Matrix<double, 1, 1>::Zero(), 2 * Qf,
            Eigen::Vector2d::Zero());
        lq.dx0_ = x0;
        return ct_test::denseKKT(lq);
    }
};

NLOptConSettings lqSettings(NLOptConSettings::NLOCP_ALGORITHM algorithm, int K_shot) {
    NLOptConSettings s;
    s.nlocp_algorithm = algorithm;
    s.K_shot = K_shot;
    s.dt = kDt;
    s.integrator = ct::core::EULER;
    s.useSensitivityIntegrator = true;
    s.epsilon = 0.0;
    s.fixedHessianCorrection = true;
    s.meritFunctionRho = 10.0;
    s.printSummary = false;
    return s;
}
}  // namespace

TEST(NLOptConSolverLQ, EveryVariantIsExactInOneIteration) {
    const OscillatorLQ lq;
    const Eigen::VectorXd z = lq.denseOptimum();
    for (const auto& variant :
         {std::make_pair(NLOptConSettings::ILQR, 1), std::make_pair(NLOptConSettings::GNMS, 1),
          std::make_pair(NLOptConSettings::GNMS, 8)}) {
        NLOptConSolver<2, 1> solver(lq.problem(), lqSettings(variant.first, variant.second));
        // A guess with wrong states (gaps for GNMS) and non-zero controls.
        ct::core::StateVectorArray<2> x(kK + 1, Eigen::Vector2d(0.3, -0.2));
        ct::core::ControlVectorArray<1> u(kK, Eigen::Matrix<double, 1, 1>::Constant(0.7));
        ct::core::FeedbackArray<2, 1> K(kK, Eigen::Matrix<double, 1, 2>::Zero());
        solver.setInitialGuess(ct::core::StateFeedbackController<2, 1>(x, u, K, kDt));
        solver.runIteration();
        double dx = 0.0, du = 0.0;
        for (int k = 0; k <= kK; ++k)
            dx = std::max(dx, (solver.getStates()[k] - z.segment(2 * k, 2)).cwiseAbs().maxCoeff());
        for (int k = 0; k < kK; ++k)
            du = std::max(du, std::abs(solver.getControls()[k](0) - z(2 * (kK + 1) + k)));
        EXPECT_LT(dx, 1e-9) << toString(variant.first) << "(" << variant.second << ")";
        EXPECT_LT(du, 1e-9) << toString(variant.first) << "(" << variant.second << ")";
        EXPECT_EQ(solver.getIterationRecords().back().alpha, 1.0);
        EXPECT_LT(solver.getDefectNorm(), 1e-12);
        // A second iteration finds nothing to improve and reports convergence.
        solver.runIteration();
        EXPECT_EQ(solver.getStatus(), SolverStatus::CONVERGED) << toString(solver.getStatus());

        // Its feedback equals the finite-horizon LQR gains along the solution.
        ct::core::StateMatrixArray<2> Ad(kK, Eigen::Matrix2d::Identity() + kDt * lq.A);
        ct::core::StateControlMatrixArray<2, 1> Bd(kK, kDt * lq.B);
        ct::core::FeedbackArray<2, 1> gains;
        FHDTLQR<2, 1> fhdtlqr(lq.problem().getCostFunction());
        fhdtlqr.designController(solver.getStates(), solver.getControls(), Ad, Bd, kDt, gains);
        const auto& policy = solver.getSolution();
        for (int k = 0; k < kK; ++k)
            EXPECT_LT((policy.K()[k] - gains[k]).cwiseAbs().maxCoeff(), 1e-9);
    }
}
