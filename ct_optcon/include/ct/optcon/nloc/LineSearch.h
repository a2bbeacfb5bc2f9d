#pragma once

#include "NLOptConSettings.h"

namespace ct {
namespace optcon {

//! What a line search did: whether (and at which alpha) a trial was accepted.
struct LineSearchResult {
    bool accepted = false;
    bool anyFinite = false;   //!< at least one trial had a finite rollout and merit
    double alpha = 0.0;       //!< the accepted step, 0 if none
    int trials = 0;           //!< trials evaluated
    double merit = 0.0;       //!< the accepted trial's merit (merit0 if none)
    double firstMerit = 0.0;  //!< the merit of the first trial (alpha_0), inf if not finite
};

/**
 * @brief The backtracking line search of the shooting solvers on a merit function phi(alpha):
 * trials alpha = alpha_0 n_alpha^i, i < maxIterations (one trial for NONE), until one is accepted.
 *
 * With phi0 = phi(0) and the directional derivative dphi: NONE accepts the first trial; SIMPLE
 * any phi < phi0; ARMIJO phi <= phi0 + c alpha dphi (c = armijo_parameter; a plain decrease when
 * dphi >= 0); GOLDSTEIN additionally phi >= phi0 + (1 - c) alpha dphi except for the first trial.
 * The trial is a callable `bool trial(double alpha, int i, double& phi)` that evaluates the
 * candidate (false if it is not finite); the accepted trial's candidate is the last one evaluated.
 * Usage: `LineSearch search(settings.lineSearchSettings);
 * LineSearchResult r = search.run(phi0, dphi, trial);`
 */
class LineSearch {
public:
    explicit LineSearch(const LineSearchSettings& settings) : settings_(settings) {}

    //! Whether the rule accepts phi at trial i (step alpha).
    bool accepts(double phi, double phi0, double dphi, double alpha, int i) const;

    template <typename Trial>
    LineSearchResult run(double phi0, double dphi, Trial& trial) const;

private:
    const LineSearchSettings& settings_;
};

}  // namespace optcon
}  // namespace ct

#include "LineSearch-impl.h"
