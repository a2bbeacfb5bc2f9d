// The DMS transcription's derivatives: the sparse Jacobian against dense finite differences
// (structure and values, both splines, with general constraints), Ipopt's derivative checker on
// first and second derivatives, and the adaptive RK5 shots against a fine reference.
#include <gtest/gtest.h>

#include <set>

#include "DmsTestProblems.h"

using namespace ct::optcon;
using namespace ct_test;

namespace {

using Nlp2 = DmsNlp<2, 1>;
using MapVec = Eigen::Map<Eigen::VectorXd>;

Eigen::VectorXd constraintsAt(Nlp2& nlp, const Eigen::VectorXd& w) {
    nlp.extractOptimizationVars(Eigen::Map<const Eigen::VectorXd>(w.data(), w.size()), true);
    Eigen::VectorXd g(static_cast<Eigen::Index>(nlp.getConstraintsCount()));
    MapVec gm(g.data(), g.size());
    nlp.evaluateConstraints(gm);
    return g;
}

//! A pendulum problem with a general constraint -2 <= theta' + 0.3 u <= 2 (intermediate) and
//! theta <= 4 (terminal), at a point away from any solution.
std::shared_ptr<Nlp2> constrainedNlp(DmsSettings::SplineType_t spline,
                                     DmsSettings::CostEvaluationType_t cost,
                                     DmsSettings::IntegrationType_t integrator) {
    auto problem = pendulumProblem(2.0);
    auto general = std::make_shared<ConstraintContainerAnalytical<2, 1>>();
    Eigen::MatrixXd C(1, 2), D(1, 1), Cf(1, 2), Df = Eigen::MatrixXd::Zero(1, 1);
    C << 0.0, 1.0;
    D << 0.3;
    Cf << 1.0, 0.0;
    general->addIntermediateConstraint(
        std::make_shared<LinearConstraint<2, 1>>(C, D, Eigen::Matrix<double, 1, 1>(-2.0),
                                                 Eigen::Matrix<double, 1, 1>(2.0)),
        false);
    general->addTerminalConstraint(
        std::make_shared<LinearConstraint<2, 1>>(Cf, Df, Eigen::Matrix<double, 1, 1>(-10.0),
                                                 Eigen::Matrix<double, 1, 1>(4.0)),
        false);
    problem.setGeneralConstraints(general);
    DmsSettings s = dmsSettings(8, 2.0, 0.05);
    s.splineType_ = spline;
    s.costEvaluationType_ = cost;
    s.integrationType_ = integrator;
    auto nlp = std::make_shared<Nlp2>(problem, s);
    ct::core::StateVectorArray<2> x(9);
    ct::core::ControlVectorArray<1> u(spline == DmsSettings::PIECEWISE_LINEAR ? 9 : 8);
    for (int i = 0; i <= 8; ++i) {
        x[size_t(i)] << 0.4 * i, 1.0 - 0.2 * i;
        if (size_t(i) < u.size())
            u[size_t(i)] << std::sin(1.3 * i);
    }
    nlp->setGuess(x, u);
    return nlp;
}

}  // namespace

TEST(DmsDerivativesTest, JacobianMatchesDenseFiniteDifferencesInStructureAndValue) {
    for (auto spline : {DmsSettings::ZERO_ORDER_HOLD, DmsSettings::PIECEWISE_LINEAR})
        for (auto integrator : {DmsSettings::RK4, DmsSettings::RK5}) {
            auto nlp = constrainedNlp(spline, DmsSettings::SIMPLE, integrator);
            const Eigen::VectorXd w = nlp->getOptimizationVars();
            const int n = static_cast<int>(w.size()),
                      m = static_cast<int>(nlp->getConstraintsCount());
            const int nnz = static_cast<int>(nlp->getNonZeroJacobianCount());
            Eigen::VectorXi rows(nnz), cols(nnz);
            Eigen::Map<Eigen::VectorXi> rm(rows.data(), nnz), cm(cols.data(), nnz);
            nlp->getSparsityPatternJacobian(nnz, rm, cm);
            Eigen::VectorXd values(nnz);
            MapVec vm(values.data(), nnz);
            nlp->extractOptimizationVars(Eigen::Map<const Eigen::VectorXd>(w.data(), n), true);
            nlp->evaluateConstraintJacobian(nnz, vm);
            Eigen::MatrixXd J = Eigen::MatrixXd::Zero(m, n);
            for (int k = 0; k < nnz; ++k)
                J(rows(k), cols(k)) += values(k);
            // Central differences of the constraints, column by column.
            Eigen::MatrixXd F(m, n);
            for (int j = 0; j < n; ++j) {
                const double e = 1e-6;
                Eigen::VectorXd wp = w, wm = w;
                wp(j) += e;
                wm(j) -= e;
                F.col(j) = (constraintsAt(*nlp, wp) - constraintsAt(*nlp, wm)) / (2 * e);
            }
            const std::string what = toString(spline) + " " + toString(integrator);
            EXPECT_LT((J - F).cwiseAbs().maxCoeff(), 1e-6) << what;
            // The non-zeros of the finite differences are exactly the structure's (no entry
            // outside it, no structural entry that is really zero).
            std::set<std::pair<int, int>> structure, numeric;
            for (int k = 0; k < nnz; ++k)
                structure.emplace(rows(k), cols(k));
            for (int r = 0; r < m; ++r)
                for (int c = 0; c < n; ++c)
                    if (std::abs(F(r, c)) > 1e-9)
                        numeric.emplace(r, c);
            EXPECT_EQ(structure, numeric) << what;
            EXPECT_EQ(structure.size(), size_t(nnz)) << what << ": duplicate entries";
        }
}

