#pragma once

#include <ct/core/common/Checks.h>

namespace ct {
namespace rbd {

template <int STATE_DIM, int CONTROL_DIM>
JointPositionPIDController<STATE_DIM, CONTROL_DIM>::JointPositionPIDController(
    int nJoints, int positionOffset, int velocityOffset, int controlDim,
    const Eigen::VectorXd& qDesired, const std::vector<PID::parameters_t>& parameters)
    : nJoints_(nJoints),
      positionOffset_(positionOffset),
      velocityOffset_(velocityOffset),
      controlDim_(controlDim) {
    const char* where = "JointPositionPIDController";
    if (nJoints < 0 || positionOffset < 0 || velocityOffset < 0 || controlDim < nJoints)
        throw ct::Error(std::string(where) +
                        ": offsets must be >= 0 and the control dimension at least nJoints");
    if (int(parameters.size()) != nJoints)
        throw ct::Error(std::string(where) + ": needs one parameter set per joint, got " +
                        std::to_string(parameters.size()) + " for " + std::to_string(nJoints));
    core::checkDimensionArgument(CONTROL_DIM, controlDim, where, "control dimension");
    for (const auto& p : parameters)
        pids_.emplace_back(p);
    setDesiredPosition(qDesired);
}

template <int STATE_DIM, int CONTROL_DIM>
void JointPositionPIDController<STATE_DIM, CONTROL_DIM>::setDesiredPosition(
    const Eigen::VectorXd& qDesired) {
    core::checkSize(qDesired, nJoints_, "JointPositionPIDController", "qDesired");
    core::checkFinite(qDesired, "JointPositionPIDController", "qDesired");
    for (int j = 0; j < nJoints_; ++j)
        pids_[j].setDesiredState(qDesired(j));
}

template <int STATE_DIM, int CONTROL_DIM>
void JointPositionPIDController<STATE_DIM, CONTROL_DIM>::computeControl(const StateVectorT& x,
                                                                        const double& t,
                                                                        ControlVectorT& u) {
    if (x.size() < positionOffset_ + nJoints_ || x.size() < velocityOffset_ + nJoints_)
        throw ct::Error("JointPositionPIDController: the state has " + std::to_string(x.size()) +
                        " entries, too few for the configured offsets");
    u.setZero(controlDim_);
    for (int j = 0; j < nJoints_; ++j)
        u(j) = pids_[j].computeControl(x(positionOffset_ + j), x(velocityOffset_ + j), t);
}

}  // namespace rbd
}  // namespace ct
