// The Gauss-Newton shooting family (iLQR, GNMS, GNMS(M)): exactness on LQ problems, agreement
// of the variants on nonlinear problems, and optimality checked by an independent method
// (the gradient of the single-shooting objective, re-implemented here, and Newton's method on it).
#include <gtest/gtest.h>

#include <ct/core/systems/LTISystem.h>

#include "TestProblems.h"

using namespace ct::optcon;
using ct_test::Pendulum;
using ct_test::PendulumLinear;

namespace {

constexpr double kDt = 0.05;
constexpr int kK = 40;  // 2 s

// The discrete map the solver differentiates (classical RK4, one substep), written again here.
template <typename Vec>
typename Vec::Scalar pendulumShootingCost(const Vec& u) {
    using T = typename Vec::Scalar;
    using V2 = Eigen::Matrix<T, 2, 1>;
    auto f = [](const V2& x, const T& uk) {
        V2 dx;
        Eigen::Matrix<T, 1, 1> uv;
        uv(0) = uk;
        ct_test::PendulumDynamics<T>::f(x, uv, dx);
        return dx;
    };
    const double q[2] = {0.5, 0.05}, qf[2] = {200.0, 20.0}, r = 0.02, target[2] = {M_PI, 0.0};
    V2 x(T(0.0), T(0.0));
    T J(0.0);
    for (int k = 0; k < u.size(); ++k) {
        for (int i = 0; i < 2; ++i)
            J += T(kDt * q[i]) * (x(i) - T(target[i])) * (x(i) - T(target[i]));
        J += T(kDt * r) * u(k) * u(k);
        // Scalar statements only: Eigen's AutoDiffScalar inside vector expressions can keep
        // references to temporaries.
        auto axpy = [](const V2& a, double h, const V2& b) {
            V2 out;
            for (int i = 0; i < 2; ++i)
                out(i) = a(i) + T(h) * b(i);
            return out;
        };
        const V2 k1 = f(x, u(k));
        const V2 k2 = f(axpy(x, kDt / 2, k1), u(k));
        const V2 k3 = f(axpy(x, kDt / 2, k2), u(k));
        const V2 k4 = f(axpy(x, kDt, k3), u(k));
        for (int i = 0; i < 2; ++i)
            x(i) = x(i) + T(kDt / 6) * (k1(i) + T(2.0) * k2(i) + T(2.0) * k3(i) + k4(i));
    }
    for (int i = 0; i < 2; ++i)
        J += T(qf[i]) * (x(i) - T(target[i])) * (x(i) - T(target[i]));
    return J;
}

// Central differences of the shooting objective (truncation ~1e-10 here, rounding ~1e-9).
Eigen::VectorXd shootingGradient(const Eigen::VectorXd& u) {
    const double h = 1e-5;
    Eigen::VectorXd g(u.size()), up = u, um = u;
    for (int i = 0; i < u.size(); ++i) {
        up(i) += h;
        um(i) -= h;
        g(i) = (pendulumShootingCost(up) - pendulumShootingCost(um)) / (2 * h);
        up(i) = um(i) = u(i);
    }
    return g;
}

Eigen::MatrixXd shootingHessian(const Eigen::VectorXd& u) {
    const double h = 1e-4;
    Eigen::MatrixXd H(u.size(), u.size());
    Eigen::VectorXd up = u, um = u;
    for (int i = 0; i < u.size(); ++i) {
        up(i) += h;
        um(i) -= h;
        H.col(i) = (shootingGradient(up) - shootingGradient(um)) / (2 * h);
        up(i) = um(i) = u(i);
    }
    return 0.5 * (H + H.transpose());
}

ct::core::StateFeedbackController<2, 1> pendulumGuess(bool interpolateStates) {
    ct::core::StateVectorArray<2> x(kK + 1, Eigen::Vector2d::Zero());
    if (interpolateStates)
        for (int k = 0; k <= kK; ++k)
            x[k] << M_PI * k / kK, 0.0;  // inconsistent states: GNMS starts with gaps
    ct::core::ControlVectorArray<1> u(kK, Eigen::Matrix<double, 1, 1>::Zero());
    ct::core::FeedbackArray<2, 1> K(kK, Eigen::Matrix<double, 1, 2>::Zero());
    return ct::core::StateFeedbackController<2, 1>(x, u, K, kDt);
}

NLOptConSolver<2, 1> makePendulumSolver(NLOptConSettings::NLOCP_ALGORITHM a, int K_shot) {
    ContinuousOptConProblem<2, 1> problem(
        kK * kDt, Eigen::Vector2d::Zero(), std::make_shared<Pendulum<>>(),
        ct_test::pendulumCost<2, 1>(), std::make_shared<PendulumLinear<>>());
    return NLOptConSolver<2, 1>(problem, ct_test::tightSettings(a, K_shot, kDt));
}

Eigen::VectorXd controlsOf(const NLOptConSolver<2, 1>& solver) {
    Eigen::VectorXd u(kK);
    for (int k = 0; k < kK; ++k)
        u(k) = solver.getControls()[k](0);
    return u;
}

}  // namespace

