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

// A derivative held as coef * base without forming the product. The base is a derivative formed
// at a node with several users (or an output); coef is the sum over paths from there of products
// of local partials, which is the same for every sweep, so the graph's sub-expression merging
// computes it once for all of them and each sweep pays one multiplication per formed node instead
// of one per operation. E.g. for c_i = sin(c_{i-1} + x) k + u c_{i-1} the tangent becomes
// (cos(.) k + u) * t_{i-1}, as one would write it by hand.
struct Scaled {
    int coef = -1;  // < 0: structurally zero
    int base = -1;
};

// Adds coef * base to a sum of scaled terms, merging terms with the same base.
void addTerm(ExpressionGraph& g, std::vector<Scaled>& terms, int coef, int base) {
    if (g.isConstant(coef, 0.0))
        return;
    for (Scaled& t : terms)
        if (t.base == base) {
            t.coef = g.binary(Op::Add, t.coef, coef);
            return;
        }
    terms.push_back({coef, base});
}

// The sum of the terms as one scaled value: kept as coef * base if they share a base, else formed.
Scaled combine(ExpressionGraph& g, const std::vector<Scaled>& terms) {
    if (terms.empty())
        return {};
    if (terms.size() == 1)
        return g.isConstant(terms[0].coef, 0.0) ? Scaled{} : terms[0];
    int acc = -1;
    for (const Scaled& t : terms) {
        const int term = g.binary(Op::Mul, t.coef, t.base);
        acc = acc < 0 ? term : g.binary(Op::Add, acc, term);
    }
    return {g.constant(1.0), acc};
}

int materialize(ExpressionGraph& g, const Scaled& s) {
    return s.coef < 0 ? -1 : g.binary(Op::Mul, s.coef, s.base);
}

// Nodes whose derivative is formed rather than kept scaled: those with several users (where
// forward tangents fan out and adjoints meet) and the given outputs.
std::vector<char> formedNodes(const ExpressionGraph& g, const std::vector<int>& outputs,
                              int lastNode) {
    std::vector<int> users(static_cast<std::size_t>(lastNode) + 1, 0);
    for (int i = 0; i <= lastNode; ++i) {
        const Node& n = g.node(i);
        for (int c : {n.a, n.b, n.c})
            if (c >= 0)
                ++users[static_cast<std::size_t>(c)];
    }
    std::vector<char> formed(users.size(), 0);
    for (std::size_t i = 0; i < users.size(); ++i)
        formed[i] = users[i] > 1;
    for (int out : outputs)
        formed[static_cast<std::size_t>(out)] = 1;
    return formed;
}

// Forward sweep for `input`: tangent[j] = d node j / d input, for nodes that depend on it.
std::vector<Scaled> forwardSweep(ExpressionGraph& g, int input, int lastNode,
                                 const std::vector<char>& formed) {
    // An output may be an input node of lower index than `input` (g_k = x_0): size for both.
    std::vector<Scaled> tangent(static_cast<std::size_t>(std::max(lastNode, input)) + 1);
    const int one = g.constant(1.0);
    tangent[static_cast<std::size_t>(input)] = {one, one};
    std::vector<Scaled> terms;
    for (int i = 0; i <= lastNode; ++i) {
        const Node n = g.node(i);
        if (n.op == Op::Input || n.op == Op::Constant)
            continue;
        // d node_i = sum over operands of (partial * tangent of operand): reuse localPartials with
        // a unit seed, then weight each contribution by the operand's tangent.
        terms.clear();
        localPartials(g, i, one, [&](int child, int partial) {
            const Scaled& t = tangent[static_cast<std::size_t>(child)];
            if (t.coef >= 0)
                addTerm(g, terms, g.binary(Op::Mul, partial, t.coef), t.base);
        });
        Scaled t = combine(g, terms);
        if (t.coef >= 0 && formed[static_cast<std::size_t>(i)])
            t = {one, materialize(g, t)};
        tangent[static_cast<std::size_t>(i)] = t;
    }
    return tangent;
}

