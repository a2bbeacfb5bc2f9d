#pragma once

#include <cmath>
#include <sstream>

#include "../common/Checks.h"
#include "steppers/StepperFactory.h"

namespace ct {
namespace core {

template <int N, typename S>
Integrator<N, S>::Integrator(SystemPtr system, IntegrationType type,
                             const EventHandlerPtrVector& eventHandlers)
    : system_(std::move(system)), type_(type), eventHandlers_(eventHandlers) {
    if (!system_)
        throw ct::Error("Integrator: the system is null");
    for (const auto& h : eventHandlers_)
        if (!h)
            throw ct::Error("Integrator: an event handler is null");
    stepper_ = makeStepper<N, S>(type_, *system_, absTol_, relTol_);
}

template <int N, typename S>
Integrator<N, S>::Integrator(const Integrator& other)
    : system_(other.system_),
      type_(other.type_),
      stepper_(other.stepper_->clone()),
      eventHandlers_(other.eventHandlers_),
      absTol_(other.absTol_),
      relTol_(other.relTol_),
      maxNumSteps_(other.maxNumSteps_) {}

template <int N, typename S>
Integrator<N, S>& Integrator<N, S>::operator=(const Integrator& other) {
    if (this != &other) {
        Integrator copy(other);
        std::swap(system_, copy.system_);
        std::swap(stepper_, copy.stepper_);
        type_ = copy.type_;
        eventHandlers_ = copy.eventHandlers_;
        absTol_ = copy.absTol_;
        relTol_ = copy.relTol_;
        maxNumSteps_ = copy.maxNumSteps_;
    }
    return *this;
}

template <int N, typename S>
Integrator<N, S>::~Integrator() = default;

template <int N, typename S>
void Integrator<N, S>::changeIntegrationType(IntegrationType type) {
    stepper_ = makeStepper<N, S>(type, *system_, absTol_, relTol_);
    type_ = type;
}

template <int N, typename S>
void Integrator<N, S>::setSystem(SystemPtr system) {
    if (!system)
        throw ct::Error("Integrator::setSystem: the system is null");
    auto stepper = makeStepper<N, S>(type_, *system, absTol_, relTol_);
    system_ = std::move(system);
    stepper_ = std::move(stepper);
}

template <int N, typename S>
void Integrator<N, S>::setTolerances(const S& absTol, const S& relTol) {
    checkPositiveFinite(absTol, "Integrator::setTolerances", "absolute tolerance");
    checkPositiveFinite(relTol, "Integrator::setTolerances", "relative tolerance");
    absTol_ = absTol;
    relTol_ = relTol;
    stepper_->setTolerances(absTol, relTol);
}

template <int N, typename S>
void Integrator<N, S>::setMaxNumSteps(std::size_t maxNumSteps) {
    if (maxNumSteps == 0)
        throw ct::Error("Integrator::setMaxNumSteps: must be > 0");
    maxNumSteps_ = maxNumSteps;
}

template <int N, typename S>
void Integrator<N, S>::addEventHandler(const EventHandlerPtr& handler) {
    if (!handler)
        throw ct::Error("Integrator::addEventHandler: the handler is null");
    eventHandlers_.push_back(handler);
}

template <int N, typename S>
void Integrator<N, S>::begin(const StateVectorT& x, const S& t0, const char* where, StateArrayT* xs,
                             TimeArrayT* ts) {
    checkSize(x, system_->stateDim(), where, "state");
    checkFinite(x, where, "initial state");
    if (!ScalarTraits<S>::isFinite(t0))
        throw ct::Error(std::string(where) + ": t0 is not finite");
    stepper_->initialize(x);
    monitor_.begin(x, type_, where, maxNumSteps_, &eventHandlers_, xs, ts);
}

// Advances (x, t) to tEnd: adaptive schemes by accepted trial steps, fixed schemes by steps of dt
// with the last one shortened. dt carries the step proposal across calls. Returns true on event.
template <int N, typename S>
bool Integrator<N, S>::advance(StateVectorT& x, S& t, const S& tEnd, S& dt, const char* where) {
    using std::abs;
    using std::max;
    const S snap = S(1e-13) * max(S(1), abs(tEnd));
    const bool adaptive = stepper_->isAdaptive();
    while (tEnd - t > snap) {
        S h = dt;
        const bool lastStep = !(t + h < tEnd - snap);
        if (lastStep)
            h = tEnd - t;
        if (adaptive) {
            int rejected = 0;
            S tTry = t;
            while (!stepper_->tryStep(*system_, x, tTry, h)) {
                if (++rejected > 500 || !(h > S(1e-14) * max(S(1), abs(t)))) {
                    std::ostringstream os;
                    os << where << " (" << toString(type_)
                       << "): step size underflow at t = " << ScalarTraits<S>::toDouble(t)
                       << " (the system may be stiff or non-smooth there)";
                    throw ct::Error(os.str());
                }
            }
            // h is now the proposal for the next step; a last step shortened to land on tEnd
            // must not shrink the proposal for the next interval.
            if (!lastStep || h > dt)
                dt = h;
            t = (tEnd - tTry > snap) ? tTry : tEnd;
        } else {
            stepper_->doStep(*system_, x, t, h);
            t = lastStep ? tEnd : t + h;
        }
        if (monitor_.afterStep(x, t))
            return true;
    }
    t = tEnd;
    return false;
}

template <int N, typename S>
void Integrator<N, S>::nSteps(StateVectorT& x, const S& t0, std::size_t n, const S& dt,
                              StateArrayT* xs, TimeArrayT* ts, const char* where) {
    checkPositiveFinite(dt, where, "dt");
    if (xs) {
        xs->clear();
        ts->clear();
        xs->reserve(n + 1);
        ts->reserve(n + 1);
        xs->push_back(x);
        ts->push_back(t0);
    }
    if (!stepper_->isAdaptive()) {
        // The monitor records each grid step; the stepper runs its loop without virtual calls.
        begin(x, t0, where, xs, ts);
        stepper_->doSteps(*system_, x, t0, dt, n, monitor_);
        return;
    }
    // Adaptive schemes take substeps of their own and report only the grid points.
    begin(x, t0, where, nullptr, nullptr);
    S dtAdaptive = dt;
    for (std::size_t k = 0; k < n; ++k) {
        // Grid times from t0 + k dt, not by accumulation, so long runs do not drift.
        S t = t0 + S(double(k)) * dt;
        const S tNext = t0 + S(double(k + 1)) * dt;
        const bool stop = advance(x, t, tNext, dtAdaptive, where);
        if (xs) {
            xs->push_back(x);
            ts->push_back(t);
        }
        if (stop)
            return;
    }
}

template <int N, typename S>
std::size_t Integrator<N, S>::numConstSteps(const S& t0, const S& tf, const S& dt,
                                            const char* where) const {
    checkPositiveFinite(dt, where, "dt");
    if (!ScalarTraits<S>::isFinite(tf) || tf < t0) {
        std::ostringstream os;
        os << where << ": final time " << ScalarTraits<S>::toDouble(tf)
           << " must be finite and >= start time " << ScalarTraits<S>::toDouble(t0);
        throw ct::Error(os.str());
    }
    const double ratio = ScalarTraits<S>::toDouble((tf - t0) / dt);
    return static_cast<std::size_t>(std::floor(ratio + 1e-8));
}

template <int N, typename S>
void Integrator<N, S>::integrate_n_steps(StateVectorT& x, const S& t0, std::size_t numSteps,
                                         const S& dt) {
    nSteps(x, t0, numSteps, dt, nullptr, nullptr, "Integrator::integrate_n_steps");
}

template <int N, typename S>
void Integrator<N, S>::integrate_n_steps(StateVectorT& x, const S& t0, std::size_t numSteps,
                                         const S& dt, StateArrayT& xs, TimeArrayT& ts) {
    nSteps(x, t0, numSteps, dt, &xs, &ts, "Integrator::integrate_n_steps");
}

template <int N, typename S>
void Integrator<N, S>::integrate_const(StateVectorT& x, const S& t0, const S& tf, const S& dt) {
    const char* where = "Integrator::integrate_const";
    nSteps(x, t0, numConstSteps(t0, tf, dt, where), dt, nullptr, nullptr, where);
}

template <int N, typename S>
void Integrator<N, S>::integrate_const(StateVectorT& x, const S& t0, const S& tf, const S& dt,
                                       StateArrayT& xs, TimeArrayT& ts) {
    const char* where = "Integrator::integrate_const";
    nSteps(x, t0, numConstSteps(t0, tf, dt, where), dt, &xs, &ts, where);
}

template <int N, typename S>
void Integrator<N, S>::integrate_adaptive(StateVectorT& x, const S& t0, const S& tf, S dtInitial) {
    const char* where = "Integrator::integrate_adaptive";
    numConstSteps(t0, tf, dtInitial, where);  // validates dt and the interval
    begin(x, t0, where, nullptr, nullptr);
    S t = t0;
    advance(x, t, tf, dtInitial, where);
}

template <int N, typename S>
void Integrator<N, S>::integrate_adaptive(StateVectorT& x, const S& t0, const S& tf,
                                          StateArrayT& xs, TimeArrayT& ts, const S dtInitial) {
    const char* where = "Integrator::integrate_adaptive";
    numConstSteps(t0, tf, dtInitial, where);
    xs.clear();
    ts.clear();
    xs.push_back(x);
    ts.push_back(t0);
    begin(x, t0, where, &xs, &ts);
    S t = t0;
    S dt = dtInitial;
    advance(x, t, tf, dt, where);
}

template <int N, typename S>
void Integrator<N, S>::integrate_times(StateVectorT& x, const TimeArrayT& times, StateArrayT& xs,
                                       const S& dtInitial) {
    const char* where = "Integrator::integrate_times";
    checkPositiveFinite(dtInitial, where, "dtInitial");
    if (times.empty())
        throw ct::Error(std::string(where) + ": the time array is empty");
    times.verifyIncreasing(where);
    begin(x, times.front(), where, nullptr, nullptr);
    xs.clear();
    xs.reserve(times.size());
    xs.push_back(x);
    S dt = dtInitial;
    for (std::size_t k = 1; k < times.size(); ++k) {
        S t = times[k - 1];
        if (advance(x, t, times[k], dt, where))
            return;
        xs.push_back(x);
    }
}

}  // namespace core
}  // namespace ct
