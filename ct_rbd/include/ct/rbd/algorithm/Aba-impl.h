#pragma once

#include <cmath>

#include "Rnea.h"

namespace ct {
namespace rbd {
namespace detail {

template <typename S>
Vector6<S> solveSpd6(const Matrix6<S>& A, const Vector6<S>& b) {
    using std::sqrt;
    Matrix6<S> L = Matrix6<S>::Zero();
    for (int j = 0; j < 6; ++j) {
        S d = A(j, j);
        for (int k = 0; k < j; ++k)
            d -= L(j, k) * L(j, k);
        L(j, j) = sqrt(d);
        for (int i = j + 1; i < 6; ++i) {
            S s = A(i, j);
            for (int k = 0; k < j; ++k)
                s -= L(i, k) * L(j, k);
            L(i, j) = s / L(j, j);
        }
    }
    Vector6<S> y;
    for (int i = 0; i < 6; ++i) {
        S s = b(i);
        for (int k = 0; k < i; ++k)
            s -= L(i, k) * y(k);
        y(i) = s / L(i, i);
    }
    Vector6<S> x;
    for (int i = 5; i >= 0; --i) {
        S s = y(i);
        for (int k = i + 1; k < 6; ++k)
            s -= L(k, i) * x(k);
        x(i) = s / L(i, i);
    }
    return x;
}

//! The three passes of ABA after data.X0[0] and data.v[0] are set; returns the root's
//! articulated inertia and bias in data.IA[0], data.pA[0].
template <typename S>
void abaPasses(const RigidBodyModel<S>& model, RigidBodyData<S>& data, const VectorX<Nd<S>>& q,
               const VectorX<Nd<S>>& v, const VectorX<Nd<S>>& tau) {
    computeTransforms(model, data, q);
    const int n = model.nBodies();
    const Matrix6<S>& I0 = model.inertiaMatrix(0);
    data.IA[0] = I0;
    data.pA[0] = crossForce(data.v[0], ForceVector<S>(I0 * data.v[0])) - data.fext[0];
    for (int i = 1; i < n; ++i) {
        const int p = model.parent(i);
        const MotionVector<S> vJ = model.motionSubspace(i) * v(i - 1);
        data.v[i] = data.Xup[i].applyMotion(data.v[p]) + vJ;
        data.c[i] = crossMotion(data.v[i], vJ);
        const Matrix6<S>& I = model.inertiaMatrix(i);
        data.IA[i] = I;
        data.pA[i] = crossForce(data.v[i], ForceVector<S>(I * data.v[i])) - data.fext[i];
    }
    for (int i = n - 1; i > 0; --i) {
        const MotionVector<Nd<S>>& Si = model.motionSubspace(i);
        data.U[i] = data.IA[i] * Si;
        data.Dinv[i] = S(1) / Si.dot(data.U[i]);
        data.u[i] = tau(i - 1) - Si.dot(data.pA[i]);
        const int p = model.parent(i);
        if (p == 0 && !model.floatingBase())
            continue;
        // IA - U D^-1 U^T, symmetric: each distinct entry once.
        Matrix6<S> Ia;
        const Vector6<S> UD = data.U[i] * data.Dinv[i];
        for (int r = 0; r < 6; ++r)
            for (int c = r; c < 6; ++c) {
                const S value = data.IA[i](r, c) - UD(r) * data.U[i](c);
                Ia(r, c) = value;
                Ia(c, r) = value;
            }
        const ForceVector<S> pa =
            data.pA[i] + Ia * data.c[i] + data.U[i] * (data.Dinv[i] * data.u[i]);
        data.IA[p] += data.Xup[i].transformInertiaToParent(Ia);
        data.pA[p] += data.Xup[i].applyTransposeForce(pa);
    }
}

template <typename S>
void abaForwardPass(const RigidBodyModel<S>& model, RigidBodyData<S>& data, int offset) {
    for (int i = 1; i < model.nBodies(); ++i) {
        const MotionVector<S> ap = data.Xup[i].applyMotion(data.a[model.parent(i)]) + data.c[i];
        const S qdd = data.Dinv[i] * (data.u[i] - data.U[i].dot(ap));
        data.ddq(offset + i - 1) = qdd;
        data.a[i] = ap + model.motionSubspace(i) * qdd;
    }
}

}  // namespace detail

template <typename S>
const VectorX<Nd<S>>& aba(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                          const VectorX<Nd<S>>& q, const VectorX<Nd<S>>& v,
                          const VectorX<Nd<S>>& tau) {
    detail::checkBaseType(model, BaseType::Fixed, "aba");
    detail::checkVector(q, model.nJoints(), "aba", "q");
    detail::checkVector(v, model.nJoints(), "aba", "v");
    detail::checkVector(tau, model.nJoints(), "aba", "tau");
    data.X0[0] = SpatialTransform<S>();
    data.v[0].setZero();
    detail::abaPasses(model, data, q, v, tau);
    data.a[0] = -detail::baseGravity(model, data.X0[0]);
    detail::abaForwardPass(model, data, 0);
    return data.ddq;
}

template <typename S>
const VectorX<Nd<S>>& aba(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                          const Isometry3<Nd<S>>& basePose, const MotionVector<Nd<S>>& baseTwist,
                          const VectorX<Nd<S>>& q, const VectorX<Nd<S>>& v,
                          const VectorX<Nd<S>>& tau, const ForceVector<Nd<S>>& baseWrench) {
    detail::checkBaseType(model, BaseType::Floating, "aba");
    detail::checkVector(q, model.nJoints(), "aba", "q");
    detail::checkVector(v, model.nJoints(), "aba", "v");
    detail::checkVector(tau, model.nJoints(), "aba", "tau");
    ct::core::checkFinite(baseTwist, "aba", "base twist");
    ct::core::checkFinite(baseWrench, "aba", "base wrench");
    ct::core::checkFinite(basePose.matrix(), "aba", "base pose");
    data.X0[0] = detail::baseTransform(basePose);
    data.v[0] = baseTwist;
    detail::abaPasses(model, data, q, v, tau);
    // Solve for the base's acceleration relative to free fall, propagate it, then add gravity
    // back to the base (RBDA 9.4).
    const ForceVector<S> bias = baseWrench - data.pA[0];
    data.a[0] = detail::solveSpd6(data.IA[0], Vector6<S>(bias));
    detail::abaForwardPass(model, data, 6);
    data.ddq.template head<6>() = data.a[0] + detail::baseGravity(model, data.X0[0]);
    return data.ddq;
}

}  // namespace rbd
}  // namespace ct
