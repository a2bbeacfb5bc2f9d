// Constraint terms: values and Jacobians against hand-derived numbers and central differences,
// the traced value and its graph Jacobian against the double ones, sparsity patterns, bounds
// (infinite accepted, infeasible rejected) and every constructor's checks.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <ct/core/derivatives/codegen/GraphDerivatives.h>
#include <ct/optcon/constraint/term/ControlInputConstraint.h>
#include <ct/optcon/constraint/term/LinearConstraint.h>
#include <ct/optcon/constraint/term/ObstacleConstraint.h>
#include <ct/optcon/constraint/term/StateConstraint.h>
#include <ct/optcon/constraint/term/TerminalConstraint.h>

#include "ExpectError.h"
#include "TestVectors.h"

using namespace ct::optcon;
using namespace ct_test;
using ct::core::ADCGScalar;
using ct::core::codegen::ExpressionGraph;
using Term = ConstraintBase<4, 2>;
using Vec4 = Eigen::Vector4d;
using Vec2 = Eigen::Vector2d;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using Eigen::VectorXi;

namespace {

const Vec4 kX(0.3, -0.7, 1.1, 0.5);
const Vec2 kU(0.2, -0.4);
const double kT = 0.7;

template <int N, int M>
struct Derivs {
    MatrixXd Jx, Ju;
};

// dg/dx and dg/du by central differences of evaluate().
template <int N, int M>
Derivs<N, M> centralDifferences(ConstraintBase<N, M>& term,
                                const typename ConstraintBase<N, M>::StateVectorT& x,
                                const typename ConstraintBase<N, M>::ControlVectorT& u, double t) {
    const double h = 1e-6;
    Derivs<N, M> d;
    const auto k = static_cast<Eigen::Index>(term.getConstraintSize());
    d.Jx.resize(k, x.size());
    d.Ju.resize(k, u.size());
    for (Eigen::Index i = 0; i < x.size(); ++i) {
        auto xp = x, xm = x;
        xp(i) += h;
        xm(i) -= h;
        d.Jx.col(i) = (term.evaluate(xp, u, t) - term.evaluate(xm, u, t)) / (2 * h);
    }
    for (Eigen::Index i = 0; i < u.size(); ++i) {
        auto up = u, um = u;
        up(i) += h;
        um(i) -= h;
        d.Ju.col(i) = (term.evaluate(x, up, t) - term.evaluate(x, um, t)) / (2 * h);
    }
    return d;
}

// The traced value interpreted on its graph, and the graph's Jacobian (dense) and pattern.
struct Traced {
    VectorXd g;
    MatrixXd Jx, Ju;
    Pattern patternX, patternU;
};
template <int N, int M>
Traced traceTerm(const ConstraintBase<N, M>& term,
                 const typename ConstraintBase<N, M>::StateVectorT& x,
                 const typename ConstraintBase<N, M>::ControlVectorT& u, double t) {
    const int n = term.stateDim(), m = term.controlDim();
    ExpressionGraph graph(n + m + 1);
    typename ConstraintBase<N, M>::TracedState xs(n);
    typename ConstraintBase<N, M>::TracedControl us(m);
    for (int i = 0; i < n; ++i)
        xs(i) = ADCGScalar(&graph, graph.input(i));
    for (int i = 0; i < m; ++i)
        us(i) = ADCGScalar(&graph, graph.input(n + i));
    const auto v = term.evaluateTraced(xs, us, ADCGScalar(&graph, graph.input(n + m)));
    std::vector<int> outputs;
    for (Eigen::Index i = 0; i < v.size(); ++i)
        outputs.push_back(v(i).nodeIn(graph));
    const auto J = ct::core::codegen::buildJacobian(graph, outputs, n + m);
    std::vector<double> in(static_cast<std::size_t>(n + m + 1)), values;
    for (int i = 0; i < n; ++i)
        in[static_cast<std::size_t>(i)] = x(i);
    for (int i = 0; i < m; ++i)
        in[static_cast<std::size_t>(n + i)] = u(i);
    in.back() = t;
    graph.evaluate(in.data(), values);
    Traced r;
    r.g.resize(v.size());
    for (Eigen::Index i = 0; i < v.size(); ++i)
        r.g(i) = values[static_cast<std::size_t>(outputs[static_cast<std::size_t>(i)])];
    r.Jx.setZero(v.size(), n);
    r.Ju.setZero(v.size(), m);
    for (std::size_t e = 0; e < J.size(); ++e) {
        const double value = values[static_cast<std::size_t>(J.nodes[e])];
        if (J.cols[e] < n) {
            r.Jx(J.rows[e], J.cols[e]) = value;
            r.patternX.insert({J.rows[e], J.cols[e]});
        } else {
            r.Ju(J.rows[e], J.cols[e] - n) = value;
            r.patternU.insert({J.rows[e], J.cols[e] - n});
        }
    }
    return r;
}

// Every generic check of a built-in term at (x, u, t): analytic Jacobians against central
// differences, the ...Into variants and the sparse values against the dense ones, the traced
// value and graph Jacobian against the double ones, and the declared pattern against the graph's.
template <int N, int M>
void checkTerm(ConstraintBase<N, M>& term, const typename ConstraintBase<N, M>::StateVectorT& x,
               const typename ConstraintBase<N, M>::ControlVectorT& u, double t) {
    SCOPED_TRACE(term.getName());
    const auto k = static_cast<Eigen::Index>(term.getConstraintSize());
    const VectorXd g = term.evaluate(x, u, t);
    ASSERT_EQ(g.size(), k);
    ASSERT_EQ(term.getLowerBound().size(), k);
    ASSERT_EQ(term.getUpperBound().size(), k);
    const MatrixXd Jx = term.jacobianState(x, u, t), Ju = term.jacobianInput(x, u, t);
    ASSERT_EQ(Jx.rows(), k);
    ASSERT_EQ(Jx.cols(), term.stateDim());
    ASSERT_EQ(Ju.rows(), k);
    ASSERT_EQ(Ju.cols(), term.controlDim());
    const auto numerical = centralDifferences(term, x, u, t);
    EXPECT_LT((Jx - numerical.Jx).cwiseAbs().maxCoeff(), 1e-8);
    EXPECT_LT((Ju - numerical.Ju).cwiseAbs().maxCoeff(), 1e-8);

    VectorXd gInto = VectorXd::Constant(k, 99.0);
    MatrixXd JxInto = MatrixXd::Constant(k, term.stateDim(), 99.0);
    MatrixXd JuInto = MatrixXd::Constant(k, term.controlDim(), 99.0);
    term.evaluateInto(x, u, t, gInto);
    term.jacobianStateInto(x, u, t, JxInto);
    term.jacobianInputInto(x, u, t, JuInto);
    EXPECT_EQ(gInto, g);
    EXPECT_EQ(JxInto, Jx);
    EXPECT_EQ(JuInto, Ju);

    VectorXi rx, cx, ru, cu;
    term.sparsityPatternState(rx, cx);
    term.sparsityPatternInput(ru, cu);
    ASSERT_EQ(static_cast<std::size_t>(rx.size()), term.getNumNonZerosJacobianState());
    ASSERT_EQ(static_cast<std::size_t>(ru.size()), term.getNumNonZerosJacobianInput());
    const VectorXd sx = term.jacobianStateSparse(x, u, t), su = term.jacobianInputSparse(x, u, t);
    ASSERT_EQ(sx.size(), rx.size());
    ASSERT_EQ(su.size(), ru.size());
    MatrixXd fromSparseX = MatrixXd::Zero(k, term.stateDim());
    MatrixXd fromSparseU = MatrixXd::Zero(k, term.controlDim());
    for (Eigen::Index e = 0; e < rx.size(); ++e)
        fromSparseX(rx(e), cx(e)) = sx(e);
    for (Eigen::Index e = 0; e < ru.size(); ++e)
        fromSparseU(ru(e), cu(e)) = su(e);
    EXPECT_EQ(fromSparseX, Jx) << "the state pattern misses a non-zero";
    EXPECT_EQ(fromSparseU, Ju) << "the input pattern misses a non-zero";

    ASSERT_TRUE(term.isTraceable());
    const Traced traced = traceTerm(term, x, u, t);
    EXPECT_LT((traced.g - g).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LT((traced.Jx - Jx).cwiseAbs().maxCoeff(), 1e-13);
    EXPECT_LT((traced.Ju - Ju).cwiseAbs().maxCoeff(), 1e-13);
    EXPECT_EQ(traced.patternX, asSet(rx, cx)) << "declared and traced state patterns differ";
    EXPECT_EQ(traced.patternU, asSet(ru, cu)) << "declared and traced input patterns differ";

    std::unique_ptr<ConstraintBase<N, M>> clone(term.clone());
    EXPECT_EQ(clone->evaluate(x, u, t), g);
    EXPECT_EQ(clone->getName(), term.getName());
}

// A user's term with only evaluate(): g = (sin(x0) u1, x3^2 + exp(u0)).
class UserTerm : public Term {
public:
    UserTerm() : Term(4, 2, "user-term") { setBounds(vec({-1, -kInf}), vec({1, 2})); }
    UserTerm* clone() const override { return new UserTerm(*this); }
    VectorXs evaluate(const StateVectorT& x, const ControlVectorT& u, double) override {
        return vec({std::sin(x(0)) * u(1), x(3) * x(3) + std::exp(u(0))});
    }
};

}  // namespace

TEST(ConstraintTerms, ControlInputConstraintOnSelectedInputs) {
    ControlInputConstraint<4, 2> term(vec({-1.0}), vec({2.0}), veci({0, 1}));
    EXPECT_EQ(term.getName(), "ControlInputConstraint");
    EXPECT_EQ(term.getConstraintSize(), 1u);
    EXPECT_EQ(term.evaluate(kX, kU, kT), vec({-0.4}));  // g = u_1
    EXPECT_EQ(term.jacobianState(kX, kU, kT), MatrixXd::Zero(1, 4));
    EXPECT_EQ(term.jacobianInput(kX, kU, kT), (MatrixXd(1, 2) << 0, 1).finished());
    EXPECT_EQ(term.getLowerBound(), vec({-1.0}));
    EXPECT_EQ(term.getUpperBound(), vec({2.0}));
    EXPECT_EQ(term.getBoxIndices(), veci({1}));
    EXPECT_TRUE(term.boundsInputs());
    VectorXi r, c;
    term.sparsityPatternInput(r, c);
    EXPECT_EQ(r, veci({0}));
    EXPECT_EQ(c, veci({1}));
    term.sparsityPatternState(r, c);
    EXPECT_EQ(r.size(), 0);
    checkTerm(term, kX, kU, kT);

    ControlInputConstraint<4, 2> all(Vec2(-1, -2), Vec2(1, 2));
    EXPECT_EQ(all.evaluate(kX, kU, kT), VectorXd(kU));
    EXPECT_EQ(all.jacobianInput(kX, kU, kT), MatrixXd::Identity(2, 2));
    EXPECT_EQ(all.getNumNonZerosJacobianInput(), 2u);
    EXPECT_EQ(all.getNumNonZerosJacobianState(), 0u);
    checkTerm(all, kX, kU, kT);
}

TEST(ConstraintTerms, StateConstraintOnSelectedStates) {
    StateConstraint<4, 2> term(vec({-1, 0}), vec({1, 2}), veci({1, 0, 1, 0}));
    EXPECT_EQ(term.evaluate(kX, kU, kT), vec({0.3, 1.1}));  // (x_0, x_2)
    MatrixXd expected = MatrixXd::Zero(2, 4);
    expected(0, 0) = 1;
    expected(1, 2) = 1;
    EXPECT_EQ(term.jacobianState(kX, kU, kT), expected);
    EXPECT_EQ(term.jacobianInput(kX, kU, kT), MatrixXd::Zero(2, 2));
    EXPECT_EQ(term.getBoxIndices(), veci({0, 2}));
    EXPECT_EQ(term.getSparsityVector(), veci({1, 0, 1, 0}));
    EXPECT_FALSE(term.boundsInputs());
    checkTerm(term, kX, kU, kT);

    StateConstraint<4, 2> all(Vec4::Constant(-5), Vec4::Constant(5));
    EXPECT_EQ(all.evaluate(kX, kU, kT), VectorXd(kX));
    EXPECT_EQ(all.jacobianState(kX, kU, kT), MatrixXd::Identity(4, 4));
    checkTerm(all, kX, kU, kT);
}

TEST(ConstraintTerms, LinearConstraintValuesJacobiansAndPattern) {
    MatrixXd C(2, 4), D(2, 2);
    C << 1, 0, -2, 0, 0, 0.5, 0, 3;
    D << 0, 1, -1, 0;
    LinearConstraint<4, 2> term(C, D, vec({-1, -kInf}), vec({1, 0.5}));
    // g_0 = 0.3 - 2 * 1.1 - 0.4 = -2.3, g_1 = 0.5 * (-0.7) + 3 * 0.5 - 0.2 = 0.95.
    const VectorXd g = term.evaluate(kX, kU, kT);
    EXPECT_NEAR(g(0), -2.3, 1e-15);
    EXPECT_NEAR(g(1), 0.95, 1e-15);
    EXPECT_EQ(term.jacobianState(kX, kU, kT), C);
    EXPECT_EQ(term.jacobianInput(kX, kU, kT), D);
    VectorXi r, c;
    term.sparsityPatternState(r, c);
    EXPECT_EQ(r, veci({0, 0, 1, 1}));
    EXPECT_EQ(c, veci({0, 2, 1, 3}));
    term.sparsityPatternInput(r, c);
    EXPECT_EQ(r, veci({0, 1}));
    EXPECT_EQ(c, veci({1, 0}));
    EXPECT_EQ(term.jacobianStateSparse(kX, kU, kT), vec({1, -2, 0.5, 3}));
    EXPECT_EQ(term.jacobianInputSparse(kX, kU, kT), vec({1, -1}));
    checkTerm(term, kX, kU, kT);

    // Dynamic sizes take n and m from C and D.
    LinearConstraint<Eigen::Dynamic, Eigen::Dynamic> dyn(MatrixXd::Ones(2, 3), MatrixXd::Ones(2, 1),
                                                         vec({0, 0}), vec({1, 1}));
    EXPECT_EQ(dyn.stateDim(), 3);
    EXPECT_EQ(dyn.controlDim(), 1);
    EXPECT_EQ(dyn.evaluate(vec({1, 2, 3}), vec({4}), 0.0), vec({10, 10}));
    checkTerm(dyn, vec({1, 2, 3}), vec({4}), 0.0);
}

TEST(ConstraintTerms, TerminalConstraintEqualityAndOffsets) {
    const Vec4 target(1, 2, 3, 4);
    TerminalConstraint<4, 2> equal(target);
    EXPECT_EQ(equal.evaluate(kX, kU, kT), VectorXd(kX));  // g = x
    EXPECT_EQ(equal.getLowerBound(), VectorXd(target));
    EXPECT_EQ(equal.getUpperBound(), VectorXd(target));
    EXPECT_EQ(equal.jacobianState(kX, kU, kT), MatrixXd::Identity(4, 4));
    checkTerm(equal, kX, kU, kT);

    TerminalConstraint<4, 2> within(target, Vec4(-0.1, -kInf, 0, -1), Vec4(0.2, 1, 0, kInf));
    EXPECT_EQ(within.getLowerBound(), vec({0.9, -kInf, 3, 3}));
    EXPECT_EQ(within.getUpperBound(), vec({1.2, 3, 3, kInf}));
    checkTerm(within, kX, kU, kT);
}

TEST(ConstraintTerms, ObstacleConstraintHandDerived) {
    // theta = 90 deg: d = R' (p - c) = (dy, -dx). With p = (2, 4), c = (1, 2), a = 2, b = 1:
    // g = (2 / 2)^2 + (-1 / 1)^2 = 2, dg/dpx = 2 dx / b^2 = 2, dg/dpy = 2 dy / a^2 = 1.
    ObstacleConstraint<4, 2> term(0, 2, Vec2(1, 2), 2.0, 1.0, M_PI / 2);
    const Vec4 x(2, 0.5, 4, -1);
    EXPECT_NEAR(term.evaluate(x, kU, kT)(0), 2.0, 1e-14);
    const MatrixXd J = term.jacobianState(x, kU, kT);
    EXPECT_NEAR(J(0, 0), 2.0, 1e-14);
    EXPECT_NEAR(J(0, 2), 1.0, 1e-14);
    EXPECT_EQ(J(0, 1), 0.0);
    EXPECT_EQ(J(0, 3), 0.0);
    EXPECT_EQ(term.jacobianInput(x, kU, kT), MatrixXd::Zero(1, 2));
    EXPECT_EQ(term.getLowerBound(), vec({1.0}));
    EXPECT_EQ(term.getUpperBound(), vec({kInf}));
    VectorXi r, c;
    term.sparsityPatternState(r, c);
    EXPECT_EQ(r, veci({0, 0}));
    EXPECT_EQ(c, veci({0, 2}));
    checkTerm(term, x, kU, kT);

    // A general rotation, against central differences and the traced value.
    ObstacleConstraint<4, 2> rotated(3, 1, Vec2(-0.2, 0.4), 0.7, 0.3, 0.4);
    checkTerm(rotated, kX, kU, kT);
    // theta = 0: g = ((px - cx) / a)^2 + ((py - cy) / b)^2 = (0.5 / 0.5)^2 + (1.5 / 3)^2.
    ObstacleConstraint<4, 2> axisAligned(1, 0, Vec2(-1.2, -1.2), 0.5, 3.0);
    EXPECT_NEAR(axisAligned.evaluate(kX, kU, kT)(0), 1.25, 1e-14);
    checkTerm(axisAligned, kX, kU, kT);

    // Dynamic sizes.
    ObstacleConstraint<Eigen::Dynamic, Eigen::Dynamic> dyn(0, 1, Vec2(1, 2), 2.0, 1.0, M_PI / 2, 3,
                                                           1);
    EXPECT_NEAR(dyn.evaluate(vec({2, 4, 0}), vec({0}), 0.0)(0), 2.0, 1e-14);
    checkTerm(dyn, vec({2, 4, 7}), vec({1}), 0.0);
}

TEST(ConstraintTerms, OtherScalarTypes) {
    ObstacleConstraint<4, 2, float> f(0, 2, Eigen::Vector2f(1, 2), 2.0f, 1.0f, float(M_PI / 2));
    EXPECT_NEAR(f.evaluate(Eigen::Vector4f(2, 0.5f, 4, -1), Eigen::Vector2f::Zero(), 0.0f)(0), 2.0f,
                1e-5f);
    // Its coefficients enter a traced value as doubles; constant inputs fold to the value.
    ASSERT_TRUE(f.isTraceable());
    ConstraintBase<4, 2, float>::TracedState xs;
    ConstraintBase<4, 2, float>::TracedControl us;
    xs << ADCGScalar(2.0), ADCGScalar(0.5), ADCGScalar(4.0), ADCGScalar(-1.0);
    us << ADCGScalar(0.0), ADCGScalar(0.0);
    EXPECT_NEAR(f.evaluateTraced(xs, us, ADCGScalar(0.0))(0).constantValue(), 2.0, 1e-6);
}

TEST(ConstraintTerms, UserTermDefaultsToCentralDifferencesAndDensePattern) {
    UserTerm term;
    const MatrixXd Jx = term.jacobianState(kX, kU, kT), Ju = term.jacobianInput(kX, kU, kT);
    MatrixXd Jx0 = MatrixXd::Zero(2, 4), Ju0 = MatrixXd::Zero(2, 2);
    Jx0(0, 0) = std::cos(kX(0)) * kU(1);
    Jx0(1, 3) = 2 * kX(3);
    Ju0(0, 1) = std::sin(kX(0));
    Ju0(1, 0) = std::exp(kU(0));
    EXPECT_LT((Jx - Jx0).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((Ju - Ju0).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_EQ(term.getNumNonZerosJacobianState(), 8u);
    EXPECT_EQ(term.getNumNonZerosJacobianInput(), 4u);
    VectorXi r, c;
    term.sparsityPatternState(r, c);
    EXPECT_EQ(r, veci({0, 0, 0, 0, 1, 1, 1, 1}));
    EXPECT_EQ(c, veci({0, 1, 2, 3, 0, 1, 2, 3}));
    const VectorXd sparse = term.jacobianStateSparse(kX, kU, kT);
    for (Eigen::Index e = 0; e < sparse.size(); ++e)
        EXPECT_EQ(sparse(e), Jx(r(e), c(e)));
    VectorXd g(2);
    term.evaluateInto(kX, kU, kT, g);
    EXPECT_EQ(g, term.evaluate(kX, kU, kT));
    MatrixXd J(2, 4);
    term.jacobianStateInto(kX, kU, kT, J);
    EXPECT_EQ(J, Jx);
    EXPECT_FALSE(term.isTraceable());
    EXPECT_CT_ERROR(traceTerm(term, kX, kU, kT), "'user-term'", "cannot be traced");
    std::string name;
    term.getName(name);
    EXPECT_EQ(name, "user-term");
    term.setName("renamed");
    EXPECT_EQ(term.getName(), "renamed");
    // A Jacobian buffer of the wrong shape is reported, naming the term.
    MatrixXd wrong(3, 4);
    EXPECT_CT_ERROR(term.jacobianStateInto(kX, kU, kT, wrong), "'renamed'", "expected 3x4");
}

TEST(ConstraintTerms, InfiniteBoundsAreNoBounds) {
    ControlInputConstraint<4, 2> free(Vec2(-kInf, -kInf), Vec2(kInf, kInf));
    EXPECT_EQ(free.getLowerBound(), vec({-kInf, -kInf}));
    EXPECT_EQ(free.getUpperBound(), vec({kInf, kInf}));
    StateConstraint<4, 2> oneSided(vec({-kInf, 0}), vec({1, kInf}), veci({0, 1, 0, 1}));
    EXPECT_EQ(oneSided.getLowerBound(), vec({-kInf, 0}));
    EXPECT_EQ(oneSided.getUpperBound(), vec({1, kInf}));
    MatrixXd C = MatrixXd::Ones(1, 4), D = MatrixXd::Zero(1, 2);
    LinearConstraint<4, 2> equality(C, D, vec({1.5}), vec({1.5}));  // lb = ub
    EXPECT_EQ(equality.getLowerBound(), equality.getUpperBound());
}

TEST(ConstraintTerms, InfeasibleBoundsThrowNamingTermIndexAndValues) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_CT_ERROR((ControlInputConstraint<4, 2>(Vec2(-1, nan), Vec2(1, 1))),
                    "ControlInputConstraint", "NaN", "index 1", "lb = nan", "ub = 1");
    EXPECT_CT_ERROR((ControlInputConstraint<4, 2>(Vec2(2, 0), Vec2(1, 1))),
                    "ControlInputConstraint", "lower bound > upper bound", "index 0", "lb = 2",
                    "ub = 1");
    EXPECT_CT_ERROR((StateConstraint<4, 2>(vec({0, kInf}), vec({1, kInf}), veci({1, 1, 0, 0}))),
                    "StateConstraint", "index 1", "lb = inf", "ub = inf");
    EXPECT_CT_ERROR((StateConstraint<4, 2>(vec({-kInf}), vec({-kInf}), veci({0, 0, 0, 1}))),
                    "StateConstraint", "index 0", "ub = -inf");
    EXPECT_CT_ERROR((LinearConstraint<4, 2>(MatrixXd::Ones(2, 4), MatrixXd::Ones(2, 2), vec({0, 3}),
                                            vec({1, 2}))),
                    "LinearConstraint", "index 1", "lb = 3", "ub = 2");
    EXPECT_CT_ERROR((TerminalConstraint<4, 2>(Vec4::Zero(), Vec4(0, 0, 0.5, 0), Vec4::Zero())),
                    "TerminalConstraint", "index 2", "lb = 0.5", "ub = 0");
}

TEST(ConstraintTerms, BoxConstructorsCheckTheSparsityAndBoundSizes) {
    EXPECT_CT_ERROR((ControlInputConstraint<4, 2>(vec({0}), vec({1}), veci({1, 0, 0}))),
                    "ControlInputConstraint", "sparsity vector has size 3, expected 2");
    EXPECT_CT_ERROR((ControlInputConstraint<4, 2>(vec({0}), vec({1}), veci({2, 0}))),
                    "ControlInputConstraint", "sparsity entry 0 is 2, expected 0 or 1");
    EXPECT_CT_ERROR((ControlInputConstraint<4, 2>(vec({0, 0}), vec({1, 1}), veci({0, 1}))),
                    "ControlInputConstraint", "lower bound has size 2, expected 1");
    EXPECT_CT_ERROR((ControlInputConstraint<4, 2>(vec({0}), vec({1, 1}), veci({0, 1}))),
                    "ControlInputConstraint", "upper bound has size 2, expected 1");
    EXPECT_CT_ERROR((StateConstraint<4, 2>(vec({0}), vec({1}), veci({1, 0}))), "StateConstraint",
                    "sparsity vector has size 2, expected 4");
    EXPECT_CT_ERROR((StateConstraint<4, 2>(vec({0}), vec({1}), veci({1, 0, -1, 0}))),
                    "StateConstraint", "sparsity entry 2 is -1");
    EXPECT_CT_ERROR((StateConstraint<4, 2>(vec({0}), vec({1}), veci({1, 0, 1, 0}))),
                    "StateConstraint", "lower bound has size 1, expected 2");
    // Run-time dimensions are checked against the template ones.
    EXPECT_CT_ERROR((ControlInputConstraint<4, 2>(Vec2(0, 0), Vec2(1, 1), 3)),
                    "ControlInputConstraint", "state dimension is 3, expected 4");
    EXPECT_CT_ERROR((StateConstraint<4, 2>(Vec4::Zero(), Vec4::Ones(), 5)), "StateConstraint",
                    "control dimension is 5, expected 2");
    // Dynamic sizes come from the sparsity vector and the given dimension.
    using DynInput = ControlInputConstraint<Eigen::Dynamic, Eigen::Dynamic>;
    DynInput dyn(vec({-1}), vec({1}), veci({0, 0, 1}), 5);
    EXPECT_EQ(dyn.stateDim(), 5);
    EXPECT_EQ(dyn.controlDim(), 3);
    EXPECT_EQ(dyn.evaluate(VectorXd::Zero(5), vec({7, 8, 9}), 0.0), vec({9}));
    checkTerm(dyn, VectorXd::Constant(5, 0.5), vec({7, 8, 9}), 0.0);
    EXPECT_CT_ERROR((DynInput(vec({-1}), vec({1}), veci({0, 0, 1}))), "ControlInputConstraint",
                    "state dimension is -1");
    using DynState = StateConstraint<Eigen::Dynamic, Eigen::Dynamic>;
    EXPECT_CT_ERROR((DynState(vec({0, 0}), vec({1}), 2)), "StateConstraint",
                    "upper bound has size 1, expected 2");
}

TEST(ConstraintTerms, LinearConstructorChecksShapesAndFiniteness) {
    const MatrixXd C = MatrixXd::Ones(2, 4), D = MatrixXd::Ones(2, 2);
    const VectorXd lb = vec({0, 0}), ub = vec({1, 1});
    EXPECT_CT_ERROR((LinearConstraint<4, 2>(MatrixXd::Ones(2, 3), D, lb, ub)), "LinearConstraint",
                    "C has 3 columns, expected 4");
    EXPECT_CT_ERROR((LinearConstraint<4, 2>(C, MatrixXd::Ones(2, 1), lb, ub)), "LinearConstraint",
                    "D has 1 columns, expected 2");
    EXPECT_CT_ERROR((LinearConstraint<4, 2>(C, MatrixXd::Ones(3, 2), lb, ub)), "LinearConstraint",
                    "D has 3 rows, expected 2");
    EXPECT_CT_ERROR((LinearConstraint<4, 2>(C, D, vec({0}), ub)), "LinearConstraint",
                    "lower bound has size 1, expected 2");
    EXPECT_CT_ERROR((LinearConstraint<4, 2>(C, D, lb, vec({1, 1, 1}))), "LinearConstraint",
                    "upper bound has size 3, expected 2");
    MatrixXd badC = C;
    badC(1, 2) = std::numeric_limits<double>::quiet_NaN();
    EXPECT_CT_ERROR((LinearConstraint<4, 2>(badC, D, lb, ub)), "LinearConstraint",
                    "C contains a non-finite value");
    MatrixXd badD = D;
    badD(0, 0) = kInf;
    EXPECT_CT_ERROR((LinearConstraint<4, 2>(C, badD, lb, ub)), "LinearConstraint",
                    "D contains a non-finite value");
}

TEST(ConstraintTerms, ObstacleAndTerminalConstructorsCheckTheirArguments) {
    EXPECT_CT_ERROR((ObstacleConstraint<4, 2>(0, 4, Vec2::Zero(), 1, 1)), "ObstacleConstraint",
                    "point index 4 is out of range");
    EXPECT_CT_ERROR((ObstacleConstraint<4, 2>(-1, 1, Vec2::Zero(), 1, 1)), "ObstacleConstraint",
                    "point index -1");
    EXPECT_CT_ERROR((ObstacleConstraint<4, 2>(2, 2, Vec2::Zero(), 1, 1)), "ObstacleConstraint",
                    "ix and iy are both 2");
    EXPECT_CT_ERROR((ObstacleConstraint<4, 2>(0, 1, Vec2::Zero(), -1, 1)), "ObstacleConstraint",
                    "semi-axis a must be finite and > 0, got -1");
    EXPECT_CT_ERROR((ObstacleConstraint<4, 2>(0, 1, Vec2::Zero(), 1, 0)), "ObstacleConstraint",
                    "semi-axis b must be finite and > 0, got 0");
    EXPECT_CT_ERROR((ObstacleConstraint<4, 2>(0, 1, Vec2(kInf, 0), 1, 1)), "ObstacleConstraint",
                    "centre contains a non-finite value");
    EXPECT_CT_ERROR((ObstacleConstraint<4, 2>(0, 1, Vec2::Zero(), 1, 1, kInf)),
                    "ObstacleConstraint", "angle is not finite");
    EXPECT_CT_ERROR((TerminalConstraint<4, 2>(Vec4(0, kInf, 0, 0))), "TerminalConstraint",
                    "x_target contains a non-finite value");
    using DynTerminal = TerminalConstraint<Eigen::Dynamic, Eigen::Dynamic>;
    EXPECT_CT_ERROR((DynTerminal(vec({1, 2}), vec({0}), vec({0, 0}), 1)), "TerminalConstraint",
                    "lb_offset has size 1x1, expected 2x1");
}
