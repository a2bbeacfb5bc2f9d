// DMS with Ipopt and NLopt: against GNMS on the same discrete problem (a damped oscillator as in
// the original's DMS test, with our own weights and target, and the pendulum swing-up), both
// splines and cost evaluators, a torque bound, and bad input.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "../constraint/ExpectError.h"
#include "DmsTestProblems.h"

using namespace ct::optcon;
using namespace ct_test;

namespace {

using Dms = DmsSolver<2, 1>;
using Gnms = NLOptConSolver<2, 1>;

double maxStateDifference(const ct::core::StateVectorArray<2>& a,
                          const ct::core::StateVectorArray<2>& b) {
    EXPECT_EQ(a.size(), b.size());
    double d = 0.0;
    for (size_t i = 0; i < std::min(a.size(), b.size()); ++i)
        d = std::max(d, (a[i] - b[i]).cwiseAbs().maxCoeff());
    return d;
}

//! DMS (ZOH, SIMPLE, RK4) and GNMS on one grid: same discrete problem, same optimum.
void expectAgreement(const ContinuousOptConProblem<2, 1>& problem, int N, int K_sim,
                     const ct::core::StateFeedbackController<2, 1>& guess) {
    const double T = problem.getTimeHorizon(), h = T / N;
    Dms dms(problem, dmsSettings(size_t(N), T, h / K_sim));
    dms.setInitialGuess(guess);
    ASSERT_TRUE(dms.solve()) << dms.summary();
    Gnms gnms(problem, gnmsSettings(h, K_sim));
    gnms.setInitialGuess(guess);
    ASSERT_TRUE(gnms.solve()) << gnms.summary();
    EXPECT_NEAR(dms.getCost(), gnms.getCost(), 1e-6);
    EXPECT_LT(maxStateDifference(dms.getStates(), gnms.getStates()), 1e-4);
    EXPECT_LT(dms.getConstraintViolation(), 1e-9);
    EXPECT_EQ(dms.getStatus(), SolverStatus::CONVERGED);
}

//! The control of one shot: u0 held, or the line from u0 to u1 over [t0, t0 + h].
class ShotControl : public ct::core::Controller<2, 1> {
public:
    ShotControl(double u0, double u1, double t0, double h) : u0_(u0), u1_(u1), t0_(t0), h_(h) {}
    ShotControl* clone() const override { return new ShotControl(*this); }
    void computeControl(const Eigen::Matrix<double, 2, 1>&, const double& t,
                        Eigen::Matrix<double, 1, 1>& u) override {
        const double tau = std::min(1.0, std::max(0.0, (t - t0_) / h_));
        u(0) = (1.0 - tau) * u0_ + tau * u1_;
    }

private:
    double u0_, u1_, t0_, h_;
};

//! The final state when the solution's controls drive the oscillator from x0, shot after shot
//! with Dormand-Prince at tight tolerances (not the DMS integrator, not its nodes).
Eigen::Vector2d simulateControls(const Dms& dms, bool linear) {
    auto system = std::make_shared<ct::core::SecondOrderSystem>(0.5, 0.01);
    ct::core::Integrator<2> integrator(system, ct::core::ODE45);
    integrator.setTolerances(1e-12, 1e-12);
    const auto& u = dms.getControls();
    const double h = dms.getStageDt();
    Eigen::Vector2d x = Eigen::Vector2d::Zero();
    for (int s = 0; s < dms.getNumStages(); ++s) {
        const double u0 = u[size_t(s)](0), u1 = linear ? u[size_t(s) + 1](0) : u0;
        system->setController(std::make_shared<ShotControl>(u0, u1, s * h, h));
        integrator.integrate_adaptive(x, s * h, (s + 1) * h, 1e-3);
    }
    return x;
}

}  // namespace

TEST(DmsSolverTest, OscillatorAgreesWithGnms) {
    expectAgreement(oscillatorProblem(), 25, 20, restGuess(25, 0.2));
}

