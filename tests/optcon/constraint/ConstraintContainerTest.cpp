// Constraint containers: stacking order and counts, Jacobians against the terms and central
// differences, ConstraintContainerAnalytical == ConstraintContainerAD (interpreted and
// JIT-compiled), sparsity patterns and sparse values, bounds and violations, bad input, clones,
// no allocation after initialize(), and the problems' constraint setters.
#include <gtest/gtest.h>

#include <unistd.h>
#include <array>
#include <filesystem>
#include <random>

#include <ct/core/systems/LTISystem.h>
#include <ct/core/systems/discrete/DiscreteLTISystem.h>
#include <ct/optcon/constraint/ConstraintContainerAD.h>
#include <ct/optcon/constraint/ConstraintContainerAnalytical.h>
#include <ct/optcon/constraint/term/ControlInputConstraint.h>
#include <ct/optcon/constraint/term/LinearConstraint.h>
#include <ct/optcon/constraint/term/ObstacleConstraint.h>
#include <ct/optcon/constraint/term/StateConstraint.h>
#include <ct/optcon/constraint/term/TerminalConstraint.h>
#include <ct/optcon/costfunction/CostFunctionAnalytical.h>
#include <ct/optcon/costfunction/term/TermQuadratic.h>
#include <ct/optcon/problem/ContinuousOptConProblem.h>
#include <ct/optcon/problem/DiscreteOptConProblem.h>

#include "../AllocationCounter.h"
#include "ExpectError.h"
#include "TestVectors.h"

using namespace ct::optcon;
using namespace ct_test;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using Eigen::VectorXi;
using Vec4 = Eigen::Vector4d;
using Vec2 = Eigen::Vector2d;
constexpr int Dyn = Eigen::Dynamic;

namespace {

// A JIT cache folder of this test binary's own, removed at exit.
class JitCacheEnvironment : public ::testing::Environment {
public:
    void SetUp() override {
        char tmpl[] = "/tmp/ct-constraint-test-XXXXXX";
        const char* dir = ::mkdtemp(tmpl);
        ASSERT_NE(dir, nullptr);
        settings.cacheDir = dir;
    }
    void TearDown() override { std::filesystem::remove_all(settings.cacheDir); }
    static ct::core::codegen::JitSettings settings;
};
ct::core::codegen::JitSettings JitCacheEnvironment::settings;
const auto* const kJitEnvironment =
    ::testing::AddGlobalTestEnvironment(new JitCacheEnvironment);  // gtest owns it

// The terms every container test uses (fresh instances per call): intermediate
//   row 0       input box on u_1                 (ControlInputConstraint)
//   rows 1-2    state box on x_0, x_2            (StateConstraint)
//   rows 3-4    C x + D u                        (LinearConstraint)
//   row 5       ellipse on (x_0, x_2)            (ObstacleConstraint)
// terminal
//   rows 0-3    x around a target                (TerminalConstraint)
//   row 4       ellipse on (x_1, x_3)            (ObstacleConstraint)
//   rows 5-6    C2 x + D2 u, evaluated at u = 0  (LinearConstraint)
template <int N, int M>
void fill(ConstraintContainerBase<N, M>& c) {
    c.addIntermediateConstraint(
        std::make_shared<ControlInputConstraint<N, M>>(vec({-1}), vec({2}), veci({0, 1}), 4));
    c.addIntermediateConstraint(std::make_shared<StateConstraint<N, M>>(
        vec({-1, -kInf}), vec({1, 2}), veci({1, 0, 1, 0}), 2));
    MatrixXd C(2, 4), D(2, 2);
    C << 1, 0, -2, 0, 0, 0.5, 0, 3;
    D << 0, 1, -1, 0;
    c.addIntermediateConstraint(
        std::make_shared<LinearConstraint<N, M>>(C, D, vec({-1, -kInf}), vec({1, 0.5})));
    c.addIntermediateConstraint(
        std::make_shared<ObstacleConstraint<N, M>>(0, 2, Vec2(0.5, -0.3), 0.7, 0.4, 0.5, 4, 2));
    c.addTerminalConstraint(std::make_shared<TerminalConstraint<N, M>>(
        vec({1, 2, 3, 4}), vec({-0.1, -kInf, 0, -1}), vec({0.2, 1, 0, kInf}), 2));
    c.addTerminalConstraint(
        std::make_shared<ObstacleConstraint<N, M>>(1, 3, Vec2(-0.5, 0.2), 0.3, 0.6, -1.1, 4, 2));
    MatrixXd C2(2, 4), D2(2, 2);
    C2 << 0, 1, 1, 0, 2, 0, 0, -1;
    D2 << 5, 0, 0, 7;
    c.addTerminalConstraint(
        std::make_shared<LinearConstraint<N, M>>(C2, D2, vec({-kInf, 0}), vec({3, kInf})));
}

// Two containers as one list, to run the same checks on each (usually analytical and AD).
template <int N, int M>
std::array<ConstraintContainerBase<N, M>*, 2> both(ConstraintContainerBase<N, M>& a,
                                                   ConstraintContainerBase<N, M>& b) {
    return {&a, &b};
}

struct Point {
    Vec4 x;
    Vec2 u;
    double t;
};
std::vector<Point> randomPoints(int count) {
    std::mt19937 gen(20240611);
    std::uniform_real_distribution<double> d(-2.0, 2.0);
    std::vector<Point> points;
    for (int i = 0; i < count; ++i)
        points.push_back({Vec4(d(gen), d(gen), d(gen), d(gen)), Vec2(d(gen), d(gen)), d(gen)});
    return points;
}

double maxAbs(const MatrixXd& a) {
    return a.size() == 0 ? 0.0 : a.cwiseAbs().maxCoeff();
}

// Everything a container gives at its current point.
struct Snapshot {
    VectorXd gi, gt, sxi, sui, sxt, sut;
    MatrixXd Jxi, Jui, Jxt, Jut;
};
template <int N, int M>
Snapshot snapshot(ConstraintContainerBase<N, M>& c) {
    return {c.evaluateIntermediate(),
            c.evaluateTerminal(),
            c.jacobianStateSparseIntermediate(),
            c.jacobianInputSparseIntermediate(),
            c.jacobianStateSparseTerminal(),
            c.jacobianInputSparseTerminal(),
            c.jacobianStateIntermediate(),
            c.jacobianInputIntermediate(),
            c.jacobianStateTerminal(),
            c.jacobianInputTerminal()};
}
double difference(const Snapshot& a, const Snapshot& b) {
    return std::max({maxAbs(a.gi - b.gi), maxAbs(a.gt - b.gt), maxAbs(a.Jxi - b.Jxi),
                     maxAbs(a.Jui - b.Jui), maxAbs(a.Jxt - b.Jxt), maxAbs(a.Jut - b.Jut)});
}

struct Patterns {
    VectorXi rxi, cxi, rui, cui, rxt, cxt, rut, cut;
};
template <int N, int M>
Patterns patterns(ConstraintContainerBase<N, M>& c) {
    Patterns p;
    c.sparsityPatternStateIntermediate(p.rxi, p.cxi);
    c.sparsityPatternInputIntermediate(p.rui, p.cui);
    c.sparsityPatternStateTerminal(p.rxt, p.cxt);
    c.sparsityPatternInputTerminal(p.rut, p.cut);
    return p;
}

// The sparse values are the dense Jacobian at the pattern, and the pattern covers every
// numerical non-zero.
void expectSparseMatchesDense(const VectorXd& sparse, const VectorXi& rows, const VectorXi& cols,
                              const MatrixXd& dense, const char* what) {
    ASSERT_EQ(sparse.size(), rows.size()) << what;
    ASSERT_EQ(cols.size(), rows.size()) << what;
    MatrixXd rebuilt = MatrixXd::Zero(dense.rows(), dense.cols());
    for (Eigen::Index e = 0; e < rows.size(); ++e) {
        EXPECT_EQ(sparse(e), dense(rows(e), cols(e))) << what << " entry " << e;
        rebuilt(rows(e), cols(e)) = sparse(e);
    }
    EXPECT_EQ(rebuilt, dense) << what << ": a numerical non-zero lies outside the pattern";
    EXPECT_EQ(asSet(rows, cols).size(), static_cast<std::size_t>(rows.size()))
        << what << ": duplicate pattern entries";
}

template <int N, int M>
void expectConsistentSparsity(ConstraintContainerBase<N, M>& c) {
    const Patterns p = patterns(c);
    EXPECT_EQ(static_cast<std::size_t>(p.rxi.size()), c.getJacobianStateNonZeroCountIntermediate());
    EXPECT_EQ(static_cast<std::size_t>(p.rui.size()), c.getJacobianInputNonZeroCountIntermediate());
    EXPECT_EQ(static_cast<std::size_t>(p.rxt.size()), c.getJacobianStateNonZeroCountTerminal());
    EXPECT_EQ(c.getJacobianInputNonZeroCountTerminal(), 0u);
    for (const auto& pt : randomPoints(5)) {
        c.setCurrentStateAndControl(pt.x, pt.u, pt.t);
        const Snapshot s = snapshot(c);
        expectSparseMatchesDense(s.sxi, p.rxi, p.cxi, s.Jxi, "state, intermediate");
        expectSparseMatchesDense(s.sui, p.rui, p.cui, s.Jui, "input, intermediate");
        expectSparseMatchesDense(s.sxt, p.rxt, p.cxt, s.Jxt, "state, terminal");
        expectSparseMatchesDense(s.sut, p.rut, p.cut, s.Jut, "input, terminal");
    }
}

// Rows with exactly `count` pattern entries.
std::vector<int> entriesPerRow(const VectorXi& rows, int numRows) {
    std::vector<int> n(static_cast<std::size_t>(numRows), 0);
    for (Eigen::Index e = 0; e < rows.size(); ++e)
        ++n[static_cast<std::size_t>(rows(e))];
    return n;
}

}  // namespace

