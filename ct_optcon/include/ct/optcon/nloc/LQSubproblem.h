#pragma once

#include <atomic>
#include <memory>
#include <vector>

#include "../lq/GNRiccatiSolver.h"
#include "../lq/LQOCSolver.h"
#include "../problem/LQOCProblem.h"
#include "LQStepModel.h"
#include "ParallelFor.h"

namespace ct {
namespace optcon {

/**
 * @brief The LQ subproblem of the shooting solvers: the LQOCProblem of the current iterate (its
 * stages filled by a callable), its factorisation by an LQOCSolver (GNRiccatiSolver by default),
 * and the step p = (dx, du) from an initial deviation dx_0 with its cost model (lqStepModel).
 *
 * prepare() linearises stages k = 0..K in parallel, then runs the backward pass; with more than
 * one thread and a solver with a stage-wise backward pass it runs the pass behind the
 * linearisation instead (stages claimed from the last one down; the thread of the recursion
 * linearises a stage itself while its next one is not ready): the same numbers, less time.
 * Usage: `LQSubproblem<2, 1> lq; lq.configure(K, 2, 1, reg);
 * lq.prepare(pool, true, linearize); LQStepModel m = lq.step(dx0, false);`
 */
template <int STATE_DIM, int CONTROL_DIM>
class LQSubproblem {
public:
    using ProblemT = LQOCProblem<STATE_DIM, CONTROL_DIM>;
    using SolverT = LQOCSolver<STATE_DIM, CONTROL_DIM>;
    using StateVectorT = typename ProblemT::StateVectorT;

    //! Which part of prepare() failed.
    enum class Phase { NONE, LINEARIZATION, FACTORIZATION };

    //! A new problem of K stages (allocates); the solver (a GNRiccatiSolver if none was set)
    //! gets it and the regularisation.
    void configure(int K, int stateDim, int controlDim, const RiccatiRegularization& reg);
    //! Replaces the solver; it keeps the regularisation and gets the problem. Throws on null.
    void setSolver(const std::shared_ptr<SolverT>& solver);
    const std::shared_ptr<SolverT>& solver() const { return solver_; }
    ProblemT& problem() { return *problem_; }
    const ProblemT& problem() const { return *problem_; }

    /**
     * Fills the problem by `linearize(k, thread)` for k = 0..K (concurrently on the pool's
     * threads) and factorises it; `pipelined` allows the overlapped backward pass. Exceptions
     * pass through after all threads stopped (failedPhase() says where; a linearisation's
     * ct::Error comes out as a ct::Error with its message).
     */
    template <typename Linearize>
    void prepare(ParallelFor& pool, bool pipelined, Linearize& linearize);
    Phase failedPhase() const { return failedPhase_; }
    //! Seconds of the last prepare(): the linearisation, and the LQ solve after (or behind) it.
    double timeLinearization() const { return timeLinearization_; }
    double timeLQSolve() const { return timeLQSolve_; }

    //! The step from dx_0 (the forward pass) and its cost slope; see lqStepModel for
    //! fixedInitialState. dx0 may be an expression: it is written into the problem's dx0_.
    template <typename Derived>
    LQStepModel step(const Eigen::MatrixBase<Derived>& dx0, bool fixedInitialState);
    //! p'Hp of the last step (the same fixedInitialState).
    double stepCurvature(bool fixedInitialState) const;

private:
    template <typename Linearize>
    void preparePipelined(ParallelFor& pool, Linearize& linearize);

    int K_ = 0;
    std::shared_ptr<ProblemT> problem_;
    std::shared_ptr<SolverT> solver_;
    std::vector<std::atomic<int>> stageReady_;  // stage k linearised (pipelined preparation)
    Phase failedPhase_ = Phase::NONE;
    double timeLinearization_ = 0.0, timeLQSolve_ = 0.0;
};

}  // namespace optcon
}  // namespace ct

#include "LQSubproblem-impl.h"
