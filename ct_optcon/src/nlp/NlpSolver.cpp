#include <ct/core/common/Error.h>
#include <ct/optcon/nlp/IpoptSolver.h>
#include <ct/optcon/nlp/NloptSolver.h>
#include <ct/optcon/nlp/NlpSolver.h>

namespace ct {
namespace optcon {

std::string toString(NlpStatus status) {
    switch (status) {
        case NlpStatus::NOT_STARTED:
            return "NOT_STARTED";
        case NlpStatus::SOLVED:
            return "SOLVED";
        case NlpStatus::ACCEPTABLE:
            return "ACCEPTABLE";
        case NlpStatus::MAX_ITERATIONS:
            return "MAX_ITERATIONS";
        case NlpStatus::MAX_TIME:
            return "MAX_TIME";
        case NlpStatus::INFEASIBLE:
            return "INFEASIBLE";
        case NlpStatus::FAILED:
            return "FAILED";
    }
    return "unknown";
}

NlpSolver::NlpSolver(std::shared_ptr<Nlp> nlp, const NlpSolverSettings& settings)
    : nlp_(std::move(nlp)), settings_(settings) {
    if (!nlp_)
        throw ct::Error("NlpSolver: the program is null");
    settings_.validate();
}

std::unique_ptr<NlpSolver> NlpSolver::create(std::shared_ptr<Nlp> nlp,
                                             const NlpSolverSettings& settings) {
    settings.validate();
    if (settings.solverType_ == NlpSolverType::NLOPT)
        return std::make_unique<NloptSolver>(std::move(nlp), settings);
    return std::make_unique<IpoptSolver>(std::move(nlp), settings);
}

bool NlpSolver::verdict(const std::string& solverName) const {
    switch (status_) {
        case NlpStatus::SOLVED:
        case NlpStatus::ACCEPTABLE:
            return true;
        case NlpStatus::MAX_ITERATIONS:
        case NlpStatus::MAX_TIME:
            return false;
        case NlpStatus::INFEASIBLE:
            throw ct::Error(solverName + ": the problem is infeasible (" + statusMessage_ + ")");
        default:
            throw ct::Error(solverName + ": the solve failed (" + statusMessage_ + ")");
    }
}

}  // namespace optcon
}  // namespace ct
