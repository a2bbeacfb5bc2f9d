#pragma once

#include <string>
#include <vector>

namespace ct {
namespace rbd {

/**
 * @brief Options of the forward-dynamics systems: actuator dynamics and end-effector forces as
 * inputs.
 *
 * With actuatorDynamics, each joint's torque follows a second-order actuator
 * tau'' = w^2 (u - tau) - 2 zeta w tau', whose (tau, tau') are appended to the state; u is the
 * commanded torque. eeForceFrames adds three inputs per frame: a force in world coordinates
 * acting at the frame's origin. Usage: `FDSystemOptions o; o.eeForceFrames = {"lf_foot"};`
 */
struct FDSystemOptions {
    bool actuatorDynamics = false;
    double actuatorFrequency = 60.0;  //!< w, rad/s
    double actuatorDamping = 1.0;     //!< zeta
    std::vector<std::string> eeForceFrames;
};

}  // namespace rbd
}  // namespace ct
