#pragma once

#include <memory>

#include "NlpSolver.h"

namespace ct {
namespace optcon {

/**
 * @brief Ipopt (interior point, Waechter and Biegler 2006) on an Nlp: the sparse Jacobian, the
 * exact Hessian of the Lagrangian or Ipopt's limited-memory quasi-Newton, Ipopt's own iteration
 * output (printLevel_ > 0) and derivative checker (derivativeTest_). Ipopt's headers stay inside
 * libct_optcon. Usage: `IpoptSolver solver(nlp, settings); bool ok = solver.solve();`
 */
class IpoptSolver : public NlpSolver {
public:
    IpoptSolver(std::shared_ptr<Nlp> nlp, const NlpSolverSettings& settings);
    ~IpoptSolver() override;

    void configure(const NlpSolverSettings& settings) override;
    bool solve() override;
    void prepareWarmStart(size_t maxIterations) override;

    //! True when ct was built with Ipopt (CT_WITH_IPOPT).
    static bool isAvailable();
    /**
     * After a solve with derivativeTest_ set: the number of entries Ipopt's derivative checker
     * flagged (0: none), or -1 when the checker did not run.
     */
    int derivativeCheckErrors() const;

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
};

}  // namespace optcon
}  // namespace ct
