// Solver iterations allocate nothing: this binary replaces the global operator new to count
// allocations while iterations run (fixed sizes, so Eigen itself keeps everything on the stack).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "TestProblems.h"

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace

void* operator new(std::size_t size) {
    if (g_counting.load())
        ++g_allocations;
    if (void* p = std::malloc(size ? size : 1))
        return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
    return operator new(size);
}
void operator delete(void* p) noexcept {
    std::free(p);
}
void operator delete[](void* p) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
    std::free(p);
}

using namespace ct::optcon;

namespace {
long allocationsDuringIterations(NLOptConSettings settings) {
    constexpr double dt = 0.05;
    constexpr int K = 40;
    ContinuousOptConProblem<2, 1> problem(
        K * dt, Eigen::Vector2d::Zero(), std::make_shared<ct_test::Pendulum<>>(),
        ct_test::pendulumCost<2, 1>(), std::make_shared<ct_test::PendulumLinear<>>());
    NLOptConSolver<2, 1> solver(problem, settings);
    ct::core::StateVectorArray<2> x(K + 1, Eigen::Vector2d::Zero());
    ct::core::ControlVectorArray<1> u(K, Eigen::Matrix<double, 1, 1>::Zero());
    ct::core::FeedbackArray<2, 1> L(K, Eigen::Matrix<double, 1, 2>::Zero());
    solver.setInitialGuess(ct::core::StateFeedbackController<2, 1>(x, u, L, dt));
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
