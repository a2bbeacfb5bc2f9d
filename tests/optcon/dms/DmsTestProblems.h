#pragma once

// DMS test problems: a damped oscillator as in the original's DMS test (our own weights and
// target) and the pendulum swing-up of the GNMS tests, with the settings that make DMS and GNMS
// solve the same discrete problem (zero-order hold, nodes' cost, RK4 with the same steps).

#include <ct/optcon/optcon.h>

#include "../nloc/TestProblems.h"

namespace ct_test {

//! x'' + 2 zeta w x' + w^2 x = u with w = 0.5, zeta = 0.01, from rest to x = (2, -1) in 5 s.
inline ct::optcon::ContinuousOptConProblem<2, 1> oscillatorProblem(double T = 5.0) {
    using namespace ct::optcon;
    const double w = 0.5, zeta = 0.01;
    auto system = std::make_shared<ct::core::SecondOrderSystem>(w, zeta);
    Eigen::Matrix2d A;
    A << 0, 1, -w * w, -2 * zeta * w;
    const Eigen::Vector2d B(0, 1.0);  // SecondOrderSystem: g_dc u, g_dc = 1
    auto linear = std::make_shared<ct::core::LTISystem<2, 1>>(A, B);
    const Eigen::Vector2d xT(2.0, -1.0);
    const Eigen::Matrix<double, 1, 1> u0 = Eigen::Matrix<double, 1, 1>::Zero();
    auto cost = std::make_shared<CostFunctionAnalytical<2, 1>>();
    cost->addIntermediateTerm(std::make_shared<TermQuadratic<2, 1>>(
        Eigen::Vector2d(0.1, 0.1).asDiagonal(), Eigen::Matrix<double, 1, 1>(1.0), xT, u0));
    cost->addFinalTerm(std::make_shared<TermQuadratic<2, 1>>(
        Eigen::Vector2d(100, 100).asDiagonal(), Eigen::Matrix<double, 1, 1>::Zero(), xT, u0));
    return ContinuousOptConProblem<2, 1>(T, Eigen::Vector2d::Zero(), system, cost, linear);
}

//! Tight Ipopt settings (limited-memory Hessian).
inline ct::optcon::DmsSettings dmsSettings(size_t N, double T, double dtSim) {
    ct::optcon::DmsSettings s;
    s.N_ = N;
    s.T_ = T;
    s.dt_sim_ = dtSim;
    s.integrationType_ = ct::optcon::DmsSettings::RK4;
    s.solverSettings_.solverType_ = ct::optcon::NlpSolverType::IPOPT;
    s.solverSettings_.ipoptSettings_.tol_ = 1e-11;
    s.solverSettings_.ipoptSettings_.constr_viol_tol_ = 1e-11;
    s.solverSettings_.ipoptSettings_.max_iter_ = 500;
    return s;
}

//! GNMS on the same grid: stages of the shot length, RK4 with the same substeps.
inline ct::optcon::NLOptConSettings gnmsSettings(double dt, int K_sim) {
    ct::optcon::NLOptConSettings s = tightSettings(ct::optcon::NLOptConSettings::GNMS, 1, dt);
    s.K_sim = K_sim;
    s.min_cost_improvement = 1e-13;
    s.maxDefectSum = 1e-11;
    s.maxConstraintViolation = 1e-9;
    return s;
}

//! Zero controls, states at x0.
inline ct::core::StateFeedbackController<2, 1> restGuess(int K, double dt,
                                                         const Eigen::Vector2d& x0 = {0, 0}) {
    ct::core::StateVectorArray<2> x(K + 1, x0);
    ct::core::ControlVectorArray<1> u(K, Eigen::Matrix<double, 1, 1>::Zero());
    ct::core::FeedbackArray<2, 1> L(K, Eigen::Matrix<double, 1, 2>::Zero());
    return ct::core::StateFeedbackController<2, 1>(x, u, L, dt);
}

}  // namespace ct_test
