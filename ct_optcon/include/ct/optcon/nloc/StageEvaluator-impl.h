#pragma once

namespace ct {
namespace optcon {

template <int N, int M>
StageEvaluator<N, M>::StageEvaluator(const ProblemT& problem, const NLOptConSettings& settings,
                                     int K)
    : settings_(settings), K_(K), constraints_(problem, K) {
    const int m = problem.controlDim();
    system_.reset(problem.getNonlinearSystem()->clone());
    controller_ = std::make_shared<core::ConstantController<N, M>>(ControlVectorT::Zero(m));
    system_->setController(controller_);
    integrator_ = std::make_unique<core::Integrator<N>>(system_, settings_.integrator);
    linearSystem_.reset(problem.getLinearSystem()->clone());
    buildSensitivities();
    cost_.reset(problem.getCostFunction()->clone());
    zeroControl_ = ControlVectorT::Zero(m);
}

template <int N, int M>
void StageEvaluator<N, M>::buildSensitivities() {
    if (settings_.useSensitivityIntegrator)
        sensitivity_ = std::make_unique<core::SensitivityIntegrator<N, M>>(
            settings_.dt, system_, linearSystem_, settings_.integrator, settings_.K_sim);
    else
        approximation_ = std::make_unique<core::SensitivityApproximation<N, M>>(
            settings_.dt, linearSystem_, settings_.discretization);
}

template <int N, int M>
void StageEvaluator<N, M>::setCostFunction(const CostFunctionQuadratic<N, M>& cost) {
    cost_.reset(cost.clone());
}

template <int N, int M>
void StageEvaluator<N, M>::setLinearSystem(const core::LinearSystem<N, M>& linearSystem) {
    linearSystem_.reset(linearSystem.clone());
    buildSensitivities();
}

template <int N, int M>
void StageEvaluator<N, M>::propagate(int k, const StateVectorT& x, const ControlVectorT& u,
                                     StateVectorT& xNext) {
    if (sensitivity_) {
        sensitivity_->propagateControlledDynamics(x, k, u, xNext);
    } else {
        controller_->setControl(u);
        xNext = x;
        integrator_->integrate_n_steps(xNext, k * settings_.dt,
                                       static_cast<std::size_t>(settings_.K_sim),
                                       settings_.dt / settings_.K_sim);
    }
}

template <int N, int M>
double StageEvaluator<N, M>::stageCost(int k, const StateVectorT& x, const ControlVectorT& u) {
    cost_->setCurrentStateAndControl(x, u, costTimeOffset_ + k * settings_.dt);
    const double soft =
        constraints_.hasSoft() ? constraints_.softPenalty(k, stageTime(k), x, u) : 0.0;
    return settings_.dt * cost_->evaluateIntermediate() + soft;
}

template <int N, int M>
double StageEvaluator<N, M>::finalCost(const StateVectorT& x) {
    cost_->setCurrentStateAndControl(x, zeroControl_, costTimeOffset_ + K_ * settings_.dt);
    const double soft =
        constraints_.hasSoft() ? constraints_.softPenalty(K_, stageTime(K_), x, zeroControl_) : 0.0;
    return cost_->evaluateTerminal() + soft;
}

template <int N, int M>
void StageEvaluator<N, M>::linearizeFinal(const StateVectorT& x, LQOCProblem<N, M>& lq) {
    const std::size_t k = static_cast<std::size_t>(K_);
    cost_->setCurrentStateAndControl(x, zeroControl_, costTimeOffset_ + K_ * settings_.dt);
    const auto& a = cost_->terminal();
    lq.Q_[k] = a.lxx;
    lq.qv_[k] = a.lx;
    lq.q_[k] = a.value;
    if (constraints_.any())
        constraints_.linearize(K_, stageTime(K_), x, zeroControl_, lq);
}

template <int N, int M>
void StageEvaluator<N, M>::linearize(int k, const StateVectorT& x, const ControlVectorT& u,
                                     const StateVectorT& d, LQOCProblem<N, M>& lq) {
    const double dt = settings_.dt;
    if (sensitivity_)
        sensitivity_->getAandB(x, u, k, lq.A_[k], lq.B_[k]);
    else
        approximation_->getAandB(x, u, k, lq.A_[k], lq.B_[k]);
    lq.b_[k] = d;
    cost_->setCurrentStateAndControl(x, u, costTimeOffset_ + k * dt);
    const auto& a = cost_->intermediate();
    lq.Q_[k] = dt * a.lxx;
    lq.P_[k] = dt * a.lux;
    lq.R_[k] = dt * a.luu;
    lq.qv_[k] = dt * a.lx;
    lq.rv_[k] = dt * a.lu;
    lq.q_[k] = dt * a.value;
    if (constraints_.any())
        constraints_.linearize(k, stageTime(k), x, u, lq);
}

}  // namespace optcon
}  // namespace ct
