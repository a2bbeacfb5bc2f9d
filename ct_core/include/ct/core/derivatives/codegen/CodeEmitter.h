#pragma once

#include <string>
#include <vector>

#include "ExpressionGraph.h"

namespace ct {
namespace core {
namespace codegen {

/**
 * @brief Emits graph nodes as straight-line C: `void NAME(const double* in, double* out,
 * double* work)` writes out[k] = value of outputs[k] for the graph inputs in[].
 *
 * Only nodes the outputs depend on are emitted, in topological order, split into functions of at
 * most `chunkSize` statements so that the C compiler's time grows linearly (one 20,000-line
 * function takes ~10x longer to compile than 500-line pieces). Values that cross a chunk
 * boundary live in `work`, whose length `NAME_work_size()` returns; the rest are locals.
 * Usage: `std::string c = emitFunction(graph, outputs, "f_jacobian");`
 */
std::string emitFunction(const ExpressionGraph& graph, const std::vector<int>& outputs,
                         const std::string& name, std::size_t chunkSize = 500);

//! Throws unless `name` is a C identifier (the emitted symbols are built from it).
void checkIdentifier(const std::string& name, const char* where);

}  // namespace codegen
}  // namespace core
}  // namespace ct
