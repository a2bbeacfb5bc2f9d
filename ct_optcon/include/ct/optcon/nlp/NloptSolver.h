#pragma once

#include <memory>

#include "NlpSolver.h"

namespace ct {
namespace optcon {

/**
 * @brief NLopt (Johnson, "The NLopt nonlinear-optimization package") on an Nlp with one of its
 * gradient-based algorithms (SLSQP, MMA, AUGLAG + L-BFGS). Rows with lb = ub become equality
 * constraints, the others one or two inequalities; the sparse Jacobian is scattered into the
 * dense rows NLopt expects, so this suits small programs. Usage: `NloptSolver solver(nlp,
 * settings); solver.solve();`
 */
class NloptSolver : public NlpSolver {
public:
    NloptSolver(std::shared_ptr<Nlp> nlp, const NlpSolverSettings& settings);
    ~NloptSolver() override;

    void configure(const NlpSolverSettings& settings) override;
    bool solve() override;
    //! NLopt keeps no multipliers: the next solve starts from the last point, with at most
    //! maxIterations (>= 1) evaluations; later solves use the settings again.
    void prepareWarmStart(size_t maxIterations) override;

    //! True when ct was built with NLopt (CT_WITH_NLOPT).
    static bool isAvailable();
    //! The evaluation table that printLevel_ > 0 prints.
    std::string summary() const;

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
    bool warmStart_ = false;
    int warmMaxEvaluations_ = 0;
};

}  // namespace optcon
}  // namespace ct
