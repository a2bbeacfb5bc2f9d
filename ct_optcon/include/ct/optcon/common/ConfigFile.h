#pragma once

#include <Eigen/Core>
#include <boost/property_tree/ptree.hpp>
#include <string>

namespace ct {
namespace optcon {

//! Blocks nested deeper than this are refused (settings files need three or four levels).
constexpr int kMaxConfigNesting = 64;

/**
 * @brief Reads a settings file as INFO (Boost.PropertyTree's format, the original toolbox's), or
 * as JSON when its name ends in .json. A missing, malformed or hostile file throws a ct::Error
 * naming the file (and the line for parse errors): a key given twice in a block, blocks nested
 * deeper than kMaxConfigNesting, a file (with its INFO `#include`s) over a few megabytes, an
 * include of something that is not a regular file (`/dev/zero`) or includes nested over 8 deep.
 * Usage: `auto tree = readConfigFile("cost.info");`
 */
boost::property_tree::ptree readConfigFile(const std::string& filename);

/**
 * @brief readConfigFile's parser on text in memory (INFO, or JSON if `json`); `name` is the
 * file name its errors give. INFO includes are read relative to the working directory, as
 * Boost's parser does. Usage: `auto tree = parseConfigText("a 1\n", false, "<string>");`
 */
boost::property_tree::ptree parseConfigText(const std::string& text, bool json,
                                            const std::string& name);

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
