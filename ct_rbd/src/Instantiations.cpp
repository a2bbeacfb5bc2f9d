// The rigid-body model, its data and the algorithms for the three scalars of
// model/InstantiatedScalars.h, compiled once; each header declares them extern.
#include <ct/rbd/algorithm/Aba.h>
#include <ct/rbd/algorithm/Crba.h>
#include <ct/rbd/algorithm/Kinematics.h>
#include <ct/rbd/algorithm/Rnea.h>
#include <ct/rbd/model/RigidBodyData.h>
#include <ct/rbd/model/RigidBodyModel.h>

namespace ct {
namespace rbd {

CT_RBD_FOR_EACH_SCALAR(CT_RBD_MODEL_INSTANCES, template)
CT_RBD_FOR_EACH_SCALAR(CT_RBD_DATA_INSTANCES, template)
CT_RBD_FOR_EACH_SCALAR(CT_RBD_KINEMATICS_INSTANCES, template)
CT_RBD_FOR_EACH_SCALAR(CT_RBD_RNEA_INSTANCES, template)
CT_RBD_FOR_EACH_SCALAR(CT_RBD_CRBA_INSTANCES, template)
CT_RBD_FOR_EACH_SCALAR(CT_RBD_ABA_INSTANCES, template)

}  // namespace rbd
}  // namespace ct
