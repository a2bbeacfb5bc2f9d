// The AVX2 + FMA backend, for the CPUs most laptops and robot computers carry: the register
// blocking of the AVX-512 backend on 16 registers of four doubles, masked loads and stores only on
// a panel's last vector when its rows are not a multiple of four, 4 x 4 transposes in registers.
#include "Backend.h"

#if CT_SMALLKERNELS_X86
#include <immintrin.h>

#include <utility>

#include "SweepInverse.h"
#include "Tiling.h"

#define CT_AVX2 __attribute__((target("avx2,fma")))

namespace ct {
namespace optcon {
namespace smallkernels {
namespace detail {
namespace {

// Lanes 0..count-1 set: the mask of a vector holding the last `count` (1..4) rows of a column.
CT_AVX2 inline __m256i laneMask(int count) {
    const __m256i lanes = _mm256_set_epi64x(3, 2, 1, 0);
    return _mm256_cmpgt_epi64(_mm256_set1_epi64x(count), lanes);
}

// C(0:4NV, 0:NC) = Z + X(0:4NV, :) Y(:, 0:NC) (Z = 0 if null; it may be C itself): NV x NC
// accumulators in registers for the whole depth, per depth step NV loads of X's column and NC
// broadcasts of Y's row. With MASKED the last vector of each column holds `tail` < 4 rows and is
// loaded and stored through a mask (nothing beyond the matrix is touched); without it every
// vector is full and plain loads and stores are used (masked stores are slow on some CPUs).
template <int NV, int NC, bool MASKED>
CT_AVX2 void microKernel(int depth, const double* X, long ldx, const double* Y, long ldy,
                         const double* Z, long ldz, double* C, long ldc, int tail) {
    const __m256i last = laneMask(tail);
    __m256d acc[NV][NC];
#pragma GCC unroll 16
    for (int j = 0; j < NC; ++j) {
#pragma GCC unroll 16
        for (int v = 0; v < NV; ++v) {
            if (!Z)
                acc[v][j] = _mm256_setzero_pd();
            else if (MASKED && v + 1 == NV)
                acc[v][j] = _mm256_maskload_pd(Z + j * ldz + 4 * v, last);
            else
                acc[v][j] = _mm256_loadu_pd(Z + j * ldz + 4 * v);
        }
    }
    for (int p = 0; p < depth; ++p) {
        const double* x = X + p * ldx;
        __m256d xv[NV];
#pragma GCC unroll 16
        for (int v = 0; v < NV; ++v)
            xv[v] = MASKED && v + 1 == NV ? _mm256_maskload_pd(x + 4 * v, last)
                                          : _mm256_loadu_pd(x + 4 * v);
            // Keep the column in registers rather than folding its loads into the FMAs (see the
            // AVX-512 backend: folded, every vector is loaded NC times).
#pragma GCC unroll 16
        for (int v = 0; v < NV; ++v)
            __asm__("" : "+x"(xv[v]));
#pragma GCC unroll 16
        for (int j = 0; j < NC; ++j) {
            const __m256d y = _mm256_broadcast_sd(Y + p + j * ldy);
#pragma GCC unroll 16
            for (int v = 0; v < NV; ++v)
                acc[v][j] = _mm256_fmadd_pd(xv[v], y, acc[v][j]);
        }
    }
#pragma GCC unroll 16
    for (int j = 0; j < NC; ++j) {
#pragma GCC unroll 16
        for (int v = 0; v < NV; ++v) {
            if (MASKED && v + 1 == NV)
                _mm256_maskstore_pd(C + j * ldc + 4 * v, last, acc[v][j]);
            else
                _mm256_storeu_pd(C + j * ldc + 4 * v, acc[v][j]);
        }
    }
}

// The tail is passed as a count, not as a mask: a vector argument through a function pointer would
// cross from code without AVX (this file's drivers) to code with it under two calling conventions.
using Kernel = void (*)(int, const double*, long, const double*, long, const double*, long, double*,
                        long, int);

// Register blocking within the 16 registers: NV x NC accumulators, NV column vectors and one
// broadcast. Panels of 3 vectors (12 rows) take blocks of 4 columns (16 registers), of 2 vectors 6
// columns (15), of 1 vector 8 columns (10), so that short panels keep enough independent FMAs.
constexpr int kMaxVectors = 3;
constexpr int kMaxColumns = 8;
constexpr int kColumnsFor[kMaxVectors + 1] = {0, 8, 6, 4};

template <int NV, bool MASKED>
struct KernelRow {
    Kernel kernels[kMaxColumns];
};

template <int NV, bool MASKED, int... NC>
constexpr KernelRow<NV, MASKED> kernelRow(std::integer_sequence<int, NC...>) {
    return {{&microKernel<NV, (NC % kColumnsFor[NV]) + 1, MASKED>...}};
}

// at(nv, nc): the kernel of nv vectors by nc <= kColumnsFor[nv] columns (the entries past that
// repeat valid kernels and are never picked).
template <bool MASKED>
struct KernelTable {
    KernelRow<1, MASKED> one = kernelRow<1, MASKED>(std::make_integer_sequence<int, kMaxColumns>());
    KernelRow<2, MASKED> two = kernelRow<2, MASKED>(std::make_integer_sequence<int, kMaxColumns>());
    KernelRow<3, MASKED> three =
        kernelRow<3, MASKED>(std::make_integer_sequence<int, kMaxColumns>());
    constexpr Kernel at(int nv, int nc) const {
        return nv == 1   ? one.kernels[nc - 1]
               : nv == 2 ? two.kernels[nc - 1]
                         : three.kernels[nc - 1];
    }
};

constexpr KernelTable<false> kFull{};
constexpr KernelTable<true> kMasked{};

void multiplyAddAvx2(int rows, int cols, int depth, const double* X, long ldx, const double* Y,
                     long ldy, const double* Z, long ldz, double* C, long ldc,
                     bool lowerTriangleOnly) {
    if (rows == 0 || cols == 0)
        return;
    // Row panels of 12 while more than 12 rows remain, then the rest (1 to 3 vectors). A column
    // block is as wide as its first panel's register budget allows; every later panel is one of 12
    // rows or fewer, whose budget is at least as wide. The lower-triangle mode starts a block's
    // panels at the 4-row boundary at or above its diagonal.
    int j0 = 0;
    while (j0 < cols) {
        int r0 = lowerTriangleOnly ? (j0 / 4) * 4 : 0;
        const int firstPanel = rows - r0 > 4 * kMaxVectors ? 4 * kMaxVectors : rows - r0;
        const int budget = kColumnsFor[firstPanel > 0 ? (firstPanel + 3) / 4 : kMaxVectors];
        const int nc = budget < cols - j0 ? budget : cols - j0;
        while (r0 < rows) {
            const int panel = rows - r0 > 4 * kMaxVectors ? 4 * kMaxVectors : rows - r0;
            const int nv = (panel + 3) / 4;
            const int tail = panel - 4 * (nv - 1);
            const double* z = Z ? Z + r0 + j0 * ldz : nullptr;
            const Kernel kernel = tail == 4 ? kFull.at(nv, nc) : kMasked.at(nv, nc);
            kernel(depth, X + r0, ldx, Y + j0 * ldy, ldy, z, ldz, C + r0 + j0 * ldc, ldc, tail);
            r0 += panel;
        }
        j0 += nc;
    }
}

// Dst(0:bc, 0:br) = Src(0:br, 0:bc)' for one block of at most 4 x 4: masked column loads, the
// transpose in registers (pairs within 128-bit lanes, then the lanes), masked stores. With
// diagonal (a block on the diagonal transposed onto itself) only the entries above its diagonal
// are stored: that mirrors the lower triangle into the upper one.
CT_AVX2 void transposeBlock(int br, int bc, const double* src, long lds, double* dst, long ldd,
                            bool diagonal) {
    const __m256i rowMask = laneMask(br);
    __m256d r[4];
    for (int j = 0; j < 4; ++j)
        r[j] = j >= bc   ? _mm256_setzero_pd()
               : br == 4 ? _mm256_loadu_pd(src + j * lds)
                         : _mm256_maskload_pd(src + j * lds, rowMask);
    const __m256d t0 = _mm256_unpacklo_pd(r[0], r[1]);  // r0[0] r1[0] r0[2] r1[2]
    const __m256d t1 = _mm256_unpackhi_pd(r[0], r[1]);  // r0[1] r1[1] r0[3] r1[3]
    const __m256d t2 = _mm256_unpacklo_pd(r[2], r[3]);
    const __m256d t3 = _mm256_unpackhi_pd(r[2], r[3]);
    const __m256d out[4] = {
        _mm256_permute2f128_pd(t0, t2, 0x20), _mm256_permute2f128_pd(t1, t3, 0x20),
        _mm256_permute2f128_pd(t0, t2, 0x31), _mm256_permute2f128_pd(t1, t3, 0x31)};
    for (int e = 0; e < br; ++e) {
        const int count = diagonal ? (e < bc ? e : bc) : bc;
        if (count == 4)
            _mm256_storeu_pd(dst + e * ldd, out[e]);
        else if (count > 0)
            _mm256_maskstore_pd(dst + e * ldd, laneMask(count), out[e]);
    }
}

CT_AVX2 bool invertAvx2(int m, const double* H, long ldh, double scale, double* Inv, long ldi,
                        double* work) {
    return sweepInverse(m, H, ldh, scale, Inv, ldi, work);
}

}  // namespace

const Backend& avx2Backend() {
    static const Backend backend{&multiplyAddAvx2, &transposeByBlocks<4, &transposeBlock>,
                                 &mirrorByBlocks<4, &transposeBlock>, &invertAvx2};
    return backend;
}

}  // namespace detail
}  // namespace smallkernels
}  // namespace optcon
}  // namespace ct

#endif
