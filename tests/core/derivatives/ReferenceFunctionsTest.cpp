// The three engines agree on a rotation-heavy 12-state quadrotor and a 36-state function with long
// dependency chains: AD and generated code to 1e-12, central differences to 1e-6.
#include <ct/core/core.h>
#include <gtest/gtest.h>

#include "ReferenceFunctions.h"

using namespace ct::core;

namespace {
codegen::JitSettings testSettings() {
    codegen::JitSettings s;
    s.cacheDir = ::testing::TempDir() + "ct-jit-cache-test";
    return s;
}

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
    cg.compileJIT(name, testSettings());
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
