// DMS for dynamic sizes, compiled once (DmsSolver.h declares these extern).
#include <ct/optcon/dms/DmsSolver.h>

namespace ct {
namespace optcon {
template class ShotIntegrator<Eigen::Dynamic, Eigen::Dynamic>;
template class DmsNlp<Eigen::Dynamic, Eigen::Dynamic>;
template class DmsSolver<Eigen::Dynamic, Eigen::Dynamic>;
}  // namespace optcon
}  // namespace ct
