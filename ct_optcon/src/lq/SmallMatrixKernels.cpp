// The one place that picks the small-matrix kernels' backend: by the CPU, capped by
// CT_SMALL_KERNELS, or as asked for. The backends themselves are in kernels/, one per file.
#include <ct/core/common/Error.h>
#include <ct/optcon/lq/SmallMatrixKernels.h>

#include <cstdlib>
#include <cstring>
#include <string>

#include "kernels/Backend.h"

namespace ct {
namespace optcon {
namespace smallkernels {

namespace {
const detail::Backend* backendOf(KernelIsa isa) {
    switch (isa) {
        case KernelIsa::Portable:
            return &detail::portableBackend();
#if CT_SMALLKERNELS_X86
        case KernelIsa::Avx2:
            return &detail::avx2Backend();
        case KernelIsa::Avx512:
            return &detail::avx512Backend();
#else
        default:
            return nullptr;
#endif
    }
    return nullptr;
}

bool cpuRuns(KernelIsa isa) {
#if CT_SMALLKERNELS_X86
    // Checked once: the answer does not change while the process runs.
    static const bool avx2 =
        __builtin_cpu_supports("avx2") != 0 && __builtin_cpu_supports("fma") != 0;
    static const bool avx512 = __builtin_cpu_supports("avx512f") != 0;
    return isa == KernelIsa::Portable || (isa == KernelIsa::Avx2 && avx2) ||
           (isa == KernelIsa::Avx512 && avx512);
#else
    return isa == KernelIsa::Portable;
#endif
}

void checkDimensions(int rows, int cols, int depth) {
    if (rows < 0 || cols < 0 || depth < 0)
        throw ct::Error("smallkernels::multiply: negative dimension (" + std::to_string(rows) +
                        " x " + std::to_string(depth) + " times " + std::to_string(depth) + " x " +
                        std::to_string(cols) + ")");
}
}  // namespace

const char* isaName(KernelIsa isa) {
    switch (isa) {
        case KernelIsa::Portable:
            return "portable";
        case KernelIsa::Avx2:
            return "avx2";
        case KernelIsa::Avx512:
            return "avx512";
    }
    return "unknown";
}

bool supported(KernelIsa isa) {
    return backendOf(isa) != nullptr && cpuRuns(isa);
}

KernelIsa defaultIsa() {
    KernelIsa cap = KernelIsa::Avx512;
    if (const char* value = std::getenv("CT_SMALL_KERNELS")) {
        if (std::strcmp(value, "avx2") == 0)
            cap = KernelIsa::Avx2;
        else if (std::strcmp(value, "portable") == 0 || std::strcmp(value, "off") == 0)
            cap = KernelIsa::Portable;
        else if (std::strcmp(value, "avx512") != 0 && std::strcmp(value, "auto") != 0 &&
                 value[0] != '\0')
            throw ct::Error("CT_SMALL_KERNELS is \"" + std::string(value) +
                            "\"; expected auto, avx512, avx2, portable or off");
    }
    for (KernelIsa isa : {KernelIsa::Avx512, KernelIsa::Avx2})
        if (static_cast<int>(isa) <= static_cast<int>(cap) && supported(isa))
            return isa;
    return KernelIsa::Portable;
}

bool available() {
    return defaultIsa() != KernelIsa::Portable;
}

Kernels::Kernels() : Kernels(defaultIsa()) {}

Kernels::Kernels(KernelIsa isa) : isa_(isa), backend_(backendOf(isa)) {
    if (!supported(isa))
        throw ct::Error(std::string("smallkernels::Kernels: the ") + isaName(isa) +
                        " kernels are not " +
                        (backend_ ? "run by this CPU" : "built into this library (not x86-64)") +
                        "; check smallkernels::supported() first");
}

void Kernels::multiply(int rows, int cols, int depth, const double* X, int ldx, const double* Y,
                       int ldy, double* C, int ldc, bool accumulate, bool lowerTriangleOnly) const {
    multiplyAdd(rows, cols, depth, X, ldx, Y, ldy, accumulate ? C : nullptr, ldc, C, ldc,
                lowerTriangleOnly);
}

void Kernels::multiplyAdd(int rows, int cols, int depth, const double* X, int ldx, const double* Y,
                          int ldy, const double* Z, int ldz, double* C, int ldc,
                          bool lowerTriangleOnly) const {
    checkDimensions(rows, cols, depth);
    backend_->multiplyAdd(rows, cols, depth, X, ldx, Y, ldy, Z, ldz, C, ldc, lowerTriangleOnly);
}

void Kernels::transpose(int rows, int cols, const double* src, int lds, double* dst,
                        int ldd) const {
    backend_->transpose(rows, cols, src, lds, dst, ldd);
}

void Kernels::mirrorLowerTriangle(int n, double* S, int ld) const {
    backend_->mirrorLowerTriangle(n, S, ld);
}

bool Kernels::invertPositiveDefinite(int m, const double* H, int ldh, double scale, double* Inv,
                                     int ldi, double* work) const {
    return backend_->invertPositiveDefinite(m, H, ldh, scale, Inv, ldi, work);
}

int invertWorkSize(int m) {
    return (m + 7) / 8 * 8 * (m + 1);
}

}  // namespace smallkernels
}  // namespace optcon
}  // namespace ct
