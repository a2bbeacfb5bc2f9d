#pragma once

#include <memory>
#include <vector>

#include "../problem/LQOCProblem.h"

namespace ct {
namespace optcon {

/**
 * @brief The interface of the solvers for an LQOCProblem: the optimal deviations dx_k, du_k and
 * the affine policy du_k = lv_k + L_k dx_k.
 *
 * setProblem sizes every workspace, so that solve() allocates nothing as long as the number of
 * stages and the dimensions stay the same.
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

    const std::vector<StateVectorT>& getSolutionState() const { return x_sol_; }
    const std::vector<ControlVectorT>& getSolutionControl() const { return u_sol_; }
    const std::vector<FeedbackMatrixT>& getFeedback() const { return L_; }
    const std::vector<ControlVectorT>& get_lv() const { return lv_; }
    //! The smallest eigenvalue of the control Hessians R + B'SB seen in the last solve().
    double getSmallestEigenvalue() const { return smallestEigenvalue_; }

protected:
    virtual void allocateWorkspace() = 0;

    std::shared_ptr<ProblemT> problem_;
    std::vector<StateVectorT> x_sol_;
    std::vector<ControlVectorT> u_sol_;
    std::vector<FeedbackMatrixT> L_;
    std::vector<ControlVectorT> lv_;
    double smallestEigenvalue_ = 0.0;
};

}  // namespace optcon
}  // namespace ct
