#pragma once

#include <ct/core/common/Checks.h>

namespace ct {
namespace rbd {

template <int STATE_DIM, int CONTROL_DIM>
InverseDynamicsController<STATE_DIM, CONTROL_DIM>::InverseDynamicsController(
    const RigidBodyModel<double>& model, const Eigen::VectorXd& kp, const Eigen::VectorXd& kd)
    : model_(model), data_(model_), kp_(kp), kd_(kd) {
    const char* where = "InverseDynamicsController";
    if (model.floatingBase())
        throw ct::Error(std::string(where) + ": the model must have a fixed base");
    const int n = model.nJoints();
    core::checkSize(kp, n, where, "kp");
    core::checkSize(kd, n, where, "kd");
    if (!kp.allFinite() || !kd.allFinite() || (n > 0 && (kp.minCoeff() <= 0 || kd.minCoeff() <= 0)))
        throw ct::Error(std::string(where) + ": the gains kp and kd must be positive and finite");
    qDes_ = vDes_ = aDes_ = q_ = v_ = a_ = Eigen::VectorXd::Zero(n);
}

template <int STATE_DIM, int CONTROL_DIM>
void InverseDynamicsController<STATE_DIM, CONTROL_DIM>::setReference(const Eigen::VectorXd& qDes,
                                                                     const Eigen::VectorXd& vDes,
                                                                     const Eigen::VectorXd& aDes) {
    const char* where = "InverseDynamicsController::setReference";
    const int n = model_.nJoints();
    core::checkSize(qDes, n, where, "qDes");
    core::checkFinite(qDes, where, "qDes");
    qDes_ = qDes;
    vDes_ = vDes.size() ? vDes : Eigen::VectorXd(Eigen::VectorXd::Zero(n));
    aDes_ = aDes.size() ? aDes : Eigen::VectorXd(Eigen::VectorXd::Zero(n));
    core::checkSize(vDes_, n, where, "vDes");
    core::checkSize(aDes_, n, where, "aDes");
    core::checkFinite(vDes_, where, "vDes");
    core::checkFinite(aDes_, where, "aDes");
}

template <int STATE_DIM, int CONTROL_DIM>
void InverseDynamicsController<STATE_DIM, CONTROL_DIM>::computeControl(const StateVectorT& x,
                                                                       const double&,
                                                                       ControlVectorT& u) {
    const int n = model_.nJoints();
    core::checkSize(x, 2 * n, "InverseDynamicsController", "state");
    q_ = x.head(n);
    v_ = x.segment(n, n);
    a_ = aDes_ + kp_.cwiseProduct(qDes_ - q_) + kd_.cwiseProduct(vDes_ - v_);
    u = rnea(model_, data_, q_, v_, a_);
}

}  // namespace rbd
}  // namespace ct
