// The inverse of a small symmetric positive-definite matrix by the sweep operator, shared by the
// backends: each includes it and compiles it inside a function carrying its own target attribute
// (it is always inlined and has internal linkage, so no copy of it is shared between them).
#pragma once

#include <cmath>

namespace ct {
namespace optcon {
namespace smallkernels {
namespace {

// The sweep operator (Goodnight 1979) takes a symmetric positive-definite H to -H^-1 in m rank-one
// steps: with d = A(k,k), A(i,j) -= A(i,k) A(k,j) / d off row and column k, then A(i,k) /= d,
// A(k,j) /= d and A(k,k) = -1/d. Its pivots d are those of H's LDL' factorisation, so H is positive
// definite exactly when every one is positive. Each step updates whole columns, padded to a
// multiple of 8 rows with zeros (they stay zero), so every inner loop is one clean SIMD loop for
// whichever target the caller is compiled for. work holds (m + 7) / 8 * 8 * (m + 1) doubles.
inline __attribute__((always_inline)) bool sweepInverse(int m, const double* H, long ldh,
                                                        double scale, double* Inv, long ldi,
                                                        double* work) {
    const int mp = (m + 7) / 8 * 8;
    double* W = work;
    double* c = work + static_cast<long>(mp) * m;
    for (int j = 0; j < m; ++j)
        for (int i = 0; i < mp; ++i)
            W[i + j * mp] = i >= m ? 0.0 : i >= j ? H[i + j * ldh] : H[j + i * ldh];
    for (int k = 0; k < m; ++k) {
        double* wk = W + k * mp;
        for (int i = 0; i < mp; ++i)
            c[i] = wk[i];
        const double d = c[k];
        if (!(d > 0.0) || !std::isfinite(d))
            return false;
        const double id = 1.0 / d;
        for (int j = 0; j < m; ++j) {
            if (j == k)
                continue;
            double* wj = W + j * mp;
            const double f = wj[k] * id;
            for (int i = 0; i < mp; ++i)
                wj[i] -= f * c[i];
            wj[k] = f;
        }
        for (int i = 0; i < mp; ++i)
            wk[i] = c[i] * id;
        wk[k] = -id;
    }
    for (int j = 0; j < m; ++j)
        for (int i = 0; i < m; ++i)
            Inv[i + j * ldi] = -scale * W[i + j * mp];
    return true;
}

}  // namespace
}  // namespace smallkernels
}  // namespace optcon
}  // namespace ct