TEST(ConstraintContainer, StacksTermsInInsertionOrder) {
    ConstraintContainerAnalytical<4, 2> c;
    fill(c);
    EXPECT_EQ(c.getIntermediateConstraintsCount(), 6u);
    EXPECT_EQ(c.getTerminalConstraintsCount(), 7u);
    EXPECT_EQ(c.getConstraintsCount(), 13u);
    EXPECT_EQ(c.getLowerBoundsIntermediate(), vec({-1, -1, -kInf, -1, -kInf, 1}));
    EXPECT_EQ(c.getUpperBoundsIntermediate(), vec({2, 1, 2, 1, 0.5, kInf}));
    EXPECT_EQ(c.getLowerBoundsTerminal(), vec({0.9, -kInf, 3, 3, 1, -kInf, 0}));
    EXPECT_EQ(c.getUpperBoundsTerminal(), vec({1.2, 3, 3, kInf, kInf, 3, kInf}));

    const Vec4 x(0.3, -0.7, 1.1, 0.5);
    const Vec2 u(0.2, -0.4);
    c.setCurrentStateAndControl(x, u, 0.7);
    const VectorXd& g = c.evaluateIntermediate();
    ASSERT_EQ(g.size(), 6);
    // Hand values: u_1; x_0, x_2; the linear rows; the ellipse (checked against its term below).
    EXPECT_EQ(g.head(3), vec({-0.4, 0.3, 1.1}));
    EXPECT_NEAR(g(3), -2.3, 1e-15);
    EXPECT_NEAR(g(4), 0.95, 1e-15);
    // Every term's rows, Jacobians included, sit at its offset.
    Eigen::Index row = 0;
    for (const auto& term : c.getIntermediateConstraints()) {
        const auto k = static_cast<Eigen::Index>(term->getConstraintSize());
        EXPECT_EQ(g.segment(row, k), term->evaluate(x, u, 0.7)) << term->getName();
        EXPECT_EQ(c.jacobianStateIntermediate().middleRows(row, k), term->jacobianState(x, u, 0.7));
        EXPECT_EQ(c.jacobianInputIntermediate().middleRows(row, k), term->jacobianInput(x, u, 0.7));
        row += k;
    }
    EXPECT_EQ(row, 6);
    // Terminal terms see u = 0 and have no input Jacobian.
    const VectorXd gt = c.evaluateTerminal();
    ASSERT_EQ(gt.size(), 7);
    EXPECT_EQ(gt.head(4), VectorXd(x));
    EXPECT_EQ(gt.tail(2), vec({-0.7 + 1.1, 0.6 - 0.5}));  // C2 x, without D2 u
    EXPECT_EQ(c.jacobianInputTerminal(), MatrixXd::Zero(7, 2));
    EXPECT_EQ(c.jacobianStateTerminal().topRows(4), MatrixXd::Identity(4, 4));
    EXPECT_EQ(c.jacobianStateTerminal().row(6), (MatrixXd(1, 4) << 2, 0, 0, -1).finished());
    c.setCurrentStateAndControl(x, Vec2(5, -3), 0.7);
    EXPECT_EQ(c.evaluateTerminal(), gt);
}

