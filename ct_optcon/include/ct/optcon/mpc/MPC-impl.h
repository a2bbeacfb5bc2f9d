#pragma once

#include <sstream>

namespace ct {
namespace optcon {
namespace detail {

inline double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace detail

template <typename SOLVER>
MPC<SOLVER>::MPC(const ProblemT& problem, const SettingsT& solverSettings,
                 const mpc_settings& mpcSettings, std::shared_ptr<PolicyHandlerT> policyHandler)
    : problem_(problem),
      solverSettings_(solverSettings),
      mpcSettings_(mpcSettings),
      T0_(problem.getTimeHorizon()),
      timings_(mpcSettings.deadlineUs_ * 1e-6) {
    mpcSettings_.validate();
    setPolicyHandler(std::move(policyHandler));
    solver_ = std::make_unique<SOLVER>(problem_, solverSettings_);
    K_ = solver_->getNumStages();
    forwardSystem_ = typename ProblemT::SystemPtr(problem_.getNonlinearSystem()->clone());
    // Made once: the delay compensation of a cycle only refills them.
    forwardPolicy_ = std::make_shared<detail::TimeShiftedPolicy<STATE_DIM, CONTROL_DIM>>();
    forwardSystem_->setController(forwardPolicy_);
    forwardIntegrator_ = std::make_unique<core::Integrator<STATE_DIM>>(
        forwardSystem_, mpcSettings_.stateForwardIntegratorType_);
    predictedState_ = problem_.getInitialState();
}

template <typename SOLVER>
void MPC<SOLVER>::setPolicyHandler(std::shared_ptr<PolicyHandlerT> handler) {
    if (!handler)
        throw ct::Error("MPC: the policy handler is null");
    handler_ = std::move(handler);
}

template <typename SOLVER>
void MPC<SOLVER>::setInitialGuess(const PolicyT& guess) {
    if (guess.empty())
        throw ct::Error("MPC::setInitialGuess: the guess is empty");
    if (!policyIsFinite(guess))
        throw ct::Error("MPC::setInitialGuess: the guess contains non-finite values");
    initialGuess_ = guess;
}

template <typename SOLVER>
void MPC<SOLVER>::resetMpc() {
    started_ = prepared_ = horizonReached_ = haveSolution_ = solverHoldsPolicy_ = false;
    timings_.clear();
    failures_ = shiftedWarmStarts_ = 0;
}

template <typename SOLVER>
double MPC<SOLVER>::delaySeconds() const {
    double delay = 1e-6 * double(mpcSettings_.additionalDelayUs_);
    if (mpcSettings_.measureDelay_ && !mpcSettings_.useExternalTiming_)
        delay += mpcSettings_.delayMeasurementMultiplier_ * lastFeedbackSeconds_;
    else
        delay += 1e-6 * double(mpcSettings_.fixedDelayUs_);
    return delay;
}

template <typename SOLVER>
bool MPC<SOLVER>::policyIsFinite(const PolicyT& p) const {
    for (const auto& x : p.x_ref())
        if (!core::allFinite(x))
            return false;
    for (const auto& u : p.uff())
        if (!core::allFinite(u))
            return false;
    for (const auto& L : p.K())
        if (!core::allFinite(L))
            return false;
    return true;
}

template <typename SOLVER>
void MPC<SOLVER>::prepareIteration(double t) {
    if (!std::isfinite(t))
        throw ct::Error("MPC::prepareIteration: t is not finite");
    if (initialGuess_.empty())
        throw ct::Error("MPC::prepareIteration: call setInitialGuess first");
    const auto start = std::chrono::steady_clock::now();
    if (!started_) {
        t0_ = t;
        started_ = true;
    }
    // The solve will start where the state is predicted: t plus the expected delay.
    const double tStart = t + (mpcSettings_.stateForwardIntegration_ ? delaySeconds() : 0.0);
    currentHorizon_ = mpcTimeHorizon(mpcSettings_, T0_, t0_, tStart);
    // The solver's nearest horizon: whole stages of dt (shooting), or N shots of any length (DMS).
    const double horizon = solver_->roundTimeHorizon(currentHorizon_);
    if (!(horizon > 0.0)) {
        horizonReached_ = true;
        prepared_ = false;
        return;
    }
    const bool sameStages =
        std::abs(horizon - solver_->getTimeHorizon()) <= 1e-9 * std::max(1.0, horizon);
    const bool warm = haveSolution_ && !mpcSettings_.coldStart_;
    try {
        // Inside the try: a new horizon can fail too (DMS recomputes its bounds for it).
        if (!sameStages)
            solver_->changeTimeHorizon(horizon);
        K_ = solver_->getNumStages();
        const double dt = solver_->getStageDt();
        solver_->setCostTimeOffset(tStart - t0_);
        // The default handler's shift of the solver's own last solution by whole stages is the
        // solver's iterate moved in place: no rollout of the overlap.
        bool shifted = false;
        const double stages = (tStart - tPolicy_) / dt;
        const PolicyHandlerT& handler = *handler_;
        // A shift is whole stages within the horizon (a jump in t by more than that, however
        // large, rolls the held last values out instead of overflowing the stage index).
        const bool inPlace = warm && solverHoldsPolicy_ && sameStages &&
                             !mpcSettings_.postTruncation_ && handler.warmStartIsStageShift() &&
                             stages > 0.0 && stages < double(K_) &&
                             std::abs(stages - std::round(stages)) < 1e-6;
        solverHoldsPolicy_ = false;  // before the shift: a throw must not leave it set
        if (inPlace)
            shifted = solver_->shiftIterate(static_cast<int>(std::lround(stages)));
        if (shifted)
            ++shiftedWarmStarts_;
        else
            solver_->setInitialGuess(
                warm ? handler_->designWarmStartingPolicy(tStart - tPolicy_, K_, dt, lastPolicy_)
                     : handler_->designWarmStartingPolicy(0.0, K_, dt, initialGuess_));
        solver_->prepareIteration();
    } catch (const std::exception& e) {
        // Any error (a user's model may throw anything): finishIteration reports it; the solver
        // is rebuilt from a guess next cycle.
        lastFailure_ = e.what();
    }
    prepared_ = true;
    prepareSeconds_ = detail::secondsSince(start);
}

template <typename SOLVER>
void MPC<SOLVER>::predictState(const StateVectorT& x, double t, double delay) {
    predictedState_ = x;
    if (!(delay > 0.0) || !haveSolution_)
        return;
    const double stepCount = std::ceil(delay / mpcSettings_.stateForwardIntegration_dt_);
    if (stepCount > double(kMaxForwardSteps))
        throw ct::Error("MPC: compensating a delay of " + std::to_string(delay) +
                        " s with stateForwardIntegration_dt_ = " +
                        std::to_string(mpcSettings_.stateForwardIntegration_dt_) + " s needs " +
                        std::to_string(stepCount) + " steps, more than " +
                        std::to_string(kMaxForwardSteps) + " per cycle");
    const int steps = std::max(1, int(stepCount));
    forwardPolicy_->set(lastPolicy_, tPolicy_);
    forwardIntegrator_->integrate_n_steps(predictedState_, t, steps, delay / steps);
}

template <typename SOLVER>
bool MPC<SOLVER>::finishIteration(const StateVectorT& x, double t, PolicyT& newPolicy,
                                  double& t_policy) {
    if (!prepared_)
        throw ct::Error(horizonReached_ ? "MPC::finishIteration: the time horizon is used up"
                                        : "MPC::finishIteration: call prepareIteration first");
    core::checkSize(x, problem_.getInitialState().size(), "MPC::finishIteration", "state x");
    core::checkFinite(x, "MPC::finishIteration", "state x");
    const auto start = std::chrono::steady_clock::now();
    prepared_ = false;
    bool ok = lastFailure_.empty();
    std::string failure = lastFailure_;
    lastFailure_.clear();
    double tStart = t;
    if (ok) {
        try {
            lastDelay_ = mpcSettings_.stateForwardIntegration_ ? delaySeconds() : 0.0;
            predictState(x, t, lastDelay_);
            tStart = t + lastDelay_;
            solver_->changeInitialState(predictedState_);
            solver_->finishIteration();
            for (int i = 1; i < mpcSettings_.maxIterationsPerCycle_; ++i)
                solver_->runIteration();
            const SolverStatus status = solver_->getStatus();
            if (status == SolverStatus::DIVERGED || status == SolverStatus::NON_FINITE) {
                ok = false;
                failure = "solver status " + toString(status) + ": " + solver_->getLastError();
            }
        } catch (const std::exception& e) {
            ok = false;
            failure = e.what();
        }
    }
    if (ok) {
        const PolicyT& solution = solver_->getSolution();
        if (!policyIsFinite(solution)) {
            ok = false;
            failure = "the solver returned a non-finite policy";
        } else if (mpcSettings_.postTruncation_) {
            // Drop the part of the policy that passed while solving.
            const double solveTime =
                mpcSettings_.useExternalTiming_
                    ? 1e-6 * double(mpcSettings_.fixedDelayUs_ + mpcSettings_.additionalDelayUs_)
                    : detail::secondsSince(start) + prepareSeconds_;
            lastPolicy_ =
                handler_->designWarmStartingPolicy(solveTime, K_, solver_->getStageDt(), solution);
            tPolicy_ = t + solveTime;
            haveSolution_ = true;
        } else {
            lastPolicy_ = solution;
            tPolicy_ = tStart;
            haveSolution_ = solverHoldsPolicy_ = true;
        }
    }
    if (!ok) {
        ++failures_;
        lastFailure_.clear();
        failureLog_ = failure;
    }
    const double feedback = detail::secondsSince(start);
    lastFeedbackSeconds_ = feedback;
    timings_.record(prepareSeconds_, feedback);
    if (!haveSolution_) {
        // Nothing good yet: hand back the initial guess from now on.
        lastPolicy_ =
            handler_->designWarmStartingPolicy(0.0, K_, solver_->getStageDt(), initialGuess_);
        tPolicy_ = t;
    }
    newPolicy = lastPolicy_;
    t_policy = tPolicy_;
    return ok;
}

template <typename SOLVER>
std::string MPC<SOLVER>::mpcSummary() const {
    std::ostringstream os;
    os << "MPC (" << toString(mpcSettings_.mpc_mode) << ", horizon " << currentHorizon_ << " s, "
       << K_ << " stages): " << timings_.summary() << "; warm starts shifted in place "
       << shiftedWarmStarts_ << "; solver failures " << failures_;
    if (!failureLog_.empty())
        os << " (last: " << failureLog_ << ")";
    return os.str();
}

}  // namespace optcon
}  // namespace ct
