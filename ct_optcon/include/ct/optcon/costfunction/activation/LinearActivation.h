#pragma once

#include <cmath>
#include <sstream>

#include <ct/core/common/Checks.h>
#include "ActivationBase.h"

namespace ct {
namespace optcon {

/**
 * @brief A ramp on an interval: a(t) = offset + slope (t - t_on) for t_on <= t <= t_off, else 0.
 * Usage: `LinearActivation a(0.0, 1.0, 2.0, 0.0);  // grows from 0 to 2 over the first second`
 */
class LinearActivation : public ActivationBase {
public:
    LinearActivation(double t_on, double t_off, double slope, double offset)
        : t_on_(t_on), t_off_(t_off), slope_(slope), offset_(offset) {
        if (!std::isfinite(t_on) || !std::isfinite(t_off) || t_off < t_on ||
            !std::isfinite(slope) || !std::isfinite(offset)) {
            std::ostringstream os;
            os << "LinearActivation: need finite values and t_on <= t_off, got t_on = " << t_on
               << ", t_off = " << t_off << ", slope = " << slope << ", offset = " << offset;
            throw ct::Error(os.str());
        }
    }
    LinearActivation* clone() const override { return new LinearActivation(*this); }
    double computeActivation(double t) const override {
        return (t >= t_on_ && t <= t_off_) ? offset_ + slope_ * (t - t_on_) : 0.0;
    }

private:
    double t_on_, t_off_, slope_, offset_;
};

}  // namespace optcon
}  // namespace ct
