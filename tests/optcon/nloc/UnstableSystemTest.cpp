// Tight convergence on an open-loop-unstable system: a pendulum balanced from a fall, whose
// upright equilibrium has the eigenvalue +sqrt(g/l - ...) ~ +3 1/s (a factor e^6 over the
// horizon). iLQR from a rollout and GNMS / GNMS(5) from states with gaps must reach the optimum
// of the discretised problem that an independent full-space Newton solve finds, to 1e-6.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "FullSpaceNewton.h"
#include "TestProblems.h"

using namespace ct::optcon;

namespace {

constexpr double kDt = 0.05;
constexpr int kK = 40;  // 2 s
constexpr double kG = 9.81, kL = 1.0, kD = 0.1;

// theta = 0 upright: theta'' = g/l sin(theta) - d theta' + u.
struct InvertedPendulumDynamics {
    template <typename T>
    void operator()(const Eigen::Matrix<T, 3, 1>& z, Eigen::Matrix<T, 2, 1>& dx) const {
        using std::sin;
        dx(0) = z(1);
        dx(1) = T(kG / kL) * sin(z(0)) - T(kD) * z(1) + z(2);
    }
};

class InvertedPendulum : public ct::core::ControlledSystem<2, 1> {
public:
    InvertedPendulum* clone() const override { return new InvertedPendulum(*this); }
    void computeControlledDynamics(const StateVectorT& x, const double&, const ControlVectorT& u,
                                   StateVectorT& dx) override {
        const Eigen::Vector3d z(x(0), x(1), u(0));
        InvertedPendulumDynamics{}(z, dx);
    }
};

class InvertedPendulumLinear : public ct::core::LinearSystem<2, 1> {
public:
    InvertedPendulumLinear* clone() const override { return new InvertedPendulumLinear(*this); }
    const StateMatrixT& getDerivativeState(const StateVectorT& x, const ControlVectorT&,
                                           const double = 0.0) override {
        A_ << 0, 1, kG / kL * std::cos(x(0)), -kD;
        return A_;
    }
    const StateControlMatrixT& getDerivativeControl(const StateVectorT&, const ControlVectorT&,
                                                    const double = 0.0) override {
        B_ << 0, 1;
        return B_;
    }

private:
    StateMatrixT A_;
    StateControlMatrixT B_;
};

using Newton = ct_test::FullSpaceNewton<2, 1, InvertedPendulumDynamics>;

const Eigen::Vector2d kX0(0.8, 0.0);  // 46 degrees from upright, falling

Newton::Weights weights() {
    Newton::Weights w;
    w.q << 1.0, 0.1;
    w.qf << 100.0, 10.0;
    w.xTarget.setZero();
    w.r << 0.05;
    w.uTarget.setZero();
    return w;
}

ContinuousOptConProblem<2, 1> problem() {
    const Newton::Weights w = weights();
    auto cost = std::make_shared<CostFunctionAnalytical<2, 1>>();
    cost->addIntermediateTerm(std::make_shared<TermQuadratic<2, 1>>(
        Eigen::Matrix2d(w.q.asDiagonal()), Eigen::Matrix<double, 1, 1>(w.r)));
    cost->addFinalTerm(std::make_shared<TermQuadratic<2, 1>>(Eigen::Matrix2d(w.qf.asDiagonal()),
                                                             Eigen::Matrix<double, 1, 1>::Zero()));
    return ContinuousOptConProblem<2, 1>(kK * kDt, kX0, std::make_shared<InvertedPendulum>(), cost,
                                         std::make_shared<InvertedPendulumLinear>());
}

// Zero controls; states held at x0 (iLQR rolls them out and watches the pendulum fall), or
// straight from x0 to upright, which no rollout gives: GNMS starts with 40 gaps.
ct::core::StateFeedbackController<2, 1> guess(bool gaps) {
    ct::core::StateVectorArray<2> x(kK + 1, kX0);
    if (gaps)
        for (int k = 0; k <= kK; ++k)
            x[k] = kX0 * (1.0 - double(k) / kK);
    ct::core::ControlVectorArray<1> u(kK, Eigen::Matrix<double, 1, 1>::Zero());
    ct::core::FeedbackArray<2, 1> L(kK, Eigen::Matrix<double, 1, 2>::Zero());
    return ct::core::StateFeedbackController<2, 1>(x, u, L, kDt);
}

Eigen::VectorXd stacked(const NLOptConSolver<2, 1>& solver, const Newton& newton) {
    Eigen::VectorXd w(newton.numVariables());
    for (int k = 0; k <= kK; ++k)
        w.segment<2>(newton.xIndex(k)) = solver.getStates()[k];
    for (int k = 0; k < kK; ++k)
        w.segment<1>(newton.uIndex(k)) = solver.getControls()[k];
    return w;
}

}  // namespace

