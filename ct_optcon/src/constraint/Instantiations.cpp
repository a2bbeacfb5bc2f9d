// Explicit instantiations of the constraint containers for dynamic sizes (the headers declare
// them extern), so that users of models known only at run time compile them once.
#include <ct/optcon/constraint/ConstraintContainerAD.h>
#include <ct/optcon/constraint/ConstraintContainerAnalytical.h>

namespace ct {
namespace optcon {

constexpr int Dyn = Eigen::Dynamic;
template class ConstraintContainerBase<Dyn, Dyn>;
template class ConstraintContainerAnalytical<Dyn, Dyn>;
template class ConstraintContainerAD<Dyn, Dyn>;

}  // namespace optcon
}  // namespace ct
