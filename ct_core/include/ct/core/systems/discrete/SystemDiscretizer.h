#pragma once

#include <memory>

#include "../../control/ConstantController.h"
#include "../../integration/Integrator.h"
#include "../ControlledSystem.h"
#include "DiscreteControlledSystem.h"

namespace ct {
namespace core {

/**
 * @brief Turns a continuous-time ControlledSystem into a discrete one by integration:
 * x_{n+1} = x_n + int_{t_n}^{t_n + dt} f(x, u_n, t) dt with u_n held (zero-order hold).
 *
 * Each step takes K_sim substeps of dt / K_sim with the chosen integrator; t_n = t_0 + n dt.
 * It works on its own clone of the system, whose controller it replaces by the held input.
 * Usage: `SystemDiscretizer<2, 1> d(system, 0.01, RK4, 4); d.propagateControlledDynamics(x, n, u,
 * xn);`
 */
template <int STATE_DIM, int CONTROL_DIM, typename SCALAR = double>
class SystemDiscretizer : public DiscreteControlledSystem<STATE_DIM, CONTROL_DIM, SCALAR> {
public:
    using Base = DiscreteControlledSystem<STATE_DIM, CONTROL_DIM, SCALAR>;
    using typename Base::ControlVectorT;
    using typename Base::StateVectorT;
    using ContinuousSystemT = ControlledSystem<STATE_DIM, CONTROL_DIM, SCALAR>;

    SystemDiscretizer(const std::shared_ptr<ContinuousSystemT>& system, const SCALAR& dt,
                      IntegrationType type = RK4, int K_sim = 1,
                      const SCALAR& startTime = SCALAR(0));
    //! Deep copy: a clone of the continuous system and a fresh integrator.
    SystemDiscretizer(const SystemDiscretizer& other);
    SystemDiscretizer* clone() const override { return new SystemDiscretizer(*this); }

    void propagateControlledDynamics(const StateVectorT& state, const int n,
                                     const ControlVectorT& control,
                                     StateVectorT& stateNext) override;

    const SCALAR& getDt() const { return dt_; }
    int getKSim() const { return K_sim_; }
    IntegrationType getIntegrationType() const { return integrator_.getIntegrationType(); }
    const std::shared_ptr<ContinuousSystemT>& getContinuousSystem() const { return system_; }

private:
    static const ContinuousSystemT& nonNull(const std::shared_ptr<ContinuousSystemT>& system);
    static std::shared_ptr<ContinuousSystemT> cloneWithHold(
        const std::shared_ptr<ContinuousSystemT>& system,
        std::shared_ptr<ConstantController<STATE_DIM, CONTROL_DIM, SCALAR>>& hold);

    std::shared_ptr<ConstantController<STATE_DIM, CONTROL_DIM, SCALAR>> hold_;
    std::shared_ptr<ContinuousSystemT> system_;
    SCALAR dt_;
    int K_sim_;
    SCALAR startTime_;
    Integrator<STATE_DIM, SCALAR> integrator_;
};

}  // namespace core
}  // namespace ct

#include "SystemDiscretizer-impl.h"

// Compiled once in libct_core (src/Instantiations.cpp).
namespace ct {
namespace core {
extern template class SystemDiscretizer<Eigen::Dynamic, Eigen::Dynamic, double>;
}
}  // namespace ct
