#pragma once

// Boost.Odeint steppers run on Eigen 3.4 vectors through range_algebra (Eigen's STL iterators).
// We deliberately avoid odeint's external/eigen/eigen_algebra.hpp: it adds operators to namespace
// Eigen, which would change the meaning of users' expressions. Only the resize traits are used.
#include <boost/numeric/odeint/algebra/default_operations.hpp>
#include <boost/numeric/odeint/algebra/range_algebra.hpp>
#include <boost/numeric/odeint/external/eigen/eigen_resize.hpp>
#include <boost/numeric/odeint/stepper/bulirsch_stoer.hpp>
#include <boost/numeric/odeint/stepper/controlled_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/euler.hpp>
#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/modified_midpoint.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_cash_karp54.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_fehlberg78.hpp>

#include <type_traits>
#include <utility>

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
namespace odeint_adapter {

namespace bno = boost::numeric::odeint;

//! The (x, dxdt, t) functor odeint calls, forwarding to System::computeDynamics.
template <int STATE_DIM, typename SCALAR>
struct SystemFunctor {
    System<STATE_DIM, SCALAR>* system;
    void operator()(const StateVector<STATE_DIM, SCALAR>& x, StateVector<STATE_DIM, SCALAR>& dxdt,
                    const SCALAR t) const {
        system->computeDynamics(x, t, dxdt);
    }
};

template <int STATE_DIM, typename SCALAR>
using State = StateVector<STATE_DIM, SCALAR>;

//! Only first-same-as-last (FSAL) steppers cache f(x) and have reset(); the others need none.
template <typename T, typename = void>
struct HasReset : std::false_type {};
template <typename T>
struct HasReset<T, std::void_t<decltype(std::declval<T&>().reset())>> : std::true_type {};

template <typename T>
void resetCache(T& stepper) {
    if constexpr (HasReset<T>::value)
        stepper.reset();
}

template <int N, typename S>
using Euler = bno::euler<State<N, S>, S, State<N, S>, S, bno::range_algebra>;
template <int N, typename S>
using RungeKutta4 = bno::runge_kutta4<State<N, S>, S, State<N, S>, S, bno::range_algebra>;
template <int N, typename S>
using ModifiedMidpoint = bno::modified_midpoint<State<N, S>, S, State<N, S>, S, bno::range_algebra>;
template <int N, typename S>
using Dopri5 = bno::runge_kutta_dopri5<State<N, S>, S, State<N, S>, S, bno::range_algebra>;
template <int N, typename S>
using CashKarp54 = bno::runge_kutta_cash_karp54<State<N, S>, S, State<N, S>, S, bno::range_algebra>;
template <int N, typename S>
using Fehlberg78 = bno::runge_kutta_fehlberg78<State<N, S>, S, State<N, S>, S, bno::range_algebra>;
template <int N, typename S>
using BulirschStoer = bno::bulirsch_stoer<State<N, S>, S, State<N, S>, S, bno::range_algebra>;

/**
 * @brief A fixed-step Boost.Odeint stepper behind ct's StepperBase.
 *
 * Usage (inside Integrator): `std::make_unique<OdeintFixedStepper<RungeKutta4<N, S>, N, S>>()`
 */
template <typename OdeintStepper, int STATE_DIM, typename SCALAR>
class OdeintFixedStepper final
    : public FixedStepper<OdeintFixedStepper<OdeintStepper, STATE_DIM, SCALAR>, STATE_DIM, SCALAR> {
public:
    using StateVectorT = StateVector<STATE_DIM, SCALAR>;

    void initialize(const StateVectorT&) override {}
    void step(System<STATE_DIM, SCALAR>& system, StateVectorT& x, const SCALAR& t,
              const SCALAR& dt) {
        stepper_.do_step(SystemFunctor<STATE_DIM, SCALAR>{&system}, x, t, dt);
    }

private:
    OdeintStepper stepper_;
};

/**
 * @brief An error-controlled Runge-Kutta stepper of Boost.Odeint behind ct's StepperBase.
 *
 * The error of a step is max_i |err_i| / (absTol + relTol (|x_i| + dt |dxdt_i|)); a step is
 * accepted when it is <= 1. Usage: `OdeintControlledStepper<Dopri5<N, S>, N, S> s(1e-8, 1e-8);`
 */
template <typename ErrorStepper, int STATE_DIM, typename SCALAR>
class OdeintControlledStepper final : public StepperBase<STATE_DIM, SCALAR> {
public:
    using typename StepperBase<STATE_DIM, SCALAR>::StateVectorT;
    using Controlled = typename bno::result_of::make_controlled<ErrorStepper>::type;