TEST(UnstableSystem, TheUprightEquilibriumIsOpenLoopUnstable) {
    InvertedPendulumLinear lin;
    const Eigen::Vector2cd eig =
        lin.getDerivativeState(Eigen::Vector2d::Zero(), Eigen::Matrix<double, 1, 1>::Zero())
            .eigenvalues();
    const double fastest = std::max(eig(0).real(), eig(1).real());
    // s^2 + d s - g/l = 0: s = (-d + sqrt(d^2 + 4 g/l)) / 2.
    EXPECT_NEAR(fastest, (-kD + std::sqrt(kD * kD + 4 * kG / kL)) / 2, 1e-12);
    EXPECT_GT(fastest * kK * kDt, 5.0);  // grows by more than e^5 over the horizon
}

TEST(UnstableSystem, AllVariantsReachTheFullSpaceNewtonOptimum) {
    const Newton newton(InvertedPendulumDynamics{}, kDt, kK, kX0, weights());

    // The reference: Newton's method on the full-space KKT system from the straight-line guess
    // (infeasible, no rollout), which is how a multiple-shooting method starts too.
    Eigen::VectorXd wStar = Eigen::VectorXd::Zero(newton.numVariables());
    for (int k = 0; k <= kK; ++k)
        wStar.segment<2>(newton.xIndex(k)) = kX0 * (1.0 - double(k) / kK);
    const int steps = newton.solve(wStar, 1e-12);
    EXPECT_GT(steps, 2);  // it had work to do
    const double optimum = newton.cost(wStar);
    // It balanced the pendulum: the final angle is small.
    EXPECT_LT(std::abs(wStar(newton.xIndex(kK))), 0.05);

    struct Variant {
        NLOptConSettings::NLOCP_ALGORITHM algorithm;
        int K_shot;
        bool gaps;
    };
    for (const Variant v :
         {Variant{NLOptConSettings::ILQR, 1, false}, Variant{NLOptConSettings::GNMS, 1, true},
          Variant{NLOptConSettings::GNMS, 5, true}}) {
        SCOPED_TRACE(std::string(v.algorithm == NLOptConSettings::ILQR ? "ILQR" : "GNMS") +
                     " K_shot " + std::to_string(v.K_shot));
        NLOptConSolver<2, 1> solver(problem(), ct_test::tightSettings(v.algorithm, v.K_shot, kDt));
        solver.setInitialGuess(guess(v.gaps));
        if (v.gaps) {
            EXPECT_GT(solver.getDefectNorm(), 0.1);  // GNMS really starts with gaps
        }
        EXPECT_TRUE(solver.solve()) << toString(solver.getStatus()) << "\n" << solver.summary();
        // All gaps closed, by the independent RK4 as well as by the solver's own count.
        EXPECT_LT(solver.getDefectNorm(), 1e-10);
        const Eigen::VectorXd w = stacked(solver, newton);
        EXPECT_LT(newton.defects(w).cwiseAbs().maxCoeff(), 1e-10);
        EXPECT_NEAR(solver.getCost(), newton.cost(w), 1e-10 * optimum);
        // Not stalled: first-order optimal, and at the Newton optimum.
        EXPECT_LT(newton.reducedGradientNorm(w), 1e-6);
        EXPECT_NEAR(solver.getCost(), optimum, 1e-6 * optimum);
        EXPECT_LT((w - wStar).cwiseAbs().maxCoeff(), 1e-5);
    }
}
