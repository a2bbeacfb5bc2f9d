#pragma once

// Nonlinear test problems for the Gauss-Newton shooting solvers.

#include <ct/optcon/optcon.h>

// Compiled once in SolverInstantiations*.cpp (the ct_optcon_test_pendulum and _support libraries).
extern template class ct::optcon::NLOptConSolver<2, 1>;
extern template class ct::optcon::DmsSolver<2, 1>;

namespace ct_test {

//! A damped pendulum, theta = 0 hanging down: theta'' = -g/l sin(theta) - d theta' + u/(m l^2).
template <typename SCALAR>
struct PendulumDynamics {
    static constexpr double g = 9.81, l = 1.0, m = 1.0, d = 0.1;
    template <typename XV, typename UV, typename DX>
    static void f(const XV& x, const UV& u, DX& dx) {
        using std::sin;
        dx(0) = x(1);
        dx(1) = -g / l * sin(x(0)) - d * x(1) + u(0) / (m * l * l);
    }
};

template <int N = 2, int M = 1>
class Pendulum : public ct::core::ControlledSystem<N, M> {
public:
    using Base = ct::core::ControlledSystem<N, M>;
    Pendulum() : Base(2, 1, ct::core::GENERAL) {}
    Pendulum* clone() const override { return new Pendulum(*this); }
    void computeControlledDynamics(const typename Base::StateVectorT& x, const double&,
                                   const typename Base::ControlVectorT& u,
                                   typename Base::StateVectorT& dx) override {
        PendulumDynamics<double>::f(x, u, dx);
    }
};

//! Analytic Jacobians of the pendulum.
template <int N = 2, int M = 1>
class PendulumLinear : public ct::core::LinearSystem<N, M> {
public:
    using Base = ct::core::LinearSystem<N, M>;
    PendulumLinear() : Base(2, 1) {
        A_.setZero(2, 2);
        B_.setZero(2, 1);
    }
    PendulumLinear* clone() const override { return new PendulumLinear(*this); }
    const typename Base::StateMatrixT& getDerivativeState(const typename Base::StateVectorT& x,
                                                          const typename Base::ControlVectorT&,
                                                          const double = 0.0) override {
        using P = PendulumDynamics<double>;
        A_ << 0, 1, -P::g / P::l * std::cos(x(0)), -P::d;
        return A_;
    }
    const typename Base::StateControlMatrixT& getDerivativeControl(
        const typename Base::StateVectorT&, const typename Base::ControlVectorT&,
        const double = 0.0) override {
        B_ << 0, 1.0 / (PendulumDynamics<double>::m * PendulumDynamics<double>::l *
                        PendulumDynamics<double>::l);
        return B_;
    }

private:
    typename Base::StateMatrixT A_;
    typename Base::StateControlMatrixT B_;
};

//! Swing-up cost: stage (x - x_T)'Q(x - x_T) + u'Ru, final (x - x_T)'Q_f(x - x_T), x_T upright.
template <int N = 2, int M = 1>
std::shared_ptr<ct::optcon::CostFunctionAnalytical<N, M>> pendulumCost() {
    using namespace ct::optcon;
    Eigen::Matrix<double, N, N> Q = Eigen::Vector2d(0.5, 0.05).asDiagonal();
    Eigen::Matrix<double, N, N> Qf = Eigen::Vector2d(200.0, 20.0).asDiagonal();
    Eigen::Matrix<double, M, M> R = Eigen::Matrix<double, M, M>::Constant(1, 1, 0.02);
    Eigen::Matrix<double, N, 1> xT(2);
    xT << M_PI, 0.0;
    Eigen::Matrix<double, M, 1> u0 = Eigen::Matrix<double, M, 1>::Zero(1);
    auto cost = std::make_shared<CostFunctionAnalytical<N, M>>(2, 1);
    cost->addIntermediateTerm(std::make_shared<TermQuadratic<N, M>>(Q, R, xT, u0, "stage"));
    cost->addFinalTerm(std::make_shared<TermQuadratic<N, M>>(
        Qf, Eigen::Matrix<double, M, M>::Zero(1, 1), xT, u0, "final"));
    return cost;
}

//! The swing-up from hanging (x0 = 0) over tf seconds, with analytic Jacobians.
inline ct::optcon::ContinuousOptConProblem<2, 1> pendulumProblem(double tf) {
    return ct::optcon::ContinuousOptConProblem<2, 1>(
        tf, Eigen::Vector2d::Zero(), std::make_shared<Pendulum<>>(), pendulumCost<2, 1>(),
        std::make_shared<PendulumLinear<>>());
}

//! Zero controls and gains; states zero, or (gaps = true) interpolated from 0 to pi, which is
//! not a rollout, so that GNMS starts with gaps.
inline ct::core::StateFeedbackController<2, 1> pendulumGuess(int K, double dt, bool gaps) {
    ct::core::StateVectorArray<2> x(K + 1, Eigen::Vector2d::Zero());
    if (gaps)
        for (int k = 0; k <= K; ++k)
            x[k] << M_PI * k / K, 0.0;
    ct::core::ControlVectorArray<1> u(K, Eigen::Matrix<double, 1, 1>::Zero());
    ct::core::FeedbackArray<2, 1> L(K, Eigen::Matrix<double, 1, 2>::Zero());
    return ct::core::StateFeedbackController<2, 1>(x, u, L, dt);
}

//! Tight settings: exact sensitivities of RK4, no regularisation, Armijo line search.
inline ct::optcon::NLOptConSettings tightSettings(ct::optcon::NLOptConSettings::NLOCP_ALGORITHM a,
                                                  int K_shot, double dt) {
    ct::optcon::NLOptConSettings s;
    s.nlocp_algorithm = a;
    s.K_shot = K_shot;
    s.dt = dt;
    s.integrator = ct::core::RK4;
    s.useSensitivityIntegrator = true;
    s.epsilon = 0.0;
    s.fixedHessianCorrection = true;
    s.max_iterations = 300;
    s.min_cost_improvement = 1e-12;
    s.maxDefectSum = 1e-10;
    s.meritFunctionRho = 10.0;
    s.lineSearchSettings.type = ct::optcon::LineSearchSettings::TYPE::ARMIJO;
    s.lineSearchSettings.maxIterations = 30;
    s.printSummary = false;
    return s;
}

}  // namespace ct_test
