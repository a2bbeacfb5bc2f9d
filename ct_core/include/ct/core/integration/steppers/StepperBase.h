#pragma once

#include <memory>

#include "../../systems/System.h"

namespace ct {
namespace core {

/**
 * @brief One integration scheme: advances a state by one step of a System's dynamics.
 *
 * Fixed-step schemes implement doStep(); error-controlled ones also tryStep(), which either
 * accepts the step (advancing x and t) or rejects it, and in both cases proposes the next dt.
 * Workspaces are members, sized by initialize(): steps allocate nothing.
 * Usage (inside Integrator): `stepper->initialize(x); stepper->doStep(sys, x, t, dt);`
 */
template <int STATE_DIM, typename SCALAR>
class StepperBase {
  public:
    using StateVectorT = StateVector<STATE_DIM, SCALAR>;

    virtual ~StepperBase() = default;
    virtual std::unique_ptr<StepperBase> clone() const = 0;

    //! Sizes workspaces like x and clears caches; called at the start of every integration.
    virtual void initialize(const StateVectorT& x) = 0;
    //! x <- one step of size dt from (x, t).
    virtual void doStep(System<STATE_DIM, SCALAR>& system, StateVectorT& x, const SCALAR& t,
                        const SCALAR& dt) = 0;
    //! Error-controlled step: on success x and t advance and true is returned; dt is updated.
    virtual bool tryStep(System<STATE_DIM, SCALAR>& system, StateVectorT& x, SCALAR& t,
                         SCALAR& dt) {
        doStep(system, x, t, dt);
        t += dt;
        return true;
    }
    virtual bool isAdaptive() const { return false; }
    virtual void setTolerances(const SCALAR& /*absTol*/, const SCALAR& /*relTol*/) {}
};

}  // namespace core
}  // namespace ct
