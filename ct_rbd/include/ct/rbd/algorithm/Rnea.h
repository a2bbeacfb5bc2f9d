#pragma once

#include "Kinematics.h"

namespace ct {
namespace rbd {

/**
 * @brief Inverse dynamics by the recursive Newton-Euler algorithm (Featherstone, RBDA 5.3).
 *
 * tau = M(q) a + h(q, v) - sum_i J_i^T fext_i: forward pass a_i = Xup_i a_parent + S_i a_i +
 * v_i x S_i v_i with gravity as a base acceleration -a_g, force f_i = I_i a_i + v_i x* I_i v_i
 * - fext_i, backward pass tau_i = S_i^T f_i. See Kinematics.h for the floating-base convention.
 * Usage: `const VectorX<double>& tau = rnea(model, data, q, v, a);`
 */
template <typename S>
const VectorX<Nd<S>>& rnea(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                           const VectorX<Nd<S>>& q, const VectorX<Nd<S>>& v,
                           const VectorX<Nd<S>>& a);
//! Floating base: returns (base wrench, joint torques), nv() entries.
template <typename S>
const VectorX<Nd<S>>& rnea(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                           const Isometry3<Nd<S>>& basePose, const MotionVector<Nd<S>>& baseTwist,
                           const MotionVector<Nd<S>>& baseAcceleration, const VectorX<Nd<S>>& q,
                           const VectorX<Nd<S>>& v, const VectorX<Nd<S>>& a);

//! h(q, v): Coriolis, centrifugal and gravity forces (rnea with a = 0 and no external forces).
template <typename S>
const VectorX<Nd<S>>& nonLinearEffects(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                                       const VectorX<Nd<S>>& q, const VectorX<Nd<S>>& v);
template <typename S>
const VectorX<Nd<S>>& nonLinearEffects(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                                       const Isometry3<Nd<S>>& basePose,
                                       const MotionVector<Nd<S>>& baseTwist,
                                       const VectorX<Nd<S>>& q, const VectorX<Nd<S>>& v);

//! g(q): the generalised gravity forces (rnea with v = a = 0 and no external forces).
template <typename S>
const VectorX<Nd<S>>& computeGravityTerms(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                                          const VectorX<Nd<S>>& q);
template <typename S>
const VectorX<Nd<S>>& computeGravityTerms(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                                          const Isometry3<Nd<S>>& basePose,
                                          const VectorX<Nd<S>>& q);

}  // namespace rbd
}  // namespace ct

#include "Rnea-impl.h"

// The instances compiled in libct_rbd (model/InstantiatedScalars.h).
#define CT_RBD_RNEA_INSTANCES(T, S)                                                             \
    T const VectorX<S>& rnea(const RigidBodyModel<S>&, RigidBodyData<S>&, const VectorX<S>&,    \
                             const VectorX<S>&, const VectorX<S>&);                             \
    T const VectorX<S>& rnea(const RigidBodyModel<S>&, RigidBodyData<S>&, const Isometry3<S>&,  \
                             const MotionVector<S>&, const MotionVector<S>&, const VectorX<S>&, \
                             const VectorX<S>&, const VectorX<S>&);                             \
    T const VectorX<S>& nonLinearEffects(const RigidBodyModel<S>&, RigidBodyData<S>&,           \
                                         const VectorX<S>&, const VectorX<S>&);                 \
    T const VectorX<S>& nonLinearEffects(const RigidBodyModel<S>&, RigidBodyData<S>&,           \
                                         const Isometry3<S>&, const MotionVector<S>&,           \
                                         const VectorX<S>&, const VectorX<S>&);                 \
    T const VectorX<S>& computeGravityTerms(const RigidBodyModel<S>&, RigidBodyData<S>&,        \
                                            const VectorX<S>&);                                 \
    T const VectorX<S>& computeGravityTerms(const RigidBodyModel<S>&, RigidBodyData<S>&,        \
                                            const Isometry3<S>&, const VectorX<S>&);
namespace ct {
namespace rbd {
CT_RBD_FOR_EACH_SCALAR(CT_RBD_RNEA_INSTANCES, extern template)
}  // namespace rbd
}  // namespace ct
