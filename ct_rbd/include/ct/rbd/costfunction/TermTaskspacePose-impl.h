#pragma once

#include <ct/optcon/common/MatrixChecks.h>

namespace ct {
namespace rbd {

template <int STATE_DIM, int CONTROL_DIM>
TermTaskspacePose<STATE_DIM, CONTROL_DIM>::TermTaskspacePose(
    const RigidBodyModel<double>& model, const std::string& frame, const Eigen::Matrix3d& Qposition,
    const Eigen::Matrix3d& Qrotation, const Isometry3<double>& reference, int stateDim,
    int controlDim, const std::string& name)
    : Base(stateDim, controlDim, name), kinematics_(model, frame), Qp_(Qposition), QR_(Qrotation) {
    const std::string where = "TermTaskspacePose '" + name + "'";
    optcon::checkWeight(Qposition, 0.0, where, "Qposition");
    optcon::checkWeight(Qrotation, 0.0, where, "Qrotation");
    kinematics_.checkStateDim(stateDim, where);
    setReference(reference);
}

template <int STATE_DIM, int CONTROL_DIM>
void TermTaskspacePose<STATE_DIM, CONTROL_DIM>::setReference(const Isometry3<double>& reference) {
    core::checkFinite(reference.matrix(), "TermTaskspacePose::setReference", "reference");
    const Eigen::Matrix3d& R = reference.linear();
    if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-9 || R.determinant() < 0)
        throw ct::Error(
            "TermTaskspacePose::setReference: the reference rotation is not a rotation");
    reference_ = reference;
}

template <int STATE_DIM, int CONTROL_DIM>
template <typename S>
S TermTaskspacePose<STATE_DIM, CONTROL_DIM>::value(const Isometry3<S>& T, const Vector3<S>& pRef,
                                                   const Matrix3<S>& RRef) const {
    const Vector3<S> ep = T.translation() - pRef;
    const Matrix3<S> D = RRef.transpose() * T.linear();
    Vector3<S> eR;
    eR << S(0.5) * (D(2, 1) - D(1, 2)), S(0.5) * (D(0, 2) - D(2, 0)), S(0.5) * (D(1, 0) - D(0, 1));
    S out(0);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            if (Qp_(i, j) != 0.0)
                out += S(Qp_(i, j)) * ep(i) * ep(j);
            if (QR_(i, j) != 0.0)
                out += S(QR_(i, j)) * eR(i) * eR(j);
        }
    return out;
}

template <int STATE_DIM, int CONTROL_DIM>
double TermTaskspacePose<STATE_DIM, CONTROL_DIM>::evaluateLocal(const StateVectorT& x,
                                                                const ControlVectorT&, double) {
    return value<double>(kinematics_.pose(x), reference_.translation(), reference_.linear());
}

template <int STATE_DIM, int CONTROL_DIM>
void TermTaskspacePose<STATE_DIM, CONTROL_DIM>::parameters(double, double* p) const {
    for (int i = 0; i < 3; ++i)
        p[i] = reference_.translation()(i);
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i)
            p[3 + 3 * j + i] = reference_.linear()(i, j);
}

template <int STATE_DIM, int CONTROL_DIM>
core::ADCGScalar TermTaskspacePose<STATE_DIM, CONTROL_DIM>::evaluateTraced(
    const TracedState& x, const TracedControl&, const TracedVector& p) const {
    using T = core::ADCGScalar;
    Vector3<T> pRef;
    Matrix3<T> RRef;
    for (int i = 0; i < 3; ++i)
        pRef(i) = p(i);
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i)
            RRef(i, j) = p(3 + 3 * j + i);
    return value<T>(kinematics_.pose(x), pRef, RRef);
}

}  // namespace rbd
}  // namespace ct