    OdeintControlledStepper(const SCALAR& absTol, const SCALAR& relTol)
        : stepper_(bno::make_controlled(absTol, relTol, ErrorStepper())) {}

    std::unique_ptr<StepperBase<STATE_DIM, SCALAR>> clone() const override {
        return std::make_unique<OdeintControlledStepper>(*this);
    }
    // FSAL schemes cache f(x) between steps; a new integration must not reuse it.
    void initialize(const StateVectorT&) override { resetCache(stepper_); }
    void doStep(System<STATE_DIM, SCALAR>& system, StateVectorT& x, const SCALAR& t,
                const SCALAR& dt) override {
        // A single unchecked step of the underlying scheme; the FSAL cache is stale afterwards.
        stepper_.stepper().do_step(SystemFunctor<STATE_DIM, SCALAR>{&system}, x, t, dt);
        resetCache(stepper_);
    }
    bool tryStep(System<STATE_DIM, SCALAR>& system, StateVectorT& x, SCALAR& t,
                 SCALAR& dt) override {
        return stepper_.try_step(SystemFunctor<STATE_DIM, SCALAR>{&system}, x, t, dt) ==
               bno::success;
    }
    bool isAdaptive() const override { return true; }
    void setTolerances(const SCALAR& absTol, const SCALAR& relTol) override {
        stepper_ = bno::make_controlled(absTol, relTol, ErrorStepper());
    }

private:
    Controlled stepper_;
};

/**
 * @brief Boost.Odeint's Bulirsch-Stoer extrapolation stepper behind ct's StepperBase.
 *
 * Usage: `OdeintBulirschStoerStepper<N, S> s(1e-8, 1e-8);`
 */
template <int STATE_DIM, typename SCALAR>
class OdeintBulirschStoerStepper final : public StepperBase<STATE_DIM, SCALAR> {
public:
    using typename StepperBase<STATE_DIM, SCALAR>::StateVectorT;

    OdeintBulirschStoerStepper(const SCALAR& absTol, const SCALAR& relTol)
        : absTol_(absTol), relTol_(relTol), stepper_(absTol, relTol) {}

    std::unique_ptr<StepperBase<STATE_DIM, SCALAR>> clone() const override {
        return std::make_unique<OdeintBulirschStoerStepper>(*this);
    }
    void initialize(const StateVectorT&) override { stepper_.reset(); }
    void doStep(System<STATE_DIM, SCALAR>& system, StateVectorT& x, const SCALAR& t,
                const SCALAR& dt) override {
        // Bulirsch-Stoer has no fixed-step form: integrate adaptively across [t, t + dt].
        SCALAR tt = t;
        SCALAR h = dt;
        const SCALAR tEnd = t + dt;
        int rejected = 0;
        while (tt < tEnd) {
            if (tt + h > tEnd)
                h = tEnd - tt;
            if (stepper_.try_step(SystemFunctor<STATE_DIM, SCALAR>{&system}, x, tt, h) !=
                bno::success) {
                if (++rejected > 1000)
                    throw ct::Error("Integrator(BULIRSCHSTOER): step size control failed");
            }
        }
    }
    bool tryStep(System<STATE_DIM, SCALAR>& system, StateVectorT& x, SCALAR& t,
                 SCALAR& dt) override {
        return stepper_.try_step(SystemFunctor<STATE_DIM, SCALAR>{&system}, x, t, dt) ==
               bno::success;
    }
    bool isAdaptive() const override { return true; }
    void setTolerances(const SCALAR& absTol, const SCALAR& relTol) override {
        absTol_ = absTol;
        relTol_ = relTol;
        stepper_ = BulirschStoer<STATE_DIM, SCALAR>(absTol, relTol);
    }

private:
    SCALAR absTol_, relTol_;
    BulirschStoer<STATE_DIM, SCALAR> stepper_;
};

}  // namespace odeint_adapter
}  // namespace core
}  // namespace ct

#pragma GCC diagnostic pop
