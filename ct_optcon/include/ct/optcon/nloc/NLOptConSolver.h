#pragma once

#include <memory>
#include <string>
#include <vector>

#include <ct/core/control/StateFeedbackController.h>
#include <ct/core/types/ControlTrajectory.h>
#include <ct/core/types/StateTrajectory.h>

#include "../lq/GNRiccatiSolver.h"
#include "../lq/RiccatiIPMSolver.h"
#include "../problem/ContinuousOptConProblem.h"
#include "ConvergenceCheck.h"
#include "IterationLog.h"
#include "LQStepModel.h"
#include "LQSubproblem.h"
#include "LineSearch.h"
#include "MeritFunction.h"
#include "NLOptConSettings.h"
#include "ParallelFor.h"
#include "ShootingIterate.h"
#include "ShotRollout.h"
#include "SolverStatus.h"
#include "StageEvaluator.h"

namespace ct {
namespace optcon {

/**
 * @brief The Gauss-Newton shooting family for min dt sum_k L(x_k, u_k, t_k) + Phi(x_K) s.t.
 * x_{k+1} = F(x_k, u_k) (the integrator over one stage): iLQR (single shooting), GNMS (multiple
 * shooting) and GNMS(M) (shots of K_shot stages), after Giftthaler et al., "A Family of
 * Iterative Gauss-Newton Shooting Methods for Nonlinear Optimal Control" (2018).
 *
 * Each iteration linearises the dynamics and expands the cost at every stage (in parallel over
 * stages), solves the LQ subproblem with the shot defects d_k = F(x_k, u_k) - x_{k+1} by the
 * Riccati recursion, and updates: shot starts x_s += alpha dx_s, controls
 * u_k += alpha lv_k + L_k (x_new_k - x_k), the states inside a shot by rollout. With one shot this
 * is iLQR's closed-loop forward pass; with one stage per shot it is GNMS. alpha comes from a line
 * search on the merit J + rho sum ||d_k||_1. Nothing is allocated inside an iteration.
 *
 * The solver is a few parts with one job each: StageEvaluator (one thread's stage map, Jacobians
 * and cost expansion), ShotRollout (the shots of an iterate under a policy, for the initial guess,
 * the line-search candidates and the warm start), LQSubproblem (the LQOCProblem, its LQOCSolver,
 * the step and its cost model lqStepModel), MeritFunction (phi = J + rho ||c||_1 and its weight),
 * LineSearch, ConvergenceCheck and IterationLog. Usage: `NLOptConSolver<2, 1> solver(problem,
 * settings); solver.setInitialGuess(policy); solver.solve(); auto policy = solver.getSolution();`
 */
template <int STATE_DIM, int CONTROL_DIM>
class NLOptConSolver {
public:
    using ProblemT = ContinuousOptConProblem<STATE_DIM, CONTROL_DIM>;
    using SettingsT = NLOptConSettings;
    using PolicyT = core::StateFeedbackController<STATE_DIM, CONTROL_DIM>;
    using Policy_t = PolicyT;  //!< the original toolbox's name
    using StateVectorT = Eigen::Matrix<double, STATE_DIM, 1>;
    using ControlVectorT = Eigen::Matrix<double, CONTROL_DIM, 1>;
    using StateMatrixT = Eigen::Matrix<double, STATE_DIM, STATE_DIM>;
    using StateControlMatrixT = Eigen::Matrix<double, STATE_DIM, CONTROL_DIM>;
    using FeedbackMatrixT = Eigen::Matrix<double, CONTROL_DIM, STATE_DIM>;
    using StateArrayT = core::StateVectorArray<STATE_DIM>;
    using ControlArrayT = core::ControlVectorArray<CONTROL_DIM>;
    using FeedbackArrayT = core::FeedbackArray<STATE_DIM, CONTROL_DIM>;

    NLOptConSolver(const ProblemT& problem, const NLOptConSettings& settings);
    ~NLOptConSolver();

    //! Replaces the settings (the workspaces are rebuilt).
    void configure(const NLOptConSettings& settings);
    const NLOptConSettings& getSettings() const { return settings_; }

    //! States x_ref (K+1 entries), controls u_ff and gains (K entries each). Shot starts take
    //! x_ref; inside shots the states follow by rollout with u = u_ff + K (x - x_ref).
    void setInitialGuess(const PolicyT& initialGuess);
    /**
     * The warm start of a receding horizon without a rollout: the iterate moves `stages` stages
     * forward (states, controls, defects and stage costs of the overlap are kept), its last state
     * and control are held over the new tail, and only the tail is rolled out. This equals
     * setInitialGuess on the shifted solution, except that x_0 (and with it u_0, which gets no
     * feedback correction) is the shifted iterate's, not the problem's initial state (the next
     * step moves it there), and that the kept defects were computed at the dynamics' old stage
     * times (the same for time-invariant systems). Call setCostTimeOffset(t0 + stages dt) first if
     * the cost runs on a clock. Returns false (and changes nothing) when it does not apply: no
     * iterate yet, shots longer than one stage, or 0 < stages < K not met; throws (and changes
     * nothing) when the new tail's rollout or cost is not finite.
     */
    bool shiftIterate(int stages);

    //! Iterates until converged or max_iterations; returns true when converged.
    bool solve();
    //! One iteration; returns true while further iterations may improve the solution.
    bool runIteration();
    //! The part of an iteration that does not need the current state: linearisation, cost
    //! expansion and the Riccati backward pass (real-time iteration, preparation phase).
    void prepareIteration();
    //! The rest: the step from the current initial state, line search and update.
    bool finishIteration();

