// Solver iterations and MPC cycles allocate nothing: this binary replaces the global operator new
// to count allocations while iterations run (fixed sizes, so Eigen itself keeps everything on the
// stack).
#include <gtest/gtest.h>

#include <ct/optcon/mpc/MPC.h>

#include "../AllocationCounter.h"  // this binary's only copy of the replaced operator new
#include "TestProblems.h"

using namespace ct::optcon;

namespace {
long allocationsDuringIterations(NLOptConSettings settings) {
    constexpr double dt = 0.05;
    constexpr int K = 40;
    const auto problem = ct_test::pendulumProblem(K * dt);
    NLOptConSolver<2, 1> solver(problem, settings);
    solver.setInitialGuess(ct_test::pendulumGuess(K, dt, false));
    solver.runIteration();  // warm-up
    g_allocations = 0;
    g_counting = true;
    for (int i = 0; i < 5; ++i) {
        solver.prepareIteration();
        solver.finishIteration();
    }
    g_counting = false;
    EXPECT_GT(solver.getIterationRecords().size(), 5u);  // the iterations did run
    return g_allocations.load();
}
}  // namespace

TEST(NoAllocation, CountingAllocatorSeesAllocations) {
    g_allocations = 0;
    g_counting = true;
    auto* p = new std::vector<double>(100);
    g_counting = false;
    delete p;
    EXPECT_GE(g_allocations.load(), 2);  // the vector and its buffer
}

TEST(NoAllocation, GNMSIterationWithSensitivityIntegrator) {
    auto s = ct_test::tightSettings(NLOptConSettings::GNMS, 1, 0.05);
    EXPECT_EQ(allocationsDuringIterations(s), 0);
}

TEST(NoAllocation, ILQRIterationWithIntegratorAndForwardEuler) {
    auto s = ct_test::tightSettings(NLOptConSettings::ILQR, 1, 0.05);
    s.useSensitivityIntegrator = false;
    s.integrator = ct::core::RK4CT;
    s.K_sim = 2;
    s.discretization = NLOptConSettings::APPROXIMATION::FORWARD_EULER;
    EXPECT_EQ(allocationsDuringIterations(s), 0);
}

TEST(NoAllocation, MultipleShootingIterationsOnOneAndTwoThreads) {
    // GNMS(5): shots of five stages; and GNMS on two threads (the pipelined preparation).
    auto shots = ct_test::tightSettings(NLOptConSettings::GNMS, 5, 0.05);
    EXPECT_EQ(allocationsDuringIterations(shots), 0);
    for (const bool pipelined : {true, false}) {
        auto threads = ct_test::tightSettings(NLOptConSettings::GNMS, 1, 0.05);
        threads.nThreads = 2;
        threads.pipelineBackwardPass = pipelined;
        EXPECT_EQ(allocationsDuringIterations(threads), 0) << "pipelined " << pipelined;
    }
}

namespace {
// MPC cycles (warm start shifted in place, one GNMS iteration, the policy handed out) after the
// first few, with `threads` solver threads.
long allocationsDuringMpcCycles(int threads, bool delayCompensation = false) {
    constexpr double dt = 0.05;
    constexpr int K = 40;
    auto s = ct_test::tightSettings(NLOptConSettings::GNMS, 1, dt);
    s.max_iterations = 1;
    s.nThreads = threads;
    mpc_settings m;
    m.useExternalTiming_ = true;
    if (delayCompensation) {
        // 10 ms of delay, integrated forward in 10 RK4 steps under the running policy.
        m.stateForwardIntegration_ = true;
        m.fixedDelayUs_ = 10000;
        m.stateForwardIntegration_dt_ = 0.001;
    }
    MPC<NLOptConSolver<2, 1>> mpc(ct_test::pendulumProblem(K * dt), s, m);
    mpc.setInitialGuess(ct_test::pendulumGuess(K, dt, false));
    ct::core::StateFeedbackController<2, 1> policy;
    double tPolicy = 0.0;
    Eigen::Vector2d x = Eigen::Vector2d::Zero();
    auto cycle = [&](int c) {
        mpc.prepareIteration(c * dt);
        EXPECT_TRUE(mpc.finishIteration(x, c * dt, policy, tPolicy));
        Eigen::Matrix<double, 1, 1> u;
        policy.computeControl(x, c * dt - tPolicy, u);
        x += dt * Eigen::Vector2d(x(1), u(0) - 9.81 * std::sin(x(0)));  // roughly the pendulum
    };
    for (int c = 0; c < 3; ++c)
        cycle(c);  // warm-up: the policies get their storage
    g_allocations = 0;
    g_counting = true;
    for (int c = 3; c < 23; ++c)
        cycle(c);
    g_counting = false;
    EXPECT_EQ(mpc.numShiftedWarmStarts(), 22);
    return g_allocations.load();
}
}  // namespace

TEST(NoAllocation, MpcCycleOnOneAndTwoThreads) {
    EXPECT_EQ(allocationsDuringMpcCycles(1), 0);
    EXPECT_EQ(allocationsDuringMpcCycles(2), 0);  // the pipelined preparation
}

TEST(NoAllocation, MpcCycleWithDelayCompensation) {
    EXPECT_EQ(allocationsDuringMpcCycles(1, true), 0);
}
