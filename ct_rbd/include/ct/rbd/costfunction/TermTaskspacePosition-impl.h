#pragma once

#include <ct/optcon/common/MatrixChecks.h>

namespace ct {
namespace rbd {

template <int STATE_DIM, int CONTROL_DIM>
TermTaskspacePosition<STATE_DIM, CONTROL_DIM>::TermTaskspacePosition(
    const RigidBodyModel<double>& model, const std::string& frame, const Eigen::Matrix3d& Q,
    const Eigen::Vector3d& reference, int stateDim, int controlDim, const std::string& name)
    : Base(stateDim, controlDim, name), kinematics_(model, frame), Q_(Q) {
    const std::string where = "TermTaskspacePosition '" + name + "'";
    optcon::checkWeight(Q, 0.0, where, "Q");
    kinematics_.checkStateDim(stateDim, where);
    setReference(reference);
}

template <int STATE_DIM, int CONTROL_DIM>
void TermTaskspacePosition<STATE_DIM, CONTROL_DIM>::setReference(const Eigen::Vector3d& reference) {
    core::checkFinite(reference, "TermTaskspacePosition::setReference", "reference");
    reference_ = reference;
}

template <int STATE_DIM, int CONTROL_DIM>
double TermTaskspacePosition<STATE_DIM, CONTROL_DIM>::evaluateLocal(const StateVectorT& x,
                                                                    const ControlVectorT&, double) {
    const Eigen::Vector3d e = kinematics_.pose(x).translation() - reference_;
    return e.dot(Q_ * e);
}

template <int STATE_DIM, int CONTROL_DIM>
void TermTaskspacePosition<STATE_DIM, CONTROL_DIM>::addQuadraticApproximation(const StateVectorT& x,
                                                                              const ControlVectorT&,
                                                                              double, double weight,
                                                                              ApproximationT& a) {
    const Eigen::Vector3d e = kinematics_.pose(x).translation() - reference_;
    const int c = kinematics_.configurationDim();
    const Eigen::MatrixXd Jp = kinematics_.jacobianInState(Eigen::VectorXd(x)).bottomRows<3>();
    a.value += weight * e.dot(Q_ * e);
    a.lx.head(c) += 2.0 * weight * Jp.transpose() * (Q_ * e);
    a.lxx.topLeftCorner(c, c) += 2.0 * weight * Jp.transpose() * Q_ * Jp;
}

template <int STATE_DIM, int CONTROL_DIM>
void TermTaskspacePosition<STATE_DIM, CONTROL_DIM>::parameters(double, double* p) const {
    for (int i = 0; i < 3; ++i)
        p[i] = reference_(i);
}

template <int STATE_DIM, int CONTROL_DIM>
core::ADCGScalar TermTaskspacePosition<STATE_DIM, CONTROL_DIM>::evaluateTraced(
    const TracedState& x, const TracedControl&, const TracedVector& p) const {
    using T = core::ADCGScalar;
    const Vector3<T> pos = kinematics_.pose(x).translation();
    Vector3<T> e;
    for (int i = 0; i < 3; ++i)
        e(i) = pos(i) - p(i);
    T value(0);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (Q_(i, j) != 0.0)
                value += T(Q_(i, j)) * e(i) * e(j);
    return value;
}

}  // namespace rbd
}  // namespace ct
