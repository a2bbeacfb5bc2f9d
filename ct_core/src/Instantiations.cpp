// Explicit instantiations of ct_core's heavy templates for double and Eigen::Dynamic, so that user
// code with run-time sizes links against them instead of compiling them again. Each header declares
// its instances extern; a definition may follow that declaration in the same file ([temp.explicit]).
#include "ct/core/control/PIDController.h"
#include "ct/core/control/StateFeedbackController.h"
#include "ct/core/integration/Integrator.h"
#include "ct/core/systems/discrete/SystemDiscretizer.h"

namespace ct {
namespace core {

template class Integrator<Eigen::Dynamic, double>;
template class SystemDiscretizer<Eigen::Dynamic, Eigen::Dynamic, double>;
template class StateFeedbackController<Eigen::Dynamic, Eigen::Dynamic, double>;
template class DiscreteTrajectoryBase<Eigen::VectorXd, double>;
template class PIDController<double>;

}  // namespace core
}  // namespace ct
