#pragma once

#include <sstream>

#include <ct/core/common/Checks.h>
#include "ActivationBase.h"

namespace ct {
namespace optcon {

/**
 * @brief Active on one interval: a(t) = 1 for t_on <= t <= t_off, else 0.
 * Usage: `SingleActivation a(0.5, 1.0);`
 */
class SingleActivation : public ActivationBase {
public:
    SingleActivation(double t_on, double t_off) : t_on_(t_on), t_off_(t_off) {
        if (!std::isfinite(t_on) || !std::isfinite(t_off) || t_off < t_on) {
            std::ostringstream os;
            os << "SingleActivation: need finite t_on <= t_off, got t_on = " << t_on
               << ", t_off = " << t_off;
            throw ct::Error(os.str());
        }
    }
    SingleActivation* clone() const override { return new SingleActivation(*this); }
    double computeActivation(double t) const override {
        return (t >= t_on_ && t <= t_off_) ? 1.0 : 0.0;
    }

private:
    double t_on_, t_off_;
};

}  // namespace optcon
}  // namespace ct
