// The rigid-body algorithms for double, compiled once.
#include <ct/rbd/Instantiations.h>

namespace ct {
namespace rbd {

template class RigidBodyModel<double>;
template struct RigidBodyData<double>;
CT_RBD_ALGORITHMS(template, double)
template class RigidBodyModel<core::ADScalar>;
template struct RigidBodyData<core::ADScalar>;
CT_RBD_ALGORITHMS(template, core::ADScalar)
template class RigidBodyModel<core::ADCGScalar>;
template struct RigidBodyData<core::ADCGScalar>;
CT_RBD_ALGORITHMS(template, core::ADCGScalar)

}  // namespace rbd
}  // namespace ct
