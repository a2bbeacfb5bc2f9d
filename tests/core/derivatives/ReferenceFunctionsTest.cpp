// The three engines agree on a rotation-heavy 12-state quadrotor and a 36-state function with long
// dependency chains: AD and generated code to 1e-12, central differences to 1e-6. AD and compiled
// code are also checked against Jacobians written by hand, at random points.
#include <ct/core/core.h>
#include <gtest/gtest.h>

#include <random>

#include "AnalyticJacobians.h"
#include "JitTestSettings.h"
#include "ReferenceFunctions.h"

using namespace ct::core;

namespace {
template <int IN>
Eigen::Matrix<double, IN, 1> testPoint() {
    Eigen::Matrix<double, IN, 1> x;
    for (int i = 0; i < IN; ++i)
        x(i) = 0.3 * std::sin(1.7 * i + 0.4) + 0.1;
    x(12 % IN) += 9.0;  // the quadrotor's thrust near hover
    return x;
}

template <int IN, int OUT, typename F>
void checkEngines(const char* name, bool withHessian) {
    const Eigen::Matrix<double, IN, 1> x = testPoint<IN>();
    DerivativesAD<IN, OUT> ad(F{});
    DerivativesNumDiff<IN, OUT> nd([](const Eigen::Matrix<double, IN, 1>& xx,
                                      Eigen::Matrix<double, OUT, 1>& yy) { F{}(xx, yy); });
    DerivativesCodegen<IN, OUT> cg(F{}, IN, OUT, codegen::DifferentiationMode::Auto, withHessian);
    const Eigen::Matrix<double, OUT, IN> J = ad.jacobian(x);
    EXPECT_LT((nd.jacobian(x) - J).cwiseAbs().maxCoeff(), 1e-6) << name;
    EXPECT_LT((cg.jacobian(x) - J).cwiseAbs().maxCoeff(), 1e-12) << name << " (interpreted)";
    cg.compileJIT(name, ct_test::jitTestSettings());
    EXPECT_LT((cg.jacobian(x) - J).cwiseAbs().maxCoeff(), 1e-12) << name << " (compiled)";
    if (withHessian) {
        const Eigen::Matrix<double, OUT, 1> w =
            Eigen::Matrix<double, OUT, 1>::LinSpaced(OUT, -1.0, 2.0);
        EXPECT_LT((cg.hessian(x, w) - ad.hessian(x, w)).cwiseAbs().maxCoeff(), 1e-12) << name;
    }
}
}  // namespace

TEST(ReferenceFunctions, QuadrotorEnginesAgree) {
    checkEngines<16, 12, ct_test::Quadrotor>("ct_test_quadrotor", true);
}

TEST(ReferenceFunctions, LongChainEnginesAgree) {
    checkEngines<48, 36, ct_test::LongChain>("ct_test_long_chain", false);
}

namespace {
// Random points with a fixed seed; thrust (input 12) near hover so the quadrotor is in its usual
// regime, the rest in [-1, 1] (away from the pitch singularity at +-pi/2).
template <int IN>
std::vector<Eigen::Matrix<double, IN, 1>> randomPoints(int count) {
    std::mt19937 rng(20240613);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    std::vector<Eigen::Matrix<double, IN, 1>> points(static_cast<std::size_t>(count));
    for (auto& x : points) {
        for (int i = 0; i < IN; ++i)
            x(i) = uniform(rng);
        x(12) += 9.81;
    }
    return points;
}

template <int IN, int OUT, typename F, typename Analytic>
void checkAgainstAnalytic(const char* name) {
    DerivativesAD<IN, OUT> ad(F{});
    DerivativesCodegen<IN, OUT> cg(F{}, IN, OUT, codegen::DifferentiationMode::Auto, false);
    cg.compileJIT(name, ct_test::jitTestSettings());
    ASSERT_TRUE(cg.isCompiled());
    Eigen::Matrix<double, OUT, IN> J;
    int index = 0;
    for (const auto& x : randomPoints<IN>(20)) {
        Analytic{}(x, J);
        EXPECT_LT((ad.jacobian(x) - J).cwiseAbs().maxCoeff(), 1e-12)
            << name << " AD, point " << index;
        EXPECT_LT((cg.jacobian(x) - J).cwiseAbs().maxCoeff(), 1e-12)
            << name << " compiled, point " << index;
        ++index;
    }
}
}  // namespace

TEST(ReferenceFunctions, QuadrotorMatchesHandWrittenJacobian) {
    checkAgainstAnalytic<16, 12, ct_test::Quadrotor, ct_test::QuadrotorJacobian>(
        "ct_test_quadrotor_analytic");
}

TEST(ReferenceFunctions, LongChainMatchesHandWrittenJacobian) {
    checkAgainstAnalytic<48, 36, ct_test::LongChain, ct_test::LongChainJacobian>(
        "ct_test_long_chain_analytic");
}
