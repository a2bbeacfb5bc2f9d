// The small-matrix kernels of the Riccati stage against Eigen's products, transposes and inverse.
#include <gtest/gtest.h>

#include <ct/core/common/Error.h>
#include <ct/optcon/lq/SmallMatrixKernels.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <vector>

using namespace ct::optcon;
using Eigen::MatrixXd;

namespace {
#define SKIP_WITHOUT_AVX512()                  \
    do {                                       \
        if (!smallkernels::available()) {      \
            GTEST_SKIP() << "no AVX-512 here"; \
        }                                      \
    } while (false)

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

TEST(SmallMatrixKernels, MultiplyEqualsEigenForEveryPanelAndColumnShape) {
    SKIP_WITHOUT_AVX512();
    // Rows: one masked lane, full vectors, 36 (4 vectors and a half one), 40 (one panel of 5),
    // 41 and 77 (panels of 32 and the rest); columns: the 4-column blocks and their tails.
    for (int rows : {1, 7, 8, 12, 36, 40, 41, 77})
        for (int cols : {1, 3, 4, 5, 12, 13})
            for (int depth : {0, 1, 5, 36}) {
                Padded X(rows, depth, 3, 1u), Y(depth, cols, 2, 2u), C(rows, cols, 5, 3u);
                const MatrixXd before = C.storage;
                const MatrixXd product =
                    depth == 0 ? MatrixXd::Zero(rows, cols) : MatrixXd(X.block() * Y.block());
                for (bool accumulate : {false, true}) {
                    C.storage = before;
                    smallkernels::multiply(rows, cols, depth, X.data(), X.ld(), Y.data(), Y.ld(),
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
                smallkernels::multiplyAdd(rows, cols, depth, X.data(), X.ld(), Y.data(), Y.ld(),
                                          Z.data(), Z.ld(), C.data(), C.ld(), false);
                EXPECT_LT((C.block() - Z.block() - product).cwiseAbs().maxCoeff(), 1e-12)
                    << rows << " x " << depth << " x " << cols << " with Z";
            }
}

TEST(SmallMatrixKernels, LowerTriangleOnlyComputesTheLowerTriangle) {
    SKIP_WITHOUT_AVX512();
    for (int n : {9, 36, 45}) {
        Padded X(n, 20, 1, 4u), Y(20, n, 0, 5u), C(n, n, 0, 6u);
        const MatrixXd before = C.storage;
        smallkernels::multiply(n, n, 20, X.data(), X.ld(), Y.data(), Y.ld(), C.data(), C.ld(), true,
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

TEST(SmallMatrixKernels, TransposeEqualsEigen) {
    for (int rows : {1, 5, 8, 12, 36, 41})
        for (int cols : {1, 7, 8, 12, 36}) {
            Padded src(rows, cols, 3, 7u), dst(cols, rows, 2, 8u);
            const MatrixXd before = dst.storage;
            smallkernels::transpose(rows, cols, src.data(), src.ld(), dst.data(), dst.ld());
            EXPECT_EQ((dst.block() - src.block().transpose()).cwiseAbs().maxCoeff(), 0.0)
                << rows << " x " << cols;
            MatrixXd outside = dst.storage - before;
            outside.topLeftCorner(cols, rows).setZero();
            EXPECT_EQ(outside.cwiseAbs().maxCoeff(), 0.0) << rows << " x " << cols;
        }
}

TEST(SmallMatrixKernels, MirrorLowerTriangleMakesTheMatrixSymmetric) {
    for (int n : {1, 3, 8, 9, 36, 41}) {
        Padded S(n, n, 3, 12u);
        const MatrixXd before = S.storage;
        smallkernels::mirrorLowerTriangle(n, S.data(), S.ld());
        const MatrixXd lower = before.topLeftCorner(n, n).triangularView<Eigen::Lower>();
        const MatrixXd expected =
            lower + lower.transpose() - MatrixXd(lower.diagonal().asDiagonal());
        EXPECT_EQ((S.block() - expected).cwiseAbs().maxCoeff(), 0.0) << n;
        MatrixXd outside = S.storage - before;
        outside.topLeftCorner(n, n).setZero();
        EXPECT_EQ(outside.cwiseAbs().maxCoeff(), 0.0) << n;
    }
}

TEST(SmallMatrixKernels, InvertPositiveDefiniteEqualsEigenAndRejectsIndefinite) {
    for (int m : {1, 2, 5, 12, 17}) {
        std::srand(10u + static_cast<unsigned>(m));
        const MatrixXd F = MatrixXd::Random(m, m);
        const MatrixXd H = F * F.transpose() + 0.5 * MatrixXd::Identity(m, m);
        MatrixXd inv = MatrixXd::Constant(m + 2, m, 99.0);  // leading dimension m + 2
        std::vector<double> work(static_cast<std::size_t>(smallkernels::invertWorkSize(m)));
        ASSERT_TRUE(smallkernels::invertPositiveDefinite(m, H.data(), m, -2.0, inv.data(), m + 2,
                                                         work.data()));
        const MatrixXd expected = -2.0 * H.inverse();
        EXPECT_LT((inv.topRows(m) - expected).cwiseAbs().maxCoeff(),
                  1e-10 * expected.cwiseAbs().maxCoeff())
            << m;
        EXPECT_EQ(inv.bottomRows(2).cwiseAbs().minCoeff(), 99.0);  // padding untouched
        // Only the lower triangle is read.
        MatrixXd lowerOnly = H;
        lowerOnly.triangularView<Eigen::StrictlyUpper>().setConstant(1e300);
        MatrixXd inv2(m, m);
        ASSERT_TRUE(smallkernels::invertPositiveDefinite(m, lowerOnly.data(), m, -2.0, inv2.data(),
                                                         m, work.data()));
        EXPECT_LT((inv2 - expected).cwiseAbs().maxCoeff(), 1e-10 * expected.cwiseAbs().maxCoeff());
    }
    std::vector<double> work(static_cast<std::size_t>(smallkernels::invertWorkSize(3)));
    double inv[9];
    const Eigen::Matrix3d indefinite = Eigen::Vector3d(1.0, -1e-3, 2.0).asDiagonal();
    EXPECT_FALSE(
        smallkernels::invertPositiveDefinite(3, indefinite.data(), 3, 1.0, inv, 3, work.data()));
    const Eigen::Matrix3d singular = Eigen::Vector3d(1.0, 0.0, 2.0).asDiagonal();
    EXPECT_FALSE(
        smallkernels::invertPositiveDefinite(3, singular.data(), 3, 1.0, inv, 3, work.data()));
    Eigen::Matrix3d notFinite = Eigen::Matrix3d::Identity();
    notFinite(2, 2) = std::numeric_limits<double>::quiet_NaN();
    EXPECT_FALSE(
        smallkernels::invertPositiveDefinite(3, notFinite.data(), 3, 1.0, inv, 3, work.data()));
}

TEST(SmallMatrixKernels, RejectsNegativeDimensions) {
    SKIP_WITHOUT_AVX512();
    double a = 1.0, b = 2.0, c = 0.0;
    EXPECT_THROW(smallkernels::multiply(-1, 1, 1, &a, 1, &b, 1, &c, 1, false, false), ct::Error);
    EXPECT_THROW(smallkernels::multiply(1, 1, -2, &a, 1, &b, 1, &c, 1, false, false), ct::Error);
    smallkernels::multiply(1, 1, 1, &a, 1, &b, 1, &c, 1, false, false);
    EXPECT_EQ(c, 2.0);
}