TEST(DmsDerivativesTest, IpoptDerivativeCheckerPassesFirstAndSecondOrder) {
    for (auto spline : {DmsSettings::ZERO_ORDER_HOLD, DmsSettings::PIECEWISE_LINEAR})
        for (auto cost : {DmsSettings::SIMPLE, DmsSettings::FULL}) {
            auto nlp = constrainedNlp(spline, cost, DmsSettings::RK4);
            nlp->getOptVector()->setInitGuess(nlp->getOptimizationVars());
            NlpSolverSettings s = dmsSettings(8, 2.0, 0.05).solverSettings_;
            s.ipoptSettings_.derivativeTest_ = "second-order";
            s.ipoptSettings_.derivativeTestTol_ = 1e-5;
            // At the guess itself (a generic point): Ipopt's random perturbation of up to 10
            // makes the cost so large that its forward differences lose 1e-4 to round-off.
            s.ipoptSettings_.point_perturbation_radius_ = 0.0;
            s.ipoptSettings_.max_iter_ = 0;
            IpoptSolver solver(nlp, s);
            EXPECT_FALSE(solver.solve());
            EXPECT_EQ(solver.derivativeCheckErrors(), 0)
                << toString(spline) << " " << toString(cost);
        }
}

TEST(DmsDerivativesTest, AdaptiveShotsMeetTheirTolerance) {
    // One pendulum shot of 0.5 s with u = 2 from (1, -0.5): RK5 at 1e-10 against RK4 with
    // 20000 steps (error about 1e-14).
    auto problem = pendulumProblem(0.5);
    DmsSettings s = dmsSettings(1, 0.5, 0.1);
    s.integrationType_ = DmsSettings::RK5;
    s.absErrTol_ = s.relErrTol_ = 1e-10;
    ShotIntegrator<2, 1> shot(problem, s);
    const Eigen::Vector2d x0(1.0, -0.5);
    const Eigen::Matrix<double, 1, 1> u(2.0);
    shot.integrate(x0, u, u, 0.0, 0.5, true, false, 0.0);
    auto system = std::make_shared<Pendulum<>>();
    system->setController(std::make_shared<ct::core::ConstantController<2, 1>>(u));
    ct::core::Integrator<2> reference(system, ct::core::RK4);
    Eigen::Vector2d x = x0;
    reference.integrate_n_steps(x, 0.0, 20000, 0.5 / 20000);
    EXPECT_LT((shot.xEnd() - x).cwiseAbs().maxCoeff(), 1e-8);
    EXPECT_GT(shot.lastSteps(), 3);    // it did adapt: more than the first step's worth
    EXPECT_LT(shot.lastSteps(), 400);  // and not at the smallest step
    // Looser tolerances take fewer steps.
    DmsSettings loose = s;
    loose.absErrTol_ = loose.relErrTol_ = 1e-5;
    ShotIntegrator<2, 1> coarse(problem, loose);
    coarse.integrate(x0, u, u, 0.0, 0.5, false, false, 0.0);
    EXPECT_LT(coarse.lastSteps(), shot.lastSteps());
    EXPECT_LT((coarse.xEnd() - x).cwiseAbs().maxCoeff(), 1e-3);
}

TEST(DmsDerivativesTest, LimitedMemoryHessianAlsoSolvesTheOscillator) {
    const auto problem = oscillatorProblem();
    DmsSettings s = dmsSettings(25, 5.0, 0.01);
    DmsSolver<2, 1> exact(problem, s);
    s.solverSettings_.ipoptSettings_.hessian_approximation_ = "limited-memory";
    DmsSolver<2, 1> lbfgs(problem, s);
    exact.setInitialGuess(restGuess(25, 0.2));
    lbfgs.setInitialGuess(restGuess(25, 0.2));
    ASSERT_TRUE(exact.solve());
    ASSERT_TRUE(lbfgs.solve());
    EXPECT_NEAR(lbfgs.getCost(), exact.getCost(), 1e-7);
    // A linear-quadratic problem: Newton's method with the Hessian needs very few iterations.
    EXPECT_LE(exact.getIterationCount(), 3);
    EXPECT_GT(lbfgs.getIterationCount(), exact.getIterationCount());
}
