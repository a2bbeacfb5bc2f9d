#pragma once

#include <vector>

namespace ct {
namespace rbd {
namespace detail {

//! The passes of RNEA after data.X0[0], data.v[0] and data.a[0] (gravity-shifted) are set.
template <typename S>
void rneaPasses(const RigidBodyModel<S>& model, RigidBodyData<S>& data, const VectorX<Nd<S>>& q,
                const VectorX<Nd<S>>& v, const VectorX<Nd<S>>& a, bool withExternalForces) {
    computeTransforms(model, data, q);
    const int n = model.nBodies();
    for (int i = 1; i < n; ++i) {
        const int p = model.parent(i);
        const MotionVector<S> vJ = model.motionSubspace(i) * v(i - 1);
        data.v[i] = data.Xup[i].applyMotion(data.v[p]) + vJ;
        data.a[i] = data.Xup[i].applyMotion(data.a[p]) + model.motionSubspace(i) * a(i - 1) +
                    crossMotion(data.v[i], vJ);
    }
    for (int i = 0; i < n; ++i) {
        const Matrix6<S>& I = model.inertiaMatrix(i);
        data.f[i] = I * data.a[i] + crossForce(data.v[i], ForceVector<S>(I * data.v[i]));
        if (withExternalForces)
            data.f[i] -= data.fext[i];
    }
    const int offset = model.floatingBase() ? 6 : 0;
    for (int i = n - 1; i > 0; --i) {
        data.tau(offset + i - 1) = model.motionSubspace(i).dot(data.f[i]);
        data.f[model.parent(i)] += data.Xup[i].applyTransposeForce(data.f[i]);
    }
    if (model.floatingBase())
        data.tau.template head<6>() = data.f[0];
}

//! The spatial gravity acceleration in base coordinates: (0, R^T g).
template <typename S>
MotionVector<S> baseGravity(const RigidBodyModel<S>& model, const SpatialTransform<S>& X0base) {
    MotionVector<S> ag;
    ag.template head<3>().setZero();
    ag.template tail<3>() = X0base.E() * model.gravity();
    return ag;
}

template <typename S>
const VectorX<Nd<S>>& rneaFixed(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                                const VectorX<Nd<S>>& q, const VectorX<Nd<S>>& v,
                                const VectorX<Nd<S>>& a, bool withExternalForces,
                                const char* where) {
    checkBaseType(model, BaseType::Fixed, where);
    checkVector(q, model.nJoints(), where, "q");
    checkVector(v, model.nJoints(), where, "v");
    checkVector(a, model.nJoints(), where, "a");
    data.X0[0] = SpatialTransform<S>();
    data.v[0].setZero();
    // A fixed base accelerating upwards at -g stands in for gravity (RBDA 5.3).
    data.a[0] = -baseGravity(model, data.X0[0]);
    rneaPasses(model, data, q, v, a, withExternalForces);
    return data.tau;
}

template <typename S>
const VectorX<Nd<S>>& rneaFloating(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                                   const Isometry3<Nd<S>>& basePose,
                                   const MotionVector<Nd<S>>& baseTwist,
                                   const MotionVector<Nd<S>>& baseAcceleration,
                                   const VectorX<Nd<S>>& q, const VectorX<Nd<S>>& v,
                                   const VectorX<Nd<S>>& a, bool withExternalForces,
                                   const char* where) {
    checkBaseType(model, BaseType::Floating, where);
    checkVector(q, model.nJoints(), where, "q");
    checkVector(v, model.nJoints(), where, "v");
    checkVector(a, model.nJoints(), where, "a");
    ct::core::checkFinite(baseTwist, where, "base twist");
    ct::core::checkFinite(baseAcceleration, where, "base acceleration");
    ct::core::checkFinite(basePose.matrix(), where, "base pose");
    data.X0[0] = baseTransform(basePose);
    data.v[0] = baseTwist;
    // Accelerations relative to free fall, so gravity drops out of the recursion.
    data.a[0] = baseAcceleration - baseGravity(model, data.X0[0]);
    rneaPasses(model, data, q, v, a, withExternalForces);
    return data.tau;
}

}  // namespace detail

template <typename S>
const VectorX<Nd<S>>& rnea(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                           const VectorX<Nd<S>>& q, const VectorX<Nd<S>>& v,
                           const VectorX<Nd<S>>& a) {
    return detail::rneaFixed(model, data, q, v, a, true, "rnea");
}

template <typename S>
const VectorX<Nd<S>>& rnea(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                           const Isometry3<Nd<S>>& basePose, const MotionVector<Nd<S>>& baseTwist,
                           const MotionVector<Nd<S>>& baseAcceleration, const VectorX<Nd<S>>& q,
                           const VectorX<Nd<S>>& v, const VectorX<Nd<S>>& a) {
    return detail::rneaFloating(model, data, basePose, baseTwist, baseAcceleration, q, v, a, true,
                                "rnea");
}

template <typename S>
const VectorX<Nd<S>>& nonLinearEffects(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                                       const VectorX<Nd<S>>& q, const VectorX<Nd<S>>& v) {
    const VectorX<Nd<S>>& zero = data.zeroJoints;
    return detail::rneaFixed(model, data, q, v, zero, false, "nonLinearEffects");
}

template <typename S>
const VectorX<Nd<S>>& nonLinearEffects(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                                       const Isometry3<Nd<S>>& basePose,
                                       const MotionVector<Nd<S>>& baseTwist,
                                       const VectorX<Nd<S>>& q, const VectorX<Nd<S>>& v) {
    const VectorX<Nd<S>>& zero = data.zeroJoints;
    return detail::rneaFloating(model, data, basePose, baseTwist,
                                MotionVector<S>(MotionVector<S>::Zero()), q, v, zero, false,
                                "nonLinearEffects");
}

template <typename S>
const VectorX<Nd<S>>& computeGravityTerms(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                                          const VectorX<Nd<S>>& q) {
    const VectorX<Nd<S>>& zero = data.zeroJoints;
    return detail::rneaFixed(model, data, q, zero, zero, false, "computeGravityTerms");
}

template <typename S>
const VectorX<Nd<S>>& computeGravityTerms(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                                          const Isometry3<Nd<S>>& basePose,
                                          const VectorX<Nd<S>>& q) {
    const VectorX<Nd<S>>& zero = data.zeroJoints;
    return detail::rneaFloating(model, data, basePose, MotionVector<S>(MotionVector<S>::Zero()),
                                MotionVector<S>(MotionVector<S>::Zero()), q, zero, zero, false,
                                "computeGravityTerms");
}

}  // namespace rbd
}  // namespace ct
