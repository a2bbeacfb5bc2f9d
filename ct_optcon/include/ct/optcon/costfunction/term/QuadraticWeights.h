#pragma once

#include <Eigen/Core>
#include <boost/property_tree/ptree.hpp>
#include <string>

namespace ct {
namespace optcon {

/**
 * @brief The weights of a quadratic cost term as a settings file gives them: Q (n x n) and R
 * (m x m), required and positive semi-definite, and the references x_des, u_des (zero if absent).
 *
 * Read from a term's `weights` block by readQuadraticWeights, which both the cost-function loader
 * and TermQuadratic::loadConfigFile use. Usage:
 * `auto w = readQuadraticWeights(block.get_child("weights"), 2, 1, where, "quadratic");`
 */
struct QuadraticWeights {
    Eigen::MatrixXd Q, R;
    Eigen::VectorXd x_des, u_des;
};

/**
 * Reads Q, R, x_des and u_des (sparse entries, readSparseMatrix) from a `weights` block for n
 * states and m controls. An unknown key, a missing Q or R, a bad entry, or a Q or R that is not
 * symmetric positive semi-definite throws a ct::Error "<where>, key 'weights.<key>': ...";
 * `kind` names the term in the last of these ("quadratic term").
 */
QuadraticWeights readQuadraticWeights(const boost::property_tree::ptree& weights, int n, int m,
                                      const std::string& where, const std::string& kind);

}  // namespace optcon
}  // namespace ct
