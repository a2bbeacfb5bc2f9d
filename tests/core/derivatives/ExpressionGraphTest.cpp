// The tracing scalar and graph differentiation against Eigen-AD derivatives and the function
// itself.
#include <ct/core/core.h>
#include <ct/core/derivatives/codegen/ADCGScalar.h>
#include <ct/core/derivatives/codegen/GraphDerivatives.h>
#include <gtest/gtest.h>

using namespace ct::core;
using namespace ct::core::codegen;

namespace {
// Uses every recorded operation once, written once for any scalar.
struct AllOps {
    template <typename T>
    void operator()(const Eigen::Matrix<T, 4, 1>& x, Eigen::Matrix<T, 3, 1>& y) const {
        using std::abs;
        using std::atan2;
        using std::cos;
        using std::exp;
        using std::log;
        using std::max;
        using std::min;
        using std::pow;
        using std::sin;
        using std::sqrt;
        using std::tan;
        using std::tanh;
        y(0) = sin(x(0)) * cos(x(1)) + tan(0.3 * x(2)) - exp(x(3) / 4.0) + log(2.0 + x(0) * x(0));
        y(1) = sqrt(1.0 + x(1) * x(1)) / (2.0 + x(2)) + atan2(x(0), 1.0 + x(1) * x(1));
        y(2) = tanh(x(0) - x(3)) + min(x(0), x(1)) * max(x(2), x(3)) - x(2) * (-x(1)) +
               conditional(x(0) > x(1), T(x(2) * x(2)), T(x(3)));
    }
};

template <int N, int M, typename F>
struct Trace {
    ExpressionGraph graph{N};
    std::vector<int> outputs;
    explicit Trace(F f) {
        Eigen::Matrix<ADCGScalar, N, 1> x;
        for (int i = 0; i < N; ++i)
            x(i) = ADCGScalar(&graph, graph.input(i));
        Eigen::Matrix<ADCGScalar, M, 1> y;
        f(x, y);
        for (int k = 0; k < M; ++k)
            outputs.push_back(y(k).nodeIn(graph));
    }
    Eigen::Matrix<double, M, 1> value(const Eigen::Matrix<double, N, 1>& x) const {
        std::vector<double> v;
        graph.evaluate(x.data(), v);
        Eigen::Matrix<double, M, 1> y;
        for (int k = 0; k < M; ++k)
            y(k) = v[static_cast<std::size_t>(outputs[static_cast<std::size_t>(k)])];
        return y;
    }
    Eigen::Matrix<double, M, N> dense(const SparseNodes& s, const std::vector<double>& v) const {
        Eigen::Matrix<double, M, N> J = Eigen::Matrix<double, M, N>::Zero();
        for (std::size_t e = 0; e < s.size(); ++e)
            J(s.rows[e], s.cols[e]) = v[static_cast<std::size_t>(s.nodes[e])];
        return J;
    }
};

// Also compares the conditional's two branches: x0 > x1 at kXa, x0 < x1 at kXb.
const Eigen::Vector4d kXa(0.9, -0.4, 0.7, -1.2);
const Eigen::Vector4d kXb(-0.3, 0.8, -0.5, 0.6);
}  // namespace

TEST(ExpressionGraph, TracedValuesEqualTheDoubleFunction) {
    Trace<4, 3, AllOps> trace(AllOps{});
    for (const Eigen::Vector4d& x : {kXa, kXb}) {
        Eigen::Vector3d y;
        AllOps{}(x, y);
        EXPECT_LT((trace.value(x) - y).cwiseAbs().maxCoeff(), 1e-15);
    }
}

TEST(ExpressionGraph, ForwardAndReverseJacobiansMatchAD) {
    for (DifferentiationMode mode : {DifferentiationMode::Forward, DifferentiationMode::Reverse}) {
        Trace<4, 3, AllOps> trace(AllOps{});
        const SparseNodes J = buildJacobian(trace.graph, trace.outputs, 4, mode);
        DerivativesAD<4, 3> ad(AllOps{});
        for (const Eigen::Vector4d& x : {kXa, kXb}) {
            std::vector<double> v;
            trace.graph.evaluate(x.data(), v);
            const Eigen::Matrix<double, 3, 4> Jg = trace.dense(J, v);
            EXPECT_LT((Jg - ad.jacobian(x)).cwiseAbs().maxCoeff(), 1e-12)
                << (mode == DifferentiationMode::Forward ? "forward" : "reverse");
        }
    }
}

TEST(ExpressionGraph, HessianMatchesNestedAD) {
    // The weights are extra graph inputs after x.
    ExpressionGraph graph(7);
    Eigen::Matrix<ADCGScalar, 4, 1> x;
    for (int i = 0; i < 4; ++i)
        x(i) = ADCGScalar(&graph, graph.input(i));
    Eigen::Matrix<ADCGScalar, 3, 1> y;
    AllOps{}(x, y);
    std::vector<int> outputs, weights;
    for (int k = 0; k < 3; ++k) {
        outputs.push_back(y(k).nodeIn(graph));
        weights.push_back(graph.input(4 + k));
    }
    const SparseNodes H = buildHessian(graph, outputs, weights, 4);
    DerivativesAD<4, 3> ad(AllOps{});
    const Eigen::Vector3d w(0.5, -1.5, 2.0);
    for (const Eigen::Vector4d& xv : {kXa, kXb}) {
        Eigen::Matrix<double, 7, 1> in;
        in << xv, w;
        std::vector<double> v;
        graph.evaluate(in.data(), v);
        Eigen::Matrix4d Hg = Eigen::Matrix4d::Zero();
        for (std::size_t e = 0; e < H.size(); ++e) {
            EXPECT_GE(H.rows[e], H.cols[e]);
            Hg(H.rows[e], H.cols[e]) = Hg(H.cols[e], H.rows[e]) =
                v[static_cast<std::size_t>(H.nodes[e])];
        }
        EXPECT_LT((Hg - ad.hessian(xv, w)).cwiseAbs().maxCoeff(), 1e-11);
    }
}

