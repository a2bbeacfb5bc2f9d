#pragma once

#include <limits>

namespace ct {
namespace core {

/**
 * @brief A single-input single-output PID controller, sampled every dt, with saturation and
 * anti-windup.
 *
 * u = k_p e + k_i sum(e dt) + k_d de/dt with e = y_des - y, clamped to [uMin, uMax]. With
 * anti-windup on, the integral is frozen while u is saturated and the error would push further
 * into saturation (conditional integration). The derivative acts on the error rate, from a
 * measured derivative or a backward difference of the measurements.
 * Usage: `PIDController<> pid({2.0, 1.0, 0.1, 0.01}); double u = pid.computeControl(y, t);`
 */
template <typename SCALAR = double>
class PIDController {
public:
    struct parameters_t {
        SCALAR k_p = SCALAR(0);
        SCALAR k_i = SCALAR(0);
        SCALAR k_d = SCALAR(0);
        SCALAR dt = SCALAR(0.001);  //!< sample time: the integral and the finite difference use it
        SCALAR uMax = std::numeric_limits<SCALAR>::infinity();
        SCALAR uMin = -std::numeric_limits<SCALAR>::infinity();
        bool antiWindup = true;
    };

    struct setpoint_t {
        SCALAR stateDesired = SCALAR(0);
        SCALAR derivativeDesired = SCALAR(0);
    };

    explicit PIDController(const parameters_t& parameters = parameters_t(),
                           const setpoint_t& setpoint = setpoint_t());

    void setDesiredState(const SCALAR& state);
    void setDesiredDerivative(const SCALAR& derivative);
    void setParameters(const parameters_t& parameters);
    const parameters_t& getParameters() const { return parameters_; }

    //! One sample: the derivative comes from the backward difference of the measurement.
    SCALAR computeControl(const SCALAR& stateMeasured, const SCALAR& t);
    //! One sample with a measured derivative of the controlled quantity.
    SCALAR computeControl(const SCALAR& stateMeasured, const SCALAR& stateDerivative,
                          const SCALAR& t);

    //! Clears the integral and the stored last measurement.
    void reset();
    const SCALAR& integralTerm() const { return integral_; }
    bool lastOutputSaturated() const { return saturated_; }

private:
    SCALAR step(const SCALAR& error, const SCALAR& errorRate);
    static void verify(const parameters_t& p);

    parameters_t parameters_;
    setpoint_t setpoint_;
    SCALAR integral_ = SCALAR(0);
    SCALAR lastMeasurement_ = SCALAR(0);
    bool hasLastMeasurement_ = false;
    bool saturated_ = false;
};

}  // namespace core
}  // namespace ct

#include "PIDController-impl.h"

// Compiled once in libct_core (src/Instantiations.cpp).
namespace ct {
namespace core {
extern template class PIDController<double>;
}
}  // namespace ct
