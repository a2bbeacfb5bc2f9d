#include <ct/optcon/common/MatrixChecks.h>

#include <algorithm>
#include <sstream>

#include <Eigen/Eigenvalues>

#include <ct/core/common/Error.h>

namespace ct {
namespace optcon {

void checkWeight(const Eigen::Ref<const Eigen::MatrixXd>& W, double minEigenvalue,
                 const std::string& where, const std::string& what) {
    std::ostringstream os;
    os << where << ": weight " << what;
    if (W.rows() != W.cols()) {
        os << " must be square, got " << W.rows() << " x " << W.cols();
        throw ct::Error(os.str());
    }
    if (!W.allFinite()) {
        os << " has non-finite entries";
        throw ct::Error(os.str());
    }
    if (W.size() == 0)
        return;
    const double scale = std::max(1.0, W.cwiseAbs().maxCoeff());
    if ((W - W.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) {
        os << " must be symmetric";
        throw ct::Error(os.str());
    }
    const double lambdaMin =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(W, Eigen::EigenvaluesOnly)
            .eigenvalues()
            .minCoeff();
    // A semi-definite weight may be singular up to rounding.
    const double tolerance = minEigenvalue > 0.0 ? 0.0 : 1e-12 * scale;
    if (lambdaMin < minEigenvalue - tolerance) {
        os << " must be positive " << (minEigenvalue > 0.0 ? "definite" : "semi-definite")
           << ", its smallest eigenvalue is " << lambdaMin;
        throw ct::Error(os.str());
    }
}

}  // namespace optcon
}  // namespace ct
