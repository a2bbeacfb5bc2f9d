#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>

#include "../../common/Error.h"
#include "../../common/ScalarTraits.h"
#include "ExpressionGraph.h"

namespace ct {
namespace core {

class ADCGScalar;

/**
 * @brief The result of comparing traced values: usable in ct::core::conditional(), but a branch
 * on it (`if (x > y)`) throws, because a recorded graph cannot follow one side of a branch.
 *
 * Comparisons of two constants stay plain booleans. Usage: `conditional(x > y, x, y)`
 */
class ADCGCondition {
public:
    ADCGCondition(bool value) : graph_(nullptr), node_(-1), value_(value) {}
    ADCGCondition(codegen::ExpressionGraph* graph, int node)
        : graph_(graph), node_(node), value_(false) {}

    //! Only for conditions between constants; a traced one throws (see the class comment).
    explicit operator bool() const {
        if (graph_ != nullptr) {
            throw ct::Error(
                "ADCGScalar: a branch on a traced value (if, ?:, std::max, Eigen's normalized(), "
                "...) cannot be recorded for code generation; use ct::core::conditional(x > y, a, "
                "b), or ct::core::min/max");
        }
        return value_;
    }
    codegen::ExpressionGraph* graph() const { return graph_; }
    int node() const { return node_; }
    bool value() const { return value_; }

private:
    codegen::ExpressionGraph* graph_;
    int node_;
    bool value_;
};

/**
 * @brief The tracing scalar: running a function on ADCGScalar records its operations in an
 * ExpressionGraph, from which derivatives and C code are generated.
 *
 * A value is either a constant (no graph) or a node of one graph; operations between constants
 * are computed at once, so only the work that depends on the inputs is recorded. Math functions
 * are found by ADL: write `using std::sin; sin(x)`. Usage: `MySystem<ct::core::ADCGScalar> traced;`
 */
class ADCGScalar {
public:
    ADCGScalar() : graph_(nullptr), node_(-1), value_(0.0) {}
    ADCGScalar(double value) : graph_(nullptr), node_(-1), value_(value) {}
    ADCGScalar(int value) : ADCGScalar(static_cast<double>(value)) {}
    //! The value of node `node` of graph `graph`.
    ADCGScalar(codegen::ExpressionGraph* graph, int node)
        : graph_(graph), node_(node), value_(0.0) {}

    bool isConstant() const { return graph_ == nullptr; }
    //! The value of a constant; throws for a traced value (its value is not known while tracing).
    double constantValue() const {
        if (!isConstant())
            throw ct::Error("ADCGScalar::constantValue: the value is traced, not a constant");
        return value_;
    }
    codegen::ExpressionGraph* graph() const { return graph_; }
    //! This value's node in `graph` (constants are added to it on demand).
    int nodeIn(codegen::ExpressionGraph& graph) const;

    ADCGScalar& operator+=(const ADCGScalar& o) { return *this = *this + o; }
    ADCGScalar& operator-=(const ADCGScalar& o) { return *this = *this - o; }
    ADCGScalar& operator*=(const ADCGScalar& o) { return *this = *this * o; }
    ADCGScalar& operator/=(const ADCGScalar& o) { return *this = *this / o; }

    friend ADCGScalar operator+(const ADCGScalar& a, const ADCGScalar& b);
    friend ADCGScalar operator-(const ADCGScalar& a, const ADCGScalar& b);
    friend ADCGScalar operator*(const ADCGScalar& a, const ADCGScalar& b);
    friend ADCGScalar operator/(const ADCGScalar& a, const ADCGScalar& b);
    friend ADCGScalar operator-(const ADCGScalar& a);
    friend ADCGScalar operator+(const ADCGScalar& a) { return a; }

