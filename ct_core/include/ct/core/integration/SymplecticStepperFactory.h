#pragma once

#include <memory>

#include "IntegrationType.h"
#include "steppers/StepperBase.h"

namespace ct {
namespace core {

/**
 * @brief Implemented by systems that can make symplectic steppers for themselves.
 *
 * Only the system knows its position and velocity split, so Integrator asks it for the stepper
 * of EULER_SYM or RK_SYM. Usage (inside Integrator): `factory->createSymplecticStepper(RK_SYM)`
 */
template <int STATE_DIM, typename SCALAR>
class SymplecticStepperFactory {
public:
    virtual ~SymplecticStepperFactory() = default;
    virtual std::unique_ptr<StepperBase<STATE_DIM, SCALAR>> createSymplecticStepper(
        IntegrationType type) const = 0;
};

}  // namespace core
}  // namespace ct
