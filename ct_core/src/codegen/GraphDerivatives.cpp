#include "ct/core/derivatives/codegen/GraphDerivatives.h"

#include <sstream>

#include "ct/core/common/Error.h"

namespace ct {
namespace core {
namespace codegen {

namespace {

// The partial derivatives of node i with respect to its operands, times a seed, handed to `emit`
// as (operand, contribution) pairs. Used by both sweep directions.
template <typename Emit>
void localPartials(ExpressionGraph& g, int i, int seed, Emit&& emit) {
    const Node n = g.node(i);
    auto mul = [&](int x, int y) { return g.binary(Op::Mul, x, y); };
    auto div = [&](int x, int y) { return g.binary(Op::Div, x, y); };
    auto neg = [&](int x) { return g.unary(Op::Neg, x); };
    auto c = [&](double v) { return g.constant(v); };
    const int zero = c(0.0);
    switch (n.op) {
        case Op::Constant:
        case Op::Input:
        case Op::Greater:
        case Op::GreaterEqual:
        case Op::Less:
        case Op::LessEqual:
            return;
        case Op::Add:
            emit(n.a, seed);
            emit(n.b, seed);
            return;
        case Op::Sub:
            emit(n.a, seed);
            emit(n.b, neg(seed));
            return;
        case Op::Mul:
            emit(n.a, mul(seed, n.b));
            emit(n.b, mul(seed, n.a));
            return;
        case Op::Div:  // d(a/b) = da / b - (a/b) db / b
            emit(n.a, div(seed, n.b));
            emit(n.b, neg(div(mul(seed, i), n.b)));
            return;
        case Op::Neg:
            emit(n.a, neg(seed));
            return;
        case Op::Sin:
            emit(n.a, mul(seed, g.unary(Op::Cos, n.a)));
            return;
        case Op::Cos:
            emit(n.a, neg(mul(seed, g.unary(Op::Sin, n.a))));
            return;
        case Op::Tan:
            emit(n.a, mul(seed, g.binary(Op::Add, c(1.0), mul(i, i))));
            return;
        case Op::Exp:
            emit(n.a, mul(seed, i));
            return;
        case Op::Log:
            emit(n.a, div(seed, n.a));
            return;
        case Op::Sqrt:
            emit(n.a, div(mul(seed, c(0.5)), i));
            return;
        case Op::Tanh:
            emit(n.a, mul(seed, g.binary(Op::Sub, c(1.0), mul(i, i))));
            return;
        case Op::Abs:  // sign(a), with sign(0) = 1
            emit(n.a, mul(seed, g.select(g.binary(Op::GreaterEqual, n.a, zero), c(1.0), c(-1.0))));
            return;
        case Op::Pow: {
            // d(a^b) = b a^(b-1) da + a^b log(a) db
            const int bMinus1 = g.binary(Op::Sub, n.b, c(1.0));
            emit(n.a, mul(seed, mul(n.b, g.binary(Op::Pow, n.a, bMinus1))));
            if (!g.isConstant(n.b))
                emit(n.b, mul(seed, mul(i, g.unary(Op::Log, n.a))));
            return;
        }
        case Op::Atan2: {  // atan2(a, b): da b / (a^2 + b^2) - db a / (a^2 + b^2)
            const int r2 = g.binary(Op::Add, mul(n.a, n.a), mul(n.b, n.b));
            emit(n.a, div(mul(seed, n.b), r2));
            emit(n.b, neg(div(mul(seed, n.a), r2)));
            return;
        }
        case Op::Min:
        case Op::Max: {
            const int aWins =
                g.binary(n.op == Op::Min ? Op::LessEqual : Op::GreaterEqual, n.a, n.b);
            emit(n.a, g.select(aWins, seed, zero));
            emit(n.b, g.select(aWins, zero, seed));
            return;
        }
        case Op::Select:
            emit(n.b, g.select(n.a, seed, zero));
            emit(n.c, g.select(n.a, zero, seed));
            return;
    }
}

// Reverse sweep from `output`: adjoint[j] = d output / d node j, for every node j it reaches.
std::vector<int> reverseSweep(ExpressionGraph& g, int output) {
    std::vector<int> adjoint(static_cast<std::size_t>(output) + 1, -1);
    adjoint[static_cast<std::size_t>(output)] = g.constant(1.0);
    for (int i = output; i >= 0; --i) {
        const int seed = adjoint[static_cast<std::size_t>(i)];
        if (seed < 0 || g.isConstant(seed, 0.0))
            continue;
        localPartials(g, i, seed, [&](int child, int contribution) {
            int& a = adjoint[static_cast<std::size_t>(child)];
            a = a < 0 ? contribution : g.binary(Op::Add, a, contribution);
        });
    }
    return adjoint;
}

// Forward sweep for `input`: tangent[j] = d node j / d input, for nodes that depend on it.
std::vector<int> forwardSweep(ExpressionGraph& g, int input, int lastNode) {
    std::vector<int> tangent(static_cast<std::size_t>(lastNode) + 1, -1);
    tangent[static_cast<std::size_t>(input)] = g.constant(1.0);
    for (int i = 0; i <= lastNode; ++i) {
        const Node n = g.node(i);
        if (n.op == Op::Input || n.op == Op::Constant)
            continue;
        // d node_i = sum over operands of (partial * tangent of operand): reuse localPartials with
        // a unit seed, then weight each contribution by the operand's tangent.
        int acc = -1;
        localPartials(g, i, g.constant(1.0), [&](int child, int partial) {
            const int t = tangent[static_cast<std::size_t>(child)];
            if (t < 0)
                return;
            const int term = g.binary(Op::Mul, partial, t);
            acc = acc < 0 ? term : g.binary(Op::Add, acc, term);
        });
        tangent[static_cast<std::size_t>(i)] = acc;
    }
    return tangent;
}

bool isStructuralZero(const ExpressionGraph& g, int node) {
    return node < 0 || g.isConstant(node, 0.0);
}

}  // namespace

SparseNodes buildJacobian(ExpressionGraph& g, const std::vector<int>& outputs, int numInputs,
                          DifferentiationMode mode) {
    if (numInputs < 0 || numInputs > g.numInputs()) {
        std::ostringstream os;
        os << "buildJacobian: numInputs " << numInputs << " outside [0, " << g.numInputs() << "]";
        throw ct::Error(os.str());
    }
    for (int out : outputs)
        if (out < 0 || static_cast<std::size_t>(out) >= g.size())
            throw ct::Error("buildJacobian: an output is not a node of the graph");
    if (mode == DifferentiationMode::Auto)
        mode = outputs.size() < static_cast<std::size_t>(numInputs) ? DifferentiationMode::Reverse
                                                                    : DifferentiationMode::Forward;
    SparseNodes J;
    if (mode == DifferentiationMode::Reverse) {
        for (std::size_t k = 0; k < outputs.size(); ++k) {
            const std::vector<int> adjoint = reverseSweep(g, outputs[k]);
            for (int i = 0; i < numInputs && static_cast<std::size_t>(i) < adjoint.size(); ++i) {
                if (isStructuralZero(g, adjoint[static_cast<std::size_t>(i)]))
                    continue;
                J.rows.push_back(static_cast<int>(k));
                J.cols.push_back(i);
                J.nodes.push_back(adjoint[static_cast<std::size_t>(i)]);
            }
        }
    } else {
        int last = -1;
        for (int out : outputs)
            last = std::max(last, out);
        std::vector<std::vector<int>> columns(static_cast<std::size_t>(numInputs));
        for (int i = 0; i < numInputs; ++i)
            columns[static_cast<std::size_t>(i)] = forwardSweep(g, i, last);
        // Emit row-major, like the reverse sweep, so both modes order entries alike.
        for (std::size_t k = 0; k < outputs.size(); ++k)
            for (int i = 0; i < numInputs; ++i) {
                const int t =
                    columns[static_cast<std::size_t>(i)][static_cast<std::size_t>(outputs[k])];
                if (isStructuralZero(g, t))
                    continue;
                J.rows.push_back(static_cast<int>(k));
                J.cols.push_back(i);
                J.nodes.push_back(t);
            }
    }
    return J;
}

SparseNodes buildHessian(ExpressionGraph& g, const std::vector<int>& outputs,
                         const std::vector<int>& weights, int numInputs) {
    if (weights.size() != outputs.size()) {
        std::ostringstream os;
        os << "buildHessian: " << weights.size() << " weights for " << outputs.size() << " outputs";
        throw ct::Error(os.str());
    }
    int weighted = g.constant(0.0);
    for (std::size_t k = 0; k < outputs.size(); ++k)
        weighted = g.binary(Op::Add, weighted, g.binary(Op::Mul, weights[k], outputs[k]));
    // The gradient of the weighted sum, then its Jacobian: forward over reverse on the graph.
    const std::vector<int> adjoint = reverseSweep(g, weighted);
    std::vector<int> gradient(static_cast<std::size_t>(numInputs));
    for (int i = 0; i < numInputs; ++i) {
        const int a = static_cast<std::size_t>(i) < adjoint.size()
                          ? adjoint[static_cast<std::size_t>(i)]
                          : -1;
        gradient[static_cast<std::size_t>(i)] = a < 0 ? g.constant(0.0) : a;
    }
    const SparseNodes full = buildJacobian(g, gradient, numInputs, DifferentiationMode::Reverse);
    SparseNodes H;
    for (std::size_t e = 0; e < full.size(); ++e) {
        if (full.rows[e] < full.cols[e])
            continue;  // symmetric: keep the lower triangle
        H.rows.push_back(full.rows[e]);
        H.cols.push_back(full.cols[e]);
        H.nodes.push_back(full.nodes[e]);
    }
    return H;
}

}  // namespace codegen
}  // namespace core
}  // namespace ct
