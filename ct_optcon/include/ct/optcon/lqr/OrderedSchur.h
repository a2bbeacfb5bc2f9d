#pragma once

#include <Eigen/Core>

namespace ct {
namespace optcon {

/**
 * @brief The real Schur form M = U T U' with the eigenvalues of negative real part ordered first
 * (LAPACK dgees with an eigenvalue selector); returns how many there are.
 * Usage: `int numStable = orderedRealSchur(H, U);`
 */
int orderedRealSchur(const Eigen::MatrixXd& M, Eigen::MatrixXd& U);

}  // namespace optcon
}  // namespace ct
