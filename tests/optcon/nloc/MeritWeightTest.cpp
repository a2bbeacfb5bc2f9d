// The weight rho of the defects in the merit function J + rho sum ||d_k||_1 is chosen by the solver
// (the exact-penalty rule of SQP), so that GNMS with default settings closes the gaps it opens.
// The problem is the original toolbox's unstable scalar test: x' = (1 + x) x + u from x0 = 2.5
// over 3 s (dt = 0.01, K_sim = 10, Euler with the sensitivity integrator), cost x^2 + u^2 and
// 10 x_K^2, every control -8.75, which holds x at its unstable equilibrium 2.5 (A = 6): the guess
// has no defects, the first Gauss-Newton step opens them. With the former fixed weight rho = 0,
// GNMS stopped after two iterations ("line search failed") with defects 6.69 and a cost of 29.25,
// below the optimum 34.64: an infeasible trajectory is cheaper.
#include <gtest/gtest.h>

#include <algorithm>

#include <random>

#include <ct/optcon/nloc/LQStepModel.h>
#include <ct/optcon/nloc/MeritFunction.h>
#include <ct/optcon/optcon.h>

using namespace ct::optcon;

namespace {

constexpr double kDt = 0.01;
constexpr int kK = 300;  // 3 s
constexpr double kX0 = 2.5, kU0 = -8.75;
constexpr double kKnownOptimum = 34.64;  // the original toolbox's test

using Vec1 = Eigen::Matrix<double, 1, 1>;

class UnstableScalar : public ct::core::ControlledSystem<1, 1> {
public:
    UnstableScalar* clone() const override { return new UnstableScalar(*this); }
    void computeControlledDynamics(const StateVectorT& x, const double&, const ControlVectorT& u,
                                   StateVectorT& dx) override {
        dx(0) = (1.0 + x(0)) * x(0) + u(0);
    }
};

class UnstableScalarLinear : public ct::core::LinearSystem<1, 1> {
public:
    UnstableScalarLinear* clone() const override { return new UnstableScalarLinear(*this); }
    const StateMatrixT& getDerivativeState(const StateVectorT& x, const ControlVectorT&,
                                           const double = 0.0) override {
        A_(0, 0) = 1.0 + 2.0 * x(0);
        return A_;
    }
    const StateControlMatrixT& getDerivativeControl(const StateVectorT&, const ControlVectorT&,
                                                    const double = 0.0) override {
        B_(0, 0) = 1.0;
        return B_;
    }

private:
    StateMatrixT A_ = StateMatrixT::Zero();
    StateControlMatrixT B_ = StateControlMatrixT::Zero();
};

ContinuousOptConProblem<1, 1> problem() {
    auto cost = std::make_shared<CostFunctionAnalytical<1, 1>>();
    cost->addIntermediateTerm(
        std::make_shared<TermQuadratic<1, 1>>(Vec1::Constant(1.0), Vec1::Constant(1.0)));
    cost->addFinalTerm(std::make_shared<TermQuadratic<1, 1>>(Vec1::Constant(10.0), Vec1::Zero()));
    return ContinuousOptConProblem<1, 1>(kK * kDt, Vec1::Constant(kX0),
                                         std::make_shared<UnstableScalar>(), cost,
                                         std::make_shared<UnstableScalarLinear>());
}

ct::core::StateFeedbackController<1, 1> guess() {
    ct::core::StateVectorArray<1> x(kK + 1, Vec1::Constant(kX0));
    ct::core::ControlVectorArray<1> u(kK, Vec1::Constant(kU0));
    ct::core::FeedbackArray<1, 1> L(kK, Vec1::Zero());
    return ct::core::StateFeedbackController<1, 1>(x, u, L, kDt);
}

// The default settings, except for the problem's discretisation.
NLOptConSettings defaults(NLOptConSettings::NLOCP_ALGORITHM algorithm, int K_shot = 1) {
    NLOptConSettings s;
    s.nlocp_algorithm = algorithm;
    s.K_shot = K_shot;
    s.dt = kDt;
    s.K_sim = 10;
    s.integrator = ct::core::EULER;
    s.useSensitivityIntegrator = true;
    s.printSummary = false;
    return s;
}

// The optimum by iLQR (a rollout: no defects, so no merit weight is involved), tightly converged.
double referenceOptimum() {
    auto s = defaults(NLOptConSettings::ILQR);
    s.min_cost_improvement = 1e-12;
    NLOptConSolver<1, 1> solver(problem(), s);
    solver.setInitialGuess(guess());
    EXPECT_TRUE(solver.solve()) << solver.summary();
    return solver.getCost();
}

std::string name(const NLOptConSettings& s) {
    return toString(s.nlocp_algorithm) + "(" + std::to_string(s.K_shot) + ")";
}

}  // namespace