TEST(ConstraintContainer, JacobiansMatchCentralDifferences) {
    ConstraintContainerAnalytical<4, 2> analytical;
    ConstraintContainerAD<4, 2> ad;
    fill(analytical);
    fill(ad);
    for (ConstraintContainerBase<4, 2>* c : both(analytical, ad)) {
        for (const auto& pt : randomPoints(4)) {
            c->setCurrentStateAndControl(pt.x, pt.u, pt.t);
            const Snapshot s = snapshot(*c);
            const double h = 1e-6;
            MatrixXd Jxi(6, 4), Jui(6, 2), Jxt(7, 4);
            for (int i = 0; i < 4; ++i) {
                Vec4 xp = pt.x, xm = pt.x;
                xp(i) += h;
                xm(i) -= h;
                c->setCurrentStateAndControl(xp, pt.u, pt.t);
                const VectorXd gip = c->evaluateIntermediate(), gtp = c->evaluateTerminal();
                c->setCurrentStateAndControl(xm, pt.u, pt.t);
                Jxi.col(i) = (gip - c->evaluateIntermediate()) / (2 * h);
                Jxt.col(i) = (gtp - c->evaluateTerminal()) / (2 * h);
            }
            for (int i = 0; i < 2; ++i) {
                Vec2 up = pt.u, um = pt.u;
                up(i) += h;
                um(i) -= h;
                c->setCurrentStateAndControl(pt.x, up, pt.t);
                const VectorXd gip = c->evaluateIntermediate();
                c->setCurrentStateAndControl(pt.x, um, pt.t);
                Jui.col(i) = (gip - c->evaluateIntermediate()) / (2 * h);
            }
            EXPECT_LT(maxAbs(s.Jxi - Jxi), 1e-7);
            EXPECT_LT(maxAbs(s.Jui - Jui), 1e-7);
            EXPECT_LT(maxAbs(s.Jxt - Jxt), 1e-7);
        }
    }
}

TEST(ConstraintContainer, ADEqualsAnalyticalInterpretedAndCompiled) {
    ConstraintContainerAnalytical<4, 2> analytical;
    ConstraintContainerAD<4, 2> ad;
    fill(analytical);
    fill(ad);
    const auto points = randomPoints(20);
    for (const auto& pt : points) {
        analytical.setCurrentStateAndControl(pt.x, pt.u, pt.t);
        ad.setCurrentStateAndControl(pt.x, pt.u, pt.t);
        EXPECT_LT(difference(snapshot(analytical), snapshot(ad)), 1e-10);
    }
    EXPECT_FALSE(ad.isCompiled());
    std::unique_ptr<ConstraintContainerBase<4, 2>> earlyClone(ad.clone());
    ad.compileJIT("ct_constraint_test", JitCacheEnvironment::settings);
    ASSERT_TRUE(ad.isCompiled());
    EXPECT_NE(ad.source("f").find("void f_all("), std::string::npos);
    EXPECT_NE(ad.source("f", true).find("void f_values("), std::string::npos);
    std::unique_ptr<ConstraintContainerBase<4, 2>> clone(ad.clone());
    using AD = ConstraintContainerAD<4, 2>;
    ASSERT_TRUE(dynamic_cast<AD&>(*clone).isCompiled());
    // A clone made before compiling shares the traced stacks, so it runs the compiled code too.
    EXPECT_TRUE(dynamic_cast<AD&>(*earlyClone).isCompiled());
    for (const auto& pt : points) {
        analytical.setCurrentStateAndControl(pt.x, pt.u, pt.t);
        ad.setCurrentStateAndControl(pt.x, pt.u, pt.t);
        clone->setCurrentStateAndControl(pt.x, pt.u, pt.t);
        earlyClone->setCurrentStateAndControl(pt.x, pt.u, pt.t);
        const Snapshot reference = snapshot(analytical);
        EXPECT_LT(difference(reference, snapshot(ad)), 1e-10);
        EXPECT_LT(difference(reference, snapshot(*clone)), 1e-10);
        EXPECT_LT(difference(reference, snapshot(*earlyClone)), 1e-10);
        // Values alone (the values-only function) agree as well.
        ad.setCurrentStateAndControl(pt.x, pt.u, pt.t);
        EXPECT_LT(maxAbs(ad.evaluateIntermediate() - reference.gi), 1e-10);
        EXPECT_LT(maxAbs(ad.evaluateTerminal() - reference.gt), 1e-10);
    }
}

TEST(ConstraintContainer, DynamicSizesMatchFixedSizes) {
    ConstraintContainerAnalytical<4, 2> fixed;
    ConstraintContainerAnalytical<Dyn, Dyn> analytical(4, 2);
    ConstraintContainerAD<Dyn, Dyn> ad(4, 2);
    fill(fixed);
    fill(analytical);
    fill(ad);
    ad.compileJIT("ct_constraint_test_dynamic", JitCacheEnvironment::settings);
    for (const auto& pt : randomPoints(10)) {
        fixed.setCurrentStateAndControl(pt.x, pt.u, pt.t);
        analytical.setCurrentStateAndControl(pt.x, pt.u, pt.t);
        ad.setCurrentStateAndControl(pt.x, pt.u, pt.t);
        const Snapshot reference = snapshot(fixed);
        EXPECT_EQ(difference(reference, snapshot(analytical)), 0.0);
        EXPECT_LT(difference(reference, snapshot(ad)), 1e-10);
    }
    expectConsistentSparsity(analytical);
    expectConsistentSparsity(ad);
}

