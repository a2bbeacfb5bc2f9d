#pragma once

#include <ct/core/control/Controller.h>
#include <ct/core/control/PIDController.h>
#include <vector>

#include "../spatial/SpatialTypes.h"

namespace ct {
namespace rbd {

/**
 * @brief Joint-position PID control of a robot's state: one ct::core::PIDController per joint.
 *
 * u_j = k_p e_j + k_i sum(e_j dt) + k_d (v_des,j - v_j), e_j = q_des,j - q_j, with q and v read
 * from the state at positionOffset and velocityOffset (0 and n for a FixBaseFDSystem, 6 and
 * 12 + n for a FloatingBaseFDSystem); inputs beyond the joints are zero.
 * Usage: `JointPositionPIDController<> pid(n, 0, n, n, qDesired, params);`
 */
template <int STATE_DIM = Eigen::Dynamic, int CONTROL_DIM = Eigen::Dynamic>
class JointPositionPIDController : public core::Controller<STATE_DIM, CONTROL_DIM, double> {
public:
    using Base = core::Controller<STATE_DIM, CONTROL_DIM, double>;
    using typename Base::ControlVectorT;
    using typename Base::StateVectorT;
    using PID = core::PIDController<double>;

    JointPositionPIDController(int nJoints, int positionOffset, int velocityOffset, int controlDim,
                               const Eigen::VectorXd& qDesired,
                               const std::vector<PID::parameters_t>& parameters);
    //! The same gains on every joint.
    JointPositionPIDController(int nJoints, int positionOffset, int velocityOffset, int controlDim,
                               const Eigen::VectorXd& qDesired, const PID::parameters_t& parameters)
        : JointPositionPIDController(nJoints, positionOffset, velocityOffset, controlDim, qDesired,
                                     std::vector<PID::parameters_t>(nJoints, parameters)) {}
    JointPositionPIDController* clone() const override {
        return new JointPositionPIDController(*this);
    }

    void setDesiredPosition(const Eigen::VectorXd& qDesired);
    void computeControl(const StateVectorT& x, const double& t, ControlVectorT& u) override;

private:
    int nJoints_, positionOffset_, velocityOffset_, controlDim_;
    std::vector<PID> pids_;
};

}  // namespace rbd
}  // namespace ct

#include "JointPositionPIDController-impl.h"