TEST(DmsSolverTest, PendulumSwingUpAgreesWithGnms) {
    // From a guess with gaps (states interpolated to upright): both solvers close them.
    expectAgreement(pendulumProblem(3.0), 30, 10, pendulumGuess(30, 0.1, true));
}

TEST(DmsSolverTest, EverySplineAndCostEvaluatorConverges) {
    // The oscillator with both splines and both cost evaluators: each converges, meets the
    // continuity constraints, and its final state is what an independent integration of its
    // controls gives (Dormand-Prince at tight tolerances, shot by shot).
    const auto problem = oscillatorProblem();
    std::vector<double> costs;
    for (auto spline : {DmsSettings::ZERO_ORDER_HOLD, DmsSettings::PIECEWISE_LINEAR})
        for (auto evaluator : {DmsSettings::SIMPLE, DmsSettings::FULL}) {
            DmsSettings s = dmsSettings(25, 5.0, 0.01);
            s.splineType_ = spline;
            s.costEvaluationType_ = evaluator;
            Dms dms(problem, s);
            dms.setInitialGuess(restGuess(25, 0.2));
            ASSERT_TRUE(dms.solve()) << dms.summary();
            EXPECT_LT(dms.getConstraintViolation(), 1e-9);
            costs.push_back(dms.getCost());

            // RK4 with 20 steps per shot against tight Dormand-Prince: ~1e-9.
            const Eigen::Vector2d x =
                simulateControls(dms, spline == DmsSettings::PIECEWISE_LINEAR);
            EXPECT_LT((x - dms.getStates().back()).cwiseAbs().maxCoeff(), 1e-7)
                << toString(spline) << " " << toString(evaluator);
            // The policy gives the spline itself: held, or the line, also on the last shot.
            auto policy = dms.getSolution();
            const auto& u = dms.getControls();
            Eigen::Matrix<double, 1, 1> uPolicy;
            for (double t : {0.05, 2.13, 4.95, 4.999}) {
                policy.computeControl(Eigen::Vector2d::Zero(), t, uPolicy);
                const int shot = std::min(int(t / 0.2), 24);
                const double w = t / 0.2 - shot;
                const double expected =
                    spline == DmsSettings::ZERO_ORDER_HOLD
                        ? u[size_t(shot)](0)
                        : (1 - w) * u[size_t(shot)](0) + w * u[size_t(shot) + 1](0);
                EXPECT_NEAR(uPolicy(0), expected, 1e-9) << toString(spline) << " t = " << t;
            }
        }
    // The four transcriptions of one continuous problem: costs within a few percent.
    for (double c : costs)
        EXPECT_NEAR(c, costs.front(), 0.05 * costs.front());
    // FULL integrates the cost along the shots: with ZOH it differs from the node sum.
    EXPECT_GT(std::abs(costs[1] - costs[0]), 1e-6);
}

TEST(DmsSolverTest, TorqueBoundAgreesWithConstrainedGnms) {
    // The pendulum swing-up with |u| <= 60 % of the free optimum's peak, on one grid.
    const int N = 40, K_sim = 5;
    const double T = 2.0, h = T / N;
    auto problem = pendulumProblem(T);
    Gnms free(problem, gnmsSettings(h, K_sim));
    free.setInitialGuess(pendulumGuess(N, h, false));
    ASSERT_TRUE(free.solve());
    double peak = 0.0;
    for (const auto& u : free.getControls())
        peak = std::max(peak, std::abs(u(0)));
    const double limit = 0.6 * peak;
    auto box = std::make_shared<ConstraintContainerAnalytical<2, 1>>();
    box->addIntermediateConstraint(
        std::make_shared<ControlInputConstraint<2, 1>>(Eigen::Matrix<double, 1, 1>(-limit),
                                                       Eigen::Matrix<double, 1, 1>(limit)),
        false);
    problem.setInputBoxConstraints(box);

    Dms dms(problem, dmsSettings(N, T, h / K_sim));
    dms.setInitialGuess(pendulumGuess(N, h, false));
    ASSERT_TRUE(dms.solve()) << dms.summary();
    NLOptConSettings gs = gnmsSettings(h, K_sim);
    gs.meritFunctionRho = 0.0;
    gs.min_cost_improvement = 1e-10;
    Gnms gnms(problem, gs);
    gnms.setInitialGuess(pendulumGuess(N, h, false));
    ASSERT_TRUE(gnms.solve()) << gnms.summary();
    double dmsPeak = 0.0;
    for (const auto& u : dms.getControls())
        dmsPeak = std::max(dmsPeak, std::abs(u(0)));
    EXPECT_LE(dmsPeak, limit + 1e-8);
    EXPECT_GT(dmsPeak, limit - 1e-6);  // it binds
    EXPECT_NEAR(dms.getCost(), gnms.getCost(), 1e-5 * gnms.getCost());
    EXPECT_LT(maxStateDifference(dms.getStates(), gnms.getStates()), 1e-3);
}