TEST(ConstraintContainer, SparsityPatterns) {
    ConstraintContainerAnalytical<4, 2> analytical;
    ConstraintContainerAD<4, 2> ad;
    fill(analytical);
    fill(ad);
    expectConsistentSparsity(analytical);
    expectConsistentSparsity(ad);
    const Patterns a = patterns(analytical), b = patterns(ad);
    // Exact patterns: the terms' declared ones are the traced graph's.
    EXPECT_EQ(asSet(a.rxi, a.cxi), asSet(b.rxi, b.cxi));
    EXPECT_EQ(asSet(a.rui, a.cui), asSet(b.rui, b.cui));
    EXPECT_EQ(asSet(a.rxt, a.cxt), asSet(b.rxt, b.cxt));
    EXPECT_EQ(b.rut.size(), 0);
    // Hand-counted: 0 + 2 + 4 + 2 state and 1 + 0 + 2 + 0 input entries; terminal 4 + 2 + 4.
    EXPECT_EQ(analytical.getJacobianStateNonZeroCountIntermediate(), 8u);
    EXPECT_EQ(analytical.getJacobianInputNonZeroCountIntermediate(), 3u);
    EXPECT_EQ(analytical.getJacobianStateNonZeroCountTerminal(), 4u + 2u + 4u);
    EXPECT_EQ(ad.getJacobianStateNonZeroCountIntermediate(), 8u);
    EXPECT_EQ(ad.getJacobianInputNonZeroCountIntermediate(), 3u);
    EXPECT_EQ(ad.getJacobianStateNonZeroCountTerminal(), 10u);
    EXPECT_EQ(a.rui, veci({0, 3, 4}));
    EXPECT_EQ(a.cui, veci({1, 1, 0}));
    // Box rows have exactly one entry: row 0 in the input pattern, rows 1-2 in the state one,
    // terminal rows 0-3 in the state one.
    for (const Patterns* p : {&a, &b}) {
        const auto inputRows = entriesPerRow(p->rui, 6), stateRows = entriesPerRow(p->rxi, 6),
                   terminalRows = entriesPerRow(p->rxt, 7);
        EXPECT_EQ(inputRows[0], 1);
        EXPECT_EQ(stateRows[0], 0);
        for (int r : {1, 2}) {
            EXPECT_EQ(stateRows[static_cast<std::size_t>(r)], 1);
            EXPECT_EQ(inputRows[static_cast<std::size_t>(r)], 0);
        }
        for (int r = 0; r < 4; ++r)
            EXPECT_EQ(terminalRows[static_cast<std::size_t>(r)], 1);
        EXPECT_EQ(terminalRows[4], 2);  // the ellipse on (x_1, x_3)
    }
}

TEST(ConstraintContainer, BoundsAndViolations) {
    ConstraintContainerAnalytical<4, 2> c;
    c.addIntermediateConstraint(
        std::make_shared<ControlInputConstraint<4, 2>>(Vec2(-kInf, -1), Vec2(kInf, 1)), false);
    c.addIntermediateConstraint(std::make_shared<StateConstraint<4, 2>>(
                                    vec({0, -kInf}), vec({kInf, 0.5}), veci({0, 1, 0, 1})),
                                false);
    EXPECT_EQ(c.getLowerBoundsIntermediate(), vec({-kInf, -1, 0, -kInf}));
    EXPECT_EQ(c.getUpperBoundsIntermediate(), vec({kInf, 1, kInf, 0.5}));
    EXPECT_EQ(c.getLowerBoundsTerminal().size(), 0);
    c.setCurrentStateAndControl(Vec4(0, -0.5, 0, 2), Vec2(1e6, -3), 0.0);
    // g = (1e6, -3, -0.5, 2): row 0 unbounded, row 1 2 below, row 2 0.5 below, row 3 1.5 above.
    EXPECT_EQ(c.evaluateIntermediate(), vec({1e6, -3, -0.5, 2}));
    EXPECT_EQ(c.getUpperBoundsViolationIntermediate(), vec({0, 0, 0, 1.5}));
    EXPECT_EQ(c.getLowerBoundsViolationIntermediate(), vec({0, -2, -0.5, 0}));
    EXPECT_EQ(c.getTotalBoundsViolationIntermediate(), vec({0, -2, -0.5, 1.5}));
    EXPECT_EQ(c.evaluateTerminal().size(), 0);
    EXPECT_EQ(c.getTotalBoundsViolationTerminal().size(), 0);
    EXPECT_EQ(c.jacobianStateTerminal().rows(), 0);
}

