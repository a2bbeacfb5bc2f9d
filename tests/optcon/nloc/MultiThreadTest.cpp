// Solver iterations on two threads give exactly the single-thread numbers (the per-stage work is
// independent); also run under ThreadSanitizer. ParallelFor rethrows a task's exception.
#include <gtest/gtest.h>

#include "TestProblems.h"

using namespace ct::optcon;

namespace {
struct Result {
    SolverStatus status;
    std::size_t iterations;
    double cost;
    ct::core::ControlVectorArray<1> u;
};

Result solveWithThreads(int threads, NLOptConSettings::NLOCP_ALGORITHM algorithm) {
    constexpr double dt = 0.05;
    constexpr int K = 40;
    const auto problem = ct_test::pendulumProblem(K * dt);
    auto settings = ct_test::tightSettings(algorithm, 4, dt);
    settings.nThreads = threads;
    settings.max_iterations = 30;
    NLOptConSolver<2, 1> solver(problem, settings);
    solver.setInitialGuess(ct_test::pendulumGuess(K, dt, true));
    solver.solve();
    return {solver.getStatus(), solver.getIterationRecords().size(), solver.getCost(),
            solver.getControls()};
}
}  // namespace

TEST(MultiThread, TwoThreadsGiveTheSingleThreadNumbers) {
    for (auto algorithm : {NLOptConSettings::GNMS, NLOptConSettings::ILQR}) {
        const auto one = solveWithThreads(1, algorithm);
        const auto two = solveWithThreads(2, algorithm);
        EXPECT_EQ(one.status, SolverStatus::CONVERGED);
        ASSERT_EQ(one.iterations, two.iterations);
        EXPECT_EQ(one.cost, two.cost);
        for (std::size_t k = 0; k < one.u.size(); ++k)
            EXPECT_EQ(one.u[k](0), two.u[k](0));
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
