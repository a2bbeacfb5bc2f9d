#pragma once

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace ct {
namespace optcon {

template <int N, int M>
DmsSolver<N, M>::DmsSolver(const ProblemT& problem, const DmsSettings& settings)
    : problem_(problem), settings_(settings) {
    settings_.T_ = problem.getTimeHorizon();
    settings_.validate();
    build();
}

template <int N, int M>
DmsSolver<N, M>::~DmsSolver() = default;

template <int N, int M>
void DmsSolver<N, M>::build() {
    // Into locals first: a failure (Ipopt's initialisation, bad settings) keeps the old pair.
    auto nlp = std::make_shared<NlpT>(problem_, settings_);
    nlp->setCostTimeOffset(costTimeOffset_);
    auto solver = NlpSolver::create(nlp, settings_.solverSettings_);
    nlp_ = std::move(nlp);
    nlpSolver_ = std::move(solver);
}

template <int N, int M>
void DmsSolver<N, M>::configure(const DmsSettings& settings) {
    DmsSettings s = settings;
    s.T_ = nlp_->getTimeHorizon();
    s.validate();
    const bool keep = haveGuess_ && s.N_ == settings_.N_ && s.splineType_ == settings_.splineType_;
    StateArrayT x;
    ControlArrayT u;
    if (keep)
        nlp_->getNodes(x, u);
    const DmsSettings previous = settings_;
    settings_ = s;
    try {
        build();
    } catch (...) {
        settings_ = previous;
        throw;
    }
    if (keep)
        nlp_->setGuess(x, u);
    else
        haveGuess_ = false;
}

template <int N, int M>
void DmsSolver<N, M>::setInitialGuess(const PolicyT& guess) {
    if (guess.empty())
        throw ct::Error("DmsSolver::setInitialGuess: the guess is empty");
    setInitialGuess(guess.x_ref(), guess.uff());
}

template <int N, int M>
void DmsSolver<N, M>::setInitialGuess(const StateArrayT& x, const ControlArrayT& u) {
    nlp_->setGuess(x, u);
    nlp_->getNodes(x_, u_);
    haveGuess_ = true;
}

template <int N, int M>
bool DmsSolver<N, M>::solve() {
    if (!haveGuess_)
        throw ct::Error("DmsSolver::solve: call setInitialGuess first");
    bool converged = false;
    try {
        converged = nlpSolver_->solve();
    } catch (const ct::Error& e) {
        status_ = SolverStatus::DIVERGED;
        lastError_ = e.what();
        readSolution();
        throw;
    }
    status_ = converged ? SolverStatus::CONVERGED : SolverStatus::MAX_ITERATIONS;
    lastError_ = converged ? "" : nlpSolver_->getStatusMessage();
    readSolution();
    // The next solve starts where this one ended.
    nlp_->getOptVector()->setInitGuess(nlp_->getOptimizationVars());
    if (settings_.printSolution_)
        std::cout << summary();
    return converged;
}

template <int N, int M>
bool DmsSolver<N, M>::runIteration() {
    try {
        return solve();
    } catch (const ct::Error& e) {
        lastError_ = e.what();
        status_ = SolverStatus::DIVERGED;
        return false;
    }
}

template <int N, int M>
void DmsSolver<N, M>::readSolution() {
    nlp_->getNodes(x_, u_);
}

template <int N, int M>
const typename DmsSolver<N, M>::PolicyT& DmsSolver<N, M>::getSolution() {
    if (!haveGuess_ || x_.empty() || u_.empty())
        throw ct::Error("DmsSolver::getSolution: no solution yet (call setInitialGuess and solve)");
    const int shots = nlp_->numShots();
    const double h = nlp_->shotLength();
    if (settings_.splineType_ == DmsSettings::ZERO_ORDER_HOLD) {
        ControlArrayT u(u_.begin(), u_.begin() + shots);
        core::FeedbackArray<N, M> L(static_cast<size_t>(shots),
                                    Eigen::Matrix<double, M, N>::Zero(u_[0].size(), x_[0].size()));
        policy_ = PolicyT(x_, u, L, h, 0.0, core::ZOH);
        return policy_;
    }
    // Samples every h / r up to T, and one more at T + h / r holding u_N: the policy's linear
    // interpolation then ramps to u_N on the last sub-interval instead of holding before it.
    const int r =
        static_cast<int>(std::min(1000.0, std::max(1.0, std::round(h / settings_.dt_sim_))));
    const int K = shots * r + 1;
    StateArrayT x(static_cast<size_t>(K + 1));
    ControlArrayT u(static_cast<size_t>(K));
    for (int k = 0; k <= K; ++k) {
        const int s = std::min(k / r, shots - 1);
        const double w = std::min(1.0, double(k - s * r) / r);
        const size_t i = static_cast<size_t>(s);
        x[static_cast<size_t>(k)] = (1.0 - w) * x_[i] + w * x_[i + 1];
        if (k < K)
            u[static_cast<size_t>(k)] = (1.0 - w) * u_[i] + w * u_[i + 1];
    }
    core::FeedbackArray<N, M> L(static_cast<size_t>(K),
                                Eigen::Matrix<double, M, N>::Zero(u_[0].size(), x_[0].size()));
    policy_ = PolicyT(x, u, L, h / r, 0.0, core::LIN);
    return policy_;
}

template <int N, int M>
core::StateTrajectory<N> DmsSolver<N, M>::getStateTrajectory() const {
    return core::StateTrajectory<N>(x_, nlp_->shotLength(), 0.0);
}

template <int N, int M>
core::ControlTrajectory<M> DmsSolver<N, M>::getControlTrajectory() const {
    core::ControlTrajectory<M> u(u_, nlp_->shotLength(), 0.0);
    if (settings_.splineType_ == DmsSettings::PIECEWISE_LINEAR)
        u.setInterpolationType(core::LIN);
    return u;
}

template <int N, int M>
double DmsSolver<N, M>::getCost() {
    nlp_->updateProblem();
    return nlp_->evaluateCostFun();
}

template <int N, int M>
double DmsSolver<N, M>::getConstraintViolation() {
    nlp_->updateProblem();
    const Eigen::Index m = static_cast<Eigen::Index>(nlp_->getConstraintsCount());
    Eigen::VectorXd g(m), lb(m), ub(m);
    Eigen::Map<Eigen::VectorXd> gm(g.data(), m), lbm(lb.data(), m), ubm(ub.data(), m);
    nlp_->evaluateConstraints(gm);
    nlp_->getConstraintBounds(lbm, ubm, static_cast<size_t>(m));
    double v = 0.0;
    for (Eigen::Index i = 0; i < m; ++i)
        v = std::max({v, g(i) - ub(i), lb(i) - g(i)});
    return v;
}

template <int N, int M>
void DmsSolver<N, M>::changeTimeHorizon(double tf) {
    nlp_->changeTimeHorizon(tf);
    problem_.setTimeHorizon(tf);
    settings_.T_ = tf;
}

template <int N, int M>
void DmsSolver<N, M>::changeInitialState(const StateVectorT& x0) {
    nlp_->changeInitialState(x0);
    problem_.setInitialState(x0);
}

template <int N, int M>
void DmsSolver<N, M>::changeCostFunction(const typename ProblemT::CostPtr& cost) {
    problem_.setCostFunction(cost);
    nlp_->changeCostFunction(cost);
}

template <int N, int M>
void DmsSolver<N, M>::changeNonlinearSystem(const typename ProblemT::SystemPtr& system) {
    problem_.setNonlinearSystem(system);
    nlp_->changeNonlinearSystem(system);
}

template <int N, int M>
void DmsSolver<N, M>::changeLinearSystem(const typename ProblemT::LinearPtr& linearSystem) {
    problem_.setLinearSystem(linearSystem);
    nlp_->changeLinearSystem(linearSystem);
}

template <int N, int M>
std::string DmsSolver<N, M>::summary() const {
    std::ostringstream os;
    os << "DmsSolver (" << settings_.N_ << " shots, " << toString(settings_.splineType_) << ", "
       << toString(settings_.integrationType_) << ", cost "
       << toString(settings_.costEvaluationType_) << ", "
       << toString(settings_.solverSettings_.solverType_) << "): " << toString(status_) << ", "
       << nlpSolver_->getIterationCount() << " iterations, objective " << std::setprecision(10)
       << nlpSolver_->getObjective() << ", " << nlp_->shotIntegrations() << " shot integrations in "
       << std::setprecision(3) << nlp_->integrationSeconds() << " s, " << nlp_->hessianEvaluations()
       << " Hessians in " << nlp_->hessianSeconds() << " s\n  " << nlpSolver_->getStatusMessage()
       << "\n";
    return os.str();
}

}  // namespace optcon
}  // namespace ct
