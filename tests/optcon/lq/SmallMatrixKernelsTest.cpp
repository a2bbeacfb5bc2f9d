// The small-matrix kernels of the Riccati stage against Eigen's products, transposes and inverse,
// on every instruction set (portable, AVX2, AVX-512) this CPU runs; and how the default is chosen.
#include <gtest/gtest.h>

#include <ct/core/common/Error.h>
#include <ct/optcon/lq/SmallMatrixKernels.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

using namespace ct::optcon;
using Eigen::MatrixXd;

namespace {
using smallkernels::KernelIsa;

// One fixture per instruction set; an instruction set this CPU lacks is skipped, saying so.
class SmallMatrixKernels : public ::testing::TestWithParam<KernelIsa> {
protected:
    void SetUp() override {
        if (!smallkernels::supported(GetParam()))
            GTEST_SKIP() << "this CPU does not run the " << smallkernels::isaName(GetParam())
                         << " kernels";
        kernels_ = smallkernels::Kernels(GetParam());
    }
    smallkernels::Kernels kernels_{KernelIsa::Portable};
};

// Operands stored inside larger matrices, so that leading dimensions differ from the row counts.
struct Padded {
    MatrixXd storage;
    int rows, cols;
    Padded(int r, int c, int pad, unsigned seed) : rows(r), cols(c) {
        std::srand(seed);
        storage = MatrixXd::Random(r + pad, c + 1);
    }
    double* data() { return storage.data(); }
    int ld() const { return static_cast<int>(storage.rows()); }
    MatrixXd block() const { return storage.topLeftCorner(rows, cols); }
};
}  // namespace

TEST_P(SmallMatrixKernels, MultiplyEqualsEigenForEveryPanelAndColumnShape) {
    // Rows: one masked lane, full vectors of 4 and 8, 12 (one AVX2 panel), 13 and 36 (panels of 12
    // and a tail; 4 AVX-512 vectors and a half one), 40 (one AVX-512 panel of 5), 41 and 77 (panels
    // of 32 and the rest); columns: the 4-, 6- and 8-column blocks and their tails.
    for (int rows : {1, 3, 4, 6, 7, 8, 12, 13, 36, 40, 41, 77})
        for (int cols : {1, 3, 4, 5, 6, 7, 9, 12, 13})
            for (int depth : {0, 1, 5, 36}) {
                Padded X(rows, depth, 3, 1u), Y(depth, cols, 2, 2u), C(rows, cols, 5, 3u);
                const MatrixXd before = C.storage;
                const MatrixXd product =
                    depth == 0 ? MatrixXd::Zero(rows, cols) : MatrixXd(X.block() * Y.block());
                for (bool accumulate : {false, true}) {
                    C.storage = before;
                    kernels_.multiply(rows, cols, depth, X.data(), X.ld(), Y.data(), Y.ld(),
                                      C.data(), C.ld(), accumulate, false);
                    const MatrixXd expected =
                        accumulate ? MatrixXd(before.topLeftCorner(rows, cols) + product) : product;
                    EXPECT_LT((C.block() - expected).cwiseAbs().maxCoeff(), 1e-12)
                        << rows << " x " << depth << " x " << cols << " accumulate " << accumulate;
                    // Nothing outside the rows x cols block is touched (masked tails).
                    MatrixXd outside = C.storage - before;
                    outside.topLeftCorner(rows, cols).setZero();
                    EXPECT_EQ(outside.cwiseAbs().maxCoeff(), 0.0) << rows << " x " << cols;
                }
                // C = Z + X Y from a separate Z.
                Padded Z(rows, cols, 1, 4u);
                C.storage = before;
                kernels_.multiplyAdd(rows, cols, depth, X.data(), X.ld(), Y.data(), Y.ld(),
                                     Z.data(), Z.ld(), C.data(), C.ld(), false);
                EXPECT_LT((C.block() - Z.block() - product).cwiseAbs().maxCoeff(), 1e-12)
                    << rows << " x " << depth << " x " << cols << " with Z";
            }
}

TEST_P(SmallMatrixKernels, LowerTriangleOnlyComputesTheLowerTriangle) {
    for (int n : {5, 9, 13, 36, 45}) {
        Padded X(n, 20, 1, 4u), Y(20, n, 0, 5u), C(n, n, 0, 6u);
        const MatrixXd before = C.storage;
        kernels_.multiply(n, n, 20, X.data(), X.ld(), Y.data(), Y.ld(), C.data(), C.ld(), true,
                          true);
        const MatrixXd expected = before.topLeftCorner(n, n) + X.block() * Y.block();
        const MatrixXd diff = C.block() - expected;
        EXPECT_LT(diff.triangularView<Eigen::Lower>().toDenseMatrix().cwiseAbs().maxCoeff(), 1e-12)
            << n;
        // Above the diagonal every entry is either untouched or the full result.
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < j; ++i)
                EXPECT_TRUE(C.storage(i, j) == before(i, j) || std::abs(diff(i, j)) < 1e-12)
                    << i << ", " << j;
        // And the triangle skips work: at n = 36 the first entry of the last column is untouched.
        if (n == 36) {
            EXPECT_EQ(C.storage(0, 35), before(0, 35));
        }
    }
}

