#include <ct/optcon/nloc/SolverStatus.h>

namespace ct {
namespace optcon {

std::string toString(SolverStatus status) {
    switch (status) {
        case SolverStatus::NOT_STARTED:
            return "not started";
        case SolverStatus::ITERATING:
            return "iterating";
        case SolverStatus::CONVERGED:
            return "converged";
        case SolverStatus::MAX_ITERATIONS:
            return "max iterations reached";
        case SolverStatus::LINE_SEARCH_FAILED:
            return "line search failed";
        case SolverStatus::DIVERGED:
            return "diverged";
        case SolverStatus::NON_FINITE:
            return "non-finite";
        case SolverStatus::INFEASIBLE:
            return "infeasible";
    }
    return "unknown";
}

}  // namespace optcon
}  // namespace ct
