// The three engines (central differences, Eigen AD, JIT-compiled code) agree on a polynomial and
// a trigonometric function at random points, and the AD and compiled Hessians agree with a
// Hessian from nested central differences (differences of a difference gradient), which
// shares no code with either.
#include <ct/core/core.h>
#include <gtest/gtest.h>

#include <random>

#include "JitTestSettings.h"
#include "ReferenceFunctions.h"

using namespace ct::core;

namespace {
// Degree up to 6, with mixed monomials and a constant.
struct Polynomial {
    template <typename T>
    void operator()(const Eigen::Matrix<T, 4, 1>& x, Eigen::Matrix<T, 3, 1>& y) const {
        y(0) = x(0) * x(0) * x(0) * x(1) - 2.0 * x(1) * x(1) * x(2) +
               0.5 * x(3) * x(3) * x(3) * x(3) + x(0) * x(2) * x(3);
        const T s = x(0) + x(1) + x(2);
        y(1) = s * s * x(3) - 3.0 * x(0) * x(0) + 1.5;
        y(2) = x(0) * x(0) * x(1) * x(1) * x(2) * x(2) - x(3) * x(3) * x(3) * x(1) + 7.0 * x(2);
    }
};

// Products and compositions of sin, cos and tan.
struct Trigonometric {
    template <typename T>
    void operator()(const Eigen::Matrix<T, 4, 1>& x, Eigen::Matrix<T, 3, 1>& y) const {
        using std::cos;
        using std::sin;
        using std::tan;
        const T c2 = cos(x(2));
        y(0) = sin(x(0) * x(1)) + c2 * c2 * x(3);
        y(1) = sin(x(0) + 2.0 * x(3)) * cos(x(1) - x(2)) + tan(0.4 * x(2));
        y(2) = cos(sin(x(1)) + x(0) * x(3)) - sin(x(3)) * sin(x(0));
    }
};

template <int N>
std::vector<Eigen::Matrix<double, N, 1>> randomPoints(int count, double range, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> uniform(-range, range);
    std::vector<Eigen::Matrix<double, N, 1>> points(static_cast<std::size_t>(count));
    for (auto& x : points)
        for (int i = 0; i < N; ++i)
            x(i) = uniform(rng);
    return points;
}

// Errors measured against the size of the reference, so that one tolerance serves entries of
// very different magnitudes (the polynomial's reach ~10^2 on [-1.5, 1.5]^4).
template <typename A, typename B>
double relativeError(const A& value, const B& reference) {
    return (value - reference).cwiseAbs().maxCoeff() /
           std::max(1.0, reference.cwiseAbs().maxCoeff());
}

// Central-difference step h = 1e-4 max(1, |x|), rounded so that x + h - x == h.
double step(double x) {
    volatile double shifted = x + 1e-4 * std::max(1.0, std::abs(x));
    return shifted - x;
}

// grad (w^T f) by central differences of the double function.
template <int N, int M, typename F>
Eigen::Matrix<double, N, 1> differenceGradient(const F& f, Eigen::Matrix<double, N, 1> x,
                                               const Eigen::Matrix<double, M, 1>& w) {
    Eigen::Matrix<double, N, 1> g;
    Eigen::Matrix<double, M, 1> yPlus, yMinus;
    for (int i = 0; i < N; ++i) {
        const double xi = x(i), h = step(xi);
        x(i) = xi + h;
        f(x, yPlus);
        x(i) = xi - h;
        f(x, yMinus);
        x(i) = xi;
        g(i) = w.dot(yPlus - yMinus) / (2.0 * h);
    }
    return g;
}

// d^2 (w^T f) / dx^2 as central differences of differenceGradient: numerical differentiation of
// numerical differentiation, not symmetrised, so it checks the engines' H without sharing any
// of their code (DerivativesNumDiff uses a single four-point stencil instead).
template <int N, int M, typename F>
Eigen::Matrix<double, N, N> nestedDifferenceHessian(const F& f, Eigen::Matrix<double, N, 1> x,
                                                    const Eigen::Matrix<double, M, 1>& w) {
    Eigen::Matrix<double, N, N> H;
    for (int j = 0; j < N; ++j) {
        const double xj = x(j), h = step(xj);
        x(j) = xj + h;
        const Eigen::Matrix<double, N, 1> gPlus = differenceGradient(f, x, w);
        x(j) = xj - h;
        const Eigen::Matrix<double, N, 1> gMinus = differenceGradient(f, x, w);
        x(j) = xj;
        H.col(j) = (gPlus - gMinus) / (2.0 * h);
    }
    return H;
}

// Tolerance of the nested differences, relative to max(1, |H|). With h ~ 1e-4 at both levels the
// truncation error is O(h^2 |f''''|) ~ 1e-8 |f''''| and rounding in w^T f (eps |w^T f|) is
// amplified by 1/h^2 to ~2e-8 |w^T f|. Measured: up to 2e-8 on the small functions and 7e-7 on
// the chain (entries up to 60, with large fourth derivatives along the chain), so 1e-5 keeps a
// margin of 15x there, yet is far below a real error in an engine's H (a wrong or missing term
// is of the order of the entries themselves).
constexpr double kNestedTolerance = 1e-5;

template <typename F>
void checkThreeEngines(const char* name) {
    DerivativesNumDiff<4, 3> nd([](const Eigen::Vector4d& x, Eigen::Vector3d& y) { F{}(x, y); });
    DerivativesAD<4, 3> ad(F{});
    DerivativesCodegen<4, 3> cg(F{});
    cg.compileJIT(name, ct_test::jitTestSettings());
    ASSERT_TRUE(cg.isCompiled());
    const auto weights = randomPoints<3>(8, 2.0, 7);
    int k = 0;
    for (const Eigen::Vector4d& x : randomPoints<4>(8, 1.5, 20240614)) {
        Eigen::Vector3d y;
        F{}(x, y);
        const Eigen::Vector3d& w = weights[static_cast<std::size_t>(k)];
        EXPECT_LT((ad.forwardZero(x) - y).cwiseAbs().maxCoeff(), 1e-14) << name << " point " << k;
        EXPECT_LT((cg.forwardZero(x) - y).cwiseAbs().maxCoeff(), 1e-14) << name << " point " << k;
        const Eigen::Matrix<double, 3, 4> J = ad.jacobian(x);
        EXPECT_LT((cg.jacobian(x) - J).cwiseAbs().maxCoeff(), 1e-12) << name << " point " << k;
        // Central differences with h = eps^(1/3): error ~ eps^(2/3) ~ 4e-11 times the scale.
        EXPECT_LT(relativeError(nd.jacobian(x), J), 1e-6) << name << " point " << k;
        const Eigen::Matrix4d H = ad.hessian(x, w);
        EXPECT_LT((cg.hessian(x, w) - H).cwiseAbs().maxCoeff(), 1e-12) << name << " point " << k;
        EXPECT_LT(relativeError(nd.hessian(x, w), H), 1e-5) << name << " point " << k;
        ++k;
    }
}

template <typename F>
void checkHessiansAgainstNestedDifferences(const char* name) {
    DerivativesAD<4, 3> ad(F{});
    DerivativesCodegen<4, 3> cg(F{});
    cg.compileJIT(name, ct_test::jitTestSettings());
    ASSERT_TRUE(cg.isCompiled());
    const auto f = [](const Eigen::Vector4d& x, Eigen::Vector3d& y) { F{}(x, y); };
    const auto weights = randomPoints<3>(6, 2.0, 11);
    int k = 0;
    for (const Eigen::Vector4d& x : randomPoints<4>(6, 1.5, 99)) {
        const Eigen::Vector3d& w = weights[static_cast<std::size_t>(k)];
        const Eigen::Matrix4d Hn = nestedDifferenceHessian<4, 3>(f, x, w);
        EXPECT_LT(relativeError(ad.hessian(x, w), Hn), kNestedTolerance) << name << " AD " << k;
        EXPECT_LT(relativeError(cg.hessian(x, w), Hn), kNestedTolerance) << name << " cg " << k;
        ++k;
    }
}
}  // namespace