TEST(MeritWeight, TheOptimumOfTheScalarProblem) {
    const double optimum = referenceOptimum();
    EXPECT_NEAR(optimum, kKnownOptimum, 1e-2);
    // GNMS with a fixed weight that is large enough finds it as well.
    auto s = defaults(NLOptConSettings::GNMS);
    s.meritFunctionRho = 10.0;
    NLOptConSolver<1, 1> solver(problem(), s);
    solver.setInitialGuess(guess());
    EXPECT_TRUE(solver.solve()) << solver.summary();
    EXPECT_LT(solver.getDefectNorm(), s.maxDefectSum);
    EXPECT_NEAR(solver.getCost(), optimum, 1e-3);
}

TEST(MeritWeight, GNMSWithDefaultSettingsClosesTheGapsAndReachesTheOptimum) {
    const double optimum = referenceOptimum();
    for (const int K_shot : {1, 5, 10}) {
        const NLOptConSettings s = defaults(NLOptConSettings::GNMS, K_shot);
        SCOPED_TRACE(name(s));
        ASSERT_EQ(s.meritFunctionRho, 0.0);  // the default floor: the weight is all automatic
        NLOptConSolver<1, 1> solver(problem(), s);
        solver.setInitialGuess(guess());
        EXPECT_EQ(solver.getDefectNorm(), 0.0);  // the guess is a rollout (an equilibrium)
        const double cost0 = solver.getCost(), defects0 = solver.getDefectNorm();
        EXPECT_TRUE(solver.solve()) << solver.summary();
        EXPECT_EQ(solver.getStatus(), SolverStatus::CONVERGED) << toString(solver.getStatus());
        EXPECT_LT(solver.getDefectNorm(), s.maxDefectSum);
        EXPECT_NEAR(solver.getCost(), optimum, 1e-3);
        EXPECT_NEAR(solver.getCost(), kKnownOptimum, 1e-2);

        const auto& records = solver.getIterationRecords();
        ASSERT_GT(records.size(), 2u);
        double rho = 0.0, costBefore = cost0, defectsBefore = defects0;
        for (const auto& r : records) {
            // The weight starts at the floor and never decreases within a solve.
            EXPECT_GE(r.rho, rho) << "iteration " << r.iteration;
            rho = r.rho;
            EXPECT_NEAR(r.merit, r.cost + r.rho * r.defectNorm, 1e-12 * r.merit);
            // Every accepted step decreased the merit with the weight its line search used.
            if (r.alpha > 0.0) {
                EXPECT_LT(r.cost + r.rho * r.defectNorm, costBefore + r.rho * defectsBefore)
                    << "iteration " << r.iteration;
            }
            costBefore = r.cost;
            defectsBefore = r.defectNorm;
        }
        EXPECT_EQ(records.front().rho, 0.0);  // no defects yet: the floor
        EXPECT_GT(records.back().rho, 0.0);   // the defects of the first step raised it
        EXPECT_EQ(solver.getMeritWeight(), records.back().rho);
        EXPECT_NE(solver.summary().find("rho"), std::string::npos);
    }
}

