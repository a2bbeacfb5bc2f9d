#pragma once

#include <memory>
#include <vector>

#include "GNRiccatiSolver.h"
#include "LQOCSolver.h"
#include "RiccatiIPMSettings.h"

namespace ct {
namespace optcon {

/**
 * @brief A primal-dual interior-point solver (Mehrotra predictor-corrector) for an LQOCProblem
 * with box bounds on dx and du, general bounds d_lb <= C dx + D du <= d_ub, terminal bounds and
 * soft constraints, each Newton step solved by one Riccati recursion, so the cost is linear in K.
 *
 * With slacks t >= 0 and multipliers lam >= 0 for every finite bound, each Newton step of the
 * KKT system is an unconstrained LQ problem in the steps, with Q + G'WG, W = lam / t (per bound,
 * condensed over the soft-constraint slacks), the KKT residuals as gradients and offsets, which
 * GNRiccatiSolver factorises once per iteration; the
 * corrector reuses the factorisation (GNRiccatiSolver::backwardVectorPass). A soft bound
 * lb - v <= g with v >= 0 adds z v + Z v^2 / 2 to the cost. State bounds at stage 0 are not
 * imposed (dx_0 is given). The policy du = lv + L dx has L from the last Newton system (the
 * solution's sensitivity with the active set held by the barrier) and lv such that it reproduces
 * the solution. A dx_0 changed after solve() (real-time iteration) is taken by
 * computeStatesAndControls(), which re-solves from the last solution (or, with
 * resolveForNewInitialState = false, applies the policy). After setProblem nothing
 * is allocated per solve as long as the constraint structure stays the same.
 * Usage: `RiccatiIPMSolver<12, 4> ipm; ipm.setProblem(lq); ipm.solve();
 * ipm.computeStatesAndControls(); auto du0 = ipm.getSolutionControl()[0];`
 */
template <int STATE_DIM, int CONTROL_DIM>
class RiccatiIPMSolver : public LQOCSolver<STATE_DIM, CONTROL_DIM> {
public:
    using Base = LQOCSolver<STATE_DIM, CONTROL_DIM>;
    using typename Base::ControlVectorT;
    using typename Base::FeedbackMatrixT;
    using typename Base::ProblemT;
    using typename Base::StateVectorT;
    using StateMatrixT = Eigen::Matrix<double, STATE_DIM, STATE_DIM>;
    using ControlMatrixT = Eigen::Matrix<double, CONTROL_DIM, CONTROL_DIM>;

    explicit RiccatiIPMSolver(const RiccatiIPMSettings& settings = RiccatiIPMSettings());

    void configure(const RiccatiIPMSettings& settings);
    const RiccatiIPMSettings& getSettings() const { return settings_; }

    /**
     * Runs the interior-point iteration. Throws a ct::Error (and sets the status) when the
     * problem is infeasible or the iteration fails numerically; MAX_ITERATIONS keeps the last
     * iterate without throwing.
     */
    void solve() override;
    //! dx_k, du_k of the solution (re-solved first if dx_0 changed since solve()).
    void computeStatesAndControls() override;
    /**
     * The stage-wise form of solve(), for the shooting solvers' pipeline: beginBackwardPass()
     * once stage K's data is in, backwardStage(k) for k = K-1 down to 0 once stage k's is (each
     * builds stage k's first Newton system and factorises it), endBackwardPass() when all are:
     * the checks of solve(), then the rest of the iteration and the following ones. The same
     * iterates as solve() to rounding.
     */
    bool supportsStagewiseBackwardPass() const override { return true; }
    void beginBackwardPass() override;
    void backwardStage(int k) override;
    void endBackwardPass() override;
    void computeFeedbackMatrices() override {}  // solve() computes L_k
    void compute_lv() override {}               // solve() computes lv_k
    void setRegularization(const RiccatiRegularization& settings) override;

    //! Moves the multipliers and slacks `stages` stages forward (receding horizon warm start);
    //! the tail repeats the last stage's. The primal warm start is reset to zero.
    void shiftWarmStart(int stages);

