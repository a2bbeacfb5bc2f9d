// The NLP interface with Ipopt and NLopt on programs with known solutions.

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "../constraint/ExpectError.h"
#include "TestNlps.h"

using namespace ct::optcon;
using namespace ct_test;

namespace {

NlpSolverSettings ipopt(const std::string& hessian = "exact") {
    NlpSolverSettings s;
    s.solverType_ = NlpSolverType::IPOPT;
    s.ipoptSettings_.hessian_approximation_ = hessian;
    s.ipoptSettings_.tol_ = 1e-10;
    s.ipoptSettings_.constr_viol_tol_ = 1e-10;
    return s;
}

NlpSolverSettings nlopt(NloptAlgorithm a) {
    NlpSolverSettings s;
    s.solverType_ = NlpSolverType::NLOPT;
    s.nloptSettings_.algorithm_ = a;
    s.nloptSettings_.maxEvaluations_ = 20000;
    return s;
}

const Eigen::Vector4d kHs071(1.0, 4.74299963, 3.82114998, 1.37940829);

}  // namespace

TEST(IpoptSolverTest, Hs071WithExactHessian) {
    auto nlp = hs071(true);
    IpoptSolver solver(nlp, ipopt("exact"));
    ASSERT_TRUE(solver.solve()) << solver.getStatusMessage();
    EXPECT_EQ(solver.getStatus(), NlpStatus::SOLVED);
    EXPECT_NEAR(solver.getObjective(), 17.0140173, 1e-6);
    EXPECT_LT((nlp->getOptimizationVars() - Eigen::VectorXd(kHs071)).cwiseAbs().maxCoeff(), 1e-6);
    // Newton's method with the exact Hessian: a handful of iterations (Ipopt's docs: 8).
    EXPECT_LE(solver.getIterationCount(), 12);
    EXPECT_EQ(solver.getIterationRecords().size(), size_t(solver.getIterationCount()) + 1);
    // The multipliers of the two constraints: both active at the solution, non-zero.
    EXPECT_EQ(nlp->getOptVector()->getConstraintMultipliers().size(), 2);
    EXPECT_GT(nlp->getOptVector()->getConstraintMultipliers().cwiseAbs().minCoeff(), 1e-3);
}

TEST(IpoptSolverTest, Hs071WithLimitedMemoryHessian) {
    auto nlp = hs071(false);
    IpoptSolver solver(nlp, ipopt("limited-memory"));
    ASSERT_TRUE(solver.solve()) << solver.getStatusMessage();
    EXPECT_NEAR(solver.getObjective(), 17.0140173, 1e-6);
    EXPECT_LT((nlp->getOptimizationVars() - Eigen::VectorXd(kHs071)).cwiseAbs().maxCoeff(), 1e-5);
}

TEST(IpoptSolverTest, WarmStartFromTheSolutionNeedsFewIterations) {
    auto nlp = hs071(true);
    IpoptSolver solver(nlp, ipopt("exact"));
    ASSERT_TRUE(solver.solve());
    const int cold = solver.getIterationCount();
    solver.prepareWarmStart(50);
    ASSERT_TRUE(solver.solve()) << solver.getStatusMessage();
    EXPECT_LT(solver.getIterationCount(), cold);
    EXPECT_NEAR(solver.getObjective(), 17.0140173, 1e-6);
}

TEST(IpoptSolverTest, DerivativeCheckerPassesCorrectAndFlagsWrongDerivatives) {
    NlpSolverSettings s = ipopt("exact");
    s.ipoptSettings_.derivativeTest_ = "second-order";
    s.ipoptSettings_.max_iter_ = 0;
    {
        IpoptSolver solver(hs071(true), s);
        EXPECT_FALSE(solver.solve());  // max_iter 0: stops at the limit, no error
        EXPECT_EQ(solver.getStatus(), NlpStatus::MAX_ITERATIONS);
        EXPECT_EQ(solver.derivativeCheckErrors(), 0);
    }
    {
        IpoptSolver solver(hs071(true, 0.5), s);  // d f / d w2 off by 0.5
        solver.solve();
        EXPECT_GE(solver.derivativeCheckErrors(), 1);
    }
}

TEST(IpoptSolverTest, ProjectionOntoAHalfPlane) {
    auto nlp = nlp2D();
    IpoptSolver solver(nlp, ipopt("exact"));
    ASSERT_TRUE(solver.solve());
    EXPECT_NEAR(nlp->getOptimizationVars()(0), 0.0, 1e-7);
    EXPECT_NEAR(nlp->getOptimizationVars()(1), 1.0, 1e-7);
    EXPECT_NEAR(solver.getObjective(), 2.0, 1e-7);
    EXPECT_GT(nlp->updates, 0);  // updateProblem ran at the new points
}