TEST(ConstraintContainer, BadInputThrows) {
    ConstraintContainerAnalytical<Dyn, Dyn> c(4, 2);
    auto box = std::make_shared<ControlInputConstraint<Dyn, Dyn>>(vec({-1, -1}), vec({1, 1}), 4);
    c.addIntermediateConstraint(box);
    EXPECT_CT_ERROR(c.evaluateIntermediate(), "evaluateIntermediate",
                    "call setCurrentStateAndControl first");
    EXPECT_CT_ERROR(c.jacobianStateTerminal(), "jacobianStateTerminal",
                    "call setCurrentStateAndControl first");
    EXPECT_CT_ERROR(c.setCurrentStateAndControl(VectorXd::Zero(3), VectorXd::Zero(2)),
                    "setCurrentStateAndControl", "x has size 3x1, expected 4x1");
    EXPECT_CT_ERROR(c.setCurrentStateAndControl(VectorXd::Zero(4), VectorXd::Zero(1)),
                    "setCurrentStateAndControl", "u has size 1x1, expected 2x1");
    EXPECT_CT_ERROR(c.setCurrentStateAndControl(vec({0, std::nan(""), 0, 0}), VectorXd::Zero(2)),
                    "setCurrentStateAndControl", "x contains a non-finite value");
    EXPECT_CT_ERROR(c.setCurrentStateAndControl(VectorXd::Zero(4), VectorXd::Zero(2), kInf),
                    "t is not finite");
    auto wrong = std::make_shared<StateConstraint<Dyn, Dyn>>(vec({0, 0, 0}), vec({1, 1, 1}), 2);
    wrong->setName("three-state-box");
    EXPECT_CT_ERROR(c.addIntermediateConstraint(wrong), "addIntermediateConstraint",
                    "'three-state-box'", "has 3 states and 2 controls, the container 4 and 2");
    EXPECT_CT_ERROR(c.addTerminalConstraint(wrong), "addTerminalConstraint", "'three-state-box'");
    EXPECT_CT_ERROR(c.addTerminalConstraint(nullptr), "the constraint is null");
    EXPECT_EQ(c.getIntermediateConstraintsCount(), 2u);  // the rejected terms changed nothing
    EXPECT_EQ(c.getTerminalConstraintsCount(), 0u);
    EXPECT_CT_ERROR((ConstraintContainerAD<4, 2>(3, 2)), "state dimension is 3, expected 4");

    // A term that cannot be traced works analytically but not in the AD container.
    struct Untraceable : ConstraintBase<4, 2> {
        Untraceable() : ConstraintBase<4, 2>(4, 2, "untraceable") { setBounds(vec({0}), vec({1})); }
        Untraceable* clone() const override { return new Untraceable(*this); }
        VectorXs evaluate(const StateVectorT& x, const ControlVectorT& u, double) override {
            return vec({x.squaredNorm() + u(0)});
        }
    };
    ConstraintContainerAnalytical<4, 2> analytical;
    analytical.addIntermediateConstraint(std::make_shared<Untraceable>());
    analytical.setCurrentStateAndControl(Vec4(1, 2, 0, 0), Vec2(0.5, 0));
    EXPECT_EQ(analytical.evaluateIntermediate(), vec({5.5}));
    EXPECT_NEAR(analytical.jacobianStateIntermediate()(0, 1), 4.0, 1e-8);  // central differences
    ConstraintContainerAD<4, 2> ad;
    ad.addIntermediateConstraint(std::make_shared<Untraceable>());
    EXPECT_CT_ERROR(ad.initialize(), "ConstraintContainerAD", "'untraceable'", "cannot be traced");
    EXPECT_CT_ERROR(ad.compileJIT("bad name", JitCacheEnvironment::settings), "compileJIT");

    // A term whose value turns non-finite is named.
    struct Singular : ConstraintBase<4, 2> {
        Singular() : ConstraintBase<4, 2>(4, 2, "one-over-x0") { setBounds(vec({0}), vec({1})); }
        Singular* clone() const override { return new Singular(*this); }
        VectorXs evaluate(const StateVectorT& x, const ControlVectorT&, double) override {
            return vec({1.0 / x(0)});
        }
    };
    analytical.addIntermediateConstraint(std::make_shared<Singular>());
    analytical.setCurrentStateAndControl(Vec4::Zero(), Vec2::Zero());
    EXPECT_CT_ERROR(analytical.evaluateIntermediate(), "'one-over-x0'", "(rows 1 to 1)",
                    "not finite");
}

TEST(ConstraintContainer, TheSamePointIsEvaluatedOnce) {
    struct Counting : ConstraintBase<4, 2> {
        int* calls;
        explicit Counting(int* c) : ConstraintBase<4, 2>(4, 2, "counting"), calls(c) {
            setBounds(vec({0}), vec({1}));
        }
        Counting* clone() const override { return new Counting(*this); }
        VectorXs evaluate(const StateVectorT& x, const ControlVectorT& u, double t) override {
            ++*calls;
            return vec({x(0) + u(1) + t});
        }
    };
    int calls = 0;
    ConstraintContainerAnalytical<4, 2> c;
    c.addIntermediateConstraint(std::make_shared<Counting>(&calls));
    c.setCurrentStateAndControl(Vec4(1, 2, 3, 4), Vec2(0.5, 0.25), 0.5);
    EXPECT_EQ(c.evaluateIntermediate(), vec({1.75}));
    c.setCurrentStateAndControl(Vec4(1, 2, 3, 4), Vec2(0.5, 0.25), 0.5);
    EXPECT_EQ(c.evaluateIntermediate(), vec({1.75}));
    EXPECT_EQ(calls, 1);
    // Any change of x, u or t is a new point.
    c.setCurrentStateAndControl(Vec4(2, 2, 3, 4), Vec2(0.5, 0.25), 0.5);
    EXPECT_EQ(c.evaluateIntermediate(), vec({2.75}));
    c.setCurrentStateAndControl(Vec4(2, 2, 3, 4), Vec2(0.5, 0.5), 0.5);
    EXPECT_EQ(c.evaluateIntermediate(), vec({3.0}));
    c.setCurrentStateAndControl(Vec4(2, 2, 3, 4), Vec2(0.5, 0.5), 1.0);
    EXPECT_EQ(c.evaluateIntermediate(), vec({3.5}));
    EXPECT_EQ(calls, 4);
}