    //! The stage products of the Newton systems' Riccati recursion (GNRiccatiSolver's setting).
    void setMatrixProducts(RiccatiProducts products) { riccati_.setMatrixProducts(products); }
    bool usesSmallMatrixKernels() const { return riccati_.usesSmallMatrixKernels(); }
    IPMStatus getStatus() const { return status_; }
    int getIterations() const { return iterations_; }
    const IPMResiduals& getResiduals() const { return residuals_; }
    //! Multipliers of the lower and upper bounds of stage k: [x rows (n), u rows (m, k < K),
    //! general rows]; zero where a bound is infinite (and for the state rows at stage 0).
    Eigen::VectorXd getLowerBoundMultipliers(int k) const { return boundMultipliers(0, k); }
    Eigen::VectorXd getUpperBoundMultipliers(int k) const { return boundMultipliers(1, k); }
    //! The costates pi_k (multipliers of dx_{k+1} = A dx_k + B du_k + b, k < K).
    const std::vector<StateVectorT>& getCostates() const { return pi_; }
    //! The largest multiplier of any bound or dynamics of the last solve (for merit weights).
    double getMaxMultiplier() const;
    //! A one-line account of the last solve (status, iterations, residuals).
    std::string report() const;

protected:
    void allocateWorkspace() override;

private:
    // Bounds are rows: stage k holds [n state rows, m input rows (k < K), ng_k general rows].
    int rowBegin(int k) const { return rowBegin_[static_cast<std::size_t>(k)]; }
    bool structureChanged() const;
    Eigen::VectorXd boundMultipliers(int side, int k) const;
    //! Size checks, the workspace, the status reset (and the problem's verify()).
    void startSolve(const char* who, bool verify);
    void loadBounds();  // lb_, ub_, soft weights, activity from the problem; checks
    void loadStageBounds(int k);
    void countPairs();                  // numPairs_ from the loaded rows
    void initializeIterate(bool warm);  // cold or warm start
    void resetPrimalDual(bool warm);    // a cold start's zero x, u, pi
    void initializeStage(int k, bool warm);
    void stageRowValues(int k);  // y_ = G z for the rows of stage k
    //! Stage k's first Newton system, for the stage-wise pass.
    void prepareStageNewtonSystem(int k);
    //! Condensed weights W_eff and gradient coefficients for targets r_c (mode: predictor or
    //! corrector), into weight_ and coefficient_.
    void condense(bool corrector, double sigmaMu);
    void condenseRows(int begin, int end, bool corrector, double sigmaMu);
    void assembleMatrices();  // Q + G'WG etc. into the inner problem
    void assembleStageMatrices(int k);
    void assembleVectors();  // q + G'c etc.
    void assembleStageVectors(int k);
    void recoverSteps(bool corrector);  // dt, dlam, ds, dls from the inner solution
    double maxStep() const;
    double complementarityAfter(double alpha) const;
    void takeStep(double alpha);
    void computeLinearResiduals();     // stationarity in x, u and the dynamics, explicitly
    void stageLinearResiduals(int k);  // stage k's, into the running maxima
    void scaleLinearResiduals(double factor);
    void computeRowResiduals();  // bounds, complementarity, soft stationarity; residuals_
    bool solveIterations(bool warm);
    //! The iteration from an initialised iterate; predictorFactorized: the first predictor's
    //! Newton system is assembled and factorised already (the stage-wise pass).
    bool iterate(bool predictorFactorized);
    void computePolicy();
    [[noreturn]] void fail(IPMStatus status, const std::string& what);

    RiccatiIPMSettings settings_;
    std::shared_ptr<ProblemT> inner_;  // the Newton systems as unconstrained LQ problems
    GNRiccatiSolver<STATE_DIM, CONTROL_DIM> riccati_;

    std::vector<int> rowBegin_;  // K + 2 entries
    std::vector<int> generalRows_;
    bool hadBox_ = false;
    int numRows_ = 0, numPairs_ = 0;
    Eigen::VectorXd lb_, ub_, softZ_, softz_, y_, dy_, weight_, coefficient_;
    Eigen::VectorXd hasLower_, hasUpper_, isSoft_;  // 1 or 0
    // Per side (0: lower, 1: upper): slack t, multiplier lam, soft violation s, its multiplier
    // ls; their steps; the affine (predictor) steps for the corrector's second-order term.
    Eigen::VectorXd t_[2], lam_[2], s_[2], ls_[2];
    Eigen::VectorXd dt_[2], dlam_[2], ds_[2], dls_[2];
    Eigen::VectorXd dtAff_[2], dlamAff_[2], dsAff_[2], dlsAff_[2];
    Eigen::VectorXd rc_[2], rcs_[2];  // complementarity targets of the current solve
    // Costates, and the residuals of the current iterate: stationarity in x and u, dynamics.
    std::vector<StateVectorT> pi_, rx_, dynamicsResidual_;
    std::vector<ControlVectorT> ru_;
    StateVectorT dpi_;
    Eigen::MatrixXd WC_, WD_;  // C'W (n x ng), D'W (m x ng)
    Eigen::VectorXd gtmp_;
    StateVectorT solvedDx0_;
    bool haveSolution_ = false;
    bool pipelineWarm_ = false;  // the stage-wise pass's start
    int nextStage_ = -2;         // the stage backwardStage expects (-1: all done, -2: none begun)
    IPMStatus status_ = IPMStatus::NOT_SOLVED;
    IPMResiduals residuals_;
    double linearStationarity_ = 0.0;
    int iterations_ = 0;
};

}  // namespace optcon
}  // namespace ct

#include "RiccatiIPMSolver-impl.h"

namespace ct {
namespace optcon {
// Compiled once in libct_optcon (src/Instantiations.cpp).
extern template class RiccatiIPMSolver<Eigen::Dynamic, Eigen::Dynamic>;
}  // namespace optcon
}  // namespace ct
