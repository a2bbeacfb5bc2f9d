#include "ct/core/derivatives/codegen/ExpressionGraph.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "ct/core/common/Error.h"

namespace ct {
namespace core {
namespace codegen {

const char* opName(Op op) {
    switch (op) {
        case Op::Constant:
            return "constant";
        case Op::Input:
            return "input";
        case Op::Add:
            return "+";
        case Op::Sub:
            return "-";
        case Op::Mul:
            return "*";
        case Op::Div:
            return "/";
        case Op::Neg:
            return "neg";
        case Op::Sin:
            return "sin";
        case Op::Cos:
            return "cos";
        case Op::Tan:
            return "tan";
        case Op::Exp:
            return "exp";
        case Op::Log:
            return "log";
        case Op::Sqrt:
            return "sqrt";
        case Op::Pow:
            return "pow";
        case Op::Abs:
            return "fabs";
        case Op::Atan2:
            return "atan2";
        case Op::Tanh:
            return "tanh";
        case Op::Min:
            return "fmin";
        case Op::Max:
            return "fmax";
        case Op::Greater:
            return ">";
        case Op::GreaterEqual:
            return ">=";
        case Op::Less:
            return "<";
        case Op::LessEqual:
            return "<=";
        case Op::Select:
            return "select";
    }
    return "?";
}

double applyOp(Op op, double a, double b, double c) {
    switch (op) {
        case Op::Add:
            return a + b;
        case Op::Sub:
            return a - b;
        case Op::Mul:
            return a * b;
        case Op::Div:
            return a / b;
        case Op::Neg:
            return -a;
        case Op::Sin:
            return std::sin(a);
        case Op::Cos:
            return std::cos(a);
        case Op::Tan:
            return std::tan(a);
        case Op::Exp:
            return std::exp(a);
        case Op::Log:
            return std::log(a);
        case Op::Sqrt:
            return std::sqrt(a);
        case Op::Pow:
            return std::pow(a, b);
        case Op::Abs:
            return std::fabs(a);
        case Op::Atan2:
            return std::atan2(a, b);
        case Op::Tanh:
            return std::tanh(a);
        case Op::Min:
            return std::fmin(a, b);
        case Op::Max:
            return std::fmax(a, b);
        case Op::Greater:
            return a > b ? 1.0 : 0.0;
        case Op::GreaterEqual:
            return a >= b ? 1.0 : 0.0;
        case Op::Less:
            return a < b ? 1.0 : 0.0;
        case Op::LessEqual:
            return a <= b ? 1.0 : 0.0;
        case Op::Select:
            return a != 0.0 ? b : c;
        case Op::Constant:
        case Op::Input:
            break;
    }
    throw ct::Error(std::string("ExpressionGraph: applyOp on a leaf node (") + opName(op) + ")");
}

std::size_t ExpressionGraph::KeyHash::operator()(const Key& k) const {
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the fields
    auto mix = [&h](std::uint64_t v) {
        for (int i = 0; i < 8; ++i) {
            h ^= (v >> (8 * i)) & 0xffu;
            h *= 1099511628211ull;
        }
    };
    mix(static_cast<std::uint64_t>(k.op));
    mix(static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.a)));
    mix(static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.b)));
    mix(static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.c)));
    mix(k.bits);
    return static_cast<std::size_t>(h);
}

ExpressionGraph::ExpressionGraph(int numInputs) : numInputs_(numInputs) {
    if (numInputs < 0)
        throw ct::Error("ExpressionGraph: the number of inputs must be >= 0");
    for (int i = 0; i < numInputs; ++i) {
        Node n;
        n.op = Op::Input;
        n.value = i;
        add(n);
    }
}

int ExpressionGraph::input(int index) const {
    if (index < 0 || index >= numInputs_) {
        std::ostringstream os;
        os << "ExpressionGraph::input: index " << index << " outside [0, " << numInputs_ << ")";
        throw ct::Error(os.str());
    }
    return index;  // inputs are the first nodes
}

int ExpressionGraph::add(const Node& n) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &n.value, sizeof(bits));
    const Key key{n.op, n.a, n.b, n.c, bits};
    auto it = index_.find(key);
    if (it != index_.end())
        return it->second;
    const int id = static_cast<int>(nodes_.size());
    nodes_.push_back(n);
    index_.emplace(key, id);
    return id;
}