TEST(ExpressionGraph, PowAndAbsMatchNumericalDifferences) {
    // Eigen's AD has no pow(AD, AD), and its nested AD no pow or abs: check those against central
    // differences.
    auto f = [](const auto& x, auto& y) {
        using std::abs;
        using std::pow;
        y(0) = pow(2.0 + x(0) * x(0), x(1)) + pow(1.5 + x(1) * x(1), 1.3) + abs(x(0) - 2.0);
    };
    Trace<2, 1, decltype(f)> trace(f);
    const SparseNodes J = buildJacobian(trace.graph, trace.outputs, 2);
    DerivativesNumDiff<2, 1> nd([](const Eigen::Vector2d& x, Eigen::Matrix<double, 1, 1>& y) {
        y(0) = std::pow(2.0 + x(0) * x(0), x(1)) + std::pow(1.5 + x(1) * x(1), 1.3) +
               std::abs(x(0) - 2.0);
    });
    const Eigen::Vector2d x(0.7, 1.6);
    std::vector<double> v;
    trace.graph.evaluate(x.data(), v);
    EXPECT_LT((trace.dense(J, v) - nd.jacobian(x)).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(ExpressionGraph, SparsityIsStructural) {
    // y0 = x0 x1, y1 = sin(x2), y2 = x3 + 0 * x0 (the product with zero is not recorded).
    auto f = [](const auto& x, auto& y) {
        using std::sin;
        y(0) = x(0) * x(1);
        y(1) = sin(x(2));
        y(2) = x(3) + 0.0 * x(0);
    };
    Trace<4, 3, decltype(f)> trace(f);
    const SparseNodes J = buildJacobian(trace.graph, trace.outputs, 4);
    Eigen::Matrix<bool, 3, 4> pattern = Eigen::Matrix<bool, 3, 4>::Constant(false);
    for (std::size_t e = 0; e < J.size(); ++e)
        pattern(J.rows[e], J.cols[e]) = true;
    Eigen::Matrix<bool, 3, 4> expected;
    expected << true, true, false, false,  //
        false, false, true, false,         //
        false, false, false, true;
    EXPECT_EQ(pattern, expected);
}

TEST(ExpressionGraph, JacobianOfAnOutputThatIsAnEarlierInput) {
    // g(x) = [x_0] w.r.t. x_0..x_2: the output is input node 0, below inputs 1 and 2. The forward
    // sweep once sized its tangents by the last output node and wrote past them for x_1 and x_2.
    auto f = [](const auto& x, auto& y) { y(0) = x(0); };
    for (DifferentiationMode mode :
         {DifferentiationMode::Forward, DifferentiationMode::Reverse, DifferentiationMode::Auto}) {
        Trace<3, 1, decltype(f)> trace(f);
        ASSERT_EQ(trace.outputs, std::vector<int>{0});
        const SparseNodes J = buildJacobian(trace.graph, trace.outputs, 3, mode);
        const Eigen::Vector3d x(0.4, -1.3, 2.1);
        std::vector<double> v;
        trace.graph.evaluate(x.data(), v);
        EXPECT_EQ(trace.dense(J, v), Eigen::RowVector3d(1.0, 0.0, 0.0))
            << "mode " << static_cast<int>(mode);
        EXPECT_EQ(J.size(), 1u);
    }
}

TEST(ExpressionGraph, MergesCommonSubexpressionsAndFoldsConstants) {
    ExpressionGraph g(2);
    const ADCGScalar a(&g, g.input(0)), b(&g, g.input(1));
    using std::sin;
    const ADCGScalar s1 = sin(a * b);
    const std::size_t before = g.size();
    const ADCGScalar s2 = sin(b * a);  // commutative product: the same nodes
    EXPECT_EQ(g.size(), before);
    EXPECT_TRUE(s1 == s2);
    const ADCGScalar same = (s1 * 1.0 + 0.0) - ADCGScalar(0.0);
    EXPECT_EQ(g.size(), before);
    EXPECT_TRUE(same == s1);
    // Operations on constants are computed, not recorded.
    const ADCGScalar folded = sin(ADCGScalar(0.5)) * 2.0;
    EXPECT_TRUE(folded.isConstant());
    EXPECT_DOUBLE_EQ(folded.constantValue(), 2.0 * std::sin(0.5));
    EXPECT_EQ(g.size(), before);
}

TEST(ExpressionGraph, BranchingOnATracedValueFailsLoudly) {
    ExpressionGraph g(1);
    const ADCGScalar x(&g, g.input(0));
    try {
        if (x > 0.0)
            FAIL() << "the branch must not be taken silently";
        FAIL() << "expected ct::Error";
    } catch (const ct::Error& e) {
        EXPECT_NE(std::string(e.what()).find("conditional"), std::string::npos);
    }
    EXPECT_THROW((void)x.constantValue(), ct::Error);
    // Between constants a comparison is an ordinary boolean.
    EXPECT_TRUE(static_cast<bool>(ADCGScalar(2.0) > ADCGScalar(1.0)));
    // Values of two traces cannot be mixed.
    ExpressionGraph other(1);
    const ADCGScalar y(&other, other.input(0));
    EXPECT_THROW((void)(x + y), ct::Error);
}
