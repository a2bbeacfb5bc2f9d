#pragma once

#include "Kinematics.h"

namespace ct {
namespace rbd {

/**
 * @brief The joint-space mass matrix M(q) by the composite-rigid-body algorithm (RBDA 6.2).
 *
 * Composite inertias Ic_parent += Xup^T Ic_i Xup; M_ij = S_i^T (X_j<-i)^T Ic_i S_j along each
 * path to the root. For a floating base M is nv x nv with the base block first; it does not
 * depend on the base pose. Usage: `const MatrixX<double>& M = crba(model, data, q);`
 */
template <typename S>
const MatrixX<S>& crba(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                       const VectorX<Nd<S>>& q);

}  // namespace rbd
}  // namespace ct

#include "Crba-impl.h"

// The instances compiled in libct_rbd (model/InstantiatedScalars.h).
#define CT_RBD_CRBA_INSTANCES(T, S) \
    T const MatrixX<S>& crba(const RigidBodyModel<S>&, RigidBodyData<S>&, const VectorX<S>&);
namespace ct {
namespace rbd {
CT_RBD_FOR_EACH_SCALAR(CT_RBD_CRBA_INSTANCES, extern template)
}  // namespace rbd
}  // namespace ct