int ExpressionGraph::constant(double value) {
    if (value == 0.0)
        value = 0.0;  // one zero: -0.0 and 0.0 merge
    Node n;
    n.op = Op::Constant;
    n.value = value;
    return add(n);
}

int ExpressionGraph::fold(Op op, int a, int b) {
    const double va = node(a).value;
    const double vb = b >= 0 ? node(b).value : 0.0;
    return constant(applyOp(op, va, vb, 0.0));
}

int ExpressionGraph::unary(Op op, int a) {
    if (isConstant(a))
        return fold(op, a, -1);
    if (op == Op::Neg && node(a).op == Op::Neg)
        return node(a).a;  // -(-x) = x
    Node n;
    n.op = op;
    n.a = a;
    return add(n);
}

int ExpressionGraph::binary(Op op, int a, int b) {
    if (isConstant(a) && isConstant(b))
        return fold(op, a, b);
    switch (op) {
        case Op::Add:
            if (isConstant(a, 0.0))
                return b;
            if (isConstant(b, 0.0))
                return a;
            break;
        case Op::Sub:
            if (isConstant(b, 0.0))
                return a;
            if (isConstant(a, 0.0))
                return unary(Op::Neg, b);
            if (a == b)
                return constant(0.0);
            break;
        case Op::Mul:
            // x * 0 = 0 as in every AD code generator: structural zeros stay zeros.
            if (isConstant(a, 0.0) || isConstant(b, 0.0))
                return constant(0.0);
            if (isConstant(a, 1.0))
                return b;
            if (isConstant(b, 1.0))
                return a;
            if (isConstant(a, -1.0))
                return unary(Op::Neg, b);
            if (isConstant(b, -1.0))
                return unary(Op::Neg, a);
            break;
        case Op::Div:
            if (isConstant(b, 1.0))
                return a;
            if (isConstant(a, 0.0))
                return constant(0.0);
            break;
        case Op::Pow:
            if (isConstant(b, 1.0))
                return a;
            if (isConstant(b, 0.0))
                return constant(1.0);
            break;
        default:
            break;
    }
    const bool commutative = op == Op::Add || op == Op::Mul || op == Op::Min || op == Op::Max;
    if (commutative && a > b)
        std::swap(a, b);
    Node n;
    n.op = op;
    n.a = a;
    n.b = b;
    return add(n);
}

int ExpressionGraph::select(int condition, int ifTrue, int ifFalse) {
    if (isConstant(condition))
        return node(condition).value != 0.0 ? ifTrue : ifFalse;
    if (ifTrue == ifFalse)
        return ifTrue;
    Node n;
    n.op = Op::Select;
    n.a = condition;
    n.b = ifTrue;
    n.c = ifFalse;
    return add(n);
}

void ExpressionGraph::evaluate(const double* x, std::vector<double>& values) const {
    values.resize(nodes_.size());
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
        const Node& n = nodes_[i];
        switch (n.op) {
            case Op::Constant:
                values[i] = n.value;
                break;
            case Op::Input:
                values[i] = x[static_cast<std::size_t>(n.value)];
                break;
            default: {
                const double a = values[static_cast<std::size_t>(n.a)];
                const double b = n.b >= 0 ? values[static_cast<std::size_t>(n.b)] : 0.0;
                const double c = n.c >= 0 ? values[static_cast<std::size_t>(n.c)] : 0.0;
                values[i] = applyOp(n.op, a, b, c);
            }
        }
    }
}

std::vector<std::vector<int>> ExpressionGraph::inputDependencies() const {
    std::vector<std::vector<int>> deps(nodes_.size());
    std::vector<int> merged;
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
        const Node& n = nodes_[i];
        if (n.op == Op::Input) {
            deps[i] = {static_cast<int>(n.value)};
            continue;
        }
        merged.clear();
        for (int child : {n.a, n.b, n.c}) {
            if (child < 0)
                continue;
            const auto& d = deps[static_cast<std::size_t>(child)];
            std::vector<int> out;
            std::set_union(merged.begin(), merged.end(), d.begin(), d.end(),
                           std::back_inserter(out));
            merged.swap(out);
        }
        deps[i] = merged;
    }
    return deps;
}

}  // namespace codegen
}  // namespace core
}  // namespace ct
