// MPC<DmsSolver>: the pendulum swung up and held by receding-horizon DMS, and a fixed final time
// whose shrinking horizon keeps the shots and shortens them.
#include <gtest/gtest.h>

#include <ct/optcon/mpc/MPC.h>

#include "DmsTestProblems.h"

using namespace ct::optcon;
using namespace ct_test;

namespace {

//! The plant: the pendulum under the policy, RK4 with 10 steps per cycle.
void simulate(Eigen::Vector2d& x, double t, double dt, double tPolicy,
              ct::core::StateFeedbackController<2, 1>& policy) {
    Pendulum<> plant;
    const int steps = 10;
    const double h = dt / steps;
    for (int i = 0; i < steps; ++i) {
        Eigen::Matrix<double, 1, 1> u;
        policy.computeControl(x, t + i * h - tPolicy, u);
        auto f = [&](const Eigen::Vector2d& y) {
            Eigen::Vector2d d;
            plant.computeControlledDynamics(y, 0.0, u, d);
            return d;
        };
        const Eigen::Vector2d k1 = f(x), k2 = f(x + h / 2 * k1), k3 = f(x + h / 2 * k2),
                              k4 = f(x + h * k3);
        x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
}

}  // namespace

TEST(DmsMpcTest, RecedingHorizonSwingsUpAndHolds) {
    const double T = 2.0, dt = 0.05;
    const int N = 20;
    DmsSettings s = dmsSettings(N, T, 0.01);
    s.solverSettings_.ipoptSettings_.tol_ = 1e-8;
    s.solverSettings_.ipoptSettings_.max_iter_ = 100;
    mpc_settings m;
    m.mpc_mode = CONSTANT_RECEDING_HORIZON;
    MPC<DmsSolver<2, 1>> mpc(pendulumProblem(T), s, m);
    mpc.setInitialGuess(pendulumGuess(N, T / N, true));
    Eigen::Vector2d x = Eigen::Vector2d::Zero();
    ct::core::StateFeedbackController<2, 1> policy;
    double tPolicy = 0.0;
    for (int cycle = 0; cycle < 80; ++cycle) {  // 4 s
        const double t = cycle * dt;
        mpc.prepareIteration(t);
        ASSERT_TRUE(mpc.finishIteration(x, t, policy, tPolicy)) << mpc.lastFailure();
        EXPECT_EQ(mpc.getSolver().getNumStages(), N);
        simulate(x, t, dt, tPolicy, policy);
    }
    EXPECT_NEAR(x(0), M_PI, 0.05);
    EXPECT_NEAR(x(1), 0.0, 0.1);
    EXPECT_EQ(mpc.numFailures(), 0);
    EXPECT_EQ(mpc.numShiftedWarmStarts(), 0);  // DMS keeps no iterate to shift
    EXPECT_NEAR(mpc.currentTimeHorizon(), T, 1e-12);
}

TEST(DmsMpcTest, FixedFinalTimeShortensTheShots) {
    const double T = 3.0, dt = 0.1;
    const int N = 30;
    DmsSettings s = dmsSettings(N, T, 0.01);
    mpc_settings m;
    m.mpc_mode = FIXED_FINAL_TIME;
    MPC<DmsSolver<2, 1>> mpc(pendulumProblem(T), s, m);
    mpc.setInitialGuess(pendulumGuess(N, T / N, true));
    // The open-loop optimum from rest, for comparison.
    DmsSolver<2, 1> open(pendulumProblem(T), s);
    open.setInitialGuess(pendulumGuess(N, T / N, true));
    ASSERT_TRUE(open.solve());

    Eigen::Vector2d x = Eigen::Vector2d::Zero();
    ct::core::StateFeedbackController<2, 1> policy;
    double tPolicy = 0.0;
    for (int cycle = 0; cycle < 30; ++cycle) {
        const double t = cycle * dt;
        mpc.prepareIteration(t);
        ASSERT_FALSE(mpc.timeHorizonReached());
        ASSERT_TRUE(mpc.finishIteration(x, t, policy, tPolicy)) << mpc.lastFailure();
        EXPECT_NEAR(mpc.getSolver().getTimeHorizon(), T - t, 1e-9);
        EXPECT_NEAR(mpc.getSolver().getStageDt(), (T - t) / N, 1e-9);
        if (cycle == 0) {
            // The first cycle solves the open-loop problem itself.
            EXPECT_NEAR(mpc.getSolver().getCost(), open.getCost(), 1e-6);
        }
        simulate(x, t, dt, tPolicy, policy);
    }
    mpc.prepareIteration(T);
    EXPECT_TRUE(mpc.timeHorizonReached());
    // Close to where the open-loop plan ends (the plant is the model; the re-plans on finer
    // grids move the end a little).
    EXPECT_LT((x - open.getStates().back()).cwiseAbs().maxCoeff(), 0.05);
    EXPECT_EQ(mpc.numFailures(), 0);
}
