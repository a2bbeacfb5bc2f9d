#pragma once

#include <memory>
#include <sstream>
#include <vector>

#include "../common/Checks.h"
#include "../types/ArrayTypes.h"
#include "../types/TimeArray.h"
#include "EventHandler.h"
#include "IntegrationType.h"

namespace ct {
namespace core {

/**
 * @brief The per-step checks of one integration: the state stays finite, the step budget holds,
 * the trajectory is recorded where asked, and the event handlers may stop it.
 *
 * Integrator owns one; steppers call afterStep() inline in their step loops, so a fixed-step
 * integration runs without a virtual call per step. Usage (inside a stepper):
 * `if (monitor.afterStep(x, t)) return;`
 */
template <int STATE_DIM, typename SCALAR>
class StepMonitor {
public:
    using StateVectorT = StateVector<STATE_DIM, SCALAR>;
    using StateArrayT = StateVectorArray<STATE_DIM, SCALAR>;
    using TimeArrayT = tpl::TimeArray<SCALAR>;
    using EventHandlerPtrVector = std::vector<std::shared_ptr<EventHandler<STATE_DIM, SCALAR>>>;

    //! Starts an integration from x; xs and ts (both or neither) record every accepted step.
    void begin(const StateVectorT& x, IntegrationType type, const char* where,
               std::size_t maxNumSteps, EventHandlerPtrVector* handlers, StateArrayT* xs,
               TimeArrayT* ts) {
        lastFinite_ = x;
        type_ = type;
        where_ = where;
        maxNumSteps_ = maxNumSteps;
        handlers_ = handlers;
        xs_ = xs;
        ts_ = ts;
        stepCount_ = 0;
        stopped_ = false;
        if (handlers_)
            for (auto& h : *handlers_)
                h->reset();
    }

    //! After a step that reached (x, t): true if an event handler asks to stop.
    inline bool afterStep(StateVectorT& x, const SCALAR& t) {
        ++stepCount_;
        if (!allFinite(x))
            throwNonFinite(x, t);
        lastFinite_ = x;
        if (stepCount_ > maxNumSteps_)
            throwTooManySteps(t);
        if (xs_) {
            xs_->push_back(x);
            ts_->push_back(t);
        }
        if (handlers_ && !handlers_->empty())
            checkEvents(x, t);
        return stopped_;
    }

    bool stopped() const { return stopped_; }
    std::size_t stepCount() const { return stepCount_; }
    IntegrationType type() const { return type_; }
    const char* where() const { return where_; }

private:
    void checkEvents(const StateVectorT& x, const SCALAR& t) {
        for (auto& h : *handlers_) {
            if (h->checkEvent(x, t)) {
                h->handleEvent(x, t);
                stopped_ = true;
            }
        }
    }

    [[noreturn]] __attribute__((noinline, cold)) void throwNonFinite(StateVectorT& x,
                                                                     const SCALAR& t) {
        std::ostringstream os;
        os << where_ << " (" << toString(type_) << "): the state became non-finite at step "
           << stepCount_ << " (t = " << ScalarTraits<SCALAR>::toDouble(t)
           << "); the state is left at the last finite value";
        x = lastFinite_;
        throw ct::Error(os.str());
    }

    [[noreturn]] __attribute__((noinline, cold)) void throwTooManySteps(const SCALAR& t) const {
        std::ostringstream os;
        os << where_ << " (" << toString(type_) << "): more than " << maxNumSteps_
           << " steps at t = " << ScalarTraits<SCALAR>::toDouble(t)
           << " (raise it with setMaxNumSteps, or loosen the tolerances)";
        throw ct::Error(os.str());
    }

    StateVectorT lastFinite_;
    IntegrationType type_ = EULERCT;
    const char* where_ = "Integrator";
    std::size_t maxNumSteps_ = 0;
    EventHandlerPtrVector* handlers_ = nullptr;
    StateArrayT* xs_ = nullptr;
    TimeArrayT* ts_ = nullptr;
    std::size_t stepCount_ = 0;
    bool stopped_ = false;
};

}  // namespace core
}  // namespace ct
