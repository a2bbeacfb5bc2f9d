#pragma once

#include <string>

namespace ct {
namespace optcon {

//! The outcome of RiccatiIPMSolver::solve().
enum class IPMStatus {
    NOT_SOLVED,
    CONVERGED,         //!< every residual below its tolerance
    MAX_ITERATIONS,    //!< the iterate is the last one reached (usable, not converged)
    INFEASIBLE,        //!< the constraints contradict each other or the dynamics
    NUMERICAL_FAILURE  //!< non-finite numbers or a step that no longer moves
};
std::string toString(IPMStatus status);

//! The four residuals of the interior-point iteration (infinity norms; mu the mean of lam t).
struct IPMResiduals {
    double stationarity = 0.0, equality = 0.0, inequality = 0.0, complementarity = 0.0;
};

/**
 * @brief Settings of RiccatiIPMSolver: tolerances on the four KKT residuals, the iteration limit
 * (NLOptConSettings::num_lqoc_iterations) and the warm start.
 *
 * The solver stops when stationarity, equality (dynamics), inequality (bounds with their
 * slacks) and complementarity (mean of lam t) are all below their tolerances.
 * Usage: `RiccatiIPMSettings s; s.maxIterations = 30; s.warmStart = true;`
 */
struct RiccatiIPMSettings {
    int maxIterations = 50;
    double tolStationarity = 1e-8;
    double tolEquality = 1e-8;
    double tolInequality = 1e-8;
    double tolComplementarity = 1e-8;
    //! Start from the previous solution (primal, multipliers and slacks) instead of from zero.
    bool warmStart = false;
    //! Slacks and multipliers of a warm start are raised to at least this value.
    double warmStartFloor = 1e-3;
    //! A cold start's slacks are max(distance to the bound, v), multipliers v^2 / slack.
    double initialValue = 1.0;
    //! Steps stop this fraction short of the boundary (slacks and multipliers stay positive).
    double fractionToBoundary = 0.995;
    //! A multiplier above this while a bound is still violated: the problem is infeasible.
    double infeasibilityMultiplier = 1e10;
    /**
     * A dx_0 changed after solve() (the feedback phase of a real-time iteration): true re-solves
     * the QP from the last solution (exact, a few more iterations); false applies the last
     * Newton system's affine policy du = lv + L dx (one forward pass; the barrier's curvature in
     * L keeps it off the active bounds to first order, as in the feedback of an RTI).
     */
    bool resolveForNewInitialState = true;
    bool verbose = false;

    //! Throws a ct::Error naming the first bad value.
    void validate() const;
};

}  // namespace optcon
}  // namespace ct
