#pragma once

#include <Eigen/Eigenvalues>
#include <sstream>
#include <string>

#include <ct/core/common/Checks.h>
#include <ct/core/common/Error.h>

namespace ct {
namespace optcon {

/**
 * @brief Throws a ct::Error unless W is finite, square, symmetric (to 1e-9 relative) and its
 * smallest eigenvalue is >= minEigenvalue (0: positive semi-definite; > 0: positive definite).
 * Usage: `checkWeight(Q, 0.0, "TermQuadratic", "Q");`
 */
template <typename Derived>
void checkWeight(const Eigen::MatrixBase<Derived>& W, double minEigenvalue,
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
    const Eigen::MatrixXd Wd = W.template cast<double>();
    const double lambdaMin =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Wd, Eigen::EigenvaluesOnly)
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
