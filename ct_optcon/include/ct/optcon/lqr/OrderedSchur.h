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

/**
 * @brief The stabilising solution P of A'P + PA - P G P + Q = 0 (G = B R^-1 B') from the
 * Hamiltonian [A, -G; -Q, -A']: its ordered Schur form (iterative = false) or its matrix sign
 * function (iterative = true); throws a ct::Error when none exists. Used by CARE.
 */
void solveCAREHamiltonian(const Eigen::MatrixXd& A, const Eigen::MatrixXd& G,
                          const Eigen::MatrixXd& Q, bool iterative, Eigen::MatrixXd& P);

}  // namespace optcon
}  // namespace ct
