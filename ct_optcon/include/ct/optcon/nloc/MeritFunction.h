#pragma once

#include <algorithm>
#include <cmath>

namespace ct {
namespace optcon {

//! The parts of the merit of an iterate: the cost J, the shot defects sum_k ||d_k||_1 and the
//! constraint violation sum ||max(0, g(w) - g_ub, g_lb - g(w))||_1 (0 without constraints).
struct MeritTerms {
    double cost = 0.0;
    double defectNorm = 0.0;
    double constraintViolation = 0.0;
    //! ||c||_1: the defects and the constraint violation together.
    double infeasibility() const { return defectNorm + constraintViolation; }
};

/**
 * @brief The l1 exact-penalty merit function of the shooting solvers,
 * phi(w) = J(w) + rho ||c(w)||_1, with c the shot defects and the constraint violation
 * (MeritTerms::infeasibility), and its penalty weight rho.
 *
 * Along an SQP step p that satisfies the linearised constraints, the directional derivative is
 * D phi = grad J'p - rho ||c||_1. updateWeight applies the rule of Nocedal & Wright (eq. 18.36),
 * rho >= (grad J'p + 1/2 max(p'Hp, 0)) / ((1 - tau) ||c||_1) with tau = 0.1, which makes p a
 * descent direction (D phi <= -1/2 max(p'Hp, 0) - tau rho ||c||_1); rho never decreases between
 * reset()s and never goes below the floor (NLOptConSettings::meritFunctionRho). ||c||_1 at
 * rounding level is ignored (see updateWeight).
 * Usage: `MeritFunction merit; merit.reset(settings.meritFunctionRho);
 * merit.updateWeight(slope, curvature, terms.infeasibility()); double phi = merit.value(terms);`
 */
class MeritFunction {
public:
    static constexpr double kTau = 0.1;  //!< the share of ||c||_1 the step must reduce phi by
    //! ||c||_1 below kRoundingLevel (1 + sum_k ||x_k||_1) is rounding (about 1000 times the
    //! rounding of the defects F(x_k, u_k) - x_{k+1}): the solvers' `negligible` in updateWeight.
    static constexpr double kRoundingLevel = 1e-12;

    //! rho = floor; the weight rises from there within one solve.
    void reset(double floor) { floor_ = rho_ = floor; }
    double weight() const { return rho_; }
    double floor() const { return floor_; }

    double value(const MeritTerms& terms) const {
        return terms.cost + rho_ * terms.infeasibility();
    }
    //! D phi along the step, from its cost slope grad J'p and the infeasibility ||c||_1.
    double directionalDerivative(double costSlope, double infeasibility) const {
        return costSlope - rho_ * infeasibility;
    }
    //! Whether updateWeight would look at a step for this infeasibility (callers can skip
    //! forming p'Hp otherwise).
    static bool appliesTo(double infeasibility, double negligible) {
        return infeasibility > negligible;
    }
    /**
     * Raises rho to the exact-penalty bound of the step (slope grad J'p, curvature p'Hp) if it
     * is below. Nothing changes when ||c||_1 <= negligible (at rounding level the bound says
     * nothing: it would divide the step's cost change by noise) or the bound is not finite.
     * Returns rho.
     */
    double updateWeight(double costSlope, double curvature, double infeasibility,
                        double negligible = 0.0) {
        if (!appliesTo(infeasibility, negligible))
            return rho_;
        const double required =
            (costSlope + 0.5 * std::max(curvature, 0.0)) / ((1.0 - kTau) * infeasibility);
        if (std::isfinite(required))
            rho_ = std::max(rho_, required);
        return rho_;
    }

private:
    double floor_ = 0.0, rho_ = 0.0;
};

}  // namespace optcon
}  // namespace ct