    //! The time-varying policy u = u_k + L_k (x - x_k), time axis starting at 0.
    const PolicyT& getSolution();
    core::StateTrajectory<STATE_DIM> getStateTrajectory() const;
    core::ControlTrajectory<CONTROL_DIM> getControlTrajectory() const;
    const StateArrayT& getStates() const { return iterate_.x; }
    const ControlArrayT& getControls() const { return iterate_.u; }
    //! J = dt sum_k L(x_k, u_k, t_k) + Phi(x_K) of the current iterate.
    double getCost() const { return iterate_.cost; }
    //! J + rho sum_k ||d_k||_1 of the current iterate, with the current merit weight rho.
    double getMerit() const { return merit_.value(iterate_.meritTerms()); }
    //! The weight rho of the defects in the merit function.
    double getMeritWeight() const { return merit_.weight(); }
    //! sum_k ||d_k||_1 over the shot defects.
    double getDefectNorm() const { return iterate_.defectNorm; }
    //! The l1 violation of the problem's constraints by the current iterate (0 without any).
    double getConstraintViolation() const { return iterate_.constraintViolation; }
    SolverStatus getStatus() const { return status_; }
    const std::string& getLastError() const { return lastError_; }
    const std::vector<IterationRecord>& getIterationRecords() const { return log_.records(); }
    int getNumStages() const { return K_; }
    //! The per-iteration table that printSummary prints.
    std::string summary() const;

    void changeTimeHorizon(double tf);
    double getTimeHorizon() const { return K_ * settings_.dt; }
    //! The stage length dt (what MPC steps its warm start by).
    double getStageDt() const { return settings_.dt; }
    //! The horizon of whole stages nearest to tf (0 when that is less than one stage).
    double roundTimeHorizon(double tf) const {
        const long K = std::lround(tf / settings_.dt);
        return K >= 1 ? double(K) * settings_.dt : 0.0;
    }
    /**
     * The cost is evaluated at t0 + k dt from now on (the dynamics keep k dt). The MPC sets t0 to
     * the time since its first cycle, so that time-varying references (TermQuadTracking, timed
     * activations) run on the controller's clock. The stored cost of the current iterate is not
     * rescored (shiftIterate relies on that): call setInitialGuess or shiftIterate next, as the
     * MPC does, before iterating.
     */
    void setCostTimeOffset(double t0);
    double getCostTimeOffset() const { return costTimeOffset_; }
    void changeInitialState(const StateVectorT& x0);
    void changeCostFunction(const typename ProblemT::CostPtr& cost);
    void changeNonlinearSystem(const typename ProblemT::SystemPtr& system);
    void changeLinearSystem(const typename ProblemT::LinearPtr& linearSystem);

    /**
     * The solver of the LQ subproblem (GNRiccatiSolver by default). It gets the epsilon
     * regularisation of the settings and this solver's LQOCProblem; the iterate is kept, the
     * next iteration uses the new solver. The pipelined preparation needs
     * supportsStagewiseBackwardPass(); other solvers run after the whole linearisation.
     */
    void setLQSolver(const std::shared_ptr<LQOCSolver<STATE_DIM, CONTROL_DIM>>& lqSolver);
    const std::shared_ptr<LQOCSolver<STATE_DIM, CONTROL_DIM>>& getLQSolver() const {
        return lq_.solver();
    }

private:
    using EvaluatorT = StageEvaluator<STATE_DIM, CONTROL_DIM>;
    using IterateT = ShootingIterate<STATE_DIM, CONTROL_DIM>;

    void build();
    void linearizeStage(EvaluatorT& e, int k);
    // Rolls out every shot of the candidate for step alpha (alpha = 0 with zero steps gives the
    // current iterate) into candidate_ and sums it up; false if anything was not finite.
    bool rolloutCandidate(double alpha, bool useStep);
    void acceptCandidate() { iterate_.swap(candidate_); }
    //! A new iterate (setInitialGuess, shiftIterate): the merit weight and the log start afresh.
    void restart();
    void record();
    //! K = tf / dt, after checking that it is a positive integer and the integrator fits.
    int checkSettingsFit(double tf, const NLOptConSettings& settings) const;

    ProblemT problem_;
    NLOptConSettings settings_;
    int K_ = 0;
    std::vector<std::unique_ptr<EvaluatorT>> workers_;  // one per thread
    std::unique_ptr<ParallelFor> pool_;
    ShotRollout<STATE_DIM, CONTROL_DIM> rollout_;

    IterateT iterate_, candidate_;  // the iterate and the line search's candidate
    MeritFunction merit_;
    double costTimeOffset_ = 0.0;
    bool initialized_ = false, prepared_ = false;
    bool userLQSolver_ = false;  // setLQSolver was called: keep that solver across rebuilds

    LQSubproblem<STATE_DIM, CONTROL_DIM> lq_;

    PolicyT policy_;
    FeedbackArrayT gains_;  // the Riccati gains as the policy's array
    SolverStatus status_ = SolverStatus::NOT_STARTED;
    std::string lastError_;
    IterationLog log_;
    IterationRecord current_;
    int iteration_ = 0;
};

}  // namespace optcon
}  // namespace ct

#include "NLOptConSolver-impl.h"

namespace ct {
namespace optcon {
// Compiled once in libct_optcon (src/Instantiations.cpp).
extern template class NLOptConSolver<Eigen::Dynamic, Eigen::Dynamic>;
}  // namespace optcon
}  // namespace ct