TEST(IpoptSolverTest, InfeasibleConstraintsGiveAClearError) {
    // 3 <= x + y and x + y <= 1 in two rows: no point satisfies both.
    auto w = std::make_shared<OptVector>(2);
    w->setInitGuess(vec({0, 0}));
    auto sum = [](const Eigen::VectorXd& x) { return vec({x.sum()}); };
    auto ones = [](const Eigen::VectorXd&) { return Eigen::MatrixXd::Ones(1, 2).eval(); };
    auto c = std::make_shared<Constraints>();
    c->add(std::make_shared<FunctionConstraint>(w, vec({3.0}), vec({kInf}), sum, ones));
    c->add(std::make_shared<FunctionConstraint>(w, vec({-kInf}), vec({1.0}), sum, ones));
    auto f = [](const Eigen::VectorXd& x) { return x.squaredNorm(); };
    auto g = [](const Eigen::VectorXd& x) { return Eigen::VectorXd(2 * x); };
    auto nlp = std::make_shared<FunctionNlp>(w, std::make_shared<FunctionCost>(w, f, g), c);
    IpoptSolver solver(nlp, ipopt("limited-memory"));
    EXPECT_CT_ERROR(solver.solve(), "infeasible");
    EXPECT_EQ(solver.getStatus(), NlpStatus::INFEASIBLE);

    NloptSolver slsqp(nlp, nlopt(NloptAlgorithm::SLSQP));
    EXPECT_THROW(slsqp.solve(), ct::Error);
    EXPECT_TRUE(slsqp.getStatus() == NlpStatus::INFEASIBLE ||
                slsqp.getStatus() == NlpStatus::FAILED);
}

TEST(IpoptSolverTest, BadProgramsGiveClearErrors) {
    // Exact Hessian asked of a program without one.
    EXPECT_CT_ERROR(IpoptSolver(rosenbrockDisc(), ipopt("exact")), "no Hessian");
    // Constraint bounds crossed.
    EXPECT_CT_ERROR(IpoptSolver(nlp2D(2.0, 1.0), ipopt()).solve(), "above its upper bound");
    // A null program.
    EXPECT_CT_ERROR(IpoptSolver(nullptr, ipopt()), "null");
    // A guess of the wrong length.
    OptVector w(2);
    EXPECT_CT_ERROR(w.setInitGuess(vec({1, 2, 3})), "3 entries");
    EXPECT_CT_ERROR(w.setBounds(vec({0, 2}), vec({1, 1})), "variable 1");
}

TEST(IpoptSolverTest, AnObjectiveThatTurnsNonFiniteIsReported) {
    // Every evaluation of f is NaN: Ipopt cannot start, and the error names the objective.
    auto w = std::make_shared<OptVector>(1);
    w->setInitGuess(vec({0.5}));
    auto f = [](const Eigen::VectorXd&) { return std::numeric_limits<double>::quiet_NaN(); };
    auto g = [](const Eigen::VectorXd&) { return vec({0.0}); };
    auto nlp = std::make_shared<FunctionNlp>(w, std::make_shared<FunctionCost>(w, f, g),
                                             std::make_shared<Constraints>());
    IpoptSolver solver(nlp, ipopt("limited-memory"));
    EXPECT_CT_ERROR(solver.solve(), "objective is not finite");
}

TEST(NloptSolverTest, RosenbrockInTheUnitDisc) {
    for (NloptAlgorithm a : {NloptAlgorithm::SLSQP, NloptAlgorithm::MMA, NloptAlgorithm::AUGLAG}) {
        auto nlp = rosenbrockDisc();
        NloptSolver solver(nlp, nlopt(a));
        ASSERT_TRUE(solver.solve()) << toString(a) << ": " << solver.getStatusMessage();
        const double tol = a == NloptAlgorithm::AUGLAG ? 1e-4 : 1e-6;
        EXPECT_NEAR(nlp->getOptimizationVars()(0), 0.78641515, tol) << toString(a);
        EXPECT_NEAR(nlp->getOptimizationVars()(1), 0.61769831, tol) << toString(a);
        EXPECT_NEAR(solver.getObjective(), 0.045674808719501, tol) << toString(a);
        EXPECT_GT(solver.getIterationCount(), 1);
    }
    auto nlp = rosenbrockDisc();
    IpoptSolver solver(nlp, ipopt("limited-memory"));
    ASSERT_TRUE(solver.solve());
    EXPECT_NEAR(solver.getObjective(), 0.045674808719501, 1e-8);
}

