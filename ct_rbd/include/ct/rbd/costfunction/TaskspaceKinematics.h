#pragma once

#include <string>

#include "../algorithm/Kinematics.h"
#include "../spatial/Rotations.h"

namespace ct {
namespace rbd {

/**
 * @brief The pose of one frame as a function of a system state, on double and on the tracing
 * scalar: the shared part of the task-space cost terms.
 *
 * The state layout is that of FixBaseFDSystem (q first) or FloatingBaseFDSystem (Euler XYZ, base
 * position, then q). jacobianInState() gives d(frame position)/dx and d(frame rotation)/dx as
 * world-aligned rows over the state's configuration entries.
 * Usage: `TaskspaceKinematics k(model, "ee"); Isometry3<double> T = k.pose(x);`
 */
class TaskspaceKinematics {
public:
    TaskspaceKinematics(const RigidBodyModel<double>& model, const std::string& frame);
    TaskspaceKinematics(const TaskspaceKinematics& other);

    //! The frame's world pose at state x (any scalar the model was prepared for).
    template <typename Derived>
    Isometry3<typename Derived::Scalar> pose(const Eigen::MatrixBase<Derived>& x) const;

    /**
     * 6 x (configuration size) rows (angular; linear) of the frame's world-aligned Jacobian with
     * respect to the state's configuration entries (q, or Euler angles, base position and q).
     */
    Eigen::MatrixXd jacobianInState(const Eigen::VectorXd& x) const;

    //! Throws unless a state of stateDim entries holds the configuration.
    void checkStateDim(int stateDim, const std::string& where) const {
        if (stateDim < configurationDim())
            throw ct::Error(where + ": the state dimension " + std::to_string(stateDim) +
                            " is smaller than the robot's configuration (" +
                            std::to_string(configurationDim()) + ")");
    }
    int configurationDim() const { return model_.nJoints() + (model_.floatingBase() ? 6 : 0); }
    const RigidBodyModel<double>& model() const { return model_; }
    const std::string& frameName() const { return frameName_; }

private:
    template <typename S>
    Isometry3<S> poseWith(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                          const VectorX<S>& config) const;

    RigidBodyModel<double> model_;
    RigidBodyModel<core::ADCGScalar> tracedModel_;
    mutable RigidBodyData<double> data_;
    mutable RigidBodyData<core::ADCGScalar> tracedData_;
    std::string frameName_;
    int frame_;
};

}  // namespace rbd
}  // namespace ct

#include "TaskspaceKinematics-impl.h"
