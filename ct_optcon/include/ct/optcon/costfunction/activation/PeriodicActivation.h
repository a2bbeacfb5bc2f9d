#pragma once

#include <cmath>
#include <sstream>

#include <ct/core/common/Checks.h>
#include "ActivationBase.h"

namespace ct {
namespace optcon {

/**
 * @brief Periodic on/off: with s = t - period_offset, active (a = 1) when s >= 0 and
 * fmod(s, period) lies in [activation_offset, activation_offset + active_percentage * period].
 * Usage: `PeriodicActivation a(0.5, 0.4, 0.0, 0.0);  // on for 0.2 s of every 0.4 s`
 */
class PeriodicActivation : public ActivationBase {
public:
    PeriodicActivation(double active_percentage, double period, double activation_offset,
                       double period_offset)
        : activePercentage_(active_percentage),
          period_(period),
          activationOffset_(activation_offset),
          periodOffset_(period_offset) {
        std::ostringstream os;
        if (!(active_percentage >= 0.0 && active_percentage <= 1.0))
            os << "active_percentage must be in [0, 1], got " << active_percentage;
        else if (!(period > 0.0) || !std::isfinite(period))
            os << "period must be finite and > 0, got " << period;
        else if (!std::isfinite(activation_offset) || !std::isfinite(period_offset))
            os << "offsets must be finite";
        if (!os.str().empty())
            throw ct::Error("PeriodicActivation: " + os.str());
    }
    PeriodicActivation* clone() const override { return new PeriodicActivation(*this); }
    double computeActivation(double t) const override {
        const double s = t - periodOffset_;
        if (s < 0.0)
            return 0.0;
        const double phase = std::fmod(s, period_);
        return (phase >= activationOffset_ &&
                phase <= activationOffset_ + activePercentage_ * period_)
                   ? 1.0
                   : 0.0;
    }

private:
    double activePercentage_, period_, activationOffset_, periodOffset_;
};

}  // namespace optcon
}  // namespace ct
