// DerivativesNumDiff and DerivativesAD against derivatives written by hand.
#include <ct/core/core.h>
#include <gtest/gtest.h>

using namespace ct::core;

namespace {
// f(x) = [x0^2 x1 + 3 x2, sin(x0) cos(x1) + exp(x2 / 2), x0 x1 x2 - sqrt(1 + x1^2)], with its
// Jacobian and the Hessians of each output derived by hand.
struct TestFunction {
    template <typename T>
    void operator()(const Eigen::Matrix<T, 3, 1>& x, Eigen::Matrix<T, 3, 1>& y) const {
        using std::cos;
        using std::exp;
        using std::sin;
        using std::sqrt;
        y(0) = x(0) * x(0) * x(1) + 3.0 * x(2);
        y(1) = sin(x(0)) * cos(x(1)) + exp(x(2) / 2.0);
        y(2) = x(0) * x(1) * x(2) - sqrt(1.0 + x(1) * x(1));
    }
    // Dynamic-size version of the same function for the Eigen::Dynamic instantiations.
    template <typename T>
    void operator()(const Eigen::Matrix<T, Eigen::Dynamic, 1>& x,
                    Eigen::Matrix<T, Eigen::Dynamic, 1>& y) const {
        Eigen::Matrix<T, 3, 1> xf = x, yf;
        (*this)(xf, yf);
        y = yf;
    }
};

Eigen::Matrix3d jacobian(const Eigen::Vector3d& x) {
    const double a = x(0), b = x(1), c = x(2);
    Eigen::Matrix3d J;
    J << 2 * a * b, a * a, 3,                                 //
        cos(a) * cos(b), -sin(a) * sin(b), 0.5 * exp(c / 2),  //
        b * c, a * c - b / std::sqrt(1 + b * b), a * b;
    return J;
}

Eigen::Matrix3d weightedHessian(const Eigen::Vector3d& x, const Eigen::Vector3d& w) {
    const double a = x(0), b = x(1), c = x(2);
    Eigen::Matrix3d H0, H1, H2;
    H0 << 2 * b, 2 * a, 0, 2 * a, 0, 0, 0, 0, 0;
    H1 << -sin(a) * cos(b), -cos(a) * sin(b), 0,  //
        -cos(a) * sin(b), -sin(a) * cos(b), 0,    //
        0, 0, 0.25 * exp(c / 2);
    H2 << 0, c, b,                              //
        c, -1.0 / std::pow(1 + b * b, 1.5), a,  //
        b, a, 0;
    return w(0) * H0 + w(1) * H1 + w(2) * H2;
}

const Eigen::Vector3d kX(0.7, -1.3, 0.4);
const Eigen::Vector3d kW(0.5, -2.0, 1.5);
}  // namespace

TEST(DerivativesAD, JacobianAndHessianMatchTheHandWrittenOnes) {
    DerivativesAD<3, 3> ad(TestFunction{});
    Eigen::Vector3d y;
    TestFunction{}(kX, y);
    EXPECT_LT((ad.forwardZero(kX) - y).norm(), 1e-15);
    EXPECT_LT((ad.jacobian(kX) - jacobian(kX)).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((ad.hessian(kX, kW) - weightedHessian(kX, kW)).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(DerivativesNumDiff, CentralDifferencesAreWithin1e6) {
    DerivativesNumDiff<3, 3> nd(
        [](const Eigen::Vector3d& x, Eigen::Vector3d& y) { TestFunction{}(x, y); });
    EXPECT_LT((nd.jacobian(kX) - jacobian(kX)).cwiseAbs().maxCoeff(), 1e-8);
    EXPECT_LT((nd.hessian(kX, kW) - weightedHessian(kX, kW)).cwiseAbs().maxCoeff(), 1e-5);
    DerivativesNumDiff<3, 3> forward(
        [](const Eigen::Vector3d& x, Eigen::Vector3d& y) { TestFunction{}(x, y); }, 3, 3, false);
    EXPECT_LT((forward.jacobian(kX) - jacobian(kX)).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(DerivativesAD, NumDiffAndADAgreeOnHessians) {
    DerivativesAD<3, 3> ad(TestFunction{});
    DerivativesNumDiff<3, 3> nd(
        [](const Eigen::Vector3d& x, Eigen::Vector3d& y) { TestFunction{}(x, y); });
    const Eigen::Matrix3d Had = ad.hessian(kX, kW);
    EXPECT_LT((Had - Had.transpose()).norm(), 1e-14);
    EXPECT_LT((nd.hessian(kX, kW) - Had).cwiseAbs().maxCoeff(), 1e-5);
}

TEST(DerivativesAD, DynamicSizesGiveTheSameNumbers) {
    DerivativesAD<Eigen::Dynamic, Eigen::Dynamic> ad(TestFunction{}, 3, 3);
    DerivativesAD<3, 3> fixed(TestFunction{});
    const Eigen::VectorXd x = kX, w = kW;
    EXPECT_LT((ad.jacobian(x) - fixed.jacobian(kX)).norm(), 1e-15);
    EXPECT_LT((ad.hessian(x, w) - fixed.hessian(kX, kW)).norm(), 1e-14);
    DerivativesNumDiff<Eigen::Dynamic, Eigen::Dynamic> nd(
        [](const Eigen::VectorXd& xx, Eigen::VectorXd& yy) { TestFunction{}(xx, yy); }, 3, 3);
    EXPECT_LT((nd.jacobian(x) - jacobian(kX)).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(DerivativesAD, ConstantOutputsHaveZeroRows) {
    DerivativesAD<2, 2> ad([](const auto& x, auto& y) {
        y(0) = x(0) * x(1);
        y(1) = 4.0;  // does not depend on x
    });
    const Eigen::Matrix2d J = ad.jacobian(Eigen::Vector2d(2.0, 3.0));
    EXPECT_DOUBLE_EQ(J(0, 0), 3.0);
    EXPECT_DOUBLE_EQ(J(0, 1), 2.0);
    EXPECT_EQ(J.row(1), Eigen::RowVector2d::Zero());
}

TEST(Derivatives, RejectBadInput) {
    DerivativesAD<Eigen::Dynamic, Eigen::Dynamic> ad(TestFunction{}, 3, 3);
    EXPECT_THROW(ad.jacobian(Eigen::VectorXd::Zero(2)), ct::Error);
    Eigen::VectorXd x = kX;
    x(1) = std::nan("");
    EXPECT_THROW(ad.jacobian(x), ct::Error);
    EXPECT_THROW(ad.hessian(Eigen::VectorXd(kX), Eigen::VectorXd::Ones(2)), ct::Error);
    EXPECT_THROW((DerivativesNumDiff<3, 3>(nullptr)), ct::Error);
    // Engines without an expression graph report a dense (conservative) sparsity pattern.
    EXPECT_TRUE(ad.jacobianSparsity().all());
}