    friend ADCGCondition operator>(const ADCGScalar& a, const ADCGScalar& b);
    friend ADCGCondition operator>=(const ADCGScalar& a, const ADCGScalar& b);
    friend ADCGCondition operator<(const ADCGScalar& a, const ADCGScalar& b);
    friend ADCGCondition operator<=(const ADCGScalar& a, const ADCGScalar& b);
    //! Equality compares the recorded expressions (same node), not values.
    friend bool operator==(const ADCGScalar& a, const ADCGScalar& b);
    friend bool operator!=(const ADCGScalar& a, const ADCGScalar& b) { return !(a == b); }

    //! Applies a recorded operation; the building block of the math functions below.
    static ADCGScalar apply(codegen::Op op, const ADCGScalar& a);
    static ADCGScalar apply(codegen::Op op, const ADCGScalar& a, const ADCGScalar& b);

private:
    static codegen::ExpressionGraph* commonGraph(const ADCGScalar& a, const ADCGScalar& b);

    codegen::ExpressionGraph* graph_;
    int node_;
    double value_;
};

ADCGScalar sin(const ADCGScalar& x);
ADCGScalar cos(const ADCGScalar& x);
ADCGScalar tan(const ADCGScalar& x);
ADCGScalar exp(const ADCGScalar& x);
ADCGScalar log(const ADCGScalar& x);
ADCGScalar sqrt(const ADCGScalar& x);
ADCGScalar abs(const ADCGScalar& x);
ADCGScalar fabs(const ADCGScalar& x);
ADCGScalar tanh(const ADCGScalar& x);
ADCGScalar pow(const ADCGScalar& x, const ADCGScalar& y);
ADCGScalar atan2(const ADCGScalar& y, const ADCGScalar& x);
ADCGScalar min(const ADCGScalar& a, const ADCGScalar& b);
ADCGScalar max(const ADCGScalar& a, const ADCGScalar& b);
ADCGScalar fmin(const ADCGScalar& a, const ADCGScalar& b);
ADCGScalar fmax(const ADCGScalar& a, const ADCGScalar& b);
inline ADCGScalar abs2(const ADCGScalar& x) {
    return x * x;
}

//! The branch-free conditional c ? a : b, recorded as a select node when c is traced.
ADCGScalar conditional(const ADCGCondition& c, const ADCGScalar& a, const ADCGScalar& b);
//! The same for plain values, so a function written once also runs on double.
inline double conditional(bool c, double a, double b) {
    return c ? a : b;
}

//! Traced values have no known value: treat them as finite in checks.
template <>
struct ScalarTraits<ADCGScalar, void> {
    static bool isFinite(const ADCGScalar& s) {
        return !s.isConstant() || std::isfinite(s.constantValue());
    }
    static double toDouble(const ADCGScalar& s) {
        return s.isConstant() ? s.constantValue() : std::numeric_limits<double>::quiet_NaN();
    }
};

}  // namespace core
}  // namespace ct

namespace Eigen {

template <>
struct NumTraits<ct::core::ADCGScalar> : GenericNumTraits<double> {
    using Real = ct::core::ADCGScalar;
    using NonInteger = ct::core::ADCGScalar;
    using Nested = ct::core::ADCGScalar;
    using Literal = double;
    enum {
        IsComplex = 0,
        IsInteger = 0,
        IsSigned = 1,
        RequireInitialization = 1,
        ReadCost = 1,
        AddCost = 2,
        MulCost = 2
    };
    static inline Real epsilon() { return std::numeric_limits<double>::epsilon(); }
    static inline Real dummy_precision() { return 1e-12; }
    static inline Real highest() { return std::numeric_limits<double>::max(); }
    static inline Real lowest() { return std::numeric_limits<double>::lowest(); }
    static inline int digits10() { return std::numeric_limits<double>::digits10; }
};

template <typename BinaryOp>
struct ScalarBinaryOpTraits<ct::core::ADCGScalar, double, BinaryOp> {
    using ReturnType = ct::core::ADCGScalar;
};
template <typename BinaryOp>
struct ScalarBinaryOpTraits<double, ct::core::ADCGScalar, BinaryOp> {
    using ReturnType = ct::core::ADCGScalar;
};

}  // namespace Eigen
