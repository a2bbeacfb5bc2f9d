#pragma once

#include <chrono>
#include <cmath>
#include <iostream>
#include <sstream>

namespace ct {
namespace optcon {

namespace nloc_detail {
inline double seconds(std::chrono::steady_clock::time_point a,
                      std::chrono::steady_clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
}
}  // namespace nloc_detail

template <int N, int M>
NLOptConSolver<N, M>::NLOptConSolver(const ProblemT& problem, const NLOptConSettings& settings)
    : problem_(problem), settings_(settings) {
    configure(settings);
}

template <int N, int M>
NLOptConSolver<N, M>::~NLOptConSolver() = default;

template <int N, int M>
void NLOptConSolver<N, M>::configure(const NLOptConSettings& settings) {
    settings.validate();
    problem_.verify();  // a problem without its horizon is named before the horizon's checks
    checkSettingsFit(problem_.getTimeHorizon(), settings);  // before anything changes
    settings_ = settings;
    build();
}

template <int N, int M>
int NLOptConSolver<N, M>::checkSettingsFit(double tf, const NLOptConSettings& s) const {
    const double stages = tf / s.dt;
    if (!(stages < NLOptConSettings::kMaxStages + 0.5)) {  // before the cast to int
        std::ostringstream os;
        os << "NLOptConSolver: the time horizon " << tf << " over dt " << s.dt << " is " << stages
           << " stages, more than " << NLOptConSettings::kMaxStages;
        throw ct::Error(os.str());
    }
    const int K = static_cast<int>(std::lround(stages));
    if (K < 1 || std::abs(K * s.dt - tf) > 1e-9 * std::max(1.0, tf)) {
        std::ostringstream os;
        os << "NLOptConSolver: the time horizon " << tf << " is not a positive multiple of dt "
           << s.dt;
        throw ct::Error(os.str());
    }
    const double n = problem_.stateDim(), m = problem_.controlDim();
    const double bytes = 12.0 * 8.0 * (n + m) * (n + m) * (K + 1);
    if (bytes > NLOptConSettings::kMaxWorkspaceBytes) {
        std::ostringstream os;
        os << "NLOptConSolver: " << K << " stages of " << n << " states and " << m
           << " inputs would need about " << bytes / 1e9 << " GB of workspace, more than "
           << NLOptConSettings::kMaxWorkspaceBytes / 1e9 << " GB (fewer stages: a larger dt)";
        throw ct::Error(os.str());
    }
    if (s.useSensitivityIntegrator) {
        const auto t = s.integrator;
        if (t != core::EULER && t != core::EULERCT && t != core::RK4 && t != core::RK4CT &&
            t != core::EULER_SYM)
            throw ct::Error(
                "NLOptConSolver: useSensitivityIntegrator supports the integrators "
                "EULER, EULERCT, RK4, RK4CT and EULER_SYM, not " +
                core::toString(t));
    }
    return K;
}

template <int N, int M>
void NLOptConSolver<N, M>::build() {
    initialized_ = prepared_ = false;  // until the new workspaces exist and a guess is set
    problem_.verify();
    K_ = checkSettingsFit(problem_.getTimeHorizon(), settings_);
    const int n = problem_.stateDim(), m = problem_.controlDim();

    workers_.clear();
    for (int t = 0; t < settings_.nThreads; ++t) {
        workers_.push_back(std::make_unique<EvaluatorT>(problem_, settings_, K_));
        workers_.back()->setCostTimeOffset(costTimeOffset_);
    }
    pool_ = std::make_unique<ParallelFor>(settings_.nThreads);
    rollout_.configure(K_, settings_.shotLength(K_), settings_.nThreads);

    iterate_.resize(K_, n, m);
    candidate_.resize(K_, n, m);

    RiccatiRegularization reg;
    reg.epsilon = settings_.epsilon;
    reg.fixedHessianCorrection = settings_.fixedHessianCorrection;
    reg.recordSmallestEigenvalue = settings_.recordSmallestEigenvalue;
    lq_.configure(K_, n, m, reg);
    // Constraints: the LQ problem gets their structure, and the interior point solves it (unless
    // the user gave an LQ solver of their own).
    const auto& constraints = workers_.front()->constraints();
    constraints.enable(lq_.problem());
    const bool wantIpm =
        settings_.lqocp_solver != NLOptConSettings::GNRICCATI_SOLVER || constraints.any();
    if (!userLQSolver_) {
        if (wantIpm) {
            RiccatiIPMSettings ipm = settings_.lqoc_solver_settings.ipmSettings();
            ipm.warmStart = true;  // the multipliers of the last iteration's LQ problem
            lq_.setSolver(std::make_shared<RiccatiIPMSolver<N, M>>(ipm));
        } else if (!std::dynamic_pointer_cast<GNRiccatiSolver<N, M>>(lq_.solver())) {
            lq_.setSolver(std::make_shared<GNRiccatiSolver<N, M>>());
        }
    }

    log_.reserve(std::max(settings_.max_iterations, 1) + 1);
    merit_.reset(settings_.meritFunctionRho);
    initialized_ = prepared_ = false;
    status_ = SolverStatus::NOT_STARTED;
    iteration_ = 0;
}

template <int N, int M>
void NLOptConSolver<N, M>::linearizeStage(EvaluatorT& e, int k) {
    const std::size_t i = static_cast<std::size_t>(k);
    if (k == K_)
        e.linearizeFinal(iterate_.x[i], lq_.problem());
    else
        e.linearize(k, iterate_.x[i], iterate_.u[i], iterate_.d[i], lq_.problem());
}

template <int N, int M>
bool NLOptConSolver<N, M>::rolloutCandidate(double alpha, bool useStep) {
    const auto& dx = lq_.solver()->getSolutionState();
    const auto& L = lq_.solver()->getFeedback();
    const auto& lv = lq_.solver()->get_lv();
    const IterateT& w = iterate_;
    // Shot starts x_s + alpha dx_s (the problem's x_0 first); u_k + alpha lv_k + L_k (x - x_k).
    auto start = [&](int k0, StateVectorT& x) {
        x = (k0 == 0) ? problem_.getInitialState() : w.x[k0];
        if (useStep && k0 > 0)
            x.noalias() += alpha * dx[k0];
    };
    auto control = [&](int k, const StateVectorT& x, StateVectorT& deviation, ControlVectorT& u) {
        u = w.u[k];
        if (useStep) {
            u.noalias() += alpha * lv[k];
            deviation = x - w.x[k];
            u.noalias() += L[k] * deviation;
        }
    };
    if (!rollout_.run(workers_, *pool_, 0, start, control, candidate_))
        return false;
    candidate_.sumUp();
    return true;
}

template <int N, int M>
void NLOptConSolver<N, M>::restart() {
    merit_.reset(settings_.meritFunctionRho);
    prepared_ = false;
    status_ = SolverStatus::NOT_STARTED;
    iteration_ = 0;
    log_.clear();
}

template <int N, int M>
void NLOptConSolver<N, M>::setInitialGuess(const PolicyT& initialGuess) {
    const char* where = "NLOptConSolver::setInitialGuess";
    if (initialGuess.empty())
        throw ct::Error(std::string(where) + ": the initial guess is empty");
    const auto& xr = initialGuess.x_ref();
    const auto& uff = initialGuess.uff();
    const auto& Kfb = initialGuess.K();
    if (static_cast<int>(uff.size()) != K_) {
        std::ostringstream os;
        os << where << ": the initial guess has " << uff.size() << " control entries, the problem "
           << K_ << " stages (tf / dt)";
        throw ct::Error(os.str());
    }
    const int n = problem_.stateDim(), m = problem_.controlDim();
    if (xr.front().size() != n || uff.front().size() != m)
        throw ct::Error(std::string(where) +
                        ": the initial guess has the wrong state or control "
                        "dimension");
    // Shot starts x_ref (the problem's x_0 first); u_ff + K (x - x_ref) inside shots.
    auto start = [&](int k0, StateVectorT& x) {
        x = (k0 == 0) ? problem_.getInitialState() : xr[k0];
    };
    auto control = [&](int k, const StateVectorT& x, StateVectorT& deviation, ControlVectorT& u) {
        deviation = x - xr[k];
        u = uff[k];
        u.noalias() += Kfb[k] * deviation;
    };
    if (!rollout_.run(workers_, *pool_, 0, start, control, candidate_)) {
        const int k = rollout_.failedStage();
        throw ct::Error(std::string(where) + ": the rollout of the initial guess failed at " +
                        (k == K_ ? std::string("the final cost") : "stage " + std::to_string(k)) +
                        ": " + rollout_.failureMessage());
    }
    candidate_.sumUp();
    if (!std::isfinite(candidate_.cost))  // checked before anything changes
        throw ct::Error(std::string(where) + ": the cost of the initial guess is not finite");
    acceptCandidate();
    initialized_ = true;
    restart();
}

template <int N, int M>
bool NLOptConSolver<N, M>::shiftIterate(int stages) {
    if (!initialized_ || rollout_.shotLength() != 1 || stages <= 0 || stages >= K_)
        return false;
    const int keep = K_ - stages;
    IterateT& c = candidate_;
    const IterateT& w = iterate_;
    for (int k = 0; k < keep; ++k) {
        c.x[k] = w.x[k + stages];
        c.u[k] = w.u[k + stages];
        c.d[k] = w.d[k + stages];
        c.stageCost[k] = w.stageCost[k + stages];
        c.stageViolation[k] = w.stageViolation[k + stages];
    }
    // The tail holds the last state and control, each stage its own shot; the last one ends
    // where its rollout does (no defect), as in setInitialGuess.
    auto start = [&](int, StateVectorT& x) { x = w.x[K_]; };
    auto control = [&](int, const StateVectorT&, StateVectorT&, ControlVectorT& u) {
        u = w.u[K_ - 1];
    };
    if (!rollout_.run(workers_, *pool_, keep, start, control, c))
        throw ct::Error("NLOptConSolver::shiftIterate: the rollout of the new tail failed: " +
                        rollout_.failureMessage());
    c.sumUp();
    if (!std::isfinite(c.cost))  // checked before anything moves
        throw ct::Error(
            "NLOptConSolver::shiftIterate: the cost of the shifted iterate is not finite");
    acceptCandidate();
    // The interior point's multipliers and slacks move with the horizon too.
    if (const auto ipm = std::dynamic_pointer_cast<RiccatiIPMSolver<N, M>>(lq_.solver()))
        ipm->shiftWarmStart(stages);
    restart();
    return true;
}

template <int N, int M>
void NLOptConSolver<N, M>::prepareIteration() {
    if (!initialized_)
        throw ct::Error("NLOptConSolver: no initial guess (call setInitialGuess first)");
    current_ = IterationRecord();
    prepared_ = false;
    auto linearize = [&](int k, int t) {
        linearizeStage(*workers_[static_cast<std::size_t>(t)], k);
    };
    using Phase = typename LQSubproblem<N, M>::Phase;
    try {
        lq_.prepare(*pool_, settings_.pipelineBackwardPass, linearize);
    } catch (const ct::Error& e) {
        if (lq_.failedPhase() == Phase::LINEARIZATION) {
            lastError_ = std::string("linearisation failed: ") + e.what();
            status_ = SolverStatus::NON_FINITE;
            throw ct::Error(lastError_);
        }
        lastError_ = e.what();
        const auto ipm = std::dynamic_pointer_cast<RiccatiIPMSolver<N, M>>(lq_.solver());
        status_ = ipm && ipm->getStatus() == IPMStatus::INFEASIBLE ? SolverStatus::INFEASIBLE
                                                                   : SolverStatus::DIVERGED;
        throw;
    } catch (...) {
        lastError_ = lq_.failedPhase() == Phase::LINEARIZATION
                         ? "linearisation failed (not a ct::Error)"
                         : "the LQ solve failed (not a ct::Error)";
        status_ = lq_.failedPhase() == Phase::LINEARIZATION ? SolverStatus::NON_FINITE
                                                            : SolverStatus::DIVERGED;
        throw;
    }
    current_.timeLinearization = lq_.timeLinearization();
    current_.timeLQSolve = lq_.timeLQSolve();
    prepared_ = true;
}

template <int N, int M>
bool NLOptConSolver<N, M>::finishIteration() {
    if (!prepared_) {
        try {
            prepareIteration();
        } catch (const ct::Error&) {
            return false;  // status and message are set
        }
    }
    prepared_ = false;
    const auto t0 = std::chrono::steady_clock::now();
    // The LQ step from the current initial state. A new initial state is taken in full at every
    // step size, so dx_0 is not part of the directional derivative along alpha.
    const bool x0Changed = (problem_.getInitialState() - iterate_.x[0]).cwiseAbs().maxCoeff() > 0.0;
    const LQStepModel step = lq_.step(problem_.getInitialState() - iterate_.x[0], x0Changed);
    const auto t1 = std::chrono::steady_clock::now();
    current_.timeLQSolve += nloc_detail::seconds(t0, t1);
    ++iteration_;
    current_.iteration = iteration_;
    if (!step.finite || !std::isfinite(step.slope)) {
        status_ = SolverStatus::NON_FINITE;
        lastError_ = "the LQ step is not finite";
        record();
        return false;
    }

    // The baseline: the current iterate, or, after a change of the initial state, the current
    // policy rolled out from the new one (alpha = 0), which every candidate must beat. Along the
    // step its defects c shrink as (1 - alpha) c to first order.
    MeritTerms baseline = iterate_.meritTerms();
    bool baselineFromNewStart = false;
    if (x0Changed && rolloutCandidate(0.0, true)) {
        baseline = candidate_.meritTerms();
        baselineFromNewStart = true;
    }
    // The merit weight: at least the exact-penalty bound of this step, so that the step descends
    // on the merit (MeritFunction::updateWeight); the line search uses the same weight. Defects
    // at the rounding level of the states do not count.
    const double infeasibility = baseline.infeasibility();
    const double negligible = MeritFunction::kRoundingLevel * (1.0 + iterate_.stateNorm());
    if (MeritFunction::appliesTo(infeasibility, negligible))
        merit_.updateWeight(step.slope, lq_.stepCurvature(x0Changed), infeasibility, negligible);
    const double merit0 = merit_.value(baseline);
    const double dmerit = merit_.directionalDerivative(step.slope, infeasibility);
    if (!std::isfinite(dmerit)) {
        status_ = SolverStatus::NON_FINITE;
        lastError_ = "the LQ step is not finite";
        record();
        return false;
    }
    // Line search: each trial rolls out the candidate of its step; the first trial's time is the
    // rollout's, the others' the line search's.
    auto tPrev = t1;
    auto trial = [&](double alpha, int i, double& merit) {
        const bool ok = rolloutCandidate(alpha, true);
        if (ok)
            merit = merit_.value(candidate_.meritTerms());
        const auto tNow = std::chrono::steady_clock::now();
        (i == 0 ? current_.timeRollout : current_.timeLineSearch) +=
            nloc_detail::seconds(tPrev, tNow);
        tPrev = tNow;
        return ok;
    };
    const LineSearchResult ls = LineSearch(settings_.lineSearchSettings).run(merit0, dmerit, trial);
    if (ls.accepted)
        acceptCandidate();  // the accepted trial is the last candidate rolled out
    current_.lineSearchSteps = ls.trials;
    current_.alpha = ls.alpha;

    const char* failure = nullptr;
    status_ =
        ConvergenceCheck(settings_).evaluate(ls, merit0, dmerit, iterate_.meritTerms(), failure);
    if (failure)
        lastError_ = failure;
    if (!ls.accepted && baselineFromNewStart && rolloutCandidate(0.0, true)) {
        // Move onto the new initial state anyway, so that the next iteration starts from it.
        acceptCandidate();
    }
    record();
    if (settings_.debugPrint)
        std::cout << "NLOptConSolver iteration " << iteration_ << ": cost " << iterate_.cost
                  << ", defects " << iterate_.defectNorm << ", alpha " << current_.alpha << ", "
                  << toString(status_) << "\n";
    return status_ == SolverStatus::ITERATING;
}

template <int N, int M>
void NLOptConSolver<N, M>::record() {
    const MeritTerms terms = iterate_.meritTerms();
    current_.cost = terms.cost;
    current_.merit = merit_.value(terms);
    current_.defectNorm = terms.defectNorm;
    current_.constraintViolation = terms.constraintViolation;
    current_.rho = merit_.weight();
    log_.push(current_);  // bounded: long MPC runs never reallocate
}

template <int N, int M>
bool NLOptConSolver<N, M>::runIteration() {
    try {
        prepareIteration();
    } catch (const ct::Error&) {
        return false;
    }
    return finishIteration();
}

template <int N, int M>
bool NLOptConSolver<N, M>::solve() {
    if (!initialized_)
        throw ct::Error("NLOptConSolver::solve: no initial guess (call setInitialGuess first)");
    log_.clear();
    iteration_ = 0;
    status_ = SolverStatus::ITERATING;
    for (int i = 0; i < settings_.max_iterations && runIteration(); ++i) {
    }
    if (status_ == SolverStatus::ITERATING)
        status_ = SolverStatus::MAX_ITERATIONS;
    if (settings_.printSummary)
        std::cout << summary();
    return status_ == SolverStatus::CONVERGED;
}

template <int N, int M>
const typename NLOptConSolver<N, M>::PolicyT& NLOptConSolver<N, M>::getSolution() {
    const auto& L = lq_.solver()->getFeedback();
    gains_.assign(L.begin(), L.end());  // reuses its storage
    policy_.update(iterate_.x, iterate_.u, gains_, settings_.dt, 0.0);
    return policy_;
}

template <int N, int M>
core::StateTrajectory<N> NLOptConSolver<N, M>::getStateTrajectory() const {
    return core::StateTrajectory<N>(iterate_.x, settings_.dt, 0.0);
}

template <int N, int M>
core::ControlTrajectory<M> NLOptConSolver<N, M>::getControlTrajectory() const {
    return core::ControlTrajectory<M>(iterate_.u, settings_.dt, 0.0);
}

template <int N, int M>
std::string NLOptConSolver<N, M>::summary() const {
    std::ostringstream os;
    os << "NLOptConSolver (" << toString(settings_.nlocp_algorithm);
    if (settings_.nlocp_algorithm == NLOptConSettings::GNMS && rollout_.shotLength() > 1)
        os << "(" << rollout_.shotLength() << ")";
    os << ", K = " << K_ << ", " << settings_.nThreads << " thread(s)): " << toString(status_)
       << "\n"
       << log_.table();
    return os.str();
}

template <int N, int M>
void NLOptConSolver<N, M>::changeTimeHorizon(double tf) {
    if (!(tf > 0.0) || !std::isfinite(tf))
        throw ct::Error("NLOptConSolver::changeTimeHorizon: tf must be finite and > 0, got " +
                        std::to_string(tf));
    checkSettingsFit(tf, settings_);  // throws before anything changes
    problem_.setTimeHorizon(tf);
    build();
}

template <int N, int M>
void NLOptConSolver<N, M>::setCostTimeOffset(double t0) {
    if (!std::isfinite(t0))
        throw ct::Error("NLOptConSolver::setCostTimeOffset: the offset is not finite");
    costTimeOffset_ = t0;
    for (auto& w : workers_)
        w->setCostTimeOffset(t0);
    prepared_ = false;  // the cost expansion of a prepared iteration used the old clock
}

template <int N, int M>
void NLOptConSolver<N, M>::changeInitialState(const StateVectorT& x0) {
    problem_.setInitialState(x0);  // the next finishIteration steps to it
}

template <int N, int M>
void NLOptConSolver<N, M>::changeCostFunction(const typename ProblemT::CostPtr& cost) {
    problem_.setCostFunction(cost);
    for (auto& w : workers_)
        w->setCostFunction(*cost);
    prepared_ = false;
    if (initialized_) {
        // The merit baseline must be the current iterate scored with the new cost.
        if (!rolloutCandidate(0.0, false))
            throw ct::Error(
                "NLOptConSolver::changeCostFunction: the new cost is not finite on "
                "the current trajectory");
        acceptCandidate();
    }
}

template <int N, int M>
void NLOptConSolver<N, M>::changeNonlinearSystem(const typename ProblemT::SystemPtr& system) {
    problem_.setNonlinearSystem(system);
    const bool had = initialized_;
    const StateArrayT x = iterate_.x;
    const ControlArrayT u = iterate_.u;
    build();
    if (had) {
        // Keep the iterate; recompute its defects and cost with the new dynamics.
        FeedbackArrayT K(static_cast<std::size_t>(K_),
                         FeedbackMatrixT::Zero(problem_.controlDim(), problem_.stateDim()));
        setInitialGuess(PolicyT(x, u, K, settings_.dt));
    }
}

template <int N, int M>
void NLOptConSolver<N, M>::setLQSolver(const std::shared_ptr<LQOCSolver<N, M>>& lqSolver) {
    lq_.setSolver(lqSolver);
    userLQSolver_ = true;
    prepared_ = false;
}

template <int N, int M>
void NLOptConSolver<N, M>::changeLinearSystem(const typename ProblemT::LinearPtr& linearSystem) {
    problem_.setLinearSystem(linearSystem);
    for (auto& w : workers_)
        w->setLinearSystem(*linearSystem);
    prepared_ = false;
}

}  // namespace optcon
}  // namespace ct
