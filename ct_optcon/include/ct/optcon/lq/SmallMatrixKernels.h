#pragma once

namespace ct {
namespace optcon {
namespace smallkernels {

namespace detail {
struct Backend;
}

//! The instruction sets the kernels are built for: plain C++ for the build's target, AVX2 + FMA,
//! AVX-512.
enum class KernelIsa { Portable, Avx2, Avx512 };

//! "portable", "avx2" or "avx512".
const char* isaName(KernelIsa isa);

//! True where this build has the instruction set's kernels and the CPU runs them.
bool supported(KernelIsa isa);

/**
 * The instruction set the kernels take when none is asked for: the widest this CPU runs, capped by
 * the environment variable CT_SMALL_KERNELS ("avx512", "avx2" or "portable"/"off"; unset or
 * "auto": no cap), so that a whole program can be run on a narrower path. Read on every call.
 * Throws ct::Error on any other value of the variable.
 */
KernelIsa defaultIsa();

//! True where defaultIsa() is a SIMD instruction set (AVX2 or AVX-512).
bool available();

/**
 * @brief Dense kernels for the small matrices of a Riccati stage (tens of rows), on one
 * instruction set: products without a general GEMM's operand packing, transposes, and the inverse
 * of a small positive-definite matrix.
 *
 * Products C = X Y or C += X Y on column-major operands (leading dimensions ldx, ldy, ldc): the
 * columns of X are read in place as SIMD vectors and the entries of Y broadcast, so nothing is
 * copied; at n = 36 the operands sit in L1 and Eigen's packing costs as much as the arithmetic it
 * feeds. Every instruction set's kernels are compiled into libct_optcon whatever the build's flags
 * (one file each, src/lq/kernels), and one is chosen at run time here. Nothing allocates; a
 * Kernels is a pointer and may be copied freely.
 * Usage: `smallkernels::Kernels k; k.multiply(n, n, n, S, n, A, n, SA, n, false, false);`
 */
class Kernels {
public:
    //! The kernels of defaultIsa().
    Kernels();
    //! The kernels of isa; throws ct::Error if !supported(isa), naming it.
    explicit Kernels(KernelIsa isa);

    KernelIsa isa() const { return isa_; }

    /**
     * C = X Y (accumulate false) or C += X Y (true); X is rows x depth, Y depth x cols. With
     * lowerTriangleOnly, only the entries C(i, j) with i >= j are guaranteed to be written (an
     * entry above the diagonal is either left as it was or computed too). Throws ct::Error if a
     * dimension is negative.
     */
    void multiply(int rows, int cols, int depth, const double* X, int ldx, const double* Y, int ldy,
                  double* C, int ldc, bool accumulate, bool lowerTriangleOnly) const;

    /**
     * C = Z + X Y, with Z (rows x cols, leading dimension ldz) read before C is written, so Z may
     * be C itself; a null Z counts as zero. lowerTriangleOnly and the errors as for multiply.
     */
    void multiplyAdd(int rows, int cols, int depth, const double* X, int ldx, const double* Y,
                     int ldy, const double* Z, int ldz, double* C, int ldc,
                     bool lowerTriangleOnly) const;

    //! Dst (cols x rows) = Src' for Src (rows x cols); column-major, the two must not overlap.
    void transpose(int rows, int cols, const double* src, int lds, double* dst, int ldd) const;

    //! S(i, j) = S(j, i) for i < j: the lower triangle of the n x n matrix S mirrored into the
    //! upper.
    void mirrorLowerTriangle(int n, double* S, int ld) const;

    /**
     * Inv = scale * H^-1 for a symmetric positive-definite H (m x m; only its lower triangle is
     * read), by the sweep operator. work holds invertWorkSize(m) doubles. Returns false, leaving
     * Inv unspecified, if H is not positive definite (a pivot, that is an entry of the D of
     * H = L D L', not positive or not finite).
     */
    bool invertPositiveDefinite(int m, const double* H, int ldh, double scale, double* Inv, int ldi,
                                double* work) const;

private:
    KernelIsa isa_;
    const detail::Backend* backend_;
};

//! The number of doubles Kernels::invertPositiveDefinite needs as work space for an m x m matrix.
int invertWorkSize(int m);

}  // namespace smallkernels
}  // namespace optcon
}  // namespace ct
