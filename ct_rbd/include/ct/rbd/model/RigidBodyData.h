#pragma once

#include <vector>

#include "RigidBodyModel.h"

namespace ct {
namespace rbd {

/**
 * @brief The workspace of the rigid-body algorithms for one model: the data half of the
 * model/data split.
 *
 * Everything an algorithm writes lives here, sized once at construction, so the algorithms
 * allocate nothing for double. Per body i (coordinates of body i): Xup (from the parent),
 * X0 (from the world), velocity v, acceleration a, force f, articulated or composite inertias.
 * Usage: `RigidBodyData<double> data(model); const auto& tau = rnea(model, data, q, v, a);`
 */
template <typename S = double>
struct RigidBodyData {
    explicit RigidBodyData(const RigidBodyModel<S>& model)
        : Xup(model.nBodies()),
          X0(model.nBodies()),
          v(model.nBodies(), MotionVector<S>::Zero()),
          a(model.nBodies(), MotionVector<S>::Zero()),
          c(model.nBodies(), MotionVector<S>::Zero()),
          f(model.nBodies(), ForceVector<S>::Zero()),
          fext(model.nBodies(), ForceVector<S>::Zero()),
          pA(model.nBodies(), ForceVector<S>::Zero()),
          U(model.nBodies(), Vector6<S>::Zero()),
          IA(model.nBodies(), Matrix6<S>::Zero()),
          Dinv(model.nBodies(), S(0)),
          u(model.nBodies(), S(0)),
          tau(VectorX<S>::Zero(model.nv())),
          ddq(VectorX<S>::Zero(model.nv())),
          M(MatrixX<S>::Zero(model.nv(), model.nv())),
          J(MatrixX<S>::Zero(6, model.nv())),
          zeroJoints(VectorX<S>::Zero(model.nJoints())),
          nBodies(model.nBodies()),
          nv(model.nv()) {}

    //! Sets every external force to zero.
    void clearExternalForces() {
        for (auto& fe : fext)
            fe.setZero();
    }

    std::vector<SpatialTransform<S>> Xup;
    std::vector<SpatialTransform<S>> X0;
    std::vector<MotionVector<S>> v, a, c;
    std::vector<ForceVector<S>> f;
    //! External spatial forces on each body, in that body's coordinates (see addExternalForce).
    std::vector<ForceVector<S>> fext;
    std::vector<ForceVector<S>> pA;
    std::vector<Vector6<S>> U;
    //! Articulated-body inertias (ABA) or composite-rigid-body inertias (CRBA).
    std::vector<Matrix6<S>> IA;
    std::vector<S> Dinv, u;
    //! Generalised forces (RNEA, nonlinear effects, gravity terms).
    VectorX<S> tau;
    //! Generalised accelerations (ABA).
    VectorX<S> ddq;
    //! The joint-space mass matrix (CRBA), symmetric and complete.
    MatrixX<S> M;
    //! The last frame Jacobian.
    MatrixX<S> J;
    //! Zero joint velocities and accelerations, for the terms that need them (never written).
    const VectorX<S> zeroJoints;
    int nBodies;
    int nv;
};

}  // namespace rbd
}  // namespace ct

// The instances compiled in libct_rbd (InstantiatedScalars.h).
#define CT_RBD_DATA_INSTANCES(T, S) T struct RigidBodyData<S>;
namespace ct {
namespace rbd {
CT_RBD_FOR_EACH_SCALAR(CT_RBD_DATA_INSTANCES, extern template)
}  // namespace rbd
}  // namespace ct
