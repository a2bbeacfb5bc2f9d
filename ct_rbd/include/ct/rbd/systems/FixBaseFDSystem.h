#pragma once

#include <ct/core/systems/ControlledSystem.h>

#include "../algorithm/Aba.h"
#include "FDSystemOptions.h"

namespace ct {
namespace rbd {

/**
 * @brief The forward dynamics of a fixed-base robot as a ControlledSystem.
 *
 * x = (q, v) (then (tau_a, tau_a') per joint with actuator dynamics), u = (tau, end-effector
 * forces); x' = (v, ABA(q, v, tau)). Sizes come from the model (Eigen::Dynamic) or are fixed by
 * the template arguments, which must then match. Usage:
 * `auto sys = std::make_shared<FixBaseFDSystem<>>(RigidBodyModel<>::fromUrdfFile(f,
 * BaseType::Fixed));`
 */
template <int STATE_DIM = Eigen::Dynamic, int CONTROL_DIM = Eigen::Dynamic,
          typename SCALAR = double>
class FixBaseFDSystem : public core::ControlledSystem<STATE_DIM, CONTROL_DIM, SCALAR> {
public:
    using Base = core::ControlledSystem<STATE_DIM, CONTROL_DIM, SCALAR>;
    using typename Base::ControlVectorT;
    using typename Base::StateVectorT;
    using typename Base::time_t;

    explicit FixBaseFDSystem(const RigidBodyModel<SCALAR>& model,
                             const FDSystemOptions& options = FDSystemOptions());
    FixBaseFDSystem* clone() const override { return new FixBaseFDSystem(*this); }

    void computeControlledDynamics(const StateVectorT& x, const time_t& t, const ControlVectorT& u,
                                   StateVectorT& dx) override;

    static int stateDimFor(const RigidBodyModel<SCALAR>& model, const FDSystemOptions& options);
    static int controlDimFor(const RigidBodyModel<SCALAR>& model, const FDSystemOptions& options);

    const RigidBodyModel<SCALAR>& model() const { return model_; }
    const FDSystemOptions& options() const { return options_; }
    int nJoints() const { return model_.nJoints(); }
    //! The last joint torques applied (the actuator outputs with actuator dynamics).
    const VectorX<SCALAR>& appliedTorques() const { return tau_; }

private:
    RigidBodyModel<SCALAR> model_;
    RigidBodyData<SCALAR> data_;
    FDSystemOptions options_;
    std::vector<int> eeFrames_;
    VectorX<SCALAR> q_, v_, tau_;
};

}  // namespace rbd
}  // namespace ct

#include "FixBaseFDSystem-impl.h"
