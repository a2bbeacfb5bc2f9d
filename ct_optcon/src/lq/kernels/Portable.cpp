// The portable backend: plain loops for the build's own target, which the compiler vectorises as
// far as that target allows. It is the reference the SIMD backends are tested against and what
// a CPU without AVX2 gets for transposes, the triangle mirror and the inverse.
#include "Backend.h"
#include "SweepInverse.h"

namespace ct {
namespace optcon {
namespace smallkernels {
namespace detail {
namespace {

void multiplyAddPortable(int rows, int cols, int depth, const double* X, long ldx, const double* Y,
                         long ldy, const double* Z, long ldz, double* C, long ldc,
                         bool lowerTriangleOnly) {
    for (int j = 0; j < cols; ++j) {
        // Z's column is read before C's is written (Z may be C), then the columns of X are added
        // in place, a saxpy each: unit stride in the innermost loop.
        const int i0 = lowerTriangleOnly ? (j < rows ? j : rows) : 0;
        double* c = C + j * ldc;
        if (Z) {
            const double* z = Z + j * ldz;
            for (int i = i0; i < rows; ++i)
                c[i] = z[i];
        } else {
            for (int i = i0; i < rows; ++i)
                c[i] = 0.0;
        }
        for (int p = 0; p < depth; ++p) {
            const double y = Y[p + j * ldy];
            const double* x = X + p * ldx;
            for (int i = i0; i < rows; ++i)
                c[i] += x[i] * y;
        }
    }
}

void transposePortable(int rows, int cols, const double* src, long lds, double* dst, long ldd) {
    for (int j = 0; j < cols; ++j)
        for (int i = 0; i < rows; ++i)
            dst[j + i * ldd] = src[i + j * lds];
}

void mirrorLowerTrianglePortable(int n, double* S, long ld) {
    for (int c = 1; c < n; ++c)
        for (int r = 0; r < c; ++r)
            S[r + c * ld] = S[c + r * ld];
}

bool invertPortable(int m, const double* H, long ldh, double scale, double* Inv, long ldi,
                    double* work) {
    return sweepInverse(m, H, ldh, scale, Inv, ldi, work);
}

}  // namespace

const Backend& portableBackend() {
    static const Backend backend{&multiplyAddPortable, &transposePortable,
                                 &mirrorLowerTrianglePortable, &invertPortable};
    return backend;
}

}  // namespace detail
}  // namespace smallkernels
}  // namespace optcon
}  // namespace ct