TEST(ConstraintContainer, AddingATermAfterInitializeReinitializes) {
    ConstraintContainerAnalytical<4, 2> analytical;
    ConstraintContainerAD<4, 2> ad;
    fill(analytical);
    fill(ad);
    ad.compileJIT("ct_constraint_test_grow", JitCacheEnvironment::settings);
    const Vec4 x(0.1, 0.2, 0.3, 0.4);
    const Vec2 u(-0.5, 0.6);
    for (ConstraintContainerBase<4, 2>* c : both(analytical, ad)) {
        c->setCurrentStateAndControl(x, u, 0.0);
        const VectorXd before = c->evaluateIntermediate();
        ASSERT_EQ(before.size(), 6);
        c->addIntermediateConstraint(
            std::make_shared<ControlInputConstraint<4, 2>>(Vec2(-1, -1), Vec2(1, 1)));
        EXPECT_FALSE(c->isInitialized());
        EXPECT_EQ(c->getIntermediateConstraintsCount(), 8u);
        const VectorXd& after = c->evaluateIntermediate();  // re-initialises
        EXPECT_TRUE(c->isInitialized());
        ASSERT_EQ(after.size(), 8);
        EXPECT_EQ(after.head(6), before);
        EXPECT_EQ(after.tail(2), VectorXd(u));
        EXPECT_EQ(c->jacobianInputIntermediate().bottomRows(2), MatrixXd::Identity(2, 2));
        EXPECT_EQ(c->getJacobianInputNonZeroCountIntermediate(), 5u);
        EXPECT_EQ(c->getUpperBoundsIntermediate().tail(2), vec({1, 1}));
    }
    EXPECT_FALSE(ad.isCompiled());  // re-traced, interpreted until compiled again
    ad.compileJIT("ct_constraint_test_grown", JitCacheEnvironment::settings);
    EXPECT_TRUE(ad.isCompiled());
    analytical.setCurrentStateAndControl(x, u, 0.0);
    ad.setCurrentStateAndControl(x, u, 0.0);
    EXPECT_LT(difference(snapshot(analytical), snapshot(ad)), 1e-10);
}

TEST(ConstraintContainer, ClonesAreIndependent) {
    ConstraintContainerAnalytical<4, 2> analytical;
    ConstraintContainerAD<4, 2> ad;
    fill(analytical);
    fill(ad);
    ad.compileJIT("ct_constraint_test", JitCacheEnvironment::settings);
    const auto points = randomPoints(2);
    for (ConstraintContainerBase<4, 2>* c : both(analytical, ad)) {
        c->setCurrentStateAndControl(points[0].x, points[0].u, points[0].t);
        const VectorXd& g = c->evaluateIntermediate();
        const MatrixXd& J = c->jacobianStateIntermediate();
        const MatrixXd& Jt = c->jacobianStateTerminal();
        const VectorXd gCopy = g;
        const MatrixXd JCopy = J, JtCopy = Jt;
        std::unique_ptr<ConstraintContainerBase<4, 2>> clone(c->clone());
        EXPECT_EQ(clone->evaluateIntermediate(), gCopy);  // the clone starts at the same point
        clone->setCurrentStateAndControl(points[1].x, points[1].u, points[1].t);
        const Snapshot other = snapshot(*clone);
        EXPECT_GT(maxAbs(other.gi - gCopy), 1e-3);
        EXPECT_NE(&clone->evaluateIntermediate(), &g);
        // The original's buffers did not move.
        EXPECT_EQ(g, gCopy);
        EXPECT_EQ(J, JCopy);
        EXPECT_EQ(Jt, JtCopy);
        EXPECT_EQ(c->evaluateIntermediate(), gCopy);
        // Terms were deep-copied: a term added to the clone is not in the original.
        clone->addTerminalConstraint(
            std::make_shared<StateConstraint<4, 2>>(Vec4::Zero(), Vec4::Ones()));
        EXPECT_EQ(clone->getTerminalConstraintsCount(), 11u);
        EXPECT_EQ(c->getTerminalConstraintsCount(), 7u);
        EXPECT_NE(clone->getIntermediateConstraints()[0], c->getIntermediateConstraints()[0]);
    }
    EXPECT_TRUE(ad.isCompiled());  // the clone's new term did not reset the original's code
}

namespace {
// Allocations during setCurrentStateAndControl and every getter, over several points.
template <int N, int M>
long allocationsDuringEvaluations(ConstraintContainerBase<N, M>& c) {
    const auto points = randomPoints(5);
    std::vector<typename ConstraintContainerBase<N, M>::StateVectorT> xs;
    std::vector<typename ConstraintContainerBase<N, M>::ControlVectorT> us;
    for (const auto& pt : points) {
        xs.emplace_back(pt.x);
        us.emplace_back(pt.u);
    }
    double sum = 0.0;
    const long allocations = ct_test::countAllocations([&] {
        for (std::size_t i = 0; i < points.size(); ++i) {
            c.setCurrentStateAndControl(xs[i], us[i], points[i].t);
            // Values first (the values-only path), then the Jacobians.
            sum += c.evaluateIntermediate().sum() + c.evaluateTerminal().sum();
            sum += c.getTotalBoundsViolationIntermediate().sum();
            sum += c.jacobianStateIntermediate().sum() + c.jacobianInputIntermediate().sum();
            sum += c.jacobianStateTerminal().sum() + c.jacobianInputTerminal().sum();
            sum += c.jacobianStateSparseIntermediate().sum() +
                   c.jacobianInputSparseIntermediate().sum();
            sum += c.jacobianStateSparseTerminal().sum() + c.jacobianInputSparseTerminal().sum();
            sum += c.getLowerBoundsIntermediate().size() + c.getUpperBoundsTerminal().size();
            sum += static_cast<double>(c.getConstraintsCount() +
                                       c.getJacobianStateNonZeroCountIntermediate());
        }
    });
    EXPECT_TRUE(std::isfinite(sum));
    return allocations;
}
}  // namespace

TEST(ConstraintContainer, CountingAllocatorSeesAllocations) {
    std::vector<double>* p = nullptr;
    EXPECT_GE(ct_test::countAllocations([&] { p = new std::vector<double>(100); }), 2);
    delete p;
    ConstraintContainerAnalytical<4, 2> c;
    fill(c);
    // Sizing the buffers does allocate, so the counter is live here.
    EXPECT_GT(ct_test::countAllocations([&] { c.initialize(); }), 0);
}

