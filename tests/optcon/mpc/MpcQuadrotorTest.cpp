// Closed-loop NMPC of the 12-state quadrotor: real-time iteration (one GNMS iteration per 20 ms
// cycle) with warm starts flies it from rest to p = (1, 0.5, 0.3), recovers from a push, and
// holds there.
#include <gtest/gtest.h>

#include <ct/optcon/mpc/MPC.h>

#include "../nloc/QuadrotorProblem.h"
#include "../nloc/TestProblems.h"

using namespace ct::optcon;

TEST(MPC, FliesTheQuadrotorToItsTargetThroughAPush) {
    const double dt = 0.02, horizon = 1.0;
    auto problem = ct_test::quadrotorProblem(horizon, "ct_test_mpc_quadrotor");
    NLOptConSettings settings = ct_test::tightSettings(NLOptConSettings::GNMS, 1, dt);
    settings.max_iterations = 1;
    MPC<NLOptConSolver<ct_test::kDyn, ct_test::kDyn>> mpc(problem, settings);
    mpc.setInitialGuess(ct_test::hoverGuess(int(horizon / dt), dt));

    ct_test::QuadrotorSystem<double> plant;
    Eigen::VectorXd x = Eigen::VectorXd::Zero(12);
    const Eigen::Vector3d target(1.0, 0.5, 0.3);
    ct::core::StateFeedbackController<ct_test::kDyn, ct_test::kDyn> policy;
    double tPolicy = 0.0, errorBeforePush = 0.0;
    const int substeps = 10;
    for (int cycle = 0; cycle < 250; ++cycle) {
        const double t = cycle * dt;
        if (cycle == 150) {
            errorBeforePush = (x.head<3>() - target).norm();
            x(6) += 0.5;  // a push: 0.5 m/s sideways
        }
        mpc.prepareIteration(t);
        ASSERT_TRUE(mpc.finishIteration(x, t, policy, tPolicy)) << mpc.lastFailure();
        // The plant, on a finer RK4 step, under the policy with its feedback.
        const double h = dt / substeps;
        for (int i = 0; i < substeps; ++i) {
            Eigen::VectorXd u;
            policy.computeControl(x, t + i * h - tPolicy, u);
            auto f = [&](const Eigen::VectorXd& y) {
                Eigen::VectorXd d(12);
                plant.computeControlledDynamics(y, 0.0, u, d);
                return d;
            };
            const Eigen::VectorXd k1 = f(x), k2 = f(x + h / 2 * k1), k3 = f(x + h / 2 * k2),
                                  k4 = f(x + h * k3);
            x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
        }
    }
    EXPECT_LT(errorBeforePush, 0.05);
    EXPECT_LT((x.head<3>() - target).norm(), 0.05);
    EXPECT_LT(x.segment<3>(6).norm(), 0.05);
    EXPECT_EQ(mpc.numFailures(), 0);
    EXPECT_EQ(mpc.timings().numCycles(), 250);
    EXPECT_GT(mpc.timings().percentile(0.5), 0.0);
}
