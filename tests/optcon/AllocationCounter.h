#pragma once

// Counts heap allocations by replacing the global operator new (and the matching deletes): while
// g_counting is true, every operator new / new[] adds one to g_allocations.
//
// Include this header in exactly ONE translation unit per test binary: it defines the replacement
// global operators, which a program may define only once (a second including file in the same
// binary fails to link with duplicate definitions of operator new). Usage:
//   #include "AllocationCounter.h"  // (or "../AllocationCounter.h")
//   const long n = ct_test::countAllocations([&] { solver.runIteration(); });
//   EXPECT_EQ(n, 0);
// or set g_allocations = 0 and g_counting = true / false around the code by hand.

#include <atomic>
#include <cstdlib>
#include <new>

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

namespace ct_test {
//! The allocations while f() runs (counting stops also when f throws).
template <typename F>
long countAllocations(F&& f) {
    struct Stop {
        ~Stop() { g_counting = false; }
    } stop;
    g_allocations = 0;
    g_counting = true;
    f();
    g_counting = false;
    return g_allocations.load();
}
}  // namespace ct_test