TEST(DmsSolverTest, NloptSolvesASmallProblemLikeIpopt) {
    const auto problem = oscillatorProblem(2.0);
    DmsSettings s = dmsSettings(8, 2.0, 0.05);
    Dms ipopt(problem, s);
    ipopt.setInitialGuess(restGuess(8, 0.25));
    ASSERT_TRUE(ipopt.solve());
    for (NloptAlgorithm a : {NloptAlgorithm::SLSQP, NloptAlgorithm::AUGLAG}) {
        s.solverSettings_.solverType_ = NlpSolverType::NLOPT;
        s.solverSettings_.nloptSettings_.algorithm_ = a;
        s.solverSettings_.nloptSettings_.maxEvaluations_ = 20000;
        Dms nlopt(problem, s);
        nlopt.setInitialGuess(restGuess(8, 0.25));
        ASSERT_TRUE(nlopt.solve()) << nlopt.summary();
        const double tol = a == NloptAlgorithm::SLSQP ? 1e-6 : 1e-3;
        EXPECT_NEAR(nlopt.getCost(), ipopt.getCost(), tol * ipopt.getCost()) << toString(a);
        EXPECT_LT(maxStateDifference(nlopt.getStates(), ipopt.getStates()), 10 * tol);
    }
}

TEST(DmsSolverTest, BadInputGivesClearErrors) {
    const auto problem = oscillatorProblem();
    DmsSettings s = dmsSettings(25, 5.0, 0.01);
    auto with = [&](auto change) {
        DmsSettings b = s;
        change(b);
        return b;
    };
    EXPECT_CT_ERROR(Dms(problem, with([](DmsSettings& b) { b.N_ = 0; })), "N_");
    EXPECT_CT_ERROR(Dms(problem, with([](DmsSettings& b) { b.dt_sim_ = 0.0; })), "dt_sim_");
    EXPECT_CT_ERROR(Dms(problem, with([](DmsSettings& b) { b.dt_sim_ = -1.0; })), "dt_sim_");
    EXPECT_CT_ERROR(with([](DmsSettings& b) { b.T_ = 0.0; }).validate(), "T_");
    EXPECT_CT_ERROR(Dms(problem, with([](DmsSettings& b) {
                            b.solverSettings_.solverType_ = NlpSolverType::SNOPT;
                        })),
                    "SNOPT");
    EXPECT_CT_ERROR(Dms(problem, with([](DmsSettings& b) {
                            b.solverSettings_.solverType_ = static_cast<NlpSolverType>(7);
                        })),
                    "unknown solverType_");
    EXPECT_CT_ERROR(
        Dms(problem, with([](DmsSettings& b) { b.objectiveType_ = DmsSettings::OPTIMIZE_GRID; })),
        "OPTIMIZE_GRID");
    EXPECT_CT_ERROR(Dms(problem, with([](DmsSettings& b) { b.nThreads_ = 100000; })), "nThreads_");
    Dms dms(problem, s);
    EXPECT_CT_ERROR(dms.solve(), "setInitialGuess first");
    EXPECT_CT_ERROR(dms.getSolution(), "no solution yet");
    // A step so small that one shot would take 2e8 steps: an error naming the limit, not a hang.
    Dms tiny(problem, with([](DmsSettings& b) { b.dt_sim_ = 1e-9; }));
    tiny.setInitialGuess(restGuess(25, 0.2));
    EXPECT_CT_ERROR(tiny.solve(), "maxStepsPerShot_");
    // The cost's clock survives a new configuration.
    dms.setCostTimeOffset(1.5);
    dms.configure(s);
    EXPECT_EQ(dms.getCostTimeOffset(), 1.5);
    EXPECT_CT_ERROR(dms.setInitialGuess(restGuess(24, 0.2)), "24 controls", "25 shots");
    EXPECT_CT_ERROR(dms.changeTimeHorizon(-1.0), "tf");
    EXPECT_CT_ERROR(dms.changeInitialState(Eigen::Vector2d(NAN, 0)), "x0");
    // Crossed box bounds are infeasible.
    auto box = std::make_shared<ConstraintContainerAnalytical<2, 1>>();
    box->addIntermediateConstraint(
        std::make_shared<ControlInputConstraint<2, 1>>(Eigen::Matrix<double, 1, 1>(-1.0),
                                                       Eigen::Matrix<double, 1, 1>(1.0)),
        false);
    box->addIntermediateConstraint(
        std::make_shared<ControlInputConstraint<2, 1>>(Eigen::Matrix<double, 1, 1>(2.0),
                                                       Eigen::Matrix<double, 1, 1>(3.0)),
        false);
    auto boxed = problem;
    boxed.setInputBoxConstraints(box);
    EXPECT_CT_ERROR(Dms(boxed, s), "infeasible box constraints");
}

