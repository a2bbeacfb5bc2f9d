// Explicit instantiations for dynamic sizes, so that users of models known only at run time
// (URDF) do not compile the solvers in every translation unit (the headers declare them extern).
#include <ct/optcon/optcon.h>

namespace ct {
namespace optcon {

constexpr int Dyn = Eigen::Dynamic;
template class GNRiccatiSolver<Dyn, Dyn>;
template class RiccatiIPMSolver<Dyn, Dyn>;
template class NLOptConSolver<Dyn, Dyn>;
template class CostFunctionAnalytical<Dyn, Dyn>;
template class CostFunctionAD<Dyn, Dyn>;
template class CARE<Dyn, Dyn>;
template class DARE<Dyn, Dyn>;
template class MPC<NLOptConSolver<Dyn, Dyn>>;

}  // namespace optcon
}  // namespace ct
