// Lines in the style of the original Control Toolbox's example programs (its NLOC, NLOC_MPC and
// LQR tutorials) compile against ct unchanged and give the numbers the problem defines.
#include <gtest/gtest.h>

#include <ct/models/Quadrotor.h>
#include <unistd.h>

#include <ct/optcon/optcon.h>
#include <fstream>

#include "../optcon/nloc/TestProblems.h"  // NLOptConSolver<2, 1> compiled once

TEST(OriginalApi, TheTutorialLinesCompileAndSolve) {
    using namespace ct::core;
    using namespace ct::optcon;
    const size_t state_dim = ct::core::SecondOrderSystem::STATE_DIM;
    const size_t control_dim = ct::core::SecondOrderSystem::CONTROL_DIM;
    EXPECT_EQ(state_dim, 2u);
    EXPECT_EQ(control_dim, 1u);
    EXPECT_EQ(ct::models::Quadrotor::STATE_DIM, 12);

    const double w_n = 0.1, zeta = 5.0;
    std::shared_ptr<ct::core::SecondOrderSystem> oscillator(
        new ct::core::SecondOrderSystem(w_n, zeta));
    std::shared_ptr<ct::core::ControlledSystem<2, 1>> dynamics = oscillator;
    std::shared_ptr<ct::core::SystemLinearizer<2, 1>> linearizer(
        new ct::core::SystemLinearizer<2, 1>(dynamics));

    const Eigen::Matrix2d Q = Eigen::Matrix2d::Identity();
    const Eigen::Matrix<double, 1, 1> R = Eigen::Matrix<double, 1, 1>::Constant(0.1);
    std::shared_ptr<ct::optcon::TermQuadratic<2, 1>> intermediateCost(
        new ct::optcon::TermQuadratic<2, 1>(Q, R));
    std::shared_ptr<ct::optcon::CostFunctionQuadratic<2, 1>> costFunction(
        new ct::optcon::CostFunctionAnalytical<2, 1>());
    costFunction->addIntermediateTerm(intermediateCost);

    StateVector<2> x0;
    x0 << 1.0, 0.0;
    ct::core::Time timeHorizon = 3.0;
    ContinuousOptConProblem<2, 1> optConProblem(timeHorizon, x0, dynamics, costFunction,
                                                linearizer);

    NLOptConSettings ilqr_settings;
    ilqr_settings.dt = 0.01;
    ilqr_settings.integrator = ct::core::IntegrationType::EULERCT;
    ilqr_settings.discretization = NLOptConSettings::APPROXIMATION::FORWARD_EULER;
    ilqr_settings.max_iterations = 10;
    ilqr_settings.nlocp_algorithm = NLOptConSettings::NLOCP_ALGORITHM::GNMS;
    ilqr_settings.lqocp_solver = NLOptConSettings::LQOCP_SOLVER::GNRICCATI_SOLVER;
    ilqr_settings.lineSearchSettings.type = LineSearchSettings::TYPE::NONE;
    ilqr_settings.printSummary = false;

    size_t K = ilqr_settings.computeK(timeHorizon);
    EXPECT_EQ(K, 300u);
    FeedbackArray<state_dim, control_dim> u0_fb(K, FeedbackMatrix<state_dim, control_dim>::Zero());
    ControlVectorArray<control_dim> u0_ff(K, ControlVector<control_dim>::Zero());
    StateVectorArray<state_dim> x_ref_init(K + 1, x0);
    NLOptConSolver<state_dim, control_dim>::Policy_t initController(x_ref_init, u0_ff, u0_fb,
                                                                    ilqr_settings.dt);

    NLOptConSolver<state_dim, control_dim> iLQR(optConProblem, ilqr_settings);
    iLQR.setInitialGuess(initController);
    iLQR.solve();
    ct::core::StateFeedbackController<state_dim, control_dim> initialSolution = iLQR.getSolution();
    // A linear system and a quadratic cost: Gauss-Newton is exact, the defects close.
    EXPECT_LT(iLQR.getDefectNorm(), 1e-10);
    EXPECT_EQ(initialSolution.uff().size(), K);
    std::ostringstream printed;
    initialSolution.getReferenceStateTrajectory().print(printed);
    EXPECT_EQ(printed.str().substr(0, 7), "0: 1 0\n");

    // The original's other way to build the problem: no time horizon or initial state yet.
    ContinuousOptConProblem<2, 1> later(dynamics, costFunction, linearizer);
    try {
        NLOptConSolver<state_dim, control_dim> tooEarly(later, ilqr_settings);
        ADD_FAILURE() << "a problem without its time horizon was accepted";
    } catch (const ct::Error& e) {
        EXPECT_NE(std::string(e.what()).find("call setTimeHorizon"), std::string::npos) << e.what();
    }
    later.setInitialState(x0);
    later.setTimeHorizon(timeHorizon);
    NLOptConSolver<state_dim, control_dim> sameSolve(later, ilqr_settings);
    sameSolve.setInitialGuess(initController);
    sameSolve.solve();
    EXPECT_NEAR(sameSolve.getCost(), iLQR.getCost(), 1e-12 * iLQR.getCost());

    // The original's cost file: a default-constructed term reads its block; verbose adding.
    {
        char dir[] = "/tmp/ct-original-api-XXXXXX";
        const std::string file = std::string(::mkdtemp(dir)) + "/nlocCost.info";
        std::ofstream(file) << "intermediateCost\n{\n weights\n {\n  Q\n  {\n   (0,0) 1.0\n"
                               "   (1,1) 1.0\n  }\n  R\n  {\n   (0,0) 0.1\n  }\n }\n}\n";
        std::shared_ptr<ct::optcon::TermQuadratic<state_dim, control_dim>> fromFile(
            new ct::optcon::TermQuadratic<state_dim, control_dim>());
        fromFile->loadConfigFile(file, "intermediateCost", false);
        EXPECT_EQ(fromFile->Q(), Q);
        EXPECT_EQ(fromFile->R(), R);
        std::shared_ptr<ct::optcon::CostFunctionQuadratic<state_dim, control_dim>> fileCost(
            new ct::optcon::CostFunctionAnalytical<state_dim, control_dim>());
        fileCost->addIntermediateTerm(fromFile, false);
        EXPECT_EQ(fileCost->intermediateTerms().size(), 1u);
    }

    ct::optcon::mpc_settings mpc_settings;
    mpc_settings.stateForwardIntegration_ = true;
    mpc_settings.measureDelay_ = false;
    mpc_settings.useExternalTiming_ = true;
    mpc_settings.mpc_mode = ct::optcon::MPC_MODE::CONSTANT_RECEDING_HORIZON;
    mpc_settings.coldStart_ = false;
    NLOptConSettings ilqr_settings_mpc = ilqr_settings;
    ilqr_settings_mpc.max_iterations = 1;
    ct::optcon::MPC<ct::optcon::NLOptConSolver<state_dim, control_dim>> ilqr_mpc(
        optConProblem, ilqr_settings_mpc, mpc_settings);
    ilqr_mpc.setInitialGuess(initialSolution);
    ct::core::StateFeedbackController<state_dim, control_dim> newPolicy;
    ct::core::Time ts_newPolicy = 0.0;
    ct::core::StateVector<state_dim> x = x0;
    for (int i = 0; i < 5; ++i) {
        const ct::core::Time t = 0.01 * i;
        ilqr_mpc.prepareIteration(t);
        ASSERT_TRUE(ilqr_mpc.finishIteration(x, t, newPolicy, ts_newPolicy));
    }
    EXPECT_FALSE(ilqr_mpc.timeHorizonReached());
    EXPECT_EQ(ilqr_mpc.timings().numCycles(), 5);

    // The LQR of the original's LQR tutorial, on the oscillator linearised at rest.
    const Eigen::Matrix2d A = linearizer->getDerivativeState(x0, ControlVector<1>::Zero());
    const Eigen::Vector2d B = linearizer->getDerivativeControl(x0, ControlVector<1>::Zero());
    ct::optcon::LQR<state_dim, control_dim> lqr;
    ct::core::FeedbackMatrix<state_dim, control_dim> Kfb;
    lqr.compute(Q, R, A, B, Kfb);
    // The closed loop A - B K (u = -K x in the original's convention) is stable.
    EXPECT_LT((A - B * Kfb).eigenvalues().real().maxCoeff(), 0.0);
}
