// The AVX-512 backend: register-blocked products of column-major operands (eight rows a vector,
// masked loads and stores at the edges), 8 x 8 transposes in registers, the sweep inverse.
#include "Backend.h"

#if CT_SMALLKERNELS_X86
#include <immintrin.h>

#include <array>
#include <cstddef>
#include <utility>

#include "SweepInverse.h"
#include "Tiling.h"

namespace ct {
namespace optcon {
namespace smallkernels {
namespace detail {
namespace {

// C(0:8NV, 0:NC) = Z + X(0:8NV, :) Y(:, 0:NC) (Z = 0 if null; it may be C itself): NV x NC
// accumulators stay in registers for the whole
// depth; per depth step NV vector loads of X's column and NC broadcasts of Y's row. The last
// vector of each column is masked (rows not a multiple of 8): no load or store beyond the matrix.
template <int NV, int NC>
__attribute__((target("avx512f,fma"))) void microKernel(int depth, const double* X, long ldx,
                                                        const double* Y, long ldy, const double* Z,
                                                        long ldz, double* C, long ldc,
                                                        __mmask8 last) {
    __m512d acc[NV][NC];
#pragma GCC unroll 16
    for (int j = 0; j < NC; ++j) {
#pragma GCC unroll 16
        for (int v = 0; v < NV; ++v) {
            if (!Z)
                acc[v][j] = _mm512_setzero_pd();
            else if (v + 1 < NV)
                acc[v][j] = _mm512_loadu_pd(Z + j * ldz + 8 * v);
            else
                acc[v][j] = _mm512_maskz_loadu_pd(last, Z + j * ldz + 8 * v);
        }
    }
    for (int p = 0; p < depth; ++p) {
        const double* x = X + p * ldx;
        __m512d xv[NV];
#pragma GCC unroll 16
        for (int v = 0; v + 1 < NV; ++v)
            xv[v] = _mm512_loadu_pd(x + 8 * v);
        xv[NV - 1] = _mm512_maskz_loadu_pd(last, x + 8 * (NV - 1));
        // Keep the column in registers: with -march=native GCC folds the loads into the NC FMAs
        // that use them, which loads each vector NC times and halves the rate (load-bound, with
        // half the columns crossing cache lines at n = 36).
#pragma GCC unroll 16
        for (int v = 0; v < NV; ++v)
            __asm__("" : "+v"(xv[v]));
#pragma GCC unroll 16
        for (int j = 0; j < NC; ++j) {
            const __m512d y = _mm512_set1_pd(Y[p + j * ldy]);
#pragma GCC unroll 16
            for (int v = 0; v < NV; ++v)
                acc[v][j] = _mm512_fmadd_pd(xv[v], y, acc[v][j]);
        }
    }
#pragma GCC unroll 16
    for (int j = 0; j < NC; ++j) {
#pragma GCC unroll 16
        for (int v = 0; v + 1 < NV; ++v)
            _mm512_storeu_pd(C + j * ldc + 8 * v, acc[v][j]);
        _mm512_mask_storeu_pd(C + j * ldc + 8 * (NV - 1), last, acc[NV - 1][j]);
    }
}

// Dst(0:bc, 0:br) = Src(0:br, 0:bc)' for one block of at most 8 x 8: eight masked column loads,
// the 8 x 8 transpose in registers (pairs, then 128- and 256-bit lanes), masked stores.
// With diagonal (a block on the diagonal transposed onto itself), only the entries above its
// diagonal are stored: that mirrors the lower triangle into the upper one.
__attribute__((target("avx512f"))) void transposeBlock(int br, int bc, const double* src, long lds,
                                                       double* dst, long ldd, bool diagonal) {
    const __mmask8 rowMask = static_cast<__mmask8>((1u << br) - 1u);
    const __mmask8 colMask = static_cast<__mmask8>((1u << bc) - 1u);
    __m512d r[8];
    for (int j = 0; j < 8; ++j)
        r[j] = j < bc ? _mm512_maskz_loadu_pd(rowMask, src + j * lds) : _mm512_setzero_pd();
    // Two-source permutes throughout (GCC 12 warns falsely inside its unpack intrinsics).
    const __m512i evens = _mm512_set_epi64(14, 6, 12, 4, 10, 2, 8, 0);
    const __m512i odds = _mm512_set_epi64(15, 7, 13, 5, 11, 3, 9, 1);
    __m512d t[8];
    for (int j = 0; j < 8; j += 2) {
        t[j] = _mm512_permutex2var_pd(r[j], evens, r[j + 1]);
        t[j + 1] = _mm512_permutex2var_pd(r[j], odds, r[j + 1]);
    }
    const __m512i pairLo = _mm512_set_epi64(13, 12, 5, 4, 9, 8, 1, 0);
    const __m512i pairHi = _mm512_set_epi64(15, 14, 7, 6, 11, 10, 3, 2);
    const __m512i halfLo = _mm512_set_epi64(11, 10, 9, 8, 3, 2, 1, 0);
    const __m512i halfHi = _mm512_set_epi64(15, 14, 13, 12, 7, 6, 5, 4);
    // u[0..3]: rows 0-3 of elements {0,4}, {2,6}, {1,5}, {3,7}; u[4..7] the same for rows 4-7.
    __m512d u[8];
    for (int h = 0; h < 8; h += 4) {
        u[h] = _mm512_permutex2var_pd(t[h], pairLo, t[h + 2]);
        u[h + 1] = _mm512_permutex2var_pd(t[h], pairHi, t[h + 2]);
        u[h + 2] = _mm512_permutex2var_pd(t[h + 1], pairLo, t[h + 3]);
        u[h + 3] = _mm512_permutex2var_pd(t[h + 1], pairHi, t[h + 3]);
    }
    static constexpr int kElement[4][2] = {{0, 4}, {2, 6}, {1, 5}, {3, 7}};
    for (int q = 0; q < 4; ++q) {
        const __m512d lo = _mm512_permutex2var_pd(u[q], halfLo, u[q + 4]);
        const __m512d hi = _mm512_permutex2var_pd(u[q], halfHi, u[q + 4]);
        const int e0 = kElement[q][0], e1 = kElement[q][1];
        if (e0 < br)
            _mm512_mask_storeu_pd(dst + e0 * ldd, diagonal ? colMask & ((1u << e0) - 1u) : colMask,
                                  lo);
        if (e1 < br)
            _mm512_mask_storeu_pd(dst + e1 * ldd, diagonal ? colMask & ((1u << e1) - 1u) : colMask,
                                  hi);
    }
}

__attribute__((target("avx512f,fma"))) bool invertAvx512(int m, const double* H, long ldh,
                                                         double scale, double* Inv, long ldi,
                                                         double* work) {
    return sweepInverse(m, H, ldh, scale, Inv, ldi, work);
}

using Kernel = void (*)(int, const double*, long, const double*, long, const double*, long, double*,
                        long, __mmask8);

// Register blocking: NV vectors (8 rows each) by NC columns of accumulators, plus NV column
// vectors and one broadcast, within the 32 vector registers. Panels of up to 5 vectors (40 rows)
// take blocks of 4 columns; panels of 1 or 2 vectors (the m rows of H, G and L) take 8, so that
// a short panel still has enough independent accumulators and loads per FMA.
constexpr int kMaxVectors = 5;
constexpr int kColumns = 4;
constexpr int kColumnsShortPanel = 8;

template <int NV, int... NC>
constexpr std::array<Kernel, sizeof...(NC)> kernelRow(std::integer_sequence<int, NC...>) {
    return {&microKernel<NV, NC + 1>...};
}

constexpr std::array<Kernel, kColumnsShortPanel> kShortKernels[2] = {
    kernelRow<1>(std::make_integer_sequence<int, kColumnsShortPanel>()),
    kernelRow<2>(std::make_integer_sequence<int, kColumnsShortPanel>())};
constexpr std::array<Kernel, kColumns> kKernels[3] = {
    kernelRow<3>(std::make_integer_sequence<int, kColumns>()),
    kernelRow<4>(std::make_integer_sequence<int, kColumns>()),
    kernelRow<5>(std::make_integer_sequence<int, kColumns>())};

Kernel pick(int nv, int nc) {
    return nv <= 2 ? kShortKernels[nv - 1][static_cast<std::size_t>(nc - 1)]
                   : kKernels[nv - 3][static_cast<std::size_t>(nc - 1)];
}

void multiplyAddAvx512(int rows, int cols, int depth, const double* X, long ldx, const double* Y,
                       long ldy, const double* Z, long ldz, double* C, long ldc,
                       bool lowerTriangleOnly) {
    if (rows == 0 || cols == 0)
        return;
    // A single short panel (up to 16 rows) takes wide column blocks; the lower-triangle mode keeps
    // blocks of 4 so that its panels can start close to the diagonal.
    const int width = rows <= 16 && !lowerTriangleOnly ? kColumnsShortPanel : kColumns;
    for (int j0 = 0; j0 < cols; j0 += width) {
        const int nc = cols - j0 < width ? cols - j0 : width;
        // Lower triangle: the panels start at the 8-row boundary at or above the block's diagonal.
        int r0 = lowerTriangleOnly ? (j0 / 8) * 8 : 0;
        while (r0 < rows) {
            const int remaining = rows - r0;
            // Panels of 32 rows while more than 40 remain, then the rest in one panel.
            const int panel = remaining > 8 * kMaxVectors ? 32 : remaining;
            const int nv = (panel + 7) / 8;
            const int tail = panel - 8 * (nv - 1);
            const __mmask8 last = static_cast<__mmask8>((1u << tail) - 1u);
            const double* z = Z ? Z + r0 + j0 * ldz : nullptr;
            pick(nv, nc)(depth, X + r0, ldx, Y + j0 * ldy, ldy, z, ldz, C + r0 + j0 * ldc, ldc,
                         last);
            r0 += panel;
        }
    }
}

}  // namespace

const Backend& avx512Backend() {
    static const Backend backend{&multiplyAddAvx512, &transposeByBlocks<8, &transposeBlock>,
                                 &mirrorByBlocks<8, &transposeBlock>, &invertAvx512};
    return backend;
}

}  // namespace detail
}  // namespace smallkernels
}  // namespace optcon
}  // namespace ct

#endif
