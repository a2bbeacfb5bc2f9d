#pragma once

#include "../spatial/Rotations.h"
#include "FDSystemHelpers.h"

namespace ct {
namespace rbd {

template <int STATE_DIM, int CONTROL_DIM, typename SCALAR>
int FloatingBaseFDSystem<STATE_DIM, CONTROL_DIM, SCALAR>::stateDimFor(
    const RigidBodyModel<SCALAR>& model, const FDSystemOptions& options) {
    return 12 + (options.actuatorDynamics ? 4 : 2) * model.nJoints();
}

template <int STATE_DIM, int CONTROL_DIM, typename SCALAR>
int FloatingBaseFDSystem<STATE_DIM, CONTROL_DIM, SCALAR>::controlDimFor(
    const RigidBodyModel<SCALAR>& model, const FDSystemOptions& options) {
    return model.nJoints() + 3 * int(options.eeForceFrames.size());
}

template <int STATE_DIM, int CONTROL_DIM, typename SCALAR>
FloatingBaseFDSystem<STATE_DIM, CONTROL_DIM, SCALAR>::FloatingBaseFDSystem(
    const RigidBodyModel<SCALAR>& model, std::shared_ptr<const EEContactModel<SCALAR>> contact,
    const FDSystemOptions& options, int controlDim)
    : Base(stateDimFor(detail::checkedBase(model, BaseType::Floating, "FloatingBaseFDSystem"),
                       options),
           controlDim, core::GENERAL),
      model_(model),
      data_(model_),
      tau_(VectorX<SCALAR>::Zero(model.nJoints())),
      baseWrench_(ForceVector<SCALAR>::Zero()),
      contact_(std::move(contact)),
      options_(detail::checkedOptions(options, "FloatingBaseFDSystem")),
      eeFrames_(detail::frameIds(model_, options.eeForceFrames)),
      contactForces_(contact_ ? contact_->frames().size() : 0, Vector3<SCALAR>::Zero()),
      q_(model.nJoints()),
      v_(model.nJoints()) {
    if (contact_)
        for (int id : contact_->frames())
            if (id < 0 || id >= int(model_.frameNames().size()))
                throw ct::Error("FloatingBaseFDSystem: the contact model names frame id " +
                                std::to_string(id) + ", which the model does not have");
}

template <int STATE_DIM, int CONTROL_DIM, typename SCALAR>
FloatingBaseFDSystem<STATE_DIM, CONTROL_DIM, SCALAR>::FloatingBaseFDSystem(
    const RigidBodyModel<SCALAR>& model, const FDSystemOptions& options)
    : FloatingBaseFDSystem(model, nullptr, options, controlDimFor(model, options)) {}

template <int STATE_DIM, int CONTROL_DIM, typename SCALAR>
FloatingBaseFDSystem<STATE_DIM, CONTROL_DIM, SCALAR>::FloatingBaseFDSystem(
    const RigidBodyModel<SCALAR>& model, const EEContactModel<SCALAR>& contact,
    const FDSystemOptions& options)
    : FloatingBaseFDSystem(model, std::make_shared<const EEContactModel<SCALAR>>(contact), options,
                           controlDimFor(model, options)) {}

template <int STATE_DIM, int CONTROL_DIM, typename SCALAR>
const EEContactModel<SCALAR>& FloatingBaseFDSystem<STATE_DIM, CONTROL_DIM, SCALAR>::contactModel()
    const {
    if (!contact_)
        throw ct::Error("FloatingBaseFDSystem::contactModel: the system has no contacts");
    return *contact_;
}

template <int STATE_DIM, int CONTROL_DIM, typename SCALAR>
Isometry3<SCALAR> FloatingBaseFDSystem<STATE_DIM, CONTROL_DIM, SCALAR>::basePose(
    const StateVectorT& x) const {
    Isometry3<SCALAR> T = Isometry3<SCALAR>::Identity();
    T.linear() = rotationFromEulerXYZ(Vector3<SCALAR>(x.template head<3>()));
    T.translation() = x.template segment<3>(3);
    return T;
}

template <int STATE_DIM, int CONTROL_DIM, typename SCALAR>
MotionVector<SCALAR> FloatingBaseFDSystem<STATE_DIM, CONTROL_DIM, SCALAR>::baseTwist(
    const StateVectorT& x) const {
    return x.template segment<6>(6 + model_.nJoints());
}

template <int STATE_DIM, int CONTROL_DIM, typename SCALAR>
typename FloatingBaseFDSystem<STATE_DIM, CONTROL_DIM, SCALAR>::StateVectorT
FloatingBaseFDSystem<STATE_DIM, CONTROL_DIM, SCALAR>::makeState(const Vector3<SCALAR>& eulerXYZ,
                                                                const Vector3<SCALAR>& position,
                                                                const VectorX<SCALAR>& q,
                                                                const MotionVector<SCALAR>& twist,
                                                                const VectorX<SCALAR>& v) const {
    const int n = model_.nJoints();
    core::checkSize(q, n, "FloatingBaseFDSystem::makeState", "q");
    if (v.size() != 0)
        core::checkSize(v, n, "FloatingBaseFDSystem::makeState", "v");
    StateVectorT x = StateVectorT::Zero(this->stateDim());
    x.template head<3>() = eulerXYZ;
    x.template segment<3>(3) = position;
    x.segment(6, n) = q;
    x.template segment<6>(6 + n) = twist;
    if (v.size() != 0)
        x.segment(12 + n, n) = v;
    return x;
}

template <int STATE_DIM, int CONTROL_DIM, typename SCALAR>
void FloatingBaseFDSystem<STATE_DIM, CONTROL_DIM, SCALAR>::mapControl(const StateVectorT& x,
                                                                      const ControlVectorT& u) {
    const int n = model_.nJoints();
    if (options_.actuatorDynamics)
        tau_ = x.segment(12 + 2 * n, n);
    else
        tau_ = u.head(n);
    baseWrench_.setZero();
    detail::addEEForceInputs(model_, data_, eeFrames_, u, n);
}

template <int STATE_DIM, int CONTROL_DIM, typename SCALAR>
void FloatingBaseFDSystem<STATE_DIM, CONTROL_DIM, SCALAR>::computeControlledDynamics(
    const StateVectorT& x, const time_t&, const ControlVectorT& u, StateVectorT& dx) {
    const int n = model_.nJoints();
    const Vector3<SCALAR> euler = x.template head<3>();
    const Isometry3<SCALAR> pose = basePose(x);
    const MotionVector<SCALAR> twist = baseTwist(x);
    q_ = x.segment(6, n);
    v_ = x.segment(12 + n, n);
    data_.clearExternalForces();
    // Contacts and end-effector forces need the frames' poses and velocities first.
    forwardKinematics(model_, data_, pose, twist, q_, v_);
    if (contact_)
        contact_->apply(model_, data_, &contactForces_);
    mapControl(x, u);
    const VectorX<SCALAR>& acc = aba(model_, data_, pose, twist, q_, v_, tau_, baseWrench_);
    dx.resize(x.size());
    dx.template head<3>() =
        eulerRatesFromBodyRatesXYZ(euler, Vector3<SCALAR>(twist.template head<3>()));
    dx.template segment<3>(3) = pose.linear() * twist.template tail<3>();
    dx.segment(6, n) = v_;
    dx.segment(6 + n, 6 + n) = acc;
    if (options_.actuatorDynamics)
        detail::actuatorDerivative(options_, x.segment(12 + 2 * n, n), x.segment(12 + 3 * n, n),
                                   u.head(n), dx.segment(12 + 2 * n, n), dx.segment(12 + 3 * n, n));
}

}  // namespace rbd
}  // namespace ct
