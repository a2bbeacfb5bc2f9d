#pragma once

#include <memory>
#include <string>
#include <vector>

#include <ct/core/derivatives/codegen/CodeEmitter.h>
#include <ct/core/derivatives/codegen/GraphDerivatives.h>
#include <ct/core/derivatives/codegen/JitCompiler.h>

#include "ConstraintContainerBase.h"

namespace ct {
namespace optcon {

/**
 * @brief A constraint container whose Jacobians come from the codegen engine: all terms of a
 * stack are traced once on ct::core::ADCGScalar as one function g(x, u, t), and
 * J = dg/d(x, u) is built on the graph with only its structural non-zeros (which are the
 * sparsity patterns).
 *
 * Each stack (intermediate, terminal) gets two functions: the values, and the values with the
 * Jacobian entries. Until compileJIT() the graph is interpreted (same numbers, slower). Clones
 * share the graph and the compiled code; compile before making clones for other threads
 * (compiling while clones evaluate is not supported). Adding a term re-traces on the next use and
 * is interpreted until compileJIT() is called again. Every term must be traceable.
 * Usage: `ConstraintContainerAD<4, 2> c; c.addIntermediateConstraint(term, false);
 * c.compileJIT("my_constraints");`
 */
template <int STATE_DIM, int CONTROL_DIM>
class ConstraintContainerAD : public ConstraintContainerBase<STATE_DIM, CONTROL_DIM> {
public:
    using Base = ConstraintContainerBase<STATE_DIM, CONTROL_DIM>;
    using typename Base::Stack;
    using typename Base::TermT;

    explicit ConstraintContainerAD(int stateDim = STATE_DIM, int controlDim = CONTROL_DIM)
        : Base(stateDim, controlDim) {}
    //! Shares the traced graphs and compiled code; the buffers keep their capacity.
    ConstraintContainerAD(const ConstraintContainerAD& other)
        : Base(other),
          traced_{other.traced_[0], other.traced_[1]},
          in_(other.in_),
          out_(other.out_),
          work_(other.work_) {
        interpreted_.reserve(other.interpreted_.capacity());
    }
    ConstraintContainerAD* clone() const override { return new ConstraintContainerAD(*this); }

    //! Compiles both stacks (or loads them from the disk cache); clones made later share the code.
    void compileJIT(const std::string& name = "ct_constraints",
                    const core::codegen::JitSettings& settings = core::codegen::JitSettings());
    //! True if every non-empty stack runs compiled code.
    bool isCompiled() const;
    //! The C source of the intermediate (terminal = false) or terminal stack.
    std::string source(const std::string& name, bool terminal = false);

protected:
    void initializeStack(bool terminal, Stack& s) override;
    void computeValues(bool terminal, Stack& s) override;
    void computeJacobians(bool terminal, Stack& s) override;
    void termsChanged() override {
        traced_[0].reset();
        traced_[1].reset();
    }

private:
    using Fn = void (*)(const double*, double*, double*);
    //! One traced stack: inputs [x, u, t] (terminal: [x, t]); outputs [g, dg/dx, dg/du].
    struct Traced {
        std::shared_ptr<core::codegen::ExpressionGraph> graph;
        std::vector<int> valueNodes, allNodes;
        Eigen::VectorXi rowsX, colsX, rowsU, colsU;
        std::shared_ptr<core::codegen::JitLibrary> library;
        Fn values = nullptr, all = nullptr;
        std::size_t workSize = 1;
    };

    Traced trace(bool terminal, const Stack& s) const;
    std::string emit(const Traced& tr, const std::string& name) const;
    void compile(Traced& tr, const std::string& name,
                 const core::codegen::JitSettings& settings) const;
    //! Writes the inputs [x, u, t] (terminal: [x, t]) of the stack and returns its trace.
    const Traced& fillInputs(bool terminal);
    //! Runs fn (a stack's compiled values or all) into out; false if the stack is not compiled.
    bool runCompiled(Fn fn, const Traced& tr, double* out);

    std::shared_ptr<Traced> traced_[2];
    std::vector<double> in_, out_, work_, interpreted_;
};

}  // namespace optcon
}  // namespace ct

#include "ConstraintContainerAD-impl.h"

namespace ct {
namespace optcon {
// Compiled once in libct_optcon (src/constraint/Instantiations.cpp).
extern template class ConstraintContainerAD<Eigen::Dynamic, Eigen::Dynamic>;
}  // namespace optcon
}  // namespace ct
