#pragma once

#include <ct/core/derivatives/codegen/ADCGScalar.h>
#include <type_traits>

namespace ct {
namespace rbd {

inline TaskspaceKinematics::TaskspaceKinematics(const RigidBodyModel<double>& model,
                                                const std::string& frame)
    : model_(model),
      tracedModel_(model.cast<core::ADCGScalar>()),
      data_(model_),
      tracedData_(tracedModel_),
      frameName_(frame),
      frame_(model.frameId(frame)) {}

inline TaskspaceKinematics::TaskspaceKinematics(const TaskspaceKinematics& other)
    : model_(other.model_),
      tracedModel_(other.tracedModel_),
      data_(model_),
      tracedData_(tracedModel_),
      frameName_(other.frameName_),
      frame_(other.frame_) {}

template <typename S>
Isometry3<S> TaskspaceKinematics::poseWith(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                                           const VectorX<S>& config) const {
    const int n = model.nJoints();
    if (model.floatingBase()) {
        Isometry3<S> base = Isometry3<S>::Identity();
        base.linear() = rotationFromEulerXYZ(Vector3<S>(config.template head<3>()));
        base.translation() = config.template segment<3>(3);
        forwardKinematics(model, data, base, VectorX<S>(config.segment(6, n)));
    } else {
        forwardKinematics(model, data, VectorX<S>(config.head(n)));
    }
    return framePose(model, data, frame_);
}

template <typename Derived>
Isometry3<typename Derived::Scalar> TaskspaceKinematics::pose(
    const Eigen::MatrixBase<Derived>& x) const {
    using S = typename Derived::Scalar;
    const int c = configurationDim();
    if (x.size() < c)
        throw ct::Error("TaskspaceKinematics: the state has " + std::to_string(x.size()) +
                        " entries, fewer than the " + std::to_string(c) + " configuration entries");
    const VectorX<S> config = x.head(c);
    if constexpr (std::is_same<S, double>::value)
        return poseWith(model_, data_, config);
    else
        return poseWith(tracedModel_, tracedData_, config);
}

inline Eigen::MatrixXd TaskspaceKinematics::jacobianInState(const Eigen::VectorXd& x) const {
    const int n = model_.nJoints();
    if (!model_.floatingBase())
        return frameJacobian(model_, data_, Eigen::VectorXd(x.head(n)), frame_);
    const Vector3<double> euler = x.head<3>();
    Isometry3<double> base = Isometry3<double>::Identity();
    base.linear() = rotationFromEulerXYZ(euler);
    base.translation() = x.segment<3>(3);
    const Eigen::MatrixXd& J =
        frameJacobian(model_, data_, base, Eigen::VectorXd(x.segment(6, n)), frame_);
    // (Euler, position) -> base twist: w_B = T(e) e', v_B = R^T p'.
    Eigen::MatrixXd out(6, 6 + n);
    out.leftCols<3>() = J.leftCols<3>() * bodyRatesFromEulerRatesXYZ(euler);
    out.middleCols<3>(3) = J.middleCols<3>(3) * base.linear().transpose();
    out.rightCols(n) = J.rightCols(n);
    return out;
}

}  // namespace rbd
}  // namespace ct
