#pragma once

#include <memory>

#include <ct/core/control/ConstantController.h>
#include <ct/core/integration/Integrator.h>
#include <ct/core/sensitivity/SensitivityApproximation.h>
#include <ct/core/sensitivity/SensitivityIntegrator.h>

#include "../problem/ContinuousOptConProblem.h"
#include "../problem/LQOCProblem.h"
#include "NLOptConSettings.h"
#include "StageConstraints.h"

namespace ct {
namespace optcon {

/**
 * @brief One thread's copy of the problem's stage functions for the shooting solvers: the stage
 * map x_{k+1} = F(x_k, u_k) (K_sim integrator substeps, or the sensitivity integrator), its
 * Jacobians A_k, B_k, the stage cost dt L(x_k, u_k, t_k) and final cost Phi(x_K), and their
 * quadratic expansions written into stage k of an LQOCProblem.
 *
 * It owns clones of the system (with a constant controller), the linearisation and the cost, so
 * that threads evaluate stages concurrently, each with its own StageEvaluator. The cost runs on
 * the clock t_k = t0 + k dt (setCostTimeOffset), the dynamics on k dt.
 * Usage: `StageEvaluator<2, 1> e(problem, settings, K); e.propagate(k, x, u, xNext);
 * double c = e.stageCost(k, x, u);`
 */
template <int STATE_DIM, int CONTROL_DIM>
class StageEvaluator {
public:
    using ProblemT = ContinuousOptConProblem<STATE_DIM, CONTROL_DIM>;
    using StateVectorT = Eigen::Matrix<double, STATE_DIM, 1>;
    using ControlVectorT = Eigen::Matrix<double, CONTROL_DIM, 1>;

    //! Clones the problem's system, linearisation and cost for the settings' discretisation.
    StageEvaluator(const ProblemT& problem, const NLOptConSettings& settings, int K);

    void setCostTimeOffset(double t0) { costTimeOffset_ = t0; }
    //! Replaces the cost (a clone of it).
    void setCostFunction(const CostFunctionQuadratic<STATE_DIM, CONTROL_DIM>& cost);
    //! Replaces the linearisation (a clone of it) and the sensitivities built on it.
    void setLinearSystem(const core::LinearSystem<STATE_DIM, CONTROL_DIM>& linearSystem);

    //! xNext = F(x, u) over stage k. Throws a ct::Error when the integration is not finite.
    void propagate(int k, const StateVectorT& x, const ControlVectorT& u, StateVectorT& xNext);
    //! dt L(x, u, t_k), plus the penalty of soft constraints violated at stage k.
    double stageCost(int k, const StateVectorT& x, const ControlVectorT& u);
    //! Phi(x) at t_K, plus the penalty of soft terminal constraints violated.
    double finalCost(const StateVectorT& x);
    //! Stage k < K of the LQ subproblem around (x, u): A_k, B_k, b_k = d (the defect), and
    //! Q_k, P_k, R_k, q_k, r_k, c_k of dt L.
    void linearize(int k, const StateVectorT& x, const ControlVectorT& u, const StateVectorT& d,
                   LQOCProblem<STATE_DIM, CONTROL_DIM>& lq);
    //! Stage K of the LQ subproblem around x: Q_K, q_K, c_K of Phi.
    void linearizeFinal(const StateVectorT& x, LQOCProblem<STATE_DIM, CONTROL_DIM>& lq);
    //! The l1 constraint violation of stage k (k = K: the terminal constraints), on the cost's
    //! clock; 0 without constraints. linearize and linearizeFinal also write the stage's bounds.
    double stageViolation(int k, const StateVectorT& x, const ControlVectorT& u) {
        return constraints_.any() ? constraints_.violation(k, stageTime(k), x, u) : 0.0;
    }
    double finalViolation(const StateVectorT& x) { return stageViolation(K_, x, zeroControl_); }
    const StageConstraints<STATE_DIM, CONTROL_DIM>& constraints() const { return constraints_; }

private:
    void buildSensitivities();
    double stageTime(int k) const { return costTimeOffset_ + k * settings_.dt; }

    NLOptConSettings settings_;
    int K_;
    double costTimeOffset_ = 0.0;
    std::shared_ptr<core::ControlledSystem<STATE_DIM, CONTROL_DIM>> system_;
    std::shared_ptr<core::ConstantController<STATE_DIM, CONTROL_DIM>> controller_;
    std::unique_ptr<core::Integrator<STATE_DIM>> integrator_;
    std::shared_ptr<core::LinearSystem<STATE_DIM, CONTROL_DIM>> linearSystem_;
    std::unique_ptr<core::SensitivityApproximation<STATE_DIM, CONTROL_DIM>> approximation_;
    std::unique_ptr<core::SensitivityIntegrator<STATE_DIM, CONTROL_DIM>> sensitivity_;
    std::unique_ptr<CostFunctionQuadratic<STATE_DIM, CONTROL_DIM>> cost_;
    ControlVectorT zeroControl_;
    StageConstraints<STATE_DIM, CONTROL_DIM> constraints_;
};

}  // namespace optcon
}  // namespace ct

#include "StageEvaluator-impl.h"