TEST(NLOptConSolver, AllVariantsReachTheSameVerifiedOptimumOfThePendulumSwingUp) {
    struct Variant {
        NLOptConSettings::NLOCP_ALGORITHM algorithm;
        int K_shot;
        bool gaps;
    };
    std::vector<Eigen::VectorXd> solutions;
    std::vector<double> costs;
    for (const Variant v :
         {Variant{NLOptConSettings::ILQR, 1, false}, Variant{NLOptConSettings::GNMS, 1, true},
          Variant{NLOptConSettings::GNMS, 5, true}}) {
        auto solver = makePendulumSolver(v.algorithm, v.K_shot);
        solver.setInitialGuess(pendulumGuess(v.gaps));
        EXPECT_TRUE(solver.solve()) << toString(solver.getStatus()) << "\n" << solver.summary();
        EXPECT_LT(solver.getDefectNorm(), 1e-10);
        // The merit never increases with a line search.
        const auto& records = solver.getIterationRecords();
        for (std::size_t i = 1; i < records.size(); ++i)
            EXPECT_LE(records[i].merit, records[i - 1].merit + 1e-12 * std::abs(records[0].merit));
        const Eigen::VectorXd u = controlsOf(solver);
        // Independent check: the solver's cost equals the re-implemented shooting objective, and
        // its gradient vanishes there.
        EXPECT_NEAR(solver.getCost(), pendulumShootingCost(u), 1e-9 * solver.getCost());
        EXPECT_LT(shootingGradient(u).cwiseAbs().maxCoeff(), 1e-6)
            << "stalled short of the optimum";
        solutions.push_back(u);
        costs.push_back(solver.getCost());
    }
    // Newton's method on the re-implemented objective, from a perturbed start, finds the same
    // point.
    Eigen::VectorXd u = solutions[0];
    for (int k = 0; k < kK; ++k)
        u(k) += 0.05 * std::sin(0.3 * k);
    for (int iter = 0; iter < 20; ++iter) {
        const Eigen::VectorXd g = shootingGradient(u);
        if (g.cwiseAbs().maxCoeff() < 1e-8)
            break;
        u -= shootingHessian(u).ldlt().solve(g);
    }
    EXPECT_LT(shootingGradient(u).cwiseAbs().maxCoeff(), 1e-7);
    const double optimum = pendulumShootingCost(u);
    for (std::size_t i = 0; i < solutions.size(); ++i) {
        EXPECT_NEAR(costs[i], optimum, 1e-6 * optimum) << "variant " << i;
        EXPECT_LT((solutions[i] - u).cwiseAbs().maxCoeff(), 1e-5) << "variant " << i;
    }
}

TEST(NLOptConSolver, DynamicSizeEqualsFixedSize) {
    auto fixed = makePendulumSolver(NLOptConSettings::GNMS, 1);
    fixed.setInitialGuess(pendulumGuess(true));
    fixed.solve();

    constexpr int Dyn = Eigen::Dynamic;
    ContinuousOptConProblem<Dyn, Dyn> problem(
        kK * kDt, Eigen::VectorXd::Zero(2), std::make_shared<Pendulum<Dyn, Dyn>>(),
        ct_test::pendulumCost<Dyn, Dyn>(), std::make_shared<PendulumLinear<Dyn, Dyn>>());
    NLOptConSolver<Dyn, Dyn> dynamic(problem,
                                     ct_test::tightSettings(NLOptConSettings::GNMS, 1, kDt));
    const auto guess = pendulumGuess(true);
    ct::core::StateVectorArray<Dyn> x(guess.x_ref().begin(), guess.x_ref().end());
    ct::core::ControlVectorArray<Dyn> u(guess.uff().begin(), guess.uff().end());
    ct::core::FeedbackArray<Dyn, Dyn> K(guess.K().begin(), guess.K().end());
    dynamic.setInitialGuess(ct::core::StateFeedbackController<Dyn, Dyn>(x, u, K, kDt));
    dynamic.solve();
    EXPECT_EQ(fixed.getIterationRecords().size(), dynamic.getIterationRecords().size());
    EXPECT_NEAR(fixed.getCost(), dynamic.getCost(), 1e-12 * fixed.getCost());
    for (int k = 0; k < kK; ++k)
        EXPECT_NEAR(fixed.getControls()[k](0), dynamic.getControls()[k](0), 1e-9);
}

