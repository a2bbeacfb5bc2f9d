#pragma once

namespace ct {
namespace optcon {

/**
 * @brief Dense kernels for the small matrices of a Riccati stage (tens of rows): products without
 * a general GEMM's operand packing, transposes, and the inverse of a small positive-definite
 * matrix.
 *
 * Products C = X Y or C += X Y on column-major operands (leading dimensions ldx, ldy, ldc): the
 * columns of X are read in place as SIMD vectors and the entries of Y broadcast, so nothing is
 * copied; at n = 36 the operands sit in L1 and Eigen's packing costs as much as the arithmetic it
 * feeds. Compiled for AVX-512 in libct_optcon whatever the build's flags, and used only where the
 * CPU has it (available()); elsewhere callers keep to Eigen. Nothing allocates.
 * Usage: `if (smallkernels::available()) smallkernels::multiply(n, n, n, S, n, A, n, SA, n, false,
 * false);`
 */
namespace smallkernels {

//! True where the CPU runs the AVX-512 kernels (checked once).
bool available();

/**
 * C = X Y (accumulate false) or C += X Y (true); X is rows x depth, Y depth x cols. With
 * lowerTriangleOnly, only the entries C(i, j) with i >= j are guaranteed to be written (column
 * blocks skip whole 8-row panels above the diagonal; an entry above it is either left as it was or
 * computed too). Throws ct::Error if the kernels are not available or a dimension is negative.
 */
void multiply(int rows, int cols, int depth, const double* X, int ldx, const double* Y, int ldy,
              double* C, int ldc, bool accumulate, bool lowerTriangleOnly);

/**
 * C = Z + X Y, with Z (rows x cols, leading dimension ldz) read before C is written, so Z may be C
 * itself; a null Z counts as zero. lowerTriangleOnly and the errors as for multiply.
 */
void multiplyAdd(int rows, int cols, int depth, const double* X, int ldx, const double* Y, int ldy,
                 const double* Z, int ldz, double* C, int ldc, bool lowerTriangleOnly);

//! Dst (cols x rows) = Src' for Src (rows x cols); column-major, the two must not overlap.
void transpose(int rows, int cols, const double* src, int lds, double* dst, int ldd);

//! S(i, j) = S(j, i) for i < j: the lower triangle of the n x n matrix S mirrored into the upper.
void mirrorLowerTriangle(int n, double* S, int ld);

//! The number of doubles invertPositiveDefinite needs as work space for an m x m matrix.
int invertWorkSize(int m);

/**
 * Inv = scale * H^-1 for a symmetric positive-definite H (m x m; only its lower triangle is read),
 * by the sweep operator. work holds invertWorkSize(m) doubles. Returns false, leaving Inv
 * unspecified, if H is not positive definite (a pivot, that is an entry of the D of H = L D L',
 * not positive or not finite).
 */
bool invertPositiveDefinite(int m, const double* H, int ldh, double scale, double* Inv, int ldi,
                            double* work);

}  // namespace smallkernels
}  // namespace optcon
}  // namespace ct
