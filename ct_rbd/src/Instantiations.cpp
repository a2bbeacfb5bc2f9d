// The rigid-body algorithms for double, compiled once.
#include <ct/rbd/Instantiations.h>

namespace ct {
namespace rbd {

template class RigidBodyModel<double>;
template struct RigidBodyData<double>;
CT_RBD_ALGORITHMS(template, double)

}  // namespace rbd
}  // namespace ct