TEST(ConstraintContainer, NoAllocationAfterInitialize) {
    ConstraintContainerAnalytical<4, 2> analytical;
    ConstraintContainerAD<4, 2> interpreted, compiled;
    ConstraintContainerAnalytical<Dyn, Dyn> analyticalDyn(4, 2);
    ConstraintContainerAD<Dyn, Dyn> compiledDyn(4, 2);
    fill(analytical);
    fill(interpreted);
    fill(compiled);
    fill(analyticalDyn);
    fill(compiledDyn);
    analytical.initialize();
    interpreted.initialize();
    analyticalDyn.initialize();
    compiled.compileJIT("ct_constraint_test", JitCacheEnvironment::settings);
    compiledDyn.compileJIT("ct_constraint_test_dynamic", JitCacheEnvironment::settings);
    EXPECT_EQ(allocationsDuringEvaluations(analytical), 0);
    EXPECT_EQ(allocationsDuringEvaluations(interpreted), 0);
    EXPECT_EQ(allocationsDuringEvaluations(compiled), 0);
    EXPECT_EQ(allocationsDuringEvaluations(analyticalDyn), 0);
    EXPECT_EQ(allocationsDuringEvaluations(compiledDyn), 0);
    // Clones of initialised containers (one per solver thread) allocate nothing either.
    std::unique_ptr<ConstraintContainerBase<4, 2>> clone(interpreted.clone());
    std::unique_ptr<ConstraintContainerBase<Dyn, Dyn>> cloneDyn(compiledDyn.clone());
    EXPECT_EQ(allocationsDuringEvaluations(*clone), 0);
    EXPECT_EQ(allocationsDuringEvaluations(*cloneDyn), 0);
}

namespace {
template <int N, int M>
std::shared_ptr<ConstraintContainerAnalytical<N, M>> container(
    std::initializer_list<std::shared_ptr<ConstraintBase<N, M>>> intermediate,
    std::initializer_list<std::shared_ptr<ConstraintBase<N, M>>> terminal = {}, int n = 4,
    int m = 2) {
    auto c = std::make_shared<ConstraintContainerAnalytical<N, M>>(n, m);
    for (const auto& t : intermediate)
        c->addIntermediateConstraint(t);
    for (const auto& t : terminal)
        c->addTerminalConstraint(t);
    return c;
}
using Term = std::shared_ptr<ConstraintBase<4, 2>>;
Term inputBox() {
    return std::make_shared<ControlInputConstraint<4, 2>>(Vec2(-1, -1), Vec2(1, 1));
}
Term stateBox() {
    return std::make_shared<StateConstraint<4, 2>>(vec({-1, -2}), vec({1, 2}), veci({0, 1, 1, 0}));
}
Term linear(double coefficient, int column, double du = 0.0) {
    MatrixXd C = MatrixXd::Zero(1, 4), D = MatrixXd::Zero(1, 2);
    C(0, column) = coefficient;
    D(0, 1) = du;
    return std::make_shared<LinearConstraint<4, 2>>(C, D, vec({-1}), vec({1}));
}

// The checks both problem classes share.
template <typename Problem>
void checkProblemSetters(Problem& p, const char* cls) {
    const std::string inputSetter = std::string(cls) + "::setInputBoxConstraints";
    const std::string stateSetter = std::string(cls) + "::setStateBoxConstraints";
    EXPECT_FALSE(p.hasInputBoxConstraints());
    EXPECT_FALSE(p.hasStateBoxConstraints());
    EXPECT_FALSE(p.hasGeneralConstraints());
    EXPECT_EQ(p.getInputBoxConstraints(), nullptr);
    EXPECT_EQ(p.getStateBoxConstraints(), nullptr);
    EXPECT_EQ(p.getGeneralConstraints(), nullptr);

    const auto inputs = container<4, 2>({inputBox()});
    const auto states = container<4, 2>(
        {stateBox()}, {std::make_shared<TerminalConstraint<4, 2>>(Vec4(1, 2, 3, 4))});
    auto general =
        container<4, 2>({linear(2.0, 1, 1.0)},
                        {std::make_shared<ObstacleConstraint<4, 2>>(0, 1, Vec2(0, 0), 1.0, 1.0)});
    p.setInputBoxConstraints(inputs);
    p.setStateBoxConstraints(states);
    p.setGeneralConstraints(general);
    EXPECT_TRUE(p.hasInputBoxConstraints());
    EXPECT_TRUE(p.hasStateBoxConstraints());
    EXPECT_TRUE(p.hasGeneralConstraints());
    EXPECT_EQ(p.getInputBoxConstraints(), inputs);
    EXPECT_EQ(p.getStateBoxConstraints(), states);
    EXPECT_EQ(p.getGeneralConstraints(), general);
    p.verify();
    // A box made of LinearConstraint rows e_i' x with coefficient 1 is a box too.
    p.setStateBoxConstraints(container<4, 2>({linear(1.0, 3)}));

    // Rows that are not boxes on one input or state; the problem keeps its containers.
    EXPECT_CT_ERROR(p.setInputBoxConstraints(container<4, 2>({inputBox(), stateBox()})),
                    inputSetter + ": row 2 of the container is not a box constraint on one input",
                    "0 structural non-zeros in its input Jacobian, expected 1");
    EXPECT_CT_ERROR(p.setInputBoxConstraints(container<4, 2>({inputBox(), linear(1.0, 0, 1.0)})),
                    inputSetter + ": row 2 of the container is not a box constraint on one input",
                    "depends on the state");
    EXPECT_CT_ERROR(p.setInputBoxConstraints(container<4, 2>({inputBox()}, {inputBox()})),
                    inputSetter, "terminal rows");
    EXPECT_CT_ERROR(p.setStateBoxConstraints(container<4, 2>({stateBox(), inputBox()})),
                    stateSetter + ": row 2 of the container is not a box constraint on one state");
    EXPECT_CT_ERROR(p.setStateBoxConstraints(container<4, 2>({stateBox(), linear(2.0, 3)})),
                    stateSetter + ": row 2 of the container is not a box constraint on one state",
                    "coefficient of state 3 is 2, expected 1");
    EXPECT_CT_ERROR(
        p.setStateBoxConstraints(container<4, 2>(
            {stateBox()},
            {std::make_shared<ObstacleConstraint<4, 2>>(0, 1, Vec2(0, 0), 1.0, 1.0)})),
        stateSetter + ": terminal row 0 of the container is not a box constraint on one state",
        "2 structural non-zeros");
    // The same checks on an AD container (patterns from the graph).
    auto adBox = std::make_shared<ConstraintContainerAD<4, 2>>();
    adBox->addIntermediateConstraint(stateBox());
    adBox->addIntermediateConstraint(linear(1.0, 0, 1.0));
    EXPECT_CT_ERROR(p.setStateBoxConstraints(adBox),
                    stateSetter + ": row 2 of the container is not a box constraint on one state",
                    "depends on the input");
    auto adInputs = std::make_shared<ConstraintContainerAD<4, 2>>();
    adInputs->addIntermediateConstraint(inputBox());
    p.setInputBoxConstraints(adInputs);
    EXPECT_EQ(p.getInputBoxConstraints(), adInputs);
    p.setInputBoxConstraints(inputs);
    EXPECT_EQ(p.getInputBoxConstraints(), inputs);
    EXPECT_EQ(p.getGeneralConstraints(), general);
    // Null removes.
    p.setGeneralConstraints(nullptr);
    EXPECT_FALSE(p.hasGeneralConstraints());
}
}  // namespace

