#pragma once

// Eigen's run-time malloc check (EIGEN_RUNTIME_NO_MALLOC), reported to a counter rather than
// aborting, so that a test can count the heap allocations of dynamic-size Eigen objects (which go
// through malloc, not operator new) inside a call. Include it before anything that includes
// Eigen, in the test file only: it also turns Eigen's other assertions on there (they still
// abort). Count with Eigen::internal::set_is_malloc_allowed(false) ... (true) around the call.
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace ct_test {
inline std::atomic<int> g_eigenAllocations{0};
inline void eigenAssertFailed(const char* condition) {
    if (std::strstr(condition, "heap allocation is forbidden") != nullptr) {
        ++g_eigenAllocations;
        return;
    }
    std::fprintf(stderr, "Eigen assertion failed: %s\n", condition);
    std::abort();
}
}  // namespace ct_test

#define EIGEN_RUNTIME_NO_MALLOC
#define eigen_assert(x) ((x) ? (void)0 : ct_test::eigenAssertFailed(#x))
