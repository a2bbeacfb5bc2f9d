#pragma once

#include <string>
#include <vector>

#include "ExpressionGraph.h"

namespace ct {
namespace core {
namespace codegen {

/**
 * @brief Where the emitted function stores its outputs: out[index[k]] = value of outputs[k], and
 * every other entry of out[0, size) is set to 0. Lets a sparse Jacobian land directly in a dense
 * (e.g. column-major) matrix, without a scatter pass.
 */
struct OutputLayout {
    std::vector<int> index;
    int size = 0;
};

/**
 * @brief Emits graph nodes as straight-line C: `void NAME(const double* in, double* out,
 * double* work)` writes out[k] = value of outputs[k] for the graph inputs in[].
 *
 * Only nodes the outputs depend on are emitted, in topological order, split into functions of at
 * most `chunkSize` statements so that the C compiler's time grows linearly (one 20,000-line
 * function takes ~10x longer to compile than 500-line pieces). Each output is stored as soon as
 * it is computed. Values that cross a chunk boundary live in `work`, whose length
 * `NAME_work_size()` returns (slots are reused once no later chunk reads them); the rest are
 * locals. Usage: `std::string c = emitFunction(graph, outputs, "f_jacobian");`
 */
std::string emitFunction(const ExpressionGraph& graph, const std::vector<int>& outputs,
                         const std::string& name, std::size_t chunkSize = 500);

//! As above, storing outputs where `layout` says (layout.index.size() == outputs.size()). If
//! the layout leaves gaps, the code zeroes them with memset: include <string.h> before it.
std::string emitFunction(const ExpressionGraph& graph, const std::vector<int>& outputs,
                         const std::string& name, std::size_t chunkSize,
                         const OutputLayout& layout);

//! Throws unless `name` is a C identifier (the emitted symbols are built from it).
void checkIdentifier(const std::string& name, const char* where);

}  // namespace codegen
}  // namespace core
}  // namespace ct
