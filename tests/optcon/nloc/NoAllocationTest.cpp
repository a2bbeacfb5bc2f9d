// Solver iterations allocate nothing: this binary replaces the global operator new to count
// allocations while iterations run (fixed sizes, so Eigen itself keeps everything on the stack).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "TestProblems.h"

// GCC pairs the replaced operator new with its own delete when inlining and then flags our free()
// of memory that our operator new took from malloc: a false positive for this replacement.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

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
