#pragma once

#include <ct/core/common/Checks.h>
#include <sstream>

namespace ct {
namespace rbd {
namespace detail {

template <typename S>
void checkBaseType(const RigidBodyModel<S>& model, BaseType expected, const char* where) {
    if (model.baseType() != expected)
        throw ct::Error(std::string(where) +
                        (expected == BaseType::Fixed
                             ? ": the model has a floating base; pass the base pose and twist"
                             : ": the model has a fixed base; call the overload without a base"));
}

template <typename S>
void checkFrame(const RigidBodyModel<S>& model, int frameId, const char* where) {
    if (frameId < 0 || frameId >= int(model.frameNames().size())) {
        std::ostringstream os;
        os << where << ": frame id " << frameId << " is out of range [0, "
           << model.frameNames().size() << ")";
        throw ct::Error(os.str());
    }
}

template <typename S>
void checkVector(const VectorX<S>& v, int n, const char* where, const char* what) {
    ct::core::checkSize(v, n, where, what);
    ct::core::checkFinite(v, where, what);
}

template <typename S>
SpatialTransform<S> baseTransform(const Isometry3<S>& basePose) {
    return SpatialTransform<S>::fromPose(basePose.linear(), basePose.translation());
}

template <typename S>
void computeTransforms(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                       const VectorX<Nd<S>>& q) {
    for (int i = 1; i < model.nBodies(); ++i) {
        data.Xup[i] = model.jointTransform(i, q(i - 1)) * model.jointPlacement(i);
        data.X0[i] = data.Xup[i] * data.X0[model.parent(i)];
    }
}

template <typename S>
void propagateVelocities(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                         const VectorX<Nd<S>>& v) {
    for (int i = 1; i < model.nBodies(); ++i)
        data.v[i] =
            data.Xup[i].applyMotion(data.v[model.parent(i)]) + model.motionSubspace(i) * v(i - 1);
}

template <typename S>
void fillJacobian(const RigidBodyModel<S>& model, RigidBodyData<S>& data, int frameId) {
    const int offset = model.floatingBase() ? 6 : 0;
    const int body = model.frameBody(frameId);
    const Vector3<S> p = framePose(model, data, frameId).translation();
    data.J.setZero();
    auto column = [&](const MotionVector<Nd<S>>& world, int col) {
        const Vector3<S> w = world.template head<3>();
        data.J.col(col).template head<3>() = w;
        data.J.col(col).template tail<3>() = world.template tail<3>() + w.cross(p);
    };
    for (int k = body; k > 0; k = model.parent(k))
        column(data.X0[k].applyInverseMotion(model.motionSubspace(k)), offset + k - 1);
    if (model.floatingBase())
        for (int c = 0; c < 6; ++c)
            column(data.X0[0].applyInverseMotion(MotionVector<S>::Unit(c)), c);
}

}  // namespace detail

template <typename S>
void forwardKinematics(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                       const VectorX<Nd<S>>& q) {
    detail::checkBaseType(model, BaseType::Fixed, "forwardKinematics");
    detail::checkVector(q, model.nJoints(), "forwardKinematics", "q");
    data.X0[0] = SpatialTransform<S>();
    detail::computeTransforms(model, data, q);
}

template <typename S>
void forwardKinematics(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                       const VectorX<Nd<S>>& q, const VectorX<Nd<S>>& v) {
    forwardKinematics(model, data, q);
    detail::checkVector(v, model.nJoints(), "forwardKinematics", "v");
    data.v[0].setZero();
    detail::propagateVelocities(model, data, v);
}

template <typename S>
void forwardKinematics(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                       const Isometry3<Nd<S>>& basePose, const VectorX<Nd<S>>& q) {
    detail::checkBaseType(model, BaseType::Floating, "forwardKinematics");
    detail::checkVector(q, model.nJoints(), "forwardKinematics", "q");
    data.X0[0] = detail::baseTransform(basePose);
    detail::computeTransforms(model, data, q);
}

template <typename S>
void forwardKinematics(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                       const Isometry3<Nd<S>>& basePose, const MotionVector<Nd<S>>& baseTwist,
                       const VectorX<Nd<S>>& q, const VectorX<Nd<S>>& v) {
    forwardKinematics(model, data, basePose, q);
    detail::checkVector(v, model.nJoints(), "forwardKinematics", "v");
    data.v[0] = baseTwist;
    detail::propagateVelocities(model, data, v);
}

template <typename S>
Isometry3<S> framePose(const RigidBodyModel<S>& model, const RigidBodyData<S>& data, int frameId) {
    detail::checkFrame(model, frameId, "framePose");
    return (model.framePlacement(frameId) * data.X0[model.frameBody(frameId)]).pose();
}

template <typename S>
MotionVector<S> frameVelocity(const RigidBodyModel<S>& model, const RigidBodyData<S>& data,
                              int frameId) {
    detail::checkFrame(model, frameId, "frameVelocity");
    const SpatialTransform<S>& Xf = model.framePlacement(frameId);
    const MotionVector<S> local = Xf.applyMotion(data.v[model.frameBody(frameId)]);
    const Matrix3<S> R = (Xf * data.X0[model.frameBody(frameId)]).E().transpose();
    MotionVector<S> out;
    out.template head<3>() = R * local.template head<3>();
    out.template tail<3>() = R * local.template tail<3>();
    return out;
}

template <typename S>
const MatrixX<S>& frameJacobian(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                                const VectorX<Nd<S>>& q, int frameId) {
    detail::checkFrame(model, frameId, "frameJacobian");
    forwardKinematics(model, data, q);
    detail::fillJacobian(model, data, frameId);
    return data.J;
}

template <typename S>
const MatrixX<S>& frameJacobian(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                                const Isometry3<Nd<S>>& basePose, const VectorX<Nd<S>>& q,
                                int frameId) {
    detail::checkFrame(model, frameId, "frameJacobian");
    forwardKinematics(model, data, basePose, q);
    detail::fillJacobian(model, data, frameId);
    return data.J;
}

template <typename S>
void addExternalForce(const RigidBodyModel<S>& model, RigidBodyData<S>& data, int frameId,
                      const Vector3<Nd<S>>& forceWorld, const Vector3<Nd<S>>& torqueWorld) {
    detail::checkFrame(model, frameId, "addExternalForce");
    const int body = model.frameBody(frameId);
    const Matrix3<S>& E = data.X0[body].E();
    // The frame origin in body coordinates is the placement's translation.
    const Vector3<Nd<S>>& p = model.framePlacement(frameId).r();
    const Vector3<S> f = E * forceWorld;
    data.fext[body].template head<3>() += p.cross(f) + E * torqueWorld;
    data.fext[body].template tail<3>() += f;
}

}  // namespace rbd
}  // namespace ct