TEST_P(SmallMatrixKernels, TransposeEqualsEigen) {
    for (int rows : {1, 3, 4, 5, 8, 12, 36, 41})
        for (int cols : {1, 2, 4, 7, 8, 12, 36}) {
            Padded src(rows, cols, 3, 7u), dst(cols, rows, 2, 8u);
            const MatrixXd before = dst.storage;
            kernels_.transpose(rows, cols, src.data(), src.ld(), dst.data(), dst.ld());
            EXPECT_EQ((dst.block() - src.block().transpose()).cwiseAbs().maxCoeff(), 0.0)
                << rows << " x " << cols;
            MatrixXd outside = dst.storage - before;
            outside.topLeftCorner(cols, rows).setZero();
            EXPECT_EQ(outside.cwiseAbs().maxCoeff(), 0.0) << rows << " x " << cols;
        }
}

TEST_P(SmallMatrixKernels, MirrorLowerTriangleMakesTheMatrixSymmetric) {
    for (int n : {1, 3, 4, 5, 8, 9, 36, 41}) {
        Padded S(n, n, 3, 12u);
        const MatrixXd before = S.storage;
        kernels_.mirrorLowerTriangle(n, S.data(), S.ld());
        const MatrixXd lower = before.topLeftCorner(n, n).triangularView<Eigen::Lower>();
        const MatrixXd expected =
            lower + lower.transpose() - MatrixXd(lower.diagonal().asDiagonal());
        EXPECT_EQ((S.block() - expected).cwiseAbs().maxCoeff(), 0.0) << n;
        MatrixXd outside = S.storage - before;
        outside.topLeftCorner(n, n).setZero();
        EXPECT_EQ(outside.cwiseAbs().maxCoeff(), 0.0) << n;
    }
}

TEST_P(SmallMatrixKernels, InvertPositiveDefiniteEqualsEigenAndRejectsIndefinite) {
    for (int m : {1, 2, 5, 12, 17}) {
        std::srand(10u + static_cast<unsigned>(m));
        const MatrixXd F = MatrixXd::Random(m, m);
        const MatrixXd H = F * F.transpose() + 0.5 * MatrixXd::Identity(m, m);
        MatrixXd inv = MatrixXd::Constant(m + 2, m, 99.0);  // leading dimension m + 2
        std::vector<double> work(static_cast<std::size_t>(smallkernels::invertWorkSize(m)));
        ASSERT_TRUE(
            kernels_.invertPositiveDefinite(m, H.data(), m, -2.0, inv.data(), m + 2, work.data()));
        const MatrixXd expected = -2.0 * H.inverse();
        EXPECT_LT((inv.topRows(m) - expected).cwiseAbs().maxCoeff(),
                  1e-10 * expected.cwiseAbs().maxCoeff())
            << m;
        EXPECT_EQ(inv.bottomRows(2).cwiseAbs().minCoeff(), 99.0);  // padding untouched
        // Only the lower triangle is read.
        MatrixXd lowerOnly = H;
        lowerOnly.triangularView<Eigen::StrictlyUpper>().setConstant(1e300);
        MatrixXd inv2(m, m);
        ASSERT_TRUE(kernels_.invertPositiveDefinite(m, lowerOnly.data(), m, -2.0, inv2.data(), m,
                                                    work.data()));
        EXPECT_LT((inv2 - expected).cwiseAbs().maxCoeff(), 1e-10 * expected.cwiseAbs().maxCoeff());
    }
    std::vector<double> work(static_cast<std::size_t>(smallkernels::invertWorkSize(3)));
    double inv[9];
    const Eigen::Matrix3d indefinite = Eigen::Vector3d(1.0, -1e-3, 2.0).asDiagonal();
    EXPECT_FALSE(
        kernels_.invertPositiveDefinite(3, indefinite.data(), 3, 1.0, inv, 3, work.data()));
    const Eigen::Matrix3d singular = Eigen::Vector3d(1.0, 0.0, 2.0).asDiagonal();
    EXPECT_FALSE(kernels_.invertPositiveDefinite(3, singular.data(), 3, 1.0, inv, 3, work.data()));
    Eigen::Matrix3d notFinite = Eigen::Matrix3d::Identity();
    notFinite(2, 2) = std::numeric_limits<double>::quiet_NaN();
    EXPECT_FALSE(kernels_.invertPositiveDefinite(3, notFinite.data(), 3, 1.0, inv, 3, work.data()));
}

