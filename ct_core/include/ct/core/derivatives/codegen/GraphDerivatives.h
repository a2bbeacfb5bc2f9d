#pragma once

#include <vector>

#include "ExpressionGraph.h"

namespace ct {
namespace core {
namespace codegen {

//! How buildJacobian sweeps the graph: forward (one sweep per input), reverse (one per output),
//! or Auto, which builds both and keeps the one whose Jacobian takes fewer operations.
enum class DifferentiationMode { Auto, Forward, Reverse };

/**
 * @brief The structurally non-zero entries of a Jacobian, each a node of the graph:
 * J(rows[k], cols[k]) = value of nodes[k]. Entries not listed are exactly zero.
 */
struct SparseNodes {
    std::vector<int> rows, cols, nodes;
    std::size_t size() const { return nodes.size(); }
};

/**
 * @brief Adds to `graph` the nodes of J = d outputs / d inputs (inputs 0..numInputs-1 of the
 * graph), by symbolic forward or reverse accumulation on the graph itself; the new nodes reuse
 * existing ones (common sub-expressions) and only structurally non-zero entries are built.
 * Products of local partials are shared by all sweeps; a sweep forms its own derivative only at
 * nodes where paths branch or join, so a chain step costs about one multiplication per entry.
 *
 * Usage: `SparseNodes J = buildJacobian(g, outputs, g.numInputs());`
 */
SparseNodes buildJacobian(ExpressionGraph& graph, const std::vector<int>& outputs, int numInputs,
                          DifferentiationMode mode = DifferentiationMode::Auto);

/**
 * @brief Adds the nodes of H = d^2 (sum_k w_k y_k) / dx^2, lower triangle (row >= col), where the
 * weights w_k are graph nodes (typically inputs appended after x): the reverse-mode gradient of
 * the weighted sum, differentiated once more.
 *
 * Usage: `SparseNodes H = buildHessian(g, outputs, weights, n);`
 */
SparseNodes buildHessian(ExpressionGraph& graph, const std::vector<int>& outputs,
                         const std::vector<int>& weights, int numInputs);

}  // namespace codegen
}  // namespace core
}  // namespace ct
