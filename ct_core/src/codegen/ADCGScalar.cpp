#include "ct/core/derivatives/codegen/ADCGScalar.h"

namespace ct {
namespace core {

using codegen::ExpressionGraph;
using codegen::Op;

int ADCGScalar::nodeIn(ExpressionGraph& graph) const {
    if (graph_ == nullptr)
        return graph.constant(value_);
    if (graph_ != &graph)
        throw ct::Error("ADCGScalar: values from two different traces were combined");
    return node_;
}

ExpressionGraph* ADCGScalar::commonGraph(const ADCGScalar& a, const ADCGScalar& b) {
    if (a.graph_ && b.graph_ && a.graph_ != b.graph_)
        throw ct::Error("ADCGScalar: values from two different traces were combined");
    return a.graph_ ? a.graph_ : b.graph_;
}

ADCGScalar ADCGScalar::apply(Op op, const ADCGScalar& a) {
    if (a.isConstant())
        return ADCGScalar(codegen::applyOp(op, a.value_, 0.0, 0.0));
    return ADCGScalar(a.graph_, a.graph_->unary(op, a.node_));
}

ADCGScalar ADCGScalar::apply(Op op, const ADCGScalar& a, const ADCGScalar& b) {
    ExpressionGraph* g = commonGraph(a, b);
    if (g == nullptr)
        return ADCGScalar(codegen::applyOp(op, a.value_, b.value_, 0.0));
    // Identities with a constant operand, decided before the constant is added to the graph.
    const bool aIs0 = a.isConstant() && a.value_ == 0.0, bIs0 = b.isConstant() && b.value_ == 0.0;
    const bool aIs1 = a.isConstant() && a.value_ == 1.0, bIs1 = b.isConstant() && b.value_ == 1.0;
    switch (op) {
        case Op::Add:
            if (aIs0)
                return b;
            if (bIs0)
                return a;
            break;
        case Op::Sub:
            if (bIs0)
                return a;
            break;
        case Op::Mul:
            if (aIs0 || bIs0)
                return ADCGScalar(0.0);
            if (aIs1)
                return b;
            if (bIs1)
                return a;
            break;
        case Op::Div:
            if (bIs1)
                return a;
            if (aIs0)
                return ADCGScalar(0.0);
            break;
        default:
            break;
    }
    return ADCGScalar(g, g->binary(op, a.nodeIn(*g), b.nodeIn(*g)));
}

ADCGScalar operator+(const ADCGScalar& a, const ADCGScalar& b) {
    return ADCGScalar::apply(Op::Add, a, b);
}
ADCGScalar operator-(const ADCGScalar& a, const ADCGScalar& b) {
    return ADCGScalar::apply(Op::Sub, a, b);
}
ADCGScalar operator*(const ADCGScalar& a, const ADCGScalar& b) {
    return ADCGScalar::apply(Op::Mul, a, b);
}
ADCGScalar operator/(const ADCGScalar& a, const ADCGScalar& b) {
    return ADCGScalar::apply(Op::Div, a, b);
}
ADCGScalar operator-(const ADCGScalar& a) {
    return ADCGScalar::apply(Op::Neg, a);
}

namespace {
ADCGCondition compare(Op op, const ADCGScalar& a, const ADCGScalar& b) {
    const ADCGScalar r = ADCGScalar::apply(op, a, b);
    if (r.isConstant())
        return ADCGCondition(r.constantValue() != 0.0);
    return ADCGCondition(r.graph(), r.nodeIn(*r.graph()));
}
}  // namespace

ADCGCondition operator>(const ADCGScalar& a, const ADCGScalar& b) {
    return compare(Op::Greater, a, b);
}
ADCGCondition operator>=(const ADCGScalar& a, const ADCGScalar& b) {
    return compare(Op::GreaterEqual, a, b);
}
ADCGCondition operator<(const ADCGScalar& a, const ADCGScalar& b) {
    return compare(Op::Less, a, b);
}
ADCGCondition operator<=(const ADCGScalar& a, const ADCGScalar& b) {
    return compare(Op::LessEqual, a, b);
}

bool operator==(const ADCGScalar& a, const ADCGScalar& b) {
    if (a.isConstant() && b.isConstant())
        return a.value_ == b.value_;
    return a.graph_ == b.graph_ && a.node_ == b.node_;
}

ADCGScalar sin(const ADCGScalar& x) {
    return ADCGScalar::apply(Op::Sin, x);
}
ADCGScalar cos(const ADCGScalar& x) {
    return ADCGScalar::apply(Op::Cos, x);
}
ADCGScalar tan(const ADCGScalar& x) {
    return ADCGScalar::apply(Op::Tan, x);
}
ADCGScalar exp(const ADCGScalar& x) {
    return ADCGScalar::apply(Op::Exp, x);
}
ADCGScalar log(const ADCGScalar& x) {
    return ADCGScalar::apply(Op::Log, x);
}
ADCGScalar sqrt(const ADCGScalar& x) {
    return ADCGScalar::apply(Op::Sqrt, x);
}
ADCGScalar abs(const ADCGScalar& x) {
    return ADCGScalar::apply(Op::Abs, x);
}
ADCGScalar fabs(const ADCGScalar& x) {
    return ADCGScalar::apply(Op::Abs, x);
}
ADCGScalar tanh(const ADCGScalar& x) {
    return ADCGScalar::apply(Op::Tanh, x);
}
ADCGScalar pow(const ADCGScalar& x, const ADCGScalar& y) {
    return ADCGScalar::apply(Op::Pow, x, y);
}
ADCGScalar atan2(const ADCGScalar& y, const ADCGScalar& x) {
    return ADCGScalar::apply(Op::Atan2, y, x);
}
ADCGScalar min(const ADCGScalar& a, const ADCGScalar& b) {
    return ADCGScalar::apply(Op::Min, a, b);
}
ADCGScalar max(const ADCGScalar& a, const ADCGScalar& b) {
    return ADCGScalar::apply(Op::Max, a, b);
}
ADCGScalar fmin(const ADCGScalar& a, const ADCGScalar& b) {
    return ADCGScalar::apply(Op::Min, a, b);
}
ADCGScalar fmax(const ADCGScalar& a, const ADCGScalar& b) {
    return ADCGScalar::apply(Op::Max, a, b);
}

ADCGScalar conditional(const ADCGCondition& c, const ADCGScalar& a, const ADCGScalar& b) {
    if (c.graph() == nullptr)
        return c.value() ? a : b;
    ExpressionGraph& g = *c.graph();
    return ADCGScalar(&g, g.select(c.node(), a.nodeIn(g), b.nodeIn(g)));
}

}  // namespace core
}  // namespace ct
