// The block loops of the SIMD backends' transposes and triangle mirrors, shared: each backend
// instantiates them with its register transpose of one block (B = its vector width).
#pragma once

namespace ct {
namespace optcon {
namespace smallkernels {
namespace {

// The register transpose of one block of at most B x B: Dst(0:bc, 0:br) = Src(0:br, 0:bc)'; with
// diagonal (a block on the diagonal onto itself) only the entries above its diagonal are stored.
using BlockTranspose = void (*)(int br, int bc, const double* src, long lds, double* dst, long ldd,
                                bool diagonal);

template <int B, BlockTranspose BLOCK>
void transposeByBlocks(int rows, int cols, const double* src, long lds, double* dst, long ldd) {
    for (int c0 = 0; c0 < cols; c0 += B)
        for (int r0 = 0; r0 < rows; r0 += B)
            BLOCK(rows - r0 < B ? rows - r0 : B, cols - c0 < B ? cols - c0 : B, src + r0 + c0 * lds,
                  lds, dst + c0 + r0 * ldd, ldd, false);
}

// The lower triangle's blocks transposed onto the upper ones: S(i, j) = S(j, i) for i < j.
template <int B, BlockTranspose BLOCK>
void mirrorByBlocks(int n, double* S, long ld) {
    for (int c0 = 0; c0 < n; c0 += B)
        for (int r0 = c0; r0 < n; r0 += B)
            BLOCK(n - r0 < B ? n - r0 : B, n - c0 < B ? n - c0 : B, S + r0 + c0 * ld, ld,
                  S + c0 + r0 * ld, ld, r0 == c0);
}

}  // namespace
}  // namespace smallkernels
}  // namespace optcon
}  // namespace ct
