#pragma once

#include <memory>
#include <vector>

#include "../systems/System.h"
#include "../types/ArrayTypes.h"
#include "../types/TimeArray.h"
#include "EventHandler.h"
#include "IntegrationType.h"
#include "StepMonitor.h"
#include "steppers/StepperBase.h"

namespace ct {
namespace core {

/**
 * @brief Integrates x' = f(x, t) of a System with a chosen scheme, fixed-step or adaptive.
 *
 * Every integrate_* call overwrites x with the final state and, where asked, records the states
 * and times it passed. After each step it checks that x is finite (otherwise it throws a ct::Error
 * naming the step and time, with x left at the last finite state) and asks the event handlers
 * whether to stop. Steps allocate nothing; workspaces are sized on the first call.
 * Usage: `Integrator<2> integ(system, RK4); integ.integrate_const(x, 0.0, 1.0, 0.001);`
 */
template <int STATE_DIM, typename SCALAR = double>
class Integrator {
public:
    using StateVectorT = StateVector<STATE_DIM, SCALAR>;
    using StateArrayT = StateVectorArray<STATE_DIM, SCALAR>;
    using TimeArrayT = tpl::TimeArray<SCALAR>;
    using SystemPtr = std::shared_ptr<System<STATE_DIM, SCALAR>>;
    using EventHandlerPtr = std::shared_ptr<EventHandler<STATE_DIM, SCALAR>>;
    using EventHandlerPtrVector = std::vector<EventHandlerPtr>;

    Integrator(SystemPtr system, IntegrationType type = EULERCT,
               const EventHandlerPtrVector& eventHandlers = {});
    //! Shares the system and the event handlers; the stepper and its workspace are copied.
    Integrator(const Integrator& other);
    Integrator& operator=(const Integrator& other);
    ~Integrator();

    void changeIntegrationType(IntegrationType type);
    IntegrationType getIntegrationType() const { return type_; }
    void setSystem(SystemPtr system);
    const SystemPtr& getSystem() const { return system_; }

    //! Error tolerances of the adaptive schemes (defaults 1e-8 absolute, 1e-8 relative).
    void setTolerances(const SCALAR& absTol, const SCALAR& relTol);
    //! Upper bound on the steps of one integrate_* call; more throws (default 1e6).
    void setMaxNumSteps(std::size_t maxNumSteps);
    void addEventHandler(const EventHandlerPtr& handler);
    void clearEventHandlers() { eventHandlers_.clear(); }
    //! True if an event handler stopped the last integration early.
    bool stoppedByEvent() const { return monitor_.stopped(); }

    //! numSteps steps of dt from t0 (adaptive schemes subdivide each step to their tolerance).
    void integrate_n_steps(StateVectorT& state, const SCALAR& startTime, std::size_t numSteps,
                           const SCALAR& dt);
    //! As above, recording the numSteps + 1 states and times, the initial one included.
    void integrate_n_steps(StateVectorT& state, const SCALAR& startTime, std::size_t numSteps,
                           const SCALAR& dt, StateArrayT& stateTrajectory,
                           TimeArrayT& timeTrajectory);

    //! Steps of dt from t0 to the last grid point t0 + k dt that is not after tf.
    void integrate_const(StateVectorT& state, const SCALAR& startTime, const SCALAR& finalTime,
                         const SCALAR& dt);
    void integrate_const(StateVectorT& state, const SCALAR& startTime, const SCALAR& finalTime,
                         const SCALAR& dt, StateArrayT& stateTrajectory,
                         TimeArrayT& timeTrajectory);

    //! From t0 exactly to tf: adaptive schemes choose their steps, fixed ones use dtInitial and
    //! shorten the last step. Records every accepted step.
    void integrate_adaptive(StateVectorT& state, const SCALAR& startTime, const SCALAR& finalTime,
                            SCALAR dtInitial = SCALAR(0.01));
    void integrate_adaptive(StateVectorT& state, const SCALAR& startTime, const SCALAR& finalTime,
                            StateArrayT& stateTrajectory, TimeArrayT& timeTrajectory,
                            const SCALAR dtInitial = SCALAR(0.01));

    //! The states at the given increasing times; state starts at times.front().
    void integrate_times(StateVectorT& state, const TimeArrayT& timeTrajectory,
                         StateArrayT& stateTrajectory, const SCALAR& dtInitial = SCALAR(0.01));

private:
    void begin(const StateVectorT& x, const SCALAR& t0, const char* where, StateArrayT* xs,
               TimeArrayT* ts);
    bool advance(StateVectorT& x, SCALAR& t, const SCALAR& tEnd, SCALAR& dt, const char* where);
    void nSteps(StateVectorT& x, const SCALAR& t0, std::size_t n, const SCALAR& dt, StateArrayT* xs,
                TimeArrayT* ts, const char* where);
    std::size_t numConstSteps(const SCALAR& t0, const SCALAR& tf, const SCALAR& dt,
                              const char* where) const;

    SystemPtr system_;
    IntegrationType type_;
    std::unique_ptr<StepperBase<STATE_DIM, SCALAR>> stepper_;
    EventHandlerPtrVector eventHandlers_;
    SCALAR absTol_ = SCALAR(1e-8);
    SCALAR relTol_ = SCALAR(1e-8);
    std::size_t maxNumSteps_ = 1000000;
    StepMonitor<STATE_DIM, SCALAR> monitor_;
};

}  // namespace core
}  // namespace ct

#include "Integrator-impl.h"

// Compiled once in libct_core (src/Instantiations.cpp).
namespace ct {
namespace core {
extern template class Integrator<Eigen::Dynamic, double>;
}
}  // namespace ct
