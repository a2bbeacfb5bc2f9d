#pragma once

#include <atomic>
#include <chrono>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

#include "../control/Controller.h"
#include "../integration/Integrator.h"
#include "../systems/ControlledSystem.h"
#include "../types/ArrayTypes.h"
#include "../types/TimeArray.h"

namespace ct {
namespace core {

/**
 * @brief Runs a controlled system and a control loop concurrently in (scaled) real time.
 *
 * A simulation thread integrates the system in steps of sim_dt; a control thread wakes every
 * control_dt, reads the latest state and calls prepareControllerIteration() and
 * finishControllerIteration(), where a subclass computes a new controller and hands it over with
 * setController(). The hand-over is thread-safe: the new controller takes effect at the next
 * simulation step, and only the simulation thread touches the system. realTimeFactor > 1 runs
 * faster than the wall clock. A subclass that overrides the hooks must call stop() in its own
 * destructor, so that no thread calls into a half-destroyed object. Usage:
 * `ControlSimulator<2, 1> sim(0.001, 0.01, x0, system); sim.simulate(1.0); sim.finish();`
 */
template <int STATE_DIM, int CONTROL_DIM>
class ControlSimulator {
public:
    using StateVectorT = StateVector<STATE_DIM, double>;
    using SystemT = ControlledSystem<STATE_DIM, CONTROL_DIM, double>;
    using ControllerT = Controller<STATE_DIM, CONTROL_DIM, double>;

    ControlSimulator(double sim_dt, double control_dt, const StateVectorT& x0,
                     std::shared_ptr<SystemT> controlledSystem, IntegrationType type = RK4,
                     double realTimeFactor = 1.0);
    //! Stops and joins the threads (errors of a run are reported only by finish()).
    virtual ~ControlSimulator();

    ControlSimulator(const ControlSimulator&) = delete;
    ControlSimulator& operator=(const ControlSimulator&) = delete;

    //! Starts both threads for `duration` seconds of simulated time and returns at once.
    void simulate(double duration);
    //! Waits for the run to end; rethrows an exception raised in either thread.
    void finish();
    //! Asks both threads to stop early, then waits like finish().
    void stop();
    bool isRunning() const { return running_.load(); }

    //! Thread-safe: the controller takes effect at the next simulation step. The simulator keeps
    //! shared ownership; do not modify the controller afterwards.
    void setController(const std::shared_ptr<ControllerT>& controller);

    //! The latest simulated state and time (thread-safe).
    StateVectorT getState() const;
    double getTime() const;
    //! The recorded states and times, one per simulation step (read after finish()).
    const StateVectorArray<STATE_DIM>& getStateTrajectory() const { return states_; }
    const TimeArray& getTimeTrajectory() const { return times_; }
    //! How many controllers were handed over and applied by the simulation thread.
    std::size_t numControllerUpdates() const { return controllerUpdates_.load(); }
    std::size_t numControlIterations() const { return controlIterations_.load(); }

protected:
    //! Called by the control thread every control_dt with the latest state, before finish...().
    virtual void prepareControllerIteration(const StateVectorT& /*x*/, double /*simTime*/) {}
    //! Called by the control thread after prepare...(); typically computes and sets a controller.
    virtual void finishControllerIteration(const StateVectorT& /*x*/, double /*simTime*/) {}
    //! Called by the simulation thread after every step (keep it short).
    virtual void finishSystemIteration(const StateVectorT& /*x*/, double /*simTime*/) {}

private:
    void simulationLoop(double duration);
    void controlLoop(double duration);
    void recordError();
    void join();
    std::chrono::steady_clock::time_point wallTimeOf(double simTime) const;

    double simDt_, controlDt_, realTimeFactor_;
    StateVectorT x_;
    double t_ = 0.0;
    std::shared_ptr<SystemT> system_;
    Integrator<STATE_DIM, double> integrator_;

    mutable std::mutex stateMutex_;
    std::mutex controllerMutex_;
    std::shared_ptr<ControllerT> pendingController_;
    bool hasPendingController_ = false;
    std::mutex errorMutex_;
    std::exception_ptr error_;

    std::atomic<bool> running_{false};
    std::atomic<bool> stopRequested_{false};
    std::atomic<std::size_t> controllerUpdates_{0};
    std::atomic<std::size_t> controlIterations_{0};
    std::chrono::steady_clock::time_point wallStart_;
    std::thread simThread_, controlThread_;
    StateVectorArray<STATE_DIM> states_;
    TimeArray times_;
};

}  // namespace core
}  // namespace ct

#include "ControlSimulator-impl.h"
