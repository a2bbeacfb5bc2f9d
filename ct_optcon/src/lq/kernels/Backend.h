// The small-matrix kernels' backends, one per instruction set and one per file; the public
// dispatch (SmallMatrixKernels.cpp) is the one place that picks among them. Every backend file
// carries its instruction set in per-function target attributes, not in file-wide flags, so that
// no inline function of a shared header is compiled for an instruction set some CPU lacks.
#pragma once

// The SIMD backends are built where GCC or clang target x86-64; elsewhere only the portable one.
#if defined(__x86_64__) && defined(__GNUC__)
#define CT_SMALLKERNELS_X86 1
#else
#define CT_SMALLKERNELS_X86 0
#endif

namespace ct {
namespace optcon {
namespace smallkernels {
namespace detail {

//! The operations of one backend; the contracts are those of smallkernels::Kernels.
struct Backend {
    void (*multiplyAdd)(int rows, int cols, int depth, const double* X, long ldx, const double* Y,
                        long ldy, const double* Z, long ldz, double* C, long ldc,
                        bool lowerTriangleOnly);
    void (*transpose)(int rows, int cols, const double* src, long lds, double* dst, long ldd);
    void (*mirrorLowerTriangle)(int n, double* S, long ld);
    bool (*invertPositiveDefinite)(int m, const double* H, long ldh, double scale, double* Inv,
                                   long ldi, double* work);
};

//! Plain C++ for the build's target (SSE2 on a portable x86-64 build); every CPU runs it.
const Backend& portableBackend();
#if CT_SMALLKERNELS_X86
//! The AVX2 + FMA and AVX-512 backends. Callers check the CPU before using one.
const Backend& avx2Backend();
const Backend& avx512Backend();
#endif

}  // namespace detail
}  // namespace smallkernels
}  // namespace optcon
}  // namespace ct