TEST_P(SmallMatrixKernels, RejectsNegativeDimensions) {
    double a = 1.0, b = 2.0, c = 0.0;
    EXPECT_THROW(kernels_.multiply(-1, 1, 1, &a, 1, &b, 1, &c, 1, false, false), ct::Error);
    EXPECT_THROW(kernels_.multiply(1, 1, -2, &a, 1, &b, 1, &c, 1, false, false), ct::Error);
    kernels_.multiply(1, 1, 1, &a, 1, &b, 1, &c, 1, false, false);
    EXPECT_EQ(c, 2.0);
}

INSTANTIATE_TEST_SUITE_P(EveryInstructionSet, SmallMatrixKernels,
                         ::testing::Values(KernelIsa::Portable, KernelIsa::Avx2, KernelIsa::Avx512),
                         [](const ::testing::TestParamInfo<KernelIsa>& param) {
                             return std::string(smallkernels::isaName(param.param));
                         });

namespace {
// Sets CT_SMALL_KERNELS for one scope and restores what was there.
class ScopedKernelCap {
public:
    explicit ScopedKernelCap(const char* value) {
        if (const char* old = std::getenv("CT_SMALL_KERNELS"))
            old_ = old, hadOld_ = true;
        if (value)
            setenv("CT_SMALL_KERNELS", value, 1);
        else
            unsetenv("CT_SMALL_KERNELS");
    }
    ~ScopedKernelCap() {
        if (hadOld_)
            setenv("CT_SMALL_KERNELS", old_.c_str(), 1);
        else
            unsetenv("CT_SMALL_KERNELS");
    }

private:
    std::string old_;
    bool hadOld_ = false;
};

KernelIsa widestSupported() {
    return smallkernels::supported(KernelIsa::Avx512) ? KernelIsa::Avx512
           : smallkernels::supported(KernelIsa::Avx2) ? KernelIsa::Avx2
                                                      : KernelIsa::Portable;
}
}  // namespace

TEST(SmallMatrixKernelsDispatch, DefaultIsTheWidestTheCpuRunsCappedByTheEnvironment) {
    EXPECT_TRUE(smallkernels::supported(KernelIsa::Portable));
    {
        ScopedKernelCap cap(nullptr);
        EXPECT_EQ(smallkernels::defaultIsa(), widestSupported());
        EXPECT_EQ(smallkernels::Kernels().isa(), widestSupported());
        EXPECT_EQ(smallkernels::available(), widestSupported() != KernelIsa::Portable);
    }
    {
        ScopedKernelCap cap("auto");
        EXPECT_EQ(smallkernels::defaultIsa(), widestSupported());
    }
    {
        ScopedKernelCap cap("avx2");
        EXPECT_EQ(smallkernels::defaultIsa(),
                  smallkernels::supported(KernelIsa::Avx2) ? KernelIsa::Avx2 : KernelIsa::Portable);
    }
    for (const char* off : {"off", "portable"}) {
        ScopedKernelCap cap(off);
        EXPECT_EQ(smallkernels::defaultIsa(), KernelIsa::Portable);
        EXPECT_FALSE(smallkernels::available());
    }
    {
        ScopedKernelCap cap("avx1024");
        try {
            smallkernels::defaultIsa();
            ADD_FAILURE() << "an unknown CT_SMALL_KERNELS was accepted";
        } catch (const ct::Error& e) {
            EXPECT_NE(std::string(e.what()).find("CT_SMALL_KERNELS is \"avx1024\""),
                      std::string::npos)
                << e.what();
        }
    }
}

TEST(SmallMatrixKernelsDispatch, AnInstructionSetTheCpuLacksIsRefusedByName) {
    for (KernelIsa isa : {KernelIsa::Avx2, KernelIsa::Avx512}) {
        if (smallkernels::supported(isa)) {
            EXPECT_EQ(smallkernels::Kernels(isa).isa(), isa);
            continue;
        }
        try {
            smallkernels::Kernels kernels(isa);
            ADD_FAILURE() << "the " << smallkernels::isaName(isa) << " kernels were accepted";
        } catch (const ct::Error& e) {
            EXPECT_NE(std::string(e.what()).find(smallkernels::isaName(isa)), std::string::npos);
        }
    }
}
