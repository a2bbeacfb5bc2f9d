#pragma once

#include <chrono>
#include <iostream>
#include <memory>
#include <string>

#include <ct/core/integration/Integrator.h>

#include "../nloc/NLOptConSolver.h"
#include "MpcPolicyHandler.h"
#include "MpcSettings.h"
#include "MpcTimeHorizon.h"
#include "MpcTimings.h"

namespace ct {
namespace optcon {

/**
 * @brief Model predictive control around any solver of the NLOptConSolver family: warm start by
 * shifting, receding or fixed horizons, delay compensation by forward integration, real-time
 * iteration, timing statistics, and robustness to solver failures.
 *
 * Each cycle: prepareIteration(t) builds the warm start and does the solver's preparation
 * (linearisation, backward pass); finishIteration(x, t, policy, t_policy) sets the measured state
 * (integrated forward over the delay if configured), finishes the iteration(s) and returns the new
 * policy, whose time axis starts at 0 at time t_policy. If the solver fails or its result is not
 * finite, the MPC returns false, keeps and hands back the last good policy, and carries on.
 * The cost runs on the MPC's clock: stage k of the solve at t is scored at time t_s - t_first +
 * k dt (t_first = the first cycle's t; t_s = t, plus the expected delay with
 * stateForwardIntegration_), so time-varying references are tracked, and previewed. The
 * prepareIteration and finishIteration of one cycle take the same t.
 * Usage: `MPC<NLOptConSolver<12, 4>> mpc(problem, solverSettings, mpcSettings);
 * mpc.setInitialGuess(guess); mpc.prepareIteration(t); mpc.finishIteration(x, t, policy, tp);`
 */
namespace detail {
//! The running policy on absolute time: u(x, t) = policy(x, t - t_policy).
template <int N, int M>
class TimeShiftedPolicy : public core::Controller<N, M, double> {
public:
    using PolicyT = core::StateFeedbackController<N, M>;
    TimeShiftedPolicy* clone() const override { return new TimeShiftedPolicy(*this); }
    //! Copies into the storage of the last policy of the same size (no allocation then).
    void set(const PolicyT& policy, double tPolicy) {
        policy_ = policy;
        t0_ = tPolicy;
    }
    void computeControl(const typename PolicyT::StateVectorT& x, const double& t,
                        typename PolicyT::ControlVectorT& u) override {
        policy_.computeControl(x, t - t0_, u);
    }

private:
    PolicyT policy_;
    double t0_ = 0.0;
};
}  // namespace detail

template <typename SOLVER>
class MPC {
public:
    using ProblemT = typename SOLVER::ProblemT;
    using SettingsT = typename SOLVER::SettingsT;
    using PolicyT = typename SOLVER::PolicyT;
    using StateVectorT = typename SOLVER::StateVectorT;
    using ControlVectorT = typename SOLVER::ControlVectorT;
    static constexpr int STATE_DIM = StateVectorT::RowsAtCompileTime;
    static constexpr int CONTROL_DIM = ControlVectorT::RowsAtCompileTime;
    using PolicyHandlerT = MpcPolicyHandler<STATE_DIM, CONTROL_DIM>;

    MPC(const ProblemT& problem, const SettingsT& solverSettings,
        const mpc_settings& mpcSettings = mpc_settings(),
        std::shared_ptr<PolicyHandlerT> policyHandler = std::make_shared<PolicyHandlerT>());

    //! The first cycle's guess (and every cycle's with coldStart_); its horizon is adapted.
    void setInitialGuess(const PolicyT& guess);
    void setPolicyHandler(std::shared_ptr<PolicyHandlerT> handler);

    //! The preparation phase at time t (before the state is measured).
    void prepareIteration(double t);
    /**
     * The feedback phase with the state x measured at time t. Writes the policy to apply and the
     * time t_policy at which its time axis starts; returns false (and the last good policy) when
     * the solver failed.
     */
    bool finishIteration(const StateVectorT& x, double t, PolicyT& newPolicy, double& t_policy);

    //! True once a fixed final time is used up (never in CONSTANT_RECEDING_HORIZON).
    bool timeHorizonReached() const { return horizonReached_; }
    //! The horizon (s) of the last prepared cycle.
    double currentTimeHorizon() const { return currentHorizon_; }
    const MpcTimings& timings() const { return timings_; }
    int numFailures() const { return failures_; }
    /**
     * Cycles whose warm start shifted the solver's iterate in place (NLOptConSolver::shiftIterate,
     * no rollout): with the default policy handler, no post-truncation, an unchanged number of
     * stages and a shift of whole stages. The others roll the shifted policy out.
     */
    int numShiftedWarmStarts() const { return shiftedWarmStarts_; }
    //! What went wrong in the last failed cycle (empty if none failed).
    const std::string& lastFailure() const { return failureLog_; }
    SOLVER& getSolver() { return *solver_; }
    const mpc_settings& getSettings() const { return mpcSettings_; }
    //! The last delay (s) used for compensation.
    double lastDelay() const { return lastDelay_; }
    //! The state the last solve started from (after forward integration).
    const StateVectorT& lastPredictedState() const { return predictedState_; }

    std::string mpcSummary() const;
    void printMpcSummary(std::ostream& os = std::cout) const { os << mpcSummary() << "\n"; }

    //! Forgets the running solution: the next cycle starts again from the initial guess.
    void resetMpc();

private:
    //! Forward integration steps per cycle past which the delay compensation is an error.
    static constexpr int kMaxForwardSteps = 100000;
    double delaySeconds() const;
    //! predictedState_ = x integrated from time t over `delay` under the running policy.
    void predictState(const StateVectorT& x, double t, double delay);
    bool policyIsFinite(const PolicyT& policy) const;

    ProblemT problem_;
    SettingsT solverSettings_;
    mpc_settings mpcSettings_;
    std::shared_ptr<PolicyHandlerT> handler_;
    std::unique_ptr<SOLVER> solver_;
    typename ProblemT::SystemPtr forwardSystem_;
    std::shared_ptr<detail::TimeShiftedPolicy<STATE_DIM, CONTROL_DIM>> forwardPolicy_;
    std::unique_ptr<core::Integrator<STATE_DIM>> forwardIntegrator_;
    PolicyT initialGuess_, lastPolicy_;
    StateVectorT predictedState_;
    double T0_ = 0.0, t0_ = 0.0, tPolicy_ = 0.0, currentHorizon_ = 0.0, lastDelay_ = 0.0;
    double lastFeedbackSeconds_ = 0.0, prepareSeconds_ = 0.0;
    int K_ = 0;
    bool started_ = false, prepared_ = false, horizonReached_ = false, haveSolution_ = false;
    //! The solver's iterate is lastPolicy_ (so the warm start can shift it in place).
    bool solverHoldsPolicy_ = false;
    int failures_ = 0, shiftedWarmStarts_ = 0;
    std::string lastFailure_;  // an error of the preparation phase, reported by the next finish
    std::string failureLog_;
    MpcTimings timings_;
};

}  // namespace optcon
}  // namespace ct

#include "MPC-impl.h"

namespace ct {
namespace optcon {
// Compiled once in libct_optcon (src/Instantiations.cpp).
extern template class MPC<NLOptConSolver<Eigen::Dynamic, Eigen::Dynamic>>;
}  // namespace optcon
}  // namespace ct
