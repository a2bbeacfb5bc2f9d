// ct::core::assignProduct / addProduct / subtractProduct: which sizes take the coefficient-based
// product, and that both paths give Eigen's product.
#include <gtest/gtest.h>

#include <ct/core/common/SmallProducts.h>

#include <Eigen/Dense>

using ct::core::isSmallFixedProduct;

namespace {
template <int R, int D, int C>
constexpr bool smallFixed() {
    return isSmallFixedProduct<Eigen::Matrix<double, R, D>, Eigen::Matrix<double, D, C>>();
}

// Each of the three forms against the plain product, from a non-zero destination.
template <typename Lhs, typename Rhs>
void expectProductsMatch(const Lhs& a, const Rhs& b) {
    using Result = Eigen::Matrix<double, Lhs::RowsAtCompileTime, Rhs::ColsAtCompileTime>;
    const Eigen::MatrixXd reference = Eigen::MatrixXd(a) * Eigen::MatrixXd(b);
    const Result start = Result::Constant(a.rows(), b.cols(), 0.25);
    Result c = start;
    ct::core::assignProduct(c, a, b);
    EXPECT_LT((Eigen::MatrixXd(c) - reference).cwiseAbs().maxCoeff(), 1e-13);
    c = start;
    ct::core::addProduct(c, a, b);
    EXPECT_LT((Eigen::MatrixXd(c) - (Eigen::MatrixXd(start) + reference)).cwiseAbs().maxCoeff(),
              1e-13);
    c = start;
    ct::core::subtractProduct(c, a, b);
    EXPECT_LT((Eigen::MatrixXd(c) - (Eigen::MatrixXd(start) - reference)).cwiseAbs().maxCoeff(),
              1e-13);
}
}  // namespace

TEST(SmallProducts, OnlyFixedSizesUpToTheLimitAreCoefficientBased) {
    static_assert(smallFixed<12, 12, 12>());
    static_assert(smallFixed<12, 12, 4>());
    static_assert(smallFixed<16, 16, 16>());
    static_assert(!smallFixed<17, 16, 16>());
    static_assert(!smallFixed<16, 17, 16>());
    static_assert(!smallFixed<16, 16, 17>());
    static_assert(!smallFixed<36, 36, 12>());
    static_assert(!smallFixed<Eigen::Dynamic, 12, 12>());
    static_assert(!smallFixed<12, Eigen::Dynamic, 12>());
    static_assert(!smallFixed<12, 12, Eigen::Dynamic>());
    // Expressions carry their sizes: a transpose of a 12 x 4 matrix is 4 x 12.
    using B = Eigen::Matrix<double, 12, 4>;
    static_assert(isSmallFixedProduct<decltype(B().transpose()), Eigen::Matrix<double, 12, 12>>());
    SUCCEED();
}

TEST(SmallProducts, BothPathsEqualEigensProduct) {
    std::srand(5);
    expectProductsMatch(Eigen::Matrix<double, 12, 12>::Random().eval(),
                        Eigen::Matrix<double, 12, 12>::Random().eval());
    expectProductsMatch(Eigen::Matrix<double, 12, 12>::Random().eval(),
                        Eigen::Matrix<double, 12, 4>::Random().eval());
    const Eigen::Matrix<double, 12, 4> B = Eigen::Matrix<double, 12, 4>::Random();
    expectProductsMatch(B.transpose(), Eigen::Matrix<double, 12, 12>::Random().eval());
    // A scaled matrix (an expression; its operand evaluated first, a Random() would be redrawn).
    const Eigen::Matrix4d R = Eigen::Matrix4d::Random();
    expectProductsMatch(0.5 * R, Eigen::Matrix<double, 4, 12>::Random().eval());
    // Past the limit and at run-time sizes: GEMM.
    expectProductsMatch(Eigen::Matrix<double, 17, 17>::Random().eval(),
                        Eigen::Matrix<double, 17, 3>::Random().eval());
    expectProductsMatch(Eigen::MatrixXd::Random(12, 12).eval(),
                        Eigen::MatrixXd::Random(12, 5).eval());
}
