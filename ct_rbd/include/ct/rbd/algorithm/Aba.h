#pragma once

#include "Kinematics.h"

namespace ct {
namespace rbd {

/**
 * @brief Forward dynamics by the articulated-body algorithm (Featherstone, RBDA 7.3).
 *
 * qdd = M(q)^-1 (tau - h(q, v) + sum_i J_i^T fext_i) in O(n): articulated inertias
 * IA_parent += Xup^T (IA - U D^-1 U^T) Xup, then a_i = Xup_i a_parent + c_i + S_i qdd_i.
 * The floating base solves IA_0 a_0 = -pA_0 first (RBDA 9.4). Branch-free, so AD and codegen
 * trace it. Usage: `const VectorX<double>& qdd = aba(model, data, q, v, tau);`
 */
template <typename S>
const VectorX<Nd<S>>& aba(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                          const VectorX<Nd<S>>& q, const VectorX<Nd<S>>& v,
                          const VectorX<Nd<S>>& tau);
//! Floating base: returns (base acceleration, joint accelerations), nv() entries; `baseWrench`
//! is an applied wrench on the base in base coordinates.
template <typename S>
const VectorX<Nd<S>>& aba(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                          const Isometry3<Nd<S>>& basePose, const MotionVector<Nd<S>>& baseTwist,
                          const VectorX<Nd<S>>& q, const VectorX<Nd<S>>& v,
                          const VectorX<Nd<S>>& tau,
                          const ForceVector<Nd<S>>& baseWrench = ForceVector<S>::Zero());

namespace detail {
//! x = A^-1 b for a symmetric positive-definite 6 x 6 A, by Cholesky without pivoting or
//! branches on values (so tracing scalars go through it).
template <typename S>
Vector6<S> solveSpd6(const Matrix6<S>& A, const Vector6<S>& b);
}  // namespace detail

}  // namespace rbd
}  // namespace ct

#include "Aba-impl.h"

// The instances compiled in libct_rbd (model/InstantiatedScalars.h).
#define CT_RBD_ABA_INSTANCES(T, S)                                                            \
    T const VectorX<S>& aba(const RigidBodyModel<S>&, RigidBodyData<S>&, const VectorX<S>&,   \
                            const VectorX<S>&, const VectorX<S>&);                            \
    T const VectorX<S>& aba(const RigidBodyModel<S>&, RigidBodyData<S>&, const Isometry3<S>&, \
                            const MotionVector<S>&, const VectorX<S>&, const VectorX<S>&,     \
                            const VectorX<S>&, const ForceVector<S>&);
namespace ct {
namespace rbd {
CT_RBD_FOR_EACH_SCALAR(CT_RBD_ABA_INSTANCES, extern template)
}  // namespace rbd
}  // namespace ct