// Reverse sweep from `output`: adjoint[j] = d output / d input j for the inputs it reaches (the
// first nodes of the graph); -1 elsewhere.
std::vector<int> reverseSweep(ExpressionGraph& g, int output, const std::vector<char>& formed) {
    std::vector<int> adjoint(static_cast<std::size_t>(output) + 1, -1);
    std::vector<std::vector<Scaled>> pending(static_cast<std::size_t>(output) + 1);
    const int one = g.constant(1.0);
    pending[static_cast<std::size_t>(output)].push_back({one, one});
    for (int i = output; i >= 0; --i) {
        std::vector<Scaled>& terms = pending[static_cast<std::size_t>(i)];
        if (terms.empty())
            continue;
        Scaled a = combine(g, terms);
        std::vector<Scaled>().swap(terms);
        if (a.coef < 0)
            continue;
        if (g.node(i).op == Op::Input) {
            adjoint[static_cast<std::size_t>(i)] = materialize(g, a);
            continue;
        }
        if (formed[static_cast<std::size_t>(i)])
            a = {one, materialize(g, a)};
        localPartials(g, i, one, [&](int child, int partial) {
            addTerm(g, pending[static_cast<std::size_t>(child)], g.binary(Op::Mul, partial, a.coef),
                    a.base);
        });
    }
    return adjoint;
}

// Operation nodes that evaluating `nodes` runs (what the emitted code contains).
std::size_t liveOperations(const ExpressionGraph& g, const std::vector<int>& nodes) {
    std::vector<char> live(g.size(), 0);
    for (int n : nodes)
        live[static_cast<std::size_t>(n)] = 1;
    std::size_t count = 0;
    for (std::size_t i = g.size(); i-- > 0;) {
        if (!live[i])
            continue;
        const Node& n = g.node(static_cast<int>(i));
        if (n.op == Op::Input || n.op == Op::Constant)
            continue;
        ++count;
        for (int c : {n.a, n.b, n.c})
            if (c >= 0)
                live[static_cast<std::size_t>(c)] = 1;
    }
    return count;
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
    if (mode == DifferentiationMode::Auto) {
        // Which mode is cheaper depends on the function's structure more than on its shape
        // (forward wins on the 36-output, 48-input chain), so build both and keep the smaller.
        ExpressionGraph reverseGraph = g;
        SparseNodes reverse =
            buildJacobian(reverseGraph, outputs, numInputs, DifferentiationMode::Reverse);
        SparseNodes forward = buildJacobian(g, outputs, numInputs, DifferentiationMode::Forward);
        if (liveOperations(reverseGraph, reverse.nodes) < liveOperations(g, forward.nodes)) {
            g = std::move(reverseGraph);
            return reverse;
        }
        return forward;
    }
    SparseNodes J;
    if (mode == DifferentiationMode::Reverse) {
        int last = -1;
        for (int out : outputs)
            last = std::max(last, out);
        const std::vector<char> formed = formedNodes(g, {}, last);
        for (std::size_t k = 0; k < outputs.size(); ++k) {
            const std::vector<int> adjoint = reverseSweep(g, outputs[k], formed);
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
        // Column by column, so that each sweep's nodes come together in the graph.
        const std::vector<char> formed = formedNodes(g, outputs, last);
        std::vector<std::vector<int>> columns(static_cast<std::size_t>(numInputs));
        for (int i = 0; i < numInputs; ++i) {
            const std::vector<Scaled> tangent = forwardSweep(g, i, last, formed);
            for (int out : outputs)
                columns[static_cast<std::size_t>(i)].push_back(
                    materialize(g, tangent[static_cast<std::size_t>(out)]));
        }
        // Emit row-major, like the reverse sweep, so both modes order entries alike.
        for (std::size_t k = 0; k < outputs.size(); ++k)
            for (int i = 0; i < numInputs; ++i) {
                const int t = columns[static_cast<std::size_t>(i)][k];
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
    const std::vector<int> adjoint = reverseSweep(g, weighted, formedNodes(g, {}, weighted));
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