TEST(NLOptConSolver, RejectsBadInput) {
    auto solver = makePendulumSolver(NLOptConSettings::ILQR, 1);
    EXPECT_THROW(solver.solve(), ct::Error);  // no initial guess
    ct::core::StateVectorArray<2> x(11, Eigen::Vector2d::Zero());
    ct::core::ControlVectorArray<1> u(10, Eigen::Matrix<double, 1, 1>::Zero());
    ct::core::FeedbackArray<2, 1> K(10, Eigen::Matrix<double, 1, 2>::Zero());
    EXPECT_THROW(solver.setInitialGuess(ct::core::StateFeedbackController<2, 1>(x, u, K, kDt)),
                 ct::Error);  // 10 stages, the problem has 40
    NLOptConSettings bad = ct_test::tightSettings(NLOptConSettings::GNMS, 1, 0.03);  // 2 s / 0.03
    ContinuousOptConProblem<2, 1> problem(kK * kDt, Eigen::Vector2d::Zero(),
                                          std::make_shared<Pendulum<>>(),
                                          ct_test::pendulumCost<2, 1>());
    EXPECT_THROW((NLOptConSolver<2, 1>(problem, bad)), ct::Error);
    bad.dt = kDt;
    bad.K_sim = 0;
    EXPECT_THROW((NLOptConSolver<2, 1>(problem, bad)), ct::Error);
    // Resource bounds: a horizon of 1e12 stages (int overflow before), of 2 million stages
    // (more than the bound), of more memory than the bound; each names what was too much.
    using Problem = ContinuousOptConProblem<2, 1>;
    const auto messageOf = [&](double tf, double dt) {
        NLOptConSettings s = ct_test::tightSettings(NLOptConSettings::GNMS, 1, dt);
        try {
            NLOptConSolver<2, 1>(
                Problem(tf, Eigen::Vector2d::Zero(), std::make_shared<Pendulum<>>(),
                        ct_test::pendulumCost<2, 1>()),
                s);
        } catch (const ct::Error& e) {
            return std::string(e.what());
        }
        return std::string("no exception");
    };
    EXPECT_NE(messageOf(1e10, 0.01).find("stages, more than 1000000"), std::string::npos);
    EXPECT_NE(messageOf(2e4, 0.01).find("stages, more than 1000000"), std::string::npos);
    {
        // 5000 stages of 200 states: about 19 GB of workspace, refused before any is allocated.
        constexpr int Dyn = Eigen::Dynamic;
        auto system = std::make_shared<ct::core::LTISystem<Dyn, Dyn>>(
            Eigen::MatrixXd::Zero(200, 200), Eigen::MatrixXd::Zero(200, 1));
        auto cost = std::make_shared<CostFunctionAnalytical<Dyn, Dyn>>(200, 1);
        cost->addIntermediateTerm(std::make_shared<TermQuadratic<Dyn, Dyn>>(
            Eigen::MatrixXd::Identity(200, 200), Eigen::MatrixXd::Identity(1, 1)));
        ContinuousOptConProblem<Dyn, Dyn> big(50.0, Eigen::VectorXd::Zero(200), system, cost,
                                              system);
        try {
            NLOptConSolver<Dyn, Dyn>(big, ct_test::tightSettings(NLOptConSettings::GNMS, 1, 0.01));
            ADD_FAILURE() << "no exception";
        } catch (const ct::Error& e) {
            EXPECT_NE(std::string(e.what()).find("GB of workspace, more than 16 GB"),
                      std::string::npos)
                << e.what();
        }
    }
    EXPECT_THROW(Problem(-1.0, Eigen::Vector2d::Zero(), std::make_shared<Pendulum<>>(),
                         ct_test::pendulumCost<2, 1>()),
                 ct::Error);
    EXPECT_THROW(Problem(1.0, Eigen::Vector2d(std::nan(""), 0.0), std::make_shared<Pendulum<>>(),
                         ct_test::pendulumCost<2, 1>()),
                 ct::Error);
}
