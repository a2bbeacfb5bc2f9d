#pragma once

#include <cmath>
#include <sstream>

#include <ct/core/common/Checks.h>
#include "ActivationBase.h"

namespace ct {
namespace optcon {

/**
 * @brief A smooth window: a(t) = sigma(alpha (t - t_on)) * sigma(alpha (t_off - t)), with the
 * logistic sigma(s) = 1 / (1 + exp(-s)); about 1 inside [t_on, t_off], decaying at rate alpha.
 * Usage: `BarrierActivation a(0.2, 0.8, 50.0);`
 */
class BarrierActivation : public ActivationBase {
public:
    BarrierActivation(double t_on, double t_off, double alpha)
        : t_on_(t_on), t_off_(t_off), alpha_(alpha) {
        if (!std::isfinite(t_on) || !std::isfinite(t_off) || t_off < t_on) {
            std::ostringstream os;
            os << "BarrierActivation: need finite t_on <= t_off, got t_on = " << t_on
               << ", t_off = " << t_off;
            throw ct::Error(os.str());
        }
        ct::core::checkPositiveFinite(alpha, "BarrierActivation", "alpha");
    }
    BarrierActivation* clone() const override { return new BarrierActivation(*this); }
    double computeActivation(double t) const override {
        return logistic(alpha_ * (t - t_on_)) * logistic(alpha_ * (t_off_ - t));
    }
    bool isActive(double) const override { return true; }

private:
    static double logistic(double s) {
        // Written so that exp never overflows.
        if (s >= 0.0)
            return 1.0 / (1.0 + std::exp(-s));
        const double e = std::exp(s);
        return e / (1.0 + e);
    }
    double t_on_, t_off_, alpha_;
};

}  // namespace optcon
}  // namespace ct
