#pragma once

#include <string>

namespace ct {
namespace optcon {

//! The outcome of NLOptConSolver::solve() or of the last iteration.
enum class SolverStatus {
    NOT_STARTED,
    ITERATING,  //!< the last iteration improved; more may help
    CONVERGED,
    MAX_ITERATIONS,
    LINE_SEARCH_FAILED,
    DIVERGED,    //!< the LQ subproblem failed (for example an indefinite Hessian)
    NON_FINITE,  //!< the rollouts or the LQ step gave non-finite numbers
    INFEASIBLE   //!< the linearised constraints cannot be met (the interior point's verdict)
};
std::string toString(SolverStatus status);

}  // namespace optcon
}  // namespace ct
