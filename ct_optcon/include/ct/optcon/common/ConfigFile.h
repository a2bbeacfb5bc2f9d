#pragma once

#include <Eigen/Core>
#include <boost/property_tree/ptree.hpp>
#include <string>

namespace ct {
namespace optcon {

/**
 * @brief Reads a settings file as INFO (Boost.PropertyTree's format, the original toolbox's), or
 * as JSON when its name ends in .json. A missing or malformed file throws a ct::Error naming the
 * file (and the line for parse errors). Usage: `auto tree = readConfigFile("cost.info");`
 */
boost::property_tree::ptree readConfigFile(const std::string& filename);

/**
 * @brief Parses a matrix block of sparse entries `(row,col) value` and an optional `scaling`
 * factor into a rows x cols matrix (other entries zero). An entry outside the matrix, a key that
 * is not an entry, or a value that is not a finite number throws a ct::Error naming the file,
 * the block and the key. Usage: `Q = readSparseMatrix(tree.get_child("Q"), 2, 2, where);`
 */
Eigen::MatrixXd readSparseMatrix(const boost::property_tree::ptree& block, int rows, int cols,
                                 const std::string& where);

//! A finite number, or a ct::Error "<where>: expected a finite number, got '<text>'".
double parseNumber(const std::string& text, const std::string& where);

}  // namespace optcon
}  // namespace ct