TEST(MeritWeight, ILQRIsUnchanged) {
    // iLQR's iterates are rollouts without defects: the weight stays at its floor and the cost
    // sequence is the one of the fixed weight (stored from the solver before the automatic weight).
    const std::vector<double> golden{60.48823928658274, 36.523671340586382, 34.687171370822092,
                                     34.64188007777215, 34.641748962531594, 34.641745367936927};
    for (const double floor : {0.0, 10.0}) {
        auto s = defaults(NLOptConSettings::ILQR);
        s.meritFunctionRho = floor;
        NLOptConSolver<1, 1> solver(problem(), s);
        solver.setInitialGuess(guess());
        EXPECT_TRUE(solver.solve()) << solver.summary();
        const auto& records = solver.getIterationRecords();
        ASSERT_EQ(records.size(), golden.size()) << solver.summary();
        for (std::size_t i = 0; i < golden.size(); ++i) {
            EXPECT_NEAR(records[i].cost, golden[i], 1e-10 * golden[i]) << "iteration " << i;
            EXPECT_EQ(records[i].defectNorm, 0.0);
            EXPECT_EQ(records[i].rho, floor);
        }
    }
}

TEST(MeritWeight, TheSettingIsAFloorAndANewIterateResetsTheWeight) {
    auto s = defaults(NLOptConSettings::GNMS);
    s.meritFunctionRho = 0.5;
    NLOptConSolver<1, 1> solver(problem(), s);
    EXPECT_EQ(solver.getMeritWeight(), 0.5);
    solver.setInitialGuess(guess());
    EXPECT_TRUE(solver.solve()) << solver.summary();
    for (const auto& r : solver.getIterationRecords())
        EXPECT_GE(r.rho, 0.5);
    EXPECT_GT(solver.getMeritWeight(), 0.5);  // the rule asked for more
    // A new iterate starts from the floor again: a new guess, or the warm start of MPC.
    solver.setInitialGuess(guess());
    EXPECT_EQ(solver.getMeritWeight(), 0.5);
    solver.solve();
    ASSERT_GT(solver.getMeritWeight(), 0.5);
    ASSERT_TRUE(solver.shiftIterate(10));
    EXPECT_EQ(solver.getMeritWeight(), 0.5);
    EXPECT_EQ(solver.getMerit(), solver.getCost() + 0.5 * solver.getDefectNorm());
}

TEST(MeritWeight, TheRuleMakesEveryStepADescentDirection) {
    // Nocedal & Wright (18.36): with rho at the bound, D phi = grad J'p - rho ||c||_1
    // <= -1/2 max(p'Hp, 0) - 0.1 rho ||c||_1.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> U(-10.0, 10.0);
    MeritFunction merit;
    merit.reset(0.25);
    double rho = merit.weight();
    for (int i = 0; i < 1000; ++i) {
        const double slope = U(rng), curvature = U(rng), c = std::abs(U(rng)) + 1e-3;
        merit.updateWeight(slope, curvature, c);
        EXPECT_GE(merit.weight(), rho);   // never decreases
        EXPECT_GE(merit.weight(), 0.25);  // the floor
        rho = merit.weight();
        const double bound = -0.5 * std::max(curvature, 0.0) - 0.1 * rho * c;
        EXPECT_LE(merit.directionalDerivative(slope, c), bound + 1e-12 * (1.0 + std::abs(bound)));
    }
    // Negligible or zero infeasibility, and non-finite bounds, change nothing.
    merit.reset(0.0);
    EXPECT_EQ(merit.updateWeight(1.0, 1.0, 0.0), 0.0);
    EXPECT_EQ(merit.updateWeight(1.0, 1.0, 1e-15, 1e-12), 0.0);
    EXPECT_EQ(merit.updateWeight(std::nan(""), 1.0, 1.0), 0.0);
    EXPECT_NEAR(merit.updateWeight(0.9, 0.0, 1.0), 1.0, 1e-15);  // 0.9 / (0.9 * 1)
    MeritTerms t;
    t.cost = 2.0;
    t.defectNorm = 0.5;
    t.constraintViolation = 0.25;
    EXPECT_EQ(merit.value(t), 2.0 + merit.weight() * 0.75);
}

