#pragma once

// The JIT settings of the ct_core tests: a cache folder of their own under the test's temporary
// directory, so that tests never touch the user's cache.

#include <ct/core/derivatives/codegen/JitCompiler.h>
#include <gtest/gtest.h>

namespace ct_test {
inline ct::core::codegen::JitSettings jitTestSettings() {
    ct::core::codegen::JitSettings s;
    s.cacheDir = ::testing::TempDir() + "ct-jit-cache-test";
    return s;
}
}  // namespace ct_test
