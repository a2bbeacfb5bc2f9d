#pragma once

#include <cmath>

#include "FDSystemHelpers.h"

namespace ct {
namespace rbd {

template <int STATE_DIM, int CONTROL_DIM, typename SCALAR>
int FixBaseFDSystem<STATE_DIM, CONTROL_DIM, SCALAR>::stateDimFor(
    const RigidBodyModel<SCALAR>& model, const FDSystemOptions& options) {
    return (options.actuatorDynamics ? 4 : 2) * model.nJoints();
}

template <int STATE_DIM, int CONTROL_DIM, typename SCALAR>
int FixBaseFDSystem<STATE_DIM, CONTROL_DIM, SCALAR>::controlDimFor(
    const RigidBodyModel<SCALAR>& model, const FDSystemOptions& options) {
    return model.nJoints() + 3 * int(options.eeForceFrames.size());
}

template <int STATE_DIM, int CONTROL_DIM, typename SCALAR>
FixBaseFDSystem<STATE_DIM, CONTROL_DIM, SCALAR>::FixBaseFDSystem(
    const RigidBodyModel<SCALAR>& model, const FDSystemOptions& options)
    : Base(stateDimFor(detail::checkedBase(model, BaseType::Fixed, "FixBaseFDSystem"), options),
           controlDimFor(model, options), core::GENERAL),
      model_(model),
      data_(model_),
      options_(detail::checkedOptions(options, "FixBaseFDSystem")),
      eeFrames_(detail::frameIds(model_, options.eeForceFrames)),
      q_(model.nJoints()),
      v_(model.nJoints()),
      tau_(model.nJoints()) {}

template <int STATE_DIM, int CONTROL_DIM, typename SCALAR>
void FixBaseFDSystem<STATE_DIM, CONTROL_DIM, SCALAR>::computeControlledDynamics(
    const StateVectorT& x, const time_t&, const ControlVectorT& u, StateVectorT& dx) {
    const int n = model_.nJoints();
    q_ = x.head(n);
    v_ = x.segment(n, n);
    if (options_.actuatorDynamics)
        tau_ = x.segment(2 * n, n);
    else
        tau_ = u.head(n);
    data_.clearExternalForces();
    if (!eeFrames_.empty()) {
        forwardKinematics(model_, data_, q_);
        detail::addEEForceInputs(model_, data_, eeFrames_, u, n);
    }
    const VectorX<SCALAR>& qdd = aba(model_, data_, q_, v_, tau_);
    dx.resize(x.size());
    dx.head(n) = v_;
    dx.segment(n, n) = qdd;
    if (options_.actuatorDynamics)
        detail::actuatorDerivative(options_, x.segment(2 * n, n), x.segment(3 * n, n), u.head(n),
                                   dx.segment(2 * n, n), dx.segment(3 * n, n));
}

}  // namespace rbd
}  // namespace ct
