#pragma once

#include "../model/RigidBodyData.h"

namespace ct {
namespace rbd {

/**
 * Conventions of every algorithm in ct_rbd.
 * - Fixed base: q, v, a, tau are joint vectors of model.nJoints() entries, in body order.
 * - Floating base: the base pose is an Isometry3 (rotation R_WB and position of the base origin
 *   in world coordinates). The base twist (w_B, v_B) is the angular velocity and the velocity of
 *   the base origin, both in base coordinates; the base acceleration is its time derivative
 *   d/dt (w_B, v_B) (so the classical acceleration of the origin is dv_B/dt + w_B x v_B).
 *   Generalised vectors of floating-base results have nv() = 6 + nJoints() entries: the six base
 *   entries (twist, acceleration, or wrench (torque, force) on the base in base coordinates)
 *   first, then the joints.
 * - Spatial vectors put the angular part first. Frame Jacobians map generalised velocities to
 *   the frame's (angular velocity, velocity of its origin), both in world coordinates.
 */

/**
 * @brief Forward kinematics: every body's transform from the world (data.X0), and with
 * velocities every body's twist in its own coordinates (data.v).
 *
 * X0_i = X_J(q_i) X_tree(i) X0_parent(i); v_i = Xup_i v_parent(i) + S_i qdot_i.
 * Usage: `forwardKinematics(model, data, q, v); auto T = framePose(model, data, foot);`
 */
template <typename S>
void forwardKinematics(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                       const VectorX<Nd<S>>& q);
template <typename S>
void forwardKinematics(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                       const VectorX<Nd<S>>& q, const VectorX<Nd<S>>& v);
//! Floating base: the base pose and twist, then the joints.
template <typename S>
void forwardKinematics(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                       const Isometry3<Nd<S>>& basePose, const VectorX<Nd<S>>& q);
template <typename S>
void forwardKinematics(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                       const Isometry3<Nd<S>>& basePose, const MotionVector<Nd<S>>& baseTwist,
                       const VectorX<Nd<S>>& q, const VectorX<Nd<S>>& v);

//! The world pose of a frame, after forwardKinematics().
template <typename S>
Isometry3<S> framePose(const RigidBodyModel<S>& model, const RigidBodyData<S>& data, int frameId);

//! The frame's (angular velocity, velocity of its origin) in world coordinates, after
//! forwardKinematics() with velocities.
template <typename S>
MotionVector<S> frameVelocity(const RigidBodyModel<S>& model, const RigidBodyData<S>& data,
                              int frameId);

/**
 * @brief The 6 x nv Jacobian of a frame: (w, v_origin) in world coordinates = J(q) qdot.
 *
 * Column of joint k on the frame's path to the root: (w_k, v_k + w_k x p_frame) with (w_k, v_k)
 * its motion subspace in world coordinates. Usage: `auto& J = frameJacobian(model, data, q, id);`
 */
template <typename S>
const MatrixX<S>& frameJacobian(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                                const VectorX<Nd<S>>& q, int frameId);
//! Floating base: the first six columns belong to the base twist (base coordinates).
template <typename S>
const MatrixX<S>& frameJacobian(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                                const Isometry3<Nd<S>>& basePose, const VectorX<Nd<S>>& q,
                                int frameId);

/**
 * @brief Adds a force (and torque) given in world coordinates and acting at a frame's origin to
 * data.fext, after forwardKinematics(). RNEA and ABA take data.fext into account.
 *
 * In the body's coordinates: f_b = E_b f, n_b = p x f_b + E_b n with p the frame origin in b.
 * Usage: `data.clearExternalForces(); addExternalForce(model, data, foot, contactForce);`
 */
template <typename S>
void addExternalForce(const RigidBodyModel<S>& model, RigidBodyData<S>& data, int frameId,
                      const Vector3<Nd<S>>& forceWorld,
                      const Vector3<Nd<S>>& torqueWorld = Vector3<S>::Zero());

namespace detail {
//! Fills data.Xup and data.X0 from q; data.X0[0] must hold the base transform.
template <typename S>
void computeTransforms(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                       const VectorX<Nd<S>>& q);
//! Throws ct::Error unless the model's base type is `expected`.
template <typename S>
void checkBaseType(const RigidBodyModel<S>& model, BaseType expected, const char* where);
template <typename S>
void checkFrame(const RigidBodyModel<S>& model, int frameId, const char* where);
//! Throws unless v has n entries, all finite.
template <typename S>
void checkVector(const VectorX<S>& v, int n, const char* where, const char* what);
template <typename S>
SpatialTransform<S> baseTransform(const Isometry3<S>& basePose);
}  // namespace detail

}  // namespace rbd
}  // namespace ct

#include "Kinematics-impl.h"

// The instances compiled in libct_rbd (model/InstantiatedScalars.h).
#define CT_RBD_KINEMATICS_INSTANCES(T, S)                                                        \
    T void forwardKinematics(const RigidBodyModel<S>&, RigidBodyData<S>&, const VectorX<S>&);    \
    T void forwardKinematics(const RigidBodyModel<S>&, RigidBodyData<S>&, const VectorX<S>&,     \
                             const VectorX<S>&);                                                 \
    T void forwardKinematics(const RigidBodyModel<S>&, RigidBodyData<S>&, const Isometry3<S>&,   \
                             const VectorX<S>&);                                                 \
    T void forwardKinematics(const RigidBodyModel<S>&, RigidBodyData<S>&, const Isometry3<S>&,   \
                             const MotionVector<S>&, const VectorX<S>&, const VectorX<S>&);      \
    T Isometry3<S> framePose(const RigidBodyModel<S>&, const RigidBodyData<S>&, int);            \
    T MotionVector<S> frameVelocity(const RigidBodyModel<S>&, const RigidBodyData<S>&, int);     \
    T const MatrixX<S>& frameJacobian(const RigidBodyModel<S>&, RigidBodyData<S>&,               \
                                      const VectorX<S>&, int);                                   \
    T const MatrixX<S>& frameJacobian(const RigidBodyModel<S>&, RigidBodyData<S>&,               \
                                      const Isometry3<S>&, const VectorX<S>&, int);              \
    T void addExternalForce(const RigidBodyModel<S>&, RigidBodyData<S>&, int, const Vector3<S>&, \
                            const Vector3<S>&);
namespace ct {
namespace rbd {
CT_RBD_FOR_EACH_SCALAR(CT_RBD_KINEMATICS_INSTANCES, extern template)
}  // namespace rbd
}  // namespace ct
