#pragma once

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "../problem/LQOCProblem.h"

namespace ct {
namespace optcon {

//! How an LQ solver keeps the control Hessian H = R + B'SB positive definite.
struct RiccatiRegularization {
    //! true: H + epsilon I (a fixed shift); false: eigenvalues of H below epsilon raised to it.
    bool fixedHessianCorrection = true;
    double epsilon = 0.0;  //!< shift or eigenvalue floor
    bool recordSmallestEigenvalue =
        false;  //!< exact getSmallestEigenvalue (a decomposition a stage)
};

/**
 * @brief The interface of the solvers for an LQOCProblem: the optimal deviations dx_k, du_k and
 * the affine policy du_k = lv_k + L_k dx_k.
 *
 * setProblem sizes every workspace, so that solve() allocates nothing as long as the number of
 * stages and the dimensions stay the same. NLOptConSolver takes its LQ solver through this
 * interface (NLOptConSolver::setLQSolver); a solver whose backward pass can run stage by stage
 * (supportsStagewiseBackwardPass) lets it overlap the linearisation with the backward pass.
 * Usage: `solver.setProblem(lq); solver.solve(); solver.computeStatesAndControls();`
 */
template <int STATE_DIM, int CONTROL_DIM>
class LQOCSolver {
public:
    using ProblemT = LQOCProblem<STATE_DIM, CONTROL_DIM>;
    using StateVectorT = typename ProblemT::StateVectorT;
    using ControlVectorT = typename ProblemT::ControlVectorT;
    using FeedbackMatrixT = typename ProblemT::FeedbackMatrixT;

    virtual ~LQOCSolver() = default;

    void setProblem(const std::shared_ptr<ProblemT>& problem) {
        if (!problem)
            throw ct::Error("LQOCSolver::setProblem: the problem is null");
        problem_ = problem;
        const int n = problem->stateDim(), m = problem->controlDim();
        const std::size_t K = static_cast<std::size_t>(problem->getNumberOfStages());
        x_sol_.assign(K + 1, StateVectorT::Zero(n));
        u_sol_.assign(K, ControlVectorT::Zero(m));
        L_.assign(K, FeedbackMatrixT::Zero(m, n));
        lv_.assign(K, ControlVectorT::Zero(m));
        allocateWorkspace();
    }
    const std::shared_ptr<ProblemT>& getProblem() const { return problem_; }

    //! Backward pass (factorisation): computes L_k and lv_k.
    virtual void solve() = 0;
    //! Forward pass: dx_k, du_k from dx_0 with the policy of solve().
    virtual void computeStatesAndControls() = 0;
    virtual void computeFeedbackMatrices() = 0;
    virtual void compute_lv() = 0;

    //! Hessian regularisation; solvers that have none may ignore it. Throws on epsilon < 0.
    virtual void setRegularization(const RiccatiRegularization& settings) {
        if (!(settings.epsilon >= 0.0) || !std::isfinite(settings.epsilon))
            throw ct::Error("LQOCSolver: the regularisation epsilon must be finite and >= 0, got " +
                            std::to_string(settings.epsilon));
        regularization_ = settings;
    }
    const RiccatiRegularization& getRegularization() const { return regularization_; }

    /**
     * Whether solve() can be split into beginBackwardPass() (once the final stage's data is in)
     * followed by backwardStage(k) for k = K-1 down to 0, each needing only stages >= k. Solvers
     * that factorise the whole problem at once (interior point, dense KKT) return false and
     * keep the defaults, which throw.
     */
    virtual bool supportsStagewiseBackwardPass() const { return false; }
    virtual void beginBackwardPass() {
        throw ct::Error("LQOCSolver: this solver has no stage-wise backward pass (call solve())");
    }
    virtual void backwardStage(int /*k*/) { beginBackwardPass(); }
    //! After backwardStage(0): what solve() does after its backward pass (nothing, for Riccati).
    virtual void endBackwardPass() {}

    const std::vector<StateVectorT>& getSolutionState() const { return x_sol_; }
    const std::vector<ControlVectorT>& getSolutionControl() const { return u_sol_; }
    const std::vector<FeedbackMatrixT>& getFeedback() const { return L_; }
    const std::vector<ControlVectorT>& get_lv() const { return lv_; }
    /**
     * The smallest eigenvalue of the control Hessians R + B'SB seen in the last solve(). With the
     * eigenvalue floor, a Hessian that a Cholesky factorisation showed to lie above the floor is
     * not decomposed and counts as +infinity here, unless recordSmallestEigenvalue is set; with
     * the fixed shift, only recordSmallestEigenvalue records it.
     */
    double getSmallestEigenvalue() const { return smallestEigenvalue_; }

protected:
    virtual void allocateWorkspace() = 0;

    //! dx_0 from the problem, then du_k = lv_k + L_k dx_k and the dynamics, for k = 0..K-1.
    void rollOutPolicy() {
        const auto& p = *problem_;
        const int K = p.getNumberOfStages();
        x_sol_[0] = p.dx0_;
        for (int k = 0; k < K; ++k) {
            const std::size_t i = static_cast<std::size_t>(k);
            auto& du = u_sol_[i];
            du = lv_[i];
            du.noalias() += L_[i] * x_sol_[i];
            auto& dxNext = x_sol_[i + 1];
            dxNext = p.b_[i];
            dxNext.noalias() += p.A_[i] * x_sol_[i];
            dxNext.noalias() += p.B_[i] * du;
        }
    }

    std::shared_ptr<ProblemT> problem_;
    std::vector<StateVectorT> x_sol_;
    std::vector<ControlVectorT> u_sol_;
    std::vector<FeedbackMatrixT> L_;
    std::vector<ControlVectorT> lv_;
    RiccatiRegularization regularization_;
    double smallestEigenvalue_ = 0.0;
};

}  // namespace optcon
}  // namespace ct
