#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace ct {
namespace core {
namespace codegen {

//! The operations an expression graph records.
enum class Op : std::uint8_t {
    Constant,
    Input,
    Add,
    Sub,
    Mul,
    Div,
    Neg,
    Sin,
    Cos,
    Tan,
    Exp,
    Log,
    Sqrt,
    Pow,
    Abs,
    Atan2,
    Tanh,
    Min,
    Max,
    Greater,  // 1 if a > b else 0
    GreaterEqual,
    Less,
    LessEqual,
    Select  // a != 0 ? b : c
};

//! The C spelling of an operation (for messages and code emission).
const char* opName(Op op);

//! One node: an operation on earlier nodes (a, b, c), a constant value, or an input index.
struct Node {
    Op op;
    std::int32_t a = -1, b = -1, c = -1;
    double value = 0.0;  // Constant: the value; Input: the input index
};

/**
 * @brief A directed acyclic graph of scalar operations, recorded by tracing a function on
 * ADCGScalar, in topological order (every node refers only to earlier ones).
 *
 * Adding a node merges it with an identical existing one (common sub-expressions), folds
 * operations on constants and applies exact algebraic identities (x + 0, x * 1, x * 0, -(-x), ...),
 * so the graph is already simplified when derivatives and code are built from it.
 * Usage: `ExpressionGraph g(2); int s = g.binary(Op::Add, g.input(0), g.input(1));`
 */
class ExpressionGraph {
public:
    explicit ExpressionGraph(int numInputs);

    int numInputs() const { return numInputs_; }
    std::size_t size() const { return nodes_.size(); }
    const Node& node(int i) const { return nodes_[static_cast<std::size_t>(i)]; }

    int input(int index) const;
    int constant(double value);
    int unary(Op op, int a);
    int binary(Op op, int a, int b);
    int select(int condition, int ifTrue, int ifFalse);

    bool isConstant(int i) const { return node(i).op == Op::Constant; }
    bool isConstant(int i, double value) const { return isConstant(i) && node(i).value == value; }

    //! Evaluates every node for input x (the reference interpreter; values.size() == size()).
    void evaluate(const double* x, std::vector<double>& values) const;

    //! Which inputs each node depends on, as sorted index lists (structural sparsity).
    std::vector<std::vector<int>> inputDependencies() const;

private:
    struct Key {
        Op op;
        std::int32_t a, b, c;
        std::uint64_t bits;
        bool operator==(const Key& o) const {
            return op == o.op && a == o.a && b == o.b && c == o.c && bits == o.bits;
        }
    };
    struct KeyHash {
        std::size_t operator()(const Key& k) const;
    };

    int add(const Node& n);
    int fold(Op op, int a, int b);

    int numInputs_;
    std::vector<Node> nodes_;
    std::unordered_map<Key, int, KeyHash> index_;
};

//! Applies one operation to values (the semantics shared by folding, the interpreter and tests).
double applyOp(Op op, double a, double b, double c);

}  // namespace codegen
}  // namespace core
}  // namespace ct
