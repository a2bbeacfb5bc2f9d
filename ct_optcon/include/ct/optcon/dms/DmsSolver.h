#pragma once

#include <memory>
#include <string>

#include <ct/core/control/StateFeedbackController.h>
#include <ct/core/types/ControlTrajectory.h>
#include <ct/core/types/StateTrajectory.h>

#include "../nloc/SolverStatus.h"
#include "../nlp/NlpSolver.h"
#include "DmsNlp.h"

namespace ct {
namespace optcon {

/**
 * @brief Classical direct multiple shooting (Bock and Plitt 1984) on a ContinuousOptConProblem:
 * the problem transcribed into the sparse NLP of DmsNlp (N_ shots, controls held or linear on
 * each shot, continuity from the exact sensitivities of each shot's integrator, the problem's
 * box and general constraints) and solved by Ipopt or NLopt (solverSettings_), whose
 * globalisation replaces GNMS's line search. With hessian_approximation_ "exact" (the DMS
 * default) Ipopt gets DmsNlp's Hessian of the Lagrangian (central differences of the exact
 * sensitivities), with "limited-memory" its quasi-Newton approximation.
 *
 * solve() returns true when the NLP solver converged, false at its iteration limit, and throws a
 * ct::Error for an infeasible or failed solve. For MPC<DmsSolver<N, M>> it offers the solver
 * interface of NLOptConSolver: a stage is a shot, prepareIteration does nothing, finishIteration
 * solves from the warm start. Usage: `DmsSolver<2, 1> dms(problem, settings);
 * dms.setInitialGuess(guess); dms.solve(); auto policy = dms.getSolution();`
 */
template <int STATE_DIM, int CONTROL_DIM>
class DmsSolver {
public:
    using ProblemT = ContinuousOptConProblem<STATE_DIM, CONTROL_DIM>;
    using SettingsT = DmsSettings;
    using PolicyT = core::StateFeedbackController<STATE_DIM, CONTROL_DIM>;
    using StateVectorT = Eigen::Matrix<double, STATE_DIM, 1>;
    using ControlVectorT = Eigen::Matrix<double, CONTROL_DIM, 1>;
    using StateArrayT = core::StateVectorArray<STATE_DIM>;
    using ControlArrayT = core::ControlVectorArray<CONTROL_DIM>;
    using NlpT = DmsNlp<STATE_DIM, CONTROL_DIM>;

    //! The horizon is the problem's (settings.T_ is replaced by it).
    DmsSolver(const ProblemT& problem, const DmsSettings& settings);
    ~DmsSolver();

    //! New settings: the NLP is rebuilt, the current point kept when the sizes agree.
    void configure(const DmsSettings& settings);
    const DmsSettings& getSettings() const { return settings_; }

    //! Node states x_ref (N_ + 1) and controls u_ff (N_); the gains are ignored.
    void setInitialGuess(const PolicyT& guess);
    //! Node states (N_ + 1) and controls (N_, or N_ + 1 for PIECEWISE_LINEAR).
    void setInitialGuess(const StateArrayT& x, const ControlArrayT& u);

    bool solve();

    /**
     * The open-loop solution as a policy (zero gains) starting at t = 0: for ZERO_ORDER_HOLD the
     * node controls on the shot grid; for PIECEWISE_LINEAR the control line sampled about every
     * dt_sim_ with linear interpolation and one sample more at T (so that the last sub-interval
     * ramps to u_N too); the states in between are interpolated (they do not enter).
     */
    const PolicyT& getSolution();
    core::StateTrajectory<STATE_DIM> getStateTrajectory() const;
    //! The node controls with the spline's interpolation (ZOH or linear).
    core::ControlTrajectory<CONTROL_DIM> getControlTrajectory() const;
    const StateArrayT& getStates() const { return x_; }
    const ControlArrayT& getControls() const { return u_; }
    //! The objective at the current point.
    double getCost();
    //! The largest violation of the NLP's constraints (continuity included) at the current point.
    double getConstraintViolation();

    double getTimeHorizon() const { return nlp_->getTimeHorizon(); }
    //! The same N_ shots over tf.
    void changeTimeHorizon(double tf);
    void changeInitialState(const StateVectorT& x0);
    void changeCostFunction(const typename ProblemT::CostPtr& cost);
    void changeNonlinearSystem(const typename ProblemT::SystemPtr& system);
    void changeLinearSystem(const typename ProblemT::LinearPtr& linearSystem);

    // The interface MPC uses.
    int getNumStages() const { return nlp_->numShots(); }
    double getStageDt() const { return nlp_->shotLength(); }
    //! Any positive horizon fits N_ shots (0 once a shot would be shorter than 1 microsecond).
    double roundTimeHorizon(double tf) const { return tf >= 1e-6 * getNumStages() ? tf : 0.0; }
    void setCostTimeOffset(double t0) {
        costTimeOffset_ = t0;
        nlp_->setCostTimeOffset(t0);
    }
    double getCostTimeOffset() const { return costTimeOffset_; }
    //! DMS keeps no iterate to shift: always false (the MPC rolls the warm start out).
    bool shiftIterate(int) { return false; }
    void prepareIteration() {}
    bool finishIteration() { return runIteration(); }
    //! One NLP solve from the current point; false on failure (status and getLastError say why).
    bool runIteration();
    SolverStatus getStatus() const { return status_; }
    const std::string& getLastError() const { return lastError_; }

    NlpSolver& getNlpSolver() { return *nlpSolver_; }
    const std::shared_ptr<NlpT>& getNlp() const { return nlp_; }
    int getIterationCount() const { return nlpSolver_->getIterationCount(); }
    std::string summary() const;

private:
    void build();
    void readSolution();

    ProblemT problem_;
    DmsSettings settings_;
    std::shared_ptr<NlpT> nlp_;
    std::unique_ptr<NlpSolver> nlpSolver_;
    StateArrayT x_;
    ControlArrayT u_;
    PolicyT policy_;
    bool haveGuess_ = false;
    double costTimeOffset_ = 0.0;
    SolverStatus status_ = SolverStatus::NOT_STARTED;
    std::string lastError_;
};

}  // namespace optcon
}  // namespace ct

#include "DmsSolver-impl.h"

namespace ct {
namespace optcon {
// Compiled once in libct_optcon (src/dms/Instantiations.cpp).
extern template class ShotIntegrator<Eigen::Dynamic, Eigen::Dynamic>;
extern template class DmsNlp<Eigen::Dynamic, Eigen::Dynamic>;
extern template class DmsSolver<Eigen::Dynamic, Eigen::Dynamic>;
}  // namespace optcon
}  // namespace ct
