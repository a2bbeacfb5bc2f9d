#pragma once

#include <string>

#include <Eigen/Core>

namespace ct {
namespace optcon {

/**
 * @brief Throws a ct::Error unless W is finite, square, symmetric (to 1e-9 relative) and its
 * smallest eigenvalue is >= minEigenvalue (0: positive semi-definite; > 0: positive definite).
 *
 * Compiled once in libct_optcon: the eigen-decomposition it needs is not instantiated again in
 * every file that constructs a cost term.
 * Usage: `checkWeight(Q, 0.0, "TermQuadratic", "Q");`
 */
void checkWeight(const Eigen::Ref<const Eigen::MatrixXd>& W, double minEigenvalue,
                 const std::string& where, const std::string& what);

}  // namespace optcon
}  // namespace ct
