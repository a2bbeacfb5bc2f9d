#pragma once

// The double, AD and codegen-tracing instantiations of the rigid-body algorithms live in
// libct_rbd; including files only declare them, which keeps their compile times short.
#include <ct/core/derivatives/ADScalar.h>
#include <ct/core/derivatives/codegen/ADCGScalar.h>

#include "algorithm/Aba.h"
#include "algorithm/Crba.h"
#include "algorithm/Kinematics.h"
#include "algorithm/Rnea.h"

// CT_RBD_ALGORITHMS(extern template, S) declares, CT_RBD_ALGORITHMS(template, S) defines.
#define CT_RBD_ALGORITHMS(T, S)                                                                  \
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
                            const Vector3<S>&);                                                  \
    T const VectorX<S>& rnea(const RigidBodyModel<S>&, RigidBodyData<S>&, const VectorX<S>&,     \
                             const VectorX<S>&, const VectorX<S>&);                              \
    T const VectorX<S>& rnea(const RigidBodyModel<S>&, RigidBodyData<S>&, const Isometry3<S>&,   \
                             const MotionVector<S>&, const MotionVector<S>&, const VectorX<S>&,  \
                             const VectorX<S>&, const VectorX<S>&);                              \
    T const VectorX<S>& nonLinearEffects(const RigidBodyModel<S>&, RigidBodyData<S>&,            \
                                         const VectorX<S>&, const VectorX<S>&);                  \
    T const VectorX<S>& nonLinearEffects(const RigidBodyModel<S>&, RigidBodyData<S>&,            \
                                         const Isometry3<S>&, const MotionVector<S>&,            \
                                         const VectorX<S>&, const VectorX<S>&);                  \
    T const VectorX<S>& computeGravityTerms(const RigidBodyModel<S>&, RigidBodyData<S>&,         \
                                            const VectorX<S>&);                                  \
    T const VectorX<S>& computeGravityTerms(const RigidBodyModel<S>&, RigidBodyData<S>&,         \
                                            const Isometry3<S>&, const VectorX<S>&);             \
    T const MatrixX<S>& crba(const RigidBodyModel<S>&, RigidBodyData<S>&, const VectorX<S>&);    \
    T const VectorX<S>& aba(const RigidBodyModel<S>&, RigidBodyData<S>&, const VectorX<S>&,      \
                            const VectorX<S>&, const VectorX<S>&);                               \
    T const VectorX<S>& aba(const RigidBodyModel<S>&, RigidBodyData<S>&, const Isometry3<S>&,    \
                            const MotionVector<S>&, const VectorX<S>&, const VectorX<S>&,        \
                            const VectorX<S>&, const ForceVector<S>&);

namespace ct {
namespace rbd {
extern template class RigidBodyModel<double>;
extern template struct RigidBodyData<double>;
CT_RBD_ALGORITHMS(extern template, double)
extern template class RigidBodyModel<core::ADScalar>;
extern template struct RigidBodyData<core::ADScalar>;
CT_RBD_ALGORITHMS(extern template, core::ADScalar)
extern template class RigidBodyModel<core::ADCGScalar>;
extern template struct RigidBodyData<core::ADCGScalar>;
CT_RBD_ALGORITHMS(extern template, core::ADCGScalar)
}  // namespace rbd
}  // namespace ct