TEST(NloptSolverTest, Hs071WithEqualityConstraints) {
    for (NloptAlgorithm a : {NloptAlgorithm::SLSQP, NloptAlgorithm::AUGLAG}) {
        auto nlp = hs071(false);
        NloptSolver solver(nlp, nlopt(a));
        ASSERT_TRUE(solver.solve()) << toString(a) << ": " << solver.getStatusMessage();
        const double tol = a == NloptAlgorithm::AUGLAG ? 1e-3 : 1e-6;
        EXPECT_NEAR(solver.getObjective(), 17.0140173, tol) << toString(a);
        EXPECT_LT((nlp->getOptimizationVars() - Eigen::VectorXd(kHs071)).cwiseAbs().maxCoeff(),
                  10 * tol)
            << toString(a);
        EXPECT_NE(solver.summary().find("converged"), std::string::npos);
    }
    // MMA cannot take the equality row.
    EXPECT_CT_ERROR(NloptSolver(hs071(false), nlopt(NloptAlgorithm::MMA)), "inequality");
}

TEST(NloptSolverTest, EvaluationLimitIsAStopNotAnError) {
    NlpSolverSettings s = nlopt(NloptAlgorithm::SLSQP);
    s.nloptSettings_.maxEvaluations_ = 3;
    NloptSolver solver(rosenbrockDisc(), s);
    EXPECT_FALSE(solver.solve());
    EXPECT_EQ(solver.getStatus(), NlpStatus::MAX_ITERATIONS);
    EXPECT_EQ(solver.getIterationCount(), 3);
    // A warm start limits the next solve only, and 0 evaluations is not a limit.
    EXPECT_CT_ERROR(solver.prepareWarmStart(0), "maxIterations");
    solver.prepareWarmStart(2);
    EXPECT_FALSE(solver.solve());
    EXPECT_EQ(solver.getIterationCount(), 2);
    EXPECT_FALSE(solver.solve());
    EXPECT_EQ(solver.getIterationCount(), 3);
}

TEST(NlpSolverSettingsTest, ValidationAndLoading) {
    NlpSolverSettings s;
    s.solverType_ = NlpSolverType::SNOPT;
    EXPECT_CT_ERROR(s.validate(), "SNOPT is not available");
    EXPECT_CT_ERROR(NlpSolver::create(nlp2D(), s), "SNOPT");
    s = NlpSolverSettings();
    s.ipoptSettings_.hessian_approximation_ = "bfgs";
    EXPECT_CT_ERROR(s.validate(), "hessian_approximation_");
    s = NlpSolverSettings();
    s.ipoptSettings_.max_iter_ = 2000000000;
    EXPECT_CT_ERROR(s.validate(), "max_iter_");
    s = NlpSolverSettings();
    s.nloptSettings_.maxEvaluations_ = 0;
    EXPECT_CT_ERROR(s.validate(), "maxEvaluations_");

    const std::string file = ::testing::TempDir() + "/nlp_settings.info";
    auto write = [&](const std::string& text) { std::ofstream(file) << text; };
    write(
        "nlp\n{\n  solverType NLOPT\n  ipopt\n  {\n    tol 1e-9\n    max_iter 77\n"
        "    hessian_approximation exact\n    linear_solver mumps\n  }\n  nlopt\n  {\n"
        "    algorithm AUGLAG\n    maxEvaluations 123\n    ftol_rel 1e-7\n  }\n}\n");
    NlpSolverSettings loaded;
    loaded.load(file);
    EXPECT_EQ(loaded.solverType_, NlpSolverType::NLOPT);
    EXPECT_EQ(loaded.ipoptSettings_.tol_, 1e-9);
    EXPECT_EQ(loaded.ipoptSettings_.max_iter_, 77);
    EXPECT_EQ(loaded.ipoptSettings_.hessian_approximation_, "exact");
    EXPECT_EQ(loaded.nloptSettings_.algorithm_, NloptAlgorithm::AUGLAG);
    EXPECT_EQ(loaded.nloptSettings_.maxEvaluations_, 123);
    EXPECT_EQ(loaded.nloptSettings_.ftol_rel_, 1e-7);
    // The solver the settings name.
    EXPECT_NE(dynamic_cast<NloptSolver*>(NlpSolver::create(nlp2D(), loaded).get()), nullptr);

    write("nlp\n{\n  ipopt\n  {\n    tolerance 1e-9\n  }\n}\n");
    EXPECT_CT_ERROR(loaded.load(file), "'tolerance': unknown key");
    write("nlp\n{\n  solverType GUROBI\n}\n");
    EXPECT_CT_ERROR(loaded.load(file), "unknown value 'GUROBI'");
    write("nlp\n{\n  ipopt\n  {\n    derivativeTest all\n  }\n}\n");
    EXPECT_CT_ERROR(loaded.load(file), "derivativeTest_");
    EXPECT_CT_ERROR(loaded.load(file, false, "dms"), "no block named 'dms'");
    std::remove(file.c_str());
    // Nothing changed by the failed loads.
    EXPECT_EQ(loaded.nloptSettings_.maxEvaluations_, 123);
}