TEST(DmsSolverTest, SettingsLoadFromInfoWithStrictKeys) {
    const std::string file = ::testing::TempDir() + "/dms_settings.info";
    auto write = [&](const std::string& text) { std::ofstream(file) << text; };
    write(
        "dms\n{\n  N 12\n  T 3.5\n  nThreads 2\n  splineType PIECEWISE_LINEAR\n"
        "  costEvaluationType FULL\n  integrationType RK5\n  dt_sim 0.02\n  absErrTol 1e-9\n"
        "  relErrTol 1e-8\n  nlp\n  {\n    solverType NLOPT\n    nlopt\n    {\n"
        "      algorithm SLSQP\n    }\n  }\n}\n");
    DmsSettings s;
    s.load(file);
    EXPECT_EQ(s.N_, 12u);
    EXPECT_EQ(s.T_, 3.5);
    EXPECT_EQ(s.nThreads_, 2u);
    EXPECT_EQ(s.splineType_, DmsSettings::PIECEWISE_LINEAR);
    EXPECT_EQ(s.costEvaluationType_, DmsSettings::FULL);
    EXPECT_EQ(s.integrationType_, DmsSettings::RK5);
    EXPECT_EQ(s.dt_sim_, 0.02);
    EXPECT_EQ(s.absErrTol_, 1e-9);
    EXPECT_EQ(s.relErrTol_, 1e-8);
    EXPECT_EQ(s.solverSettings_.solverType_, NlpSolverType::NLOPT);
    write("dms\n{\n  N 12\n  shots 3\n}\n");
    EXPECT_CT_ERROR(s.load(file), "'shots': unknown key");
    write("dms\n{\n  N 0\n}\n");
    EXPECT_CT_ERROR(s.load(file), "N_");
    write("dms\n{\n  dt_sim -0.1\n}\n");
    EXPECT_CT_ERROR(s.load(file), "dt_sim_");
    write("dms\n{\n  integrationType RK45\n}\n");
    EXPECT_CT_ERROR(s.load(file), "unknown value 'RK45'");
    std::remove(file.c_str());
    EXPECT_EQ(s.N_, 12u);  // unchanged by the failed loads
}
