#pragma once

#include <memory>
#include <string>
#include <vector>

#include "Nlp.h"
#include "NlpSolverSettings.h"

namespace ct {
namespace optcon {

//! How the last NLP solve ended.
enum class NlpStatus {
    NOT_STARTED,
    SOLVED,          //!< converged to the tolerances
    ACCEPTABLE,      //!< converged to the acceptable tolerances
    MAX_ITERATIONS,  //!< stopped at the iteration (or evaluation) limit
    MAX_TIME,        //!< stopped at the time limit
    INFEASIBLE,      //!< the constraints could not be met (local infeasibility)
    FAILED           //!< any other stop: error in an evaluation, numerical trouble
};
std::string toString(NlpStatus status);

//! One iteration of an NLP solver: objective, primal and dual infeasibility (NaN if unknown).
struct NlpIterationRecord {
    int iteration = 0;
    double objective = 0.0, primalInfeasibility = 0.0, dualInfeasibility = 0.0;
};

/**
 * @brief The interface of the NLP solvers (IpoptSolver, NloptSolver) on an Nlp. solve() returns
 * true when it converged and false when it stopped at a limit; it throws a ct::Error (with the
 * solver's reason) when the problem is infeasible or the solve failed. The solution is in the
 * Nlp's OptVector. create() builds the solver that NlpSolverSettings::solverType_ names.
 * Usage: `auto solver = NlpSolver::create(nlp, settings); solver->solve();`
 */
class NlpSolver {
public:
    NlpSolver(std::shared_ptr<Nlp> nlp, const NlpSolverSettings& settings);
    virtual ~NlpSolver() = default;

    static std::unique_ptr<NlpSolver> create(std::shared_ptr<Nlp> nlp,
                                             const NlpSolverSettings& settings);

    virtual void configure(const NlpSolverSettings& settings) = 0;
    virtual bool solve() = 0;
    //! The next solve starts from the last solution and multipliers, with maxIterations.
    virtual void prepareWarmStart(size_t maxIterations) = 0;

    bool isInitialized() const { return isInitialized_; }
    NlpStatus getStatus() const { return status_; }
    //! The solver's own words for how the last solve ended.
    const std::string& getStatusMessage() const { return statusMessage_; }
    int getIterationCount() const { return iterations_; }
    double getObjective() const { return objective_; }
    const std::vector<NlpIterationRecord>& getIterationRecords() const { return records_; }
    const NlpSolverSettings& getSettings() const { return settings_; }

protected:
    //! The status' verdict: true, false, or a ct::Error for INFEASIBLE and FAILED.
    bool verdict(const std::string& solverName) const;

    std::shared_ptr<Nlp> nlp_;
    NlpSolverSettings settings_;
    bool isInitialized_ = false;
    NlpStatus status_ = NlpStatus::NOT_STARTED;
    std::string statusMessage_;
    int iterations_ = 0;
    double objective_ = 0.0;
    std::vector<NlpIterationRecord> records_;
};

}  // namespace optcon
}  // namespace ct
