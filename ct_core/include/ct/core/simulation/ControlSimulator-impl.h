#pragma once

#include <cmath>

#include "../common/Checks.h"

namespace ct {
namespace core {

template <int N, int M>
ControlSimulator<N, M>::ControlSimulator(double sim_dt, double control_dt, const StateVectorT& x0,
                                         std::shared_ptr<SystemT> controlledSystem,
                                         IntegrationType type, double realTimeFactor)
    : simDt_(sim_dt),
      controlDt_(control_dt),
      realTimeFactor_(realTimeFactor),
      x_(x0),
      system_(std::move(controlledSystem)),
      integrator_(system_ ? system_ : throw ct::Error("ControlSimulator: the system is null"),
                  type) {
    const char* where = "ControlSimulator";
    checkPositiveFinite(sim_dt, where, "sim_dt");
    checkPositiveFinite(control_dt, where, "control_dt");
    checkPositiveFinite(realTimeFactor, where, "realTimeFactor");
    checkSize(x0, system_->stateDim(), where, "initial state x0");
    checkFinite(x0, where, "initial state x0");
}

template <int N, int M>
ControlSimulator<N, M>::~ControlSimulator() {
    stopRequested_.store(true);
    join();
}

template <int N, int M>
void ControlSimulator<N, M>::simulate(double duration) {
    checkPositiveFinite(duration, "ControlSimulator::simulate", "duration");
    if (running_.load() || simThread_.joinable())
        throw ct::Error("ControlSimulator::simulate: a run is in progress; call finish() first");
    stopRequested_.store(false);
    error_ = nullptr;
    states_.clear();
    times_.clear();
    states_.push_back(x_);
    times_.push_back(t_);
    running_.store(true);
    wallStart_ = std::chrono::steady_clock::now();
    const double start = t_;
    simThread_ = std::thread([this, duration, start] { simulationLoop(start + duration); });
    controlThread_ = std::thread([this, duration, start] { controlLoop(start + duration); });
}

template <int N, int M>
std::chrono::steady_clock::time_point ControlSimulator<N, M>::wallTimeOf(double elapsedSim) const {
    const auto wall = std::chrono::duration<double>(elapsedSim / realTimeFactor_);
    return wallStart_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(wall);
}

template <int N, int M>
void ControlSimulator<N, M>::recordError() {
    std::lock_guard<std::mutex> lock(errorMutex_);
    if (!error_)
        error_ = std::current_exception();
    stopRequested_.store(true);
}

template <int N, int M>
void ControlSimulator<N, M>::simulationLoop(double tEnd) {
    try {
        StateVectorT x;
        double t;
        {
            std::lock_guard<std::mutex> lock(stateMutex_);
            x = x_;
            t = t_;
        }
        const double t0 = t;
        const auto steps = static_cast<std::size_t>(std::floor((tEnd - t0) / simDt_ + 1e-8));
        for (std::size_t k = 0; k < steps && !stopRequested_.load(); ++k) {
            {
                std::lock_guard<std::mutex> lock(controllerMutex_);
                if (hasPendingController_) {
                    system_->setController(pendingController_);
                    pendingController_.reset();
                    hasPendingController_ = false;
                    ++controllerUpdates_;
                }
            }
            integrator_.integrate_n_steps(x, t, 1, simDt_);
            t = t0 + double(k + 1) * simDt_;
            {
                std::lock_guard<std::mutex> lock(stateMutex_);
                x_ = x;
                t_ = t;
            }
            states_.push_back(x);
            times_.push_back(t);
            finishSystemIteration(x, t);
            std::this_thread::sleep_until(wallTimeOf(t - t0));
        }
    } catch (...) {
        recordError();
    }
    running_.store(false);
}

template <int N, int M>
void ControlSimulator<N, M>::controlLoop(double tEnd) {
    try {
        for (std::size_t k = 0; !stopRequested_.load() && running_.load(); ++k) {
            const StateVectorT x = getState();
            const double t = getTime();
            if (t >= tEnd)
                break;
            prepareControllerIteration(x, t);
            finishControllerIteration(x, t);
            ++controlIterations_;
            std::this_thread::sleep_until(wallTimeOf(double(k + 1) * controlDt_));
        }
    } catch (...) {
        recordError();
    }
}

template <int N, int M>
void ControlSimulator<N, M>::join() {
    if (simThread_.joinable())
        simThread_.join();
    if (controlThread_.joinable())
        controlThread_.join();
    running_.store(false);
}

template <int N, int M>
void ControlSimulator<N, M>::finish() {
    join();
    std::exception_ptr error;
    {
        std::lock_guard<std::mutex> lock(errorMutex_);
        error = error_;
        error_ = nullptr;
    }
    if (error)
        std::rethrow_exception(error);
}

template <int N, int M>
void ControlSimulator<N, M>::stop() {
    stopRequested_.store(true);
    finish();
}

template <int N, int M>
void ControlSimulator<N, M>::setController(const std::shared_ptr<ControllerT>& controller) {
    if (!controller)
        throw ct::Error("ControlSimulator::setController: the controller is null");
    std::lock_guard<std::mutex> lock(controllerMutex_);
    pendingController_ = controller;
    hasPendingController_ = true;
}

template <int N, int M>
typename ControlSimulator<N, M>::StateVectorT ControlSimulator<N, M>::getState() const {
    std::lock_guard<std::mutex> lock(stateMutex_);
    return x_;
}

template <int N, int M>
double ControlSimulator<N, M>::getTime() const {
    std::lock_guard<std::mutex> lock(stateMutex_);
    return t_;
}

}  // namespace core
}  // namespace ct
