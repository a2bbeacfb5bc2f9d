#pragma once

#include <memory>

#include "../../systems/System.h"
#include "../StepMonitor.h"

namespace ct {
namespace core {

/**
 * @brief One integration scheme: advances a state by steps of a System's dynamics.
 *
 * Fixed-step schemes derive from FixedStepper and implement a non-virtual step(); error-controlled
 * ones implement tryStep(), which either accepts a step (advancing x and t) or rejects it, and in
 * both cases proposes the next dt. Workspaces are members, sized by initialize(): steps allocate
 * nothing. Usage (inside Integrator): `stepper->initialize(x); stepper->doSteps(sys, x, t0, dt, n,
 * m);`
 */
template <int STATE_DIM, typename SCALAR>
class StepperBase {
public:
    using StateVectorT = StateVector<STATE_DIM, SCALAR>;
    using SystemT = System<STATE_DIM, SCALAR>;
    using MonitorT = StepMonitor<STATE_DIM, SCALAR>;

    virtual ~StepperBase() = default;
    virtual std::unique_ptr<StepperBase> clone() const = 0;

    //! Sizes workspaces like x and clears caches; called at the start of every integration.
    virtual void initialize(const StateVectorT& x) = 0;
    //! x <- one step of size dt from (x, t).
    virtual void doStep(SystemT& system, StateVectorT& x, const SCALAR& t, const SCALAR& dt) = 0;
    //! n steps on the grid t0 + k dt, each followed by monitor.afterStep(); stops on an event.
    virtual void doSteps(SystemT& system, StateVectorT& x, const SCALAR& t0, const SCALAR& dt,
                         std::size_t n, MonitorT& monitor) {
        for (std::size_t k = 0; k < n; ++k) {
            doStep(system, x, t0 + SCALAR(double(k)) * dt, dt);
            if (monitor.afterStep(x, t0 + SCALAR(double(k + 1)) * dt))
                return;
        }
    }
    //! Error-controlled step: on success x and t advance and true is returned; dt is updated.
    virtual bool tryStep(SystemT& system, StateVectorT& x, SCALAR& t, SCALAR& dt) {
        doStep(system, x, t, dt);
        t += dt;
        return true;
    }
    virtual bool isAdaptive() const { return false; }
    virtual void setTolerances(const SCALAR& /*absTol*/, const SCALAR& /*relTol*/) {}
};

/**
 * @brief Base of the fixed-step schemes: Derived::step() is called directly inside the step loop,
 * so a whole integrate_n_steps() costs one virtual call instead of one per step.
 *
 * Usage: `class MyStepper final : public FixedStepper<MyStepper, N, S> { void step(...); ... };`
 */
template <class Derived, int STATE_DIM, typename SCALAR>
class FixedStepper : public StepperBase<STATE_DIM, SCALAR> {
public:
    using Base = StepperBase<STATE_DIM, SCALAR>;
    using typename Base::MonitorT;
    using typename Base::StateVectorT;
    using typename Base::SystemT;

    std::unique_ptr<Base> clone() const final {
        return std::make_unique<Derived>(static_cast<const Derived&>(*this));
    }
    void doStep(SystemT& system, StateVectorT& x, const SCALAR& t, const SCALAR& dt) final {
        static_cast<Derived&>(*this).step(system, x, t, dt);
    }
    void doSteps(SystemT& system, StateVectorT& x, const SCALAR& t0, const SCALAR& dt,
                 std::size_t n, MonitorT& monitor) final {
        // Stepping a member copy rather than the caller's vector lets the compiler see that the
        // state cannot alias the stage workspaces; measured 10-20 % faster on small systems.
        xWork_ = x;
        Derived& self = static_cast<Derived&>(*this);
        try {
            for (std::size_t k = 0; k < n; ++k) {
                self.step(system, xWork_, t0 + SCALAR(double(k)) * dt, dt);
                if (monitor.afterStep(xWork_, t0 + SCALAR(double(k + 1)) * dt))
                    break;
            }
        } catch (...) {
            x = xWork_;  // the monitor left the last finite state here
            throw;
        }
        x = xWork_;
    }

private:
    StateVectorT xWork_;
};

}  // namespace core
}  // namespace ct