TEST(ConstraintProblems, ContinuousProblemSetters) {
    const MatrixXd A = MatrixXd::Identity(4, 4), B = MatrixXd::Ones(4, 2);
    auto system = std::make_shared<ct::core::LTISystem<4, 2>>(A, B);
    auto cost = std::make_shared<CostFunctionAnalytical<4, 2>>();
    cost->addIntermediateTerm(std::make_shared<TermQuadratic<4, 2>>(Eigen::Matrix4d::Identity(),
                                                                    Eigen::Matrix2d::Identity()));
    ContinuousOptConProblem<4, 2> p(2.0, Vec4::Zero(), system, cost, system);
    checkProblemSetters(p, "ContinuousOptConProblem");
    // The constructor with constraints runs the same checks.
    ContinuousOptConProblem<4, 2> withConstraints(2.0, Vec4::Zero(), system, cost, system,
                                                  container<4, 2>({inputBox()}),
                                                  container<4, 2>({stateBox()}));
    EXPECT_TRUE(withConstraints.hasInputBoxConstraints());
    EXPECT_TRUE(withConstraints.hasStateBoxConstraints());
    EXPECT_FALSE(withConstraints.hasGeneralConstraints());
    EXPECT_CT_ERROR((ContinuousOptConProblem<4, 2>(2.0, Vec4::Zero(), system, cost, system,
                                                   container<4, 2>({stateBox()}))),
                    "setInputBoxConstraints: row 0 of the container is not a box constraint");

    // Dynamic sizes: containers of other dimensions are rejected, naming the container.
    auto dynSystem = std::make_shared<ct::core::LTISystem<Dyn, Dyn>>(A, B);
    auto dynCost = std::make_shared<CostFunctionAnalytical<Dyn, Dyn>>(4, 2);
    ContinuousOptConProblem<Dyn, Dyn> dyn(2.0, VectorXd::Zero(4), dynSystem, dynCost, dynSystem);
    auto small = std::make_shared<ConstraintContainerAnalytical<Dyn, Dyn>>(3, 2);
    EXPECT_CT_ERROR(dyn.setGeneralConstraints(small),
                    "ContinuousOptConProblem::setGeneralConstraints",
                    "the general constraints have 3 states and 2 controls, the system 4 and 2");
    EXPECT_CT_ERROR(
        dyn.setInputBoxConstraints(std::make_shared<ConstraintContainerAnalytical<Dyn, Dyn>>(4, 1)),
        "the input box constraints have 4 states and 1 controls");
    EXPECT_CT_ERROR(dyn.setStateBoxConstraints(small), "the state box constraints have 3 states");
    EXPECT_FALSE(dyn.hasGeneralConstraints());
    dyn.setGeneralConstraints(std::make_shared<ConstraintContainerAD<Dyn, Dyn>>(4, 2));
    EXPECT_TRUE(dyn.hasGeneralConstraints());
    dyn.verify();
}

TEST(ConstraintProblems, DiscreteProblemSetters) {
    const MatrixXd A = MatrixXd::Identity(4, 4), B = MatrixXd::Ones(4, 2);
    auto system = std::make_shared<ct::core::DiscreteLTISystem<4, 2>>(A, B);
    auto cost = std::make_shared<CostFunctionAnalytical<4, 2>>();
    DiscreteOptConProblem<4, 2> p(20, Vec4::Zero(), system, cost, system);
    checkProblemSetters(p, "DiscreteOptConProblem");
    DiscreteOptConProblem<4, 2> withConstraints(20, Vec4::Zero(), system, cost, system, nullptr,
                                                nullptr, container<4, 2>({linear(3.0, 0)}));
    EXPECT_FALSE(withConstraints.hasInputBoxConstraints());
    EXPECT_TRUE(withConstraints.hasGeneralConstraints());

    auto dynSystem = std::make_shared<ct::core::DiscreteLTISystem<Dyn, Dyn>>(A, B);
    auto dynCost = std::make_shared<CostFunctionAnalytical<Dyn, Dyn>>(4, 2);
    DiscreteOptConProblem<Dyn, Dyn> dyn(20, VectorXd::Zero(4), dynSystem, dynCost, dynSystem);
    EXPECT_CT_ERROR(
        dyn.setGeneralConstraints(std::make_shared<ConstraintContainerAnalytical<Dyn, Dyn>>(4, 3)),
        "DiscreteOptConProblem::setGeneralConstraints",
        "the general constraints have 4 states and 3 controls, the system 4 and 2");
    EXPECT_CT_ERROR((DiscreteOptConProblem<Dyn, Dyn>(
                        20, VectorXd::Zero(4), dynSystem, dynCost, dynSystem,
                        std::make_shared<ConstraintContainerAnalytical<Dyn, Dyn>>(5, 2))),
                    "setInputBoxConstraints", "the input box constraints have 5 states");
}