TEST(MeritWeight, TheLQStepModelIsTheQuadraticFormOfTheLQProblem) {
    // Slope and curvature against the dense gradient and Hessian of a random LQ problem.
    constexpr int K = 3, n = 2, m = 1;
    LQOCProblem<n, m> lq(K);
    std::vector<Eigen::Vector2d> dx(K + 1);
    std::vector<Eigen::Matrix<double, 1, 1>> du(K);
    const int nz = (K + 1) * n + K * m;
    Eigen::VectorXd g(nz), p(nz);
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(nz, nz);
    auto xi = [](int k) { return k * n; };
    auto ui = [](int k) { return (K + 1) * n + k * m; };
    for (int k = 0; k <= K; ++k) {
        lq.Q_[k].setRandom();
        lq.Q_[k] = (lq.Q_[k] + lq.Q_[k].transpose()).eval();
        lq.qv_[k].setRandom();
        dx[k].setRandom();
        H.block<n, n>(xi(k), xi(k)) = lq.Q_[k];
        g.segment<n>(xi(k)) = lq.qv_[k];
        p.segment<n>(xi(k)) = dx[k];
        if (k == K)
            break;
        lq.P_[k].setRandom();
        lq.R_[k].setRandom();
        lq.R_[k] = (lq.R_[k] + lq.R_[k].transpose()).eval();
        lq.rv_[k].setRandom();
        du[k].setRandom();
        H.block<m, n>(ui(k), xi(k)) = lq.P_[k];
        H.block<n, m>(xi(k), ui(k)) = lq.P_[k].transpose();
        H.block<m, m>(ui(k), ui(k)) = lq.R_[k];
        g.segment<m>(ui(k)) = lq.rv_[k];
        p.segment<m>(ui(k)) = du[k];
    }
    const LQStepModel full = lqStepModel(lq, dx, du, false);
    EXPECT_TRUE(full.finite);
    EXPECT_NEAR(full.slope, g.dot(p), 1e-12);
    EXPECT_NEAR(full.curvature, p.dot(H * p), 1e-12);
    // A fixed initial state: dx_0 is left out of the step.
    Eigen::VectorXd p0 = p;
    p0.segment<n>(xi(0)).setZero();
    const LQStepModel fixed = lqStepModel(lq, dx, du, true);
    EXPECT_NEAR(fixed.slope, g.dot(p0), 1e-12);
    EXPECT_NEAR(fixed.curvature, p0.dot(H * p0), 1e-12);
    EXPECT_EQ(lqStepModel(lq, dx, du, false, false).curvature, 0.0);  // not asked for
    // Soft general rows: the penalty z v + Z v^2 / 2 of the violated ones along the step, against
    // its exact values at +-h (row 0 above its bound, row 1 below, row 2 inside).
    lq.enableGeneralConstraints(3, 0);
    Eigen::Vector3d Z(2.0, 0.5, 4.0), z(0.3, 0.1, 1.0);
    lq.setSoftGeneralConstraints(Z, z, Eigen::VectorXd(0), Eigen::VectorXd(0));
    for (int k = 0; k < K; ++k) {
        lq.C_[k].setRandom();
        lq.D_[k].setRandom();
        lq.d_lb_[k] << -2.0, 0.4, -1.0;  // lb - g
        lq.d_ub_[k] << -0.7, 3.0, 1.0;   // ub - g
    }
    auto penalty = [&](double a) {
        double sum = 0.0;
        for (int k = 0; k < K; ++k)
            for (int r = 0; r < 3; ++r) {
                const double y = a * (lq.C_[k].row(r).dot(dx[k]) + lq.D_[k].row(r).dot(du[k]));
                const double v = std::max({0.0, y - lq.d_ub_[k](r), lq.d_lb_[k](r) - y});
                sum += z(r) * v + 0.5 * Z(r) * v * v;
            }
        return sum;
    };
    const double h = 1e-4;
    const LQStepModel soft = lqStepModel(lq, dx, du, false);
    EXPECT_NEAR(soft.slope - full.slope, (penalty(h) - penalty(-h)) / (2 * h), 1e-6);
    EXPECT_NEAR(soft.curvature - full.curvature,
                (penalty(h) - 2 * penalty(0.0) + penalty(-h)) / (h * h), 1e-3);
    EXPECT_GT(std::abs(soft.slope - full.slope), 1e-3);  // the penalty counts
    dx[2](1) = std::nan("");
    EXPECT_FALSE(lqStepModel(lq, dx, du, false).finite);
}
