#pragma once

#include <algorithm>
#include <cmath>

#include "LineSearch.h"
#include "MeritFunction.h"
#include "NLOptConSettings.h"
#include "SolverStatus.h"

namespace ct {
namespace optcon {

/**
 * @brief The status of a shooting iteration from its line search: converged when the merit
 * changed by at most min_cost_improvement and the iterate is feasible (defects sum to at most
 * maxDefectSum, the constraint violation to at most maxConstraintViolation).
 *
 * |phi0 - phi_new| <= min_cost_improvement and feasibility after an accepted step;
 * when no trial was accepted, the iterate is at the optimum (converged) if the first trial and the
 * directional derivative change phi by at most max(min_cost_improvement, 1e-13 max(1, |phi0|))
 * (rounding), else the line search failed; non-finite if no trial was finite.
 * Usage: `ConvergenceCheck check(settings); const char* why = nullptr;
 * SolverStatus s = check.evaluate(result, phi0, dphi, iterateTerms, why);`
 */
class ConvergenceCheck {
public:
    explicit ConvergenceCheck(const NLOptConSettings& settings)
        : minImprovement_(settings.min_cost_improvement),
          maxDefectSum_(settings.maxDefectSum),
          maxViolation_(settings.maxConstraintViolation) {}

    //! Whether the iterate meets the feasibility tolerances.
    bool feasible(const MeritTerms& iterate) const {
        return iterate.defectNorm <= maxDefectSum_ && iterate.constraintViolation <= maxViolation_;
    }

    /**
     * The status after the line search `ls` from merit phi0 with directional derivative dphi;
     * `iterate` holds the terms of the iterate after the step (the unchanged one if no step was
     * accepted). `message` is set to the reason of a failure, else left alone.
     */
    SolverStatus evaluate(const LineSearchResult& ls, double phi0, double dphi,
                          const MeritTerms& iterate, const char*& message) const {
        if (ls.accepted) {
            const bool smallChange = std::abs(phi0 - ls.merit) <= minImprovement_;
            return smallChange && feasible(iterate) ? SolverStatus::CONVERGED
                                                    : SolverStatus::ITERATING;
        }
        if (!ls.anyFinite) {
            message = "every line-search candidate had a non-finite rollout or cost";
            return SolverStatus::NON_FINITE;
        }
        // At the optimum no step decreases the merit beyond rounding: that is convergence.
        const double tolerance = std::max(minImprovement_, 1e-13 * std::max(1.0, std::abs(phi0)));
        const bool atOptimum =
            std::abs(ls.firstMerit - phi0) <= tolerance && std::abs(dphi) <= tolerance;
        if (atOptimum && feasible(iterate))
            return SolverStatus::CONVERGED;
        message = "no step size decreased the merit function";
        return SolverStatus::LINE_SEARCH_FAILED;
    }

private:
    double minImprovement_, maxDefectSum_, maxViolation_;
};

}  // namespace optcon
}  // namespace ct
