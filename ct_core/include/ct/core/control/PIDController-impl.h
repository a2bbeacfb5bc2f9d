#pragma once

#include <algorithm>
#include <sstream>

#include "../common/Checks.h"

namespace ct {
namespace core {

template <typename SCALAR>
PIDController<SCALAR>::PIDController(const parameters_t& parameters, const setpoint_t& setpoint)
    : parameters_(parameters), setpoint_(setpoint) {
    verify(parameters_);
}

template <typename SCALAR>
void PIDController<SCALAR>::verify(const parameters_t& p) {
    checkPositiveFinite(p.dt, "PIDController", "parameters.dt");
    if (!ScalarTraits<SCALAR>::isFinite(p.k_p) || !ScalarTraits<SCALAR>::isFinite(p.k_i) ||
        !ScalarTraits<SCALAR>::isFinite(p.k_d))
        throw ct::Error("PIDController: gains k_p, k_i and k_d must be finite");
    if (!(p.uMin < p.uMax)) {
        std::ostringstream os;
        os << "PIDController: saturation bounds must satisfy uMin < uMax, got uMin = " << p.uMin
           << ", uMax = " << p.uMax;
        throw ct::Error(os.str());
    }
}

template <typename SCALAR>
void PIDController<SCALAR>::setDesiredState(const SCALAR& state) {
    if (!ScalarTraits<SCALAR>::isFinite(state))
        throw ct::Error("PIDController::setDesiredState: the setpoint is not finite");
    setpoint_.stateDesired = state;
}

template <typename SCALAR>
void PIDController<SCALAR>::setDesiredDerivative(const SCALAR& derivative) {
    if (!ScalarTraits<SCALAR>::isFinite(derivative))
        throw ct::Error("PIDController::setDesiredDerivative: the setpoint is not finite");
    setpoint_.derivativeDesired = derivative;
}

template <typename SCALAR>
void PIDController<SCALAR>::setParameters(const parameters_t& parameters) {
    verify(parameters);
    parameters_ = parameters;
}

template <typename SCALAR>
void PIDController<SCALAR>::reset() {
    integral_ = SCALAR(0);
    hasLastMeasurement_ = false;
    saturated_ = false;
}

template <typename SCALAR>
SCALAR PIDController<SCALAR>::computeControl(const SCALAR& stateMeasured, const SCALAR& t) {
    (void)t;
    if (!ScalarTraits<SCALAR>::isFinite(stateMeasured))
        throw ct::Error("PIDController::computeControl: the measurement is not finite");
    // Without a previous sample there is no difference quotient; the first sample has no D action.
    const SCALAR measuredRate = hasLastMeasurement_
                                    ? (stateMeasured - lastMeasurement_) / parameters_.dt
                                    : setpoint_.derivativeDesired;
    lastMeasurement_ = stateMeasured;
    hasLastMeasurement_ = true;
    return step(setpoint_.stateDesired - stateMeasured, setpoint_.derivativeDesired - measuredRate);
}

template <typename SCALAR>
SCALAR PIDController<SCALAR>::computeControl(const SCALAR& stateMeasured,
                                             const SCALAR& stateDerivative, const SCALAR& t) {
    (void)t;
    if (!ScalarTraits<SCALAR>::isFinite(stateMeasured) ||
        !ScalarTraits<SCALAR>::isFinite(stateDerivative))
        throw ct::Error("PIDController::computeControl: the measurement is not finite");
    lastMeasurement_ = stateMeasured;
    hasLastMeasurement_ = true;
    return step(setpoint_.stateDesired - stateMeasured,
                setpoint_.derivativeDesired - stateDerivative);
}

template <typename SCALAR>
SCALAR PIDController<SCALAR>::step(const SCALAR& error, const SCALAR& errorRate) {
    const parameters_t& p = parameters_;
    const SCALAR previousIntegral = integral_;
    integral_ += error * p.dt;
    SCALAR u = p.k_p * error + p.k_i * integral_ + p.k_d * errorRate;
    saturated_ = false;
    if (u > p.uMax || u < p.uMin) {
        saturated_ = true;
        // Conditional integration: integrating further would only deepen the saturation.
        const bool pushesFurther =
            (u > p.uMax && error * p.k_i > SCALAR(0)) || (u < p.uMin && error * p.k_i < SCALAR(0));
        if (p.antiWindup && pushesFurther)
            integral_ = previousIntegral;
        u = std::min(std::max(u, p.uMin), p.uMax);
    }
    return u;
}

}  // namespace core
}  // namespace ct
