#pragma once

#include <cmath>
#include <sstream>

#include <ct/core/common/Error.h>

#include "../spatial/Rotations.h"

namespace ct {
namespace rbd {

template <typename S>
RigidBodyModel<S>::RigidBodyModel(BaseType base, const std::string& rootLinkName,
                                  const SpatialInertia<S>& rootInertia)
    : baseType_(base), gravity_(S(0), S(0), S(-9.81)) {
    parent_.push_back(-1);
    jointType_.push_back(JointType::Revolute);
    axisIndex_.push_back(-1);
    axis_.push_back(Vector3<S>::Zero());
    subspace_.push_back(MotionVector<S>::Zero());
    placement_.emplace_back();
    inertia_.push_back(rootInertia);
    inertiaMatrix_.push_back(rootInertia.matrix());
    bodyNames_.push_back(rootLinkName);
    addFrame(rootLinkName, 0, SpatialTransform<S>());
}

template <typename S>
RigidBodyModel<S> RigidBodyModel<S>::fromUrdfFile(const std::string& path, BaseType base) {
    const std::string xml = detail::readTextFile(path, "RigidBodyModel::fromUrdfFile");
    return detail::parseUrdf(xml, base, "URDF file '" + path + "'").template cast<S>();
}

template <typename S>
RigidBodyModel<S> RigidBodyModel<S>::fromUrdfString(const std::string& xml, BaseType base) {
    return detail::parseUrdf(xml, base, "URDF string").template cast<S>();
}

template <typename S>
int RigidBodyModel<S>::addBody(int parent, const std::string& jointName, JointType type,
                               const Vector3<S>& axis, const SpatialTransform<S>& placement,
                               const std::string& linkName, const SpatialInertia<S>& inertia,
                               const JointLimits<S>& limits) {
    checkBody(parent, "RigidBodyModel::addBody");
    if (hasFrame(linkName))
        throw ct::Error("RigidBodyModel::addBody: a frame named '" + linkName + "' exists already");
    for (const auto& name : jointNames_)
        if (name == jointName)
            throw ct::Error("RigidBodyModel::addBody: a joint named '" + jointName +
                            "' exists already");
    // The axis is model data, so comparing its entries is fine for any scalar.
    int axisIndex = -1;
    for (int k = 0; k < 3; ++k)
        if (axis(k) == S(1) && axis((k + 1) % 3) == S(0) && axis((k + 2) % 3) == S(0))
            axisIndex = k;
    MotionVector<S> subspace = MotionVector<S>::Zero();
    if (type == JointType::Revolute)
        subspace.template head<3>() = axis;
    else
        subspace.template tail<3>() = axis;

    parent_.push_back(parent);
    jointType_.push_back(type);
    axisIndex_.push_back(axisIndex);
    axis_.push_back(axis);
    subspace_.push_back(subspace);
    placement_.push_back(placement);
    inertia_.push_back(inertia);
    inertiaMatrix_.push_back(inertia.matrix());
    bodyNames_.push_back(linkName);
    jointNames_.push_back(jointName);
    limits_.push_back(limits);
    const int body = nBodies() - 1;
    addFrame(linkName, body, SpatialTransform<S>());
    return body;
}

template <typename S>
int RigidBodyModel<S>::addFrame(const std::string& name, int body,
                                const SpatialTransform<S>& placement) {
    checkBody(body, "RigidBodyModel::addFrame");
    if (hasFrame(name))
        throw ct::Error("RigidBodyModel::addFrame: a frame named '" + name + "' exists already");
    frameNames_.push_back(name);
    frameBody_.push_back(body);
    framePlacement_.push_back(placement);
    return int(frameNames_.size()) - 1;
}

template <typename S>
void RigidBodyModel<S>::addInertia(int body, const SpatialInertia<S>& inertiaInBody) {
    checkBody(body, "RigidBodyModel::addInertia");
    inertia_[body] = inertia_[body] + inertiaInBody;
    inertiaMatrix_[body] = inertia_[body].matrix();
}

template <typename S>
bool RigidBodyModel<S>::hasFrame(const std::string& name) const {
    for (const auto& f : frameNames_)
        if (f == name)
            return true;
    return false;
}

template <typename S>
int RigidBodyModel<S>::frameId(const std::string& name) const {
    for (std::size_t i = 0; i < frameNames_.size(); ++i)
        if (frameNames_[i] == name)
            return int(i);
    std::ostringstream os;
    os << "RigidBodyModel::frameId: no frame named '" << name << "'; frames are:";
    for (const auto& f : frameNames_)
        os << " " << f;
    throw ct::Error(os.str());
}

template <typename S>
int RigidBodyModel<S>::jointId(const std::string& name) const {
    for (std::size_t i = 0; i < jointNames_.size(); ++i)
        if (jointNames_[i] == name)
            return int(i);
    std::ostringstream os;
    os << "RigidBodyModel::jointId: no moving joint named '" << name << "'; joints are:";
    for (const auto& j : jointNames_)
        os << " " << j;
    throw ct::Error(os.str());
}

template <typename S>
S RigidBodyModel<S>::totalMass() const {
    S m(0);
    for (const auto& I : inertia_)
        m += I.mass();
    return m;
}

template <typename S>
SpatialTransform<S> RigidBodyModel<S>::jointTransform(int body, const S& q) const {
    if (jointType_[body] == JointType::Prismatic)
        return SpatialTransform<S>(Matrix3<S>::Identity(), Vector3<S>(axis_[body] * q));
    using std::cos;
    using std::sin;
    const int k = axisIndex_[body];
    if (k < 0)
        return SpatialTransform<S>(rotationAboutAxis(axis_[body], q).transpose(),
                                   Vector3<S>::Zero());
    // A coordinate axis: E = R^T has only four entries that depend on q.
    const S c = cos(q), s = sin(q);
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    Matrix3<S> E = Matrix3<S>::Zero();
    E(k, k) = S(1);
    E(i, i) = c;
    E(j, j) = c;
    E(i, j) = s;
    E(j, i) = -s;
    return SpatialTransform<S>(E, Vector3<S>::Zero());
}

template <typename S>
VectorX<S> RigidBodyModel<S>::limitsVector(S JointLimits<S>::*field) const {
    VectorX<S> v(nJoints());
    for (int j = 0; j < nJoints(); ++j)
        v(j) = limits_[j].*field;
    return v;
}

template <typename S>
template <typename T>
RigidBodyModel<T> RigidBodyModel<S>::cast() const {
    RigidBodyModel<T> out(baseType_, bodyNames_[0]);
    out.gravity_ = gravity_.template cast<T>();
    out.parent_ = parent_;
    out.jointType_ = jointType_;
    out.axisIndex_ = axisIndex_;
    out.axis_.clear();
    out.subspace_.clear();
    out.placement_.clear();
    out.inertia_.clear();
    out.inertiaMatrix_.clear();
    for (int b = 0; b < nBodies(); ++b) {
        out.axis_.push_back(axis_[b].template cast<T>());
        out.subspace_.push_back(subspace_[b].template cast<T>());
        out.placement_.push_back(placement_[b].template cast<T>());
        out.inertia_.push_back(inertia_[b].template cast<T>());
        out.inertiaMatrix_.push_back(inertiaMatrix_[b].template cast<T>());
    }
    out.bodyNames_ = bodyNames_;
    out.jointNames_ = jointNames_;
    out.limits_.clear();
    for (const auto& l : limits_)
        out.limits_.push_back(JointLimits<T>{T(l.lower), T(l.upper), T(l.velocity), T(l.effort)});
    out.frameNames_ = frameNames_;
    out.frameBody_ = frameBody_;
    out.framePlacement_.clear();
    for (const auto& X : framePlacement_)
        out.framePlacement_.push_back(X.template cast<T>());
    return out;
}

template <typename S>
void RigidBodyModel<S>::checkBody(int body, const char* where) const {
    if (body < 0 || body >= nBodies()) {
        std::ostringstream os;
        os << where << ": body index " << body << " is out of range [0, " << nBodies() << ")";
        throw ct::Error(os.str());
    }
}

}  // namespace rbd
}  // namespace ct
