#pragma once

#include <memory>
#include <vector>

#include "../nloc/ParallelFor.h"
#include "../nlp/Nlp.h"
#include "ShotIntegrator.h"

namespace ct {
namespace optcon {

/**
 * @brief Direct multiple shooting (Bock and Plitt 1984) of a ContinuousOptConProblem as a sparse
 * NLP: variables w = (x_0, u_0, x_1, u_1, ..., x_N[, u_N]) at the N + 1 nodes of a uniform grid
 * (u_N only for PIECEWISE_LINEAR), constraints x_0 = x0, the continuity x(t_{i+1}; x_i, u_i) =
 * x_{i+1} of every shot, and the problem's general constraints at the nodes (intermediate at
 * 0..N-1, terminal at N); box constraints become bounds on the variables (states at nodes 1..N).
 * The objective is sum_i h L(x_i, u_i, t_i) + Phi(x_N) (SIMPLE, trapezoidal for PIECEWISE_LINEAR)
 * or the integral of L along the shots (FULL).
 *
 * The shots are integrated in parallel (nThreads_), once per point for values and once more with
 * sensitivities when derivatives are asked for; the Jacobian's structure is fixed at
 * construction. Usage: `auto nlp = std::make_shared<DmsNlp<2, 1>>(problem, settings);
 * nlp->setGuess(x, u); IpoptSolver(nlp, s.solverSettings_).solve();`
 */
template <int STATE_DIM, int CONTROL_DIM>
class DmsNlp : public Nlp {
public:
    using ProblemT = ContinuousOptConProblem<STATE_DIM, CONTROL_DIM>;
    using StateVectorT = Eigen::Matrix<double, STATE_DIM, 1>;
    using ControlVectorT = Eigen::Matrix<double, CONTROL_DIM, 1>;
    using StateArrayT = core::StateVectorArray<STATE_DIM>;
    using ControlArrayT = core::ControlVectorArray<CONTROL_DIM>;
    using ContainerT = ConstraintContainerBase<STATE_DIM, CONTROL_DIM>;

    DmsNlp(const ProblemT& problem, const DmsSettings& settings);
    ~DmsNlp() override;

    void updateProblem() override;
    double evaluateCostFun() override;
    void evaluateCostGradient(const size_t n, MapVecXs& grad) override;
    void evaluateConstraints(MapVecXs& values) override;
    void evaluateConstraintJacobian(const int nele_jac, MapVecXs& jac) override;
    void getSparsityPatternJacobian(const int nele_jac, MapVecXi& iRow, MapVecXi& jCol) override;
    size_t getConstraintsCount() const override { return static_cast<size_t>(gLb_.size()); }
    size_t getNonZeroJacobianCount() const override { return static_cast<size_t>(jRow_.size()); }
    void getConstraintBounds(MapVecXs& lowerBound, MapVecXs& upperBound, const size_t m) override;
    //! The Hessian of the Lagrangian: see evaluateHessian.
    bool hasHessian() const override { return true; }
    size_t getNonZeroHessianCount() override { return static_cast<size_t>(hRow_.size()); }
    void getSparsityPatternHessian(const int nele_hes, MapVecXi& iRow, MapVecXi& jCol) override;
    /**
     * obj_fac d2f/dw2 + lambda' d2g/dw2, block by block: each shot's block over (x_s, u_s
     * [, u_{s+1}]) from central differences of its exact sensitivities (and of the FULL cost's
     * gradient), one pair of sensitivity integrations per local variable; the stage and final
     * costs' own second derivatives at the nodes (SIMPLE); central differences of the general
     * constraints' Jacobians at the nodes. With fixed steps accurate to about 1e-8 relative;
     * with RK5 a perturbation may change the accepted steps, which adds noise of the order of the
     * tolerances over the perturbation (1e-5). Not exact.
     */
    void evaluateHessian(const int nele_hes, MapVecXs& hes, const double obj_fac,
                         MapConstVecXs& lambda) override;

    //! Node states (N + 1) and controls (N, or N + 1 for PIECEWISE_LINEAR) as the guess.
    void setGuess(const StateArrayT& x, const ControlArrayT& u);
    //! The current point's node states and controls.
    void getNodes(StateArrayT& x, ControlArrayT& u) const;

