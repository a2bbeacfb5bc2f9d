#pragma once

#include <memory>
#include <type_traits>

#include "../IntegrationType.h"
#include "../SymplecticStepperFactory.h"
#include "EulerCTStepper.h"
#include "OdeintSteppers.h"
#include "RK4CTStepper.h"
#include "StepperBase.h"

// Odeint's steppers copy their fixed-size Eigen buffers before first use; GCC flags those copies
// of not-yet-written storage, which are harmless (the buffers are written before being read).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#ifndef __clang__  // clang has no -Wmaybe-uninitialized
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

namespace ct {
namespace core {

/**
 * @brief Creates the stepper of an IntegrationType for a system.
 *
 * Symplectic schemes come from the system itself (it must be a SymplecticSystem); Odeint schemes
 * need a floating-point scalar. Both mismatches throw a ct::Error that names the fix.
 * Usage: `auto stepper = makeStepper<2, double>(RK4, *system, 1e-8, 1e-8);`
 */
template <int STATE_DIM, typename SCALAR>
std::unique_ptr<StepperBase<STATE_DIM, SCALAR>> makeStepper(IntegrationType type,
                                                            const System<STATE_DIM, SCALAR>& system,
                                                            const SCALAR& absTol,
                                                            const SCALAR& relTol) {
    using namespace odeint_adapter;
    constexpr int N = STATE_DIM;
    using S = SCALAR;
    if (isSymplectic(type)) {
        const auto* factory = dynamic_cast<const SymplecticStepperFactory<N, S>*>(&system);
        if (factory == nullptr) {
            throw ct::Error("Integrator: " + toString(type) +
                            " needs a SymplecticSystem; this system is not one (use e.g. RK4)");
        }
        return factory->createSymplecticStepper(type);
    }
    if (type == EULERCT)
        return std::make_unique<EulerCTStepper<N, S>>();
    if (type == RK4CT)
        return std::make_unique<RK4CTStepper<N, S>>();
    if constexpr (std::is_floating_point<S>::value) {
        switch (type) {
            case EULER:
                return std::make_unique<OdeintFixedStepper<Euler<N, S>, N, S>>();
            case RK4:
                return std::make_unique<OdeintFixedStepper<RungeKutta4<N, S>, N, S>>();
            case MODIFIED_MIDPOINT:
                return std::make_unique<OdeintFixedStepper<ModifiedMidpoint<N, S>, N, S>>();
            case ODE45:
                return std::make_unique<OdeintControlledStepper<Dopri5<N, S>, N, S>>(absTol,
                                                                                     relTol);
            case RK5VARIABLE:
                return std::make_unique<OdeintControlledStepper<CashKarp54<N, S>, N, S>>(absTol,
                                                                                         relTol);
            case RK78:
                return std::make_unique<OdeintControlledStepper<Fehlberg78<N, S>, N, S>>(absTol,
                                                                                         relTol);
            case BULIRSCHSTOER:
                return std::make_unique<OdeintBulirschStoerStepper<N, S>>(absTol, relTol);
            default:
                break;
        }
        throw ct::Error("Integrator: unknown IntegrationType " + toString(type));
    } else {
        (void)absTol;
        (void)relTol;
        throw ct::Error("Integrator: " + toString(type) +
                        " uses Boost.Odeint, which needs a floating-point scalar; use EULERCT or "
                        "RK4CT for AD scalars");
    }
}

}  // namespace core
}  // namespace ct

#pragma GCC diagnostic pop