TEST(EnginesAgree, Polynomial) {
    checkThreeEngines<Polynomial>("ct_test_engines_polynomial");
}

TEST(EnginesAgree, Trigonometric) {
    checkThreeEngines<Trigonometric>("ct_test_engines_trigonometric");
}

TEST(HessiansAgainstNestedDifferences, Polynomial) {
    checkHessiansAgainstNestedDifferences<Polynomial>("ct_test_engines_polynomial");
}

TEST(HessiansAgainstNestedDifferences, Trigonometric) {
    checkHessiansAgainstNestedDifferences<Trigonometric>("ct_test_engines_trigonometric");
}

TEST(HessiansAgainstNestedDifferences, LongChain) {
    // The same entry as DerivativesCodegenTest's chain (a cache hit when both run).
    DerivativesCodegen<48, 36> cg(ct_test::LongChain{});
    cg.compileJIT("ct_test_long_chain_hessian", ct_test::jitTestSettings());
    ASSERT_TRUE(cg.isCompiled());
    DerivativesAD<48, 36> ad(ct_test::LongChain{});
    const auto f = [](const Eigen::Matrix<double, 48, 1>& x, Eigen::Matrix<double, 36, 1>& y) {
        ct_test::LongChain{}(x, y);
    };
    const auto weights = randomPoints<36>(3, 1.0, 5);
    int k = 0;
    for (const Eigen::Matrix<double, 48, 1>& x : randomPoints<48>(3, 1.0, 1234)) {
        const Eigen::Matrix<double, 36, 1>& w = weights[static_cast<std::size_t>(k)];
        const Eigen::Matrix<double, 48, 48> Hn = nestedDifferenceHessian<48, 36>(f, x, w);
        const Eigen::Matrix<double, 48, 48> Had = ad.hessian(x, w);
        EXPECT_LT(relativeError(Had, Hn), kNestedTolerance) << "AD, point " << k;
        EXPECT_LT(relativeError(cg.hessian(x, w), Hn), kNestedTolerance) << "codegen, point " << k;
        EXPECT_LT((cg.hessian(x, w) - Had).cwiseAbs().maxCoeff(), 1e-12) << "point " << k;
        ++k;
    }
}