    //! The horizon (the shot length h = tf / N); bounds are re-evaluated at the new node times.
    void changeTimeHorizon(double tf);
    void changeInitialState(const StateVectorT& x0);
    void setCostTimeOffset(double t0) {
        costTimeOffset_ = t0;
        updateProblem();
    }
    void changeCostFunction(const typename ProblemT::CostPtr& cost);
    void changeNonlinearSystem(const typename ProblemT::SystemPtr& system);
    void changeLinearSystem(const typename ProblemT::LinearPtr& linear);

    int numShots() const { return N_; }
    int numNodeControls() const { return Nu_; }
    double shotLength() const { return h_; }
    double getTimeHorizon() const { return h_ * N_; }
    //! Index of x_i and u_i in w.
    int xIndex(int i) const { return i * (n_ + m_); }
    int uIndex(int i) const { return i * (n_ + m_) + n_; }
    //! Seconds spent integrating shots since construction (all threads' wall time).
    double integrationSeconds() const { return integrationSeconds_; }
    int shotIntegrations() const { return shotIntegrations_; }
    //! Seconds spent in evaluateHessian since construction, and its calls.
    double hessianSeconds() const { return hessianSeconds_; }
    int hessianEvaluations() const { return hessianEvaluations_; }
    //! Integrates every shot at the current point (the states inside come from it).
    const StateVectorT& shotEnd(int i);

private:
    void buildStructure();
    void buildHessianStructure();
    //! The block's local variables' current values.
    void gatherLocal(int block, Eigen::VectorXd& v) const;
    //! Adds the central-difference Hessian of lambda' g(x, u) of the general constraints at node
    //! i (terminal at N) to the block's leading (x, u) entries.
    void addConstraintHessian(int node, const Eigen::Ref<const Eigen::VectorXd>& lambda,
                              Eigen::MatrixXd& block);
    void updateVariableBounds();
    //! The variables' bounds from the box constraints at the node times of shot length h.
    void computeVariableBounds(double h, Eigen::VectorXd& lb, Eigen::VectorXd& ub);
    //! Applies a change to every thread's shot integrator; the cached shots are stale then.
    template <typename F>
    void forEachWorker(F&& change) {
        for (auto& w : workers_)
            change(*w);
        updateProblem();
    }
    void integrateShots(bool sensitivities);
    double nodeWeight(int i) const;
    Eigen::Ref<const Eigen::VectorXd> xNode(int i) const;
    Eigen::Ref<const Eigen::VectorXd> uNode(int i) const;

    ProblemT problem_;
    DmsSettings settings_;
    int n_, m_, N_, Nu_;
    double h_;
    double costTimeOffset_ = 0.0;
    bool fullCost_;
    int ngI_ = 0, ngT_ = 0;  // general rows per node, terminal
    std::unique_ptr<ContainerT> general_;
    std::unique_ptr<CostFunctionQuadratic<STATE_DIM, CONTROL_DIM>> cost_;

    std::vector<std::unique_ptr<ShotIntegrator<STATE_DIM, CONTROL_DIM>>> workers_;
    std::unique_ptr<ParallelFor> pool_;
    // Results per shot.
    StateArrayT xEnd_;
    std::vector<Eigen::Matrix<double, STATE_DIM, Eigen::Dynamic>> S_;
    std::vector<double> J_;
    std::vector<Eigen::VectorXd> gJ_;
    bool valuesValid_ = false, sensitivitiesValid_ = false;

    Eigen::VectorXd gLb_, gUb_;
    Eigen::VectorXi jRow_, jCol_;
    // The Hessian: one dense block per shot (its local variables) and one for the last node;
    // blocks overlap in u_{s+1} (PIECEWISE_LINEAR), so each block entry maps to a merged slot.
    std::vector<std::vector<int>> blockVars_, blockSlots_;
    std::vector<Eigen::MatrixXd> blockH_;
    Eigen::VectorXi hRow_, hCol_;
    struct HessianWork {
        Eigen::VectorXd v, vp, colP, colM;
    };
    std::vector<HessianWork> hessianWork_;
    struct ConstraintHessianWork {
        Eigen::VectorXd v, vp, colP, colM;
    };
    ConstraintHessianWork constraintWork_;
    Eigen::VectorXi gxRows_, gxCols_, guRows_, guCols_, gtRows_, gtCols_;
    StateVectorT x0_, xTmp_;
    ControlVectorT uTmp_, uZero_;
    double integrationSeconds_ = 0.0, hessianSeconds_ = 0.0;
    int shotIntegrations_ = 0, hessianEvaluations_ = 0;
};

}  // namespace optcon
}  // namespace ct

#include "DmsNlp-impl.h"
