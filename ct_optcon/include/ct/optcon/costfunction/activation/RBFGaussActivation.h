#pragma once

#include <cmath>
#include <sstream>

#include <ct/core/common/Checks.h>
#include "ActivationBase.h"

namespace ct {
namespace optcon {

/**
 * @brief A Gaussian bump in time: a(t) = exp(-(t - mu)^2 / (2 sigma^2)).
 * Usage: `RBFGaussActivation a(1.0, 0.1);  // peaks at t = 1 s`
 */
class RBFGaussActivation : public ActivationBase {
public:
    RBFGaussActivation(double mu, double sigma) : mu_(mu), sigma_(sigma) {
        if (!std::isfinite(mu))
            throw ct::Error("RBFGaussActivation: mu must be finite");
        ct::core::checkPositiveFinite(sigma, "RBFGaussActivation", "sigma");
    }
    RBFGaussActivation* clone() const override { return new RBFGaussActivation(*this); }
    double computeActivation(double t) const override {
        const double d = (t - mu_) / sigma_;
        return std::exp(-0.5 * d * d);
    }
    bool isActive(double) const override { return true; }

private:
    double mu_, sigma_;
};

}  // namespace optcon
}  // namespace ct
