#pragma once

#include <sstream>

namespace ct {
namespace core {

template <int N, int M, typename S>
std::shared_ptr<typename SystemDiscretizer<N, M, S>::ContinuousSystemT>
SystemDiscretizer<N, M, S>::cloneWithHold(const std::shared_ptr<ContinuousSystemT>& system,
                                          std::shared_ptr<ConstantController<N, M, S>>& hold) {
    std::shared_ptr<ContinuousSystemT> copy(nonNull(system).clone());
    hold =
        std::make_shared<ConstantController<N, M, S>>(ControlVectorT::Zero(system->controlDim()));
    copy->setController(hold);
    return copy;
}

template <int N, int M, typename S>
const typename SystemDiscretizer<N, M, S>::ContinuousSystemT& SystemDiscretizer<N, M, S>::nonNull(
    const std::shared_ptr<ContinuousSystemT>& system) {
    if (!system)
        throw ct::Error("SystemDiscretizer: the continuous system is null");
    return *system;
}

template <int N, int M, typename S>
SystemDiscretizer<N, M, S>::SystemDiscretizer(const std::shared_ptr<ContinuousSystemT>& system,
                                              const S& dt, IntegrationType type, int K_sim,
                                              const S& startTime)
    : Base(nonNull(system).stateDim(), nonNull(system).controlDim(), GENERAL),
      system_(cloneWithHold(system, hold_)),
      dt_(dt),
      K_sim_(K_sim),
      startTime_(startTime),
      integrator_(system_, type) {
    checkPositiveFinite(dt, "SystemDiscretizer", "dt");
    if (K_sim < 1) {
        std::ostringstream os;
        os << "SystemDiscretizer: K_sim (substeps per step) must be >= 1, got " << K_sim;
        throw ct::Error(os.str());
    }
}

template <int N, int M, typename S>
SystemDiscretizer<N, M, S>::SystemDiscretizer(const SystemDiscretizer& other)
    : Base(other),
      system_(cloneWithHold(other.system_, hold_)),
      dt_(other.dt_),
      K_sim_(other.K_sim_),
      startTime_(other.startTime_),
      integrator_(system_, other.integrator_.getIntegrationType()) {}

template <int N, int M, typename S>
void SystemDiscretizer<N, M, S>::propagateControlledDynamics(const StateVectorT& x, const int n,
                                                             const ControlVectorT& u,
                                                             StateVectorT& xNext) {
    const char* where = "SystemDiscretizer::propagateControlledDynamics";
    checkSize(u, this->controlDim(), where, "control u");
    hold_->setControl(u);
    xNext = x;
    const S t = startTime_ + S(double(n)) * dt_;
    integrator_.integrate_n_steps(xNext, t, static_cast<std::size_t>(K_sim_),
                                  dt_ / S(double(K_sim_)));
}

}  // namespace core
}  // namespace ct
