#pragma once

#include <algorithm>
#include <atomic>
#include <fstream>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "Derivatives.h"
#include "codegen/ADCGScalar.h"
#include "codegen/CodeEmitter.h"
#include "codegen/GraphDerivatives.h"
#include "codegen/JitCompiler.h"

namespace ct {
namespace core {

/**
 * @brief Derivatives of y = f(x) from a recorded expression graph, compiled to machine code.
 *
 * The user's function runs once on ADCGScalar; the Jacobian (forward or reverse mode, only its
 * structurally non-zero entries) and the Hessian of w^T f are built on the graph, emitted as C in
 * chunks, compiled by the system compiler and loaded (compileJIT, cached on disk). Until then the
 * graph is interpreted, which gives the same numbers slowly. Sparsity patterns are exact.
 * Clones share the graph and the compiled code, whether made before or after compileJIT: a
 * clone made before uses the code as soon as it is published, and compileJIT may run while clones
 * evaluate on other threads (they interpret until then). Each object is still for one thread.
 * Usage: `DerivativesCodegen<3, 2> d(f); d.compileJIT("my_f"); const auto& J = d.jacobian(x);`
 */
template <int IN_DIM, int OUT_DIM>
class DerivativesCodegen : public Derivatives<IN_DIM, OUT_DIM, double> {
public:
    using Base = Derivatives<IN_DIM, OUT_DIM, double>;
    using typename Base::HessianSparsityT;
    using typename Base::HessianT;
    using typename Base::InVectorT;
    using typename Base::JacobianSparsityT;
    using typename Base::JacobianT;
    using typename Base::OutVectorT;
    using TracedIn = Eigen::Matrix<ADCGScalar, IN_DIM, 1>;
    using TracedOut = Eigen::Matrix<ADCGScalar, OUT_DIM, 1>;

    //! Traces f once; withHessian = false skips the second-order graph (e.g. for linearizers).
    template <typename F>
    explicit DerivativesCodegen(
        F f, int inputDim = IN_DIM, int outputDim = OUT_DIM,
        codegen::DifferentiationMode mode = codegen::DifferentiationMode::Auto,
        bool withHessian = true)
        : Base(inputDim, outputDim) {
        auto graph = std::make_shared<codegen::ExpressionGraph>(inputDim + outputDim);
        TracedIn x(inputDim);
        for (int i = 0; i < inputDim; ++i)
            x(i) = ADCGScalar(graph.get(), graph->input(i));
        TracedOut y(outputDim);
        f(static_cast<const TracedIn&>(x), y);
        std::vector<int> outputs, weights;
        for (int k = 0; k < outputDim; ++k) {
            outputs.push_back(y(k).nodeIn(*graph));
            weights.push_back(graph->input(inputDim + k));
        }
        const codegen::SparseNodes J = codegen::buildJacobian(*graph, outputs, inputDim, mode);
        const codegen::SparseNodes H =
            withHessian ? codegen::buildHessian(*graph, outputs, weights, inputDim)
                        : codegen::SparseNodes();
        shared_ = std::make_shared<Shared>(graph, std::move(outputs), J, H);
        resizeBuffers();
    }

    DerivativesCodegen* clone() const override { return new DerivativesCodegen(*this); }

    //! Compiles the value, Jacobian and Hessian functions (or loads them from the cache) for
    //! this object and all its clones, those made before included. Safe to call while clones
    //! evaluate on other threads.
    void compileJIT(const std::string& name = "ct_derivatives",
                    const codegen::JitSettings& settings = codegen::JitSettings()) {
        auto& s = *shared_;
        std::lock_guard<std::mutex> lock(s.compileMutex);
        auto c = std::make_unique<Compiled>();
        c->library = codegen::JitCompiler::compile(name, source(name), settings);
        c->forward = reinterpret_cast<Fn>(c->library->symbol(name + "_forward"));
        c->jacobian = reinterpret_cast<Fn>(c->library->symbol(name + "_jacobian"));
        c->hessian = reinterpret_cast<Fn>(c->library->symbol(name + "_hessian"));
        using SizeFn = int (*)();
        const int work =
            std::max({reinterpret_cast<SizeFn>(c->library->symbol(name + "_forward_work_size"))(),
                      reinterpret_cast<SizeFn>(c->library->symbol(name + "_jacobian_work_size"))(),
                      reinterpret_cast<SizeFn>(c->library->symbol(name + "_hessian_work_size"))()});
        c->workSize = static_cast<std::size_t>(std::max(work, 1));
        // An earlier version stays loaded: a clone on another thread may be inside it right now.
        const Compiled* published = c.get();
        s.versions.push_back(std::move(c));
        s.compiled.store(published, std::memory_order_release);
    }
    bool isCompiled() const { return compiled() != nullptr; }

    //! The C source of the three functions (what compileJIT compiles). Unlike generateCode's,
    //! these write the dense, column-major J and (both triangles of) H.
    std::string source(const std::string& name) const { return sourceFor(name, true); }

    /**
     * @brief Writes a self-contained `<outDir>/<name>.h` and `<name>.c` (C99, only <math.h>) that
     * a project compiles in: `<name>_forward`, `<name>_jacobian`, `<name>_hessian` with their
     * `_work_size()`, the dimensions, and the sparsity of the Jacobian and Hessian entries.
     * Throws a ct::Error naming the file that cannot be written.
     */
    void generateCode(const std::string& name, const std::string& outDir) const {
        codegen::checkIdentifier(name, "DerivativesCodegen::generateCode");
        const auto& s = *shared_;
        std::string header = "/* Generated by ct (DerivativesCodegen); do not edit. */\n";
        header += "#ifndef " + name + "_H\n#define " + name +
                  "_H\n\n#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n";
        header += "enum { " + name + "_input_dim = " + std::to_string(this->inputDim()) + ", " +
                  name + "_output_dim = " + std::to_string(this->outputDim()) + ", " + name +
                  "_jacobian_nnz = " + std::to_string(s.J.size()) + ", " + name +
                  "_hessian_nnz = " + std::to_string(s.H.size()) + " };\n\n";
        header +=
            "/* in: inputs x (input_dim), then for the Hessian the weights w (output_dim).\n"
            "   out: values, or the non-zero entries listed by the _rows/_cols arrays.\n"
            "   work: a buffer of _work_size() doubles. */\n";
        for (const char* f : {"forward", "jacobian", "hessian"}) {
            header += "void " + name + "_" + f + "(const double* in, double* out, double* work);\n";
            header += "int " + name + "_" + f + "_work_size(void);\n";
        }
        header += "extern const int " + name + "_jacobian_rows[], " + name + "_jacobian_cols[];\n";
        header += "extern const int " + name + "_hessian_rows[], " + name + "_hessian_cols[];\n";
        header += "\n#ifdef __cplusplus\n}\n#endif\n\n#endif\n";
        auto list = [](const std::vector<int>& v) {
            std::string out = "{";
            for (std::size_t i = 0; i < v.size(); ++i)
                out += (i ? ", " : "") + std::to_string(v[i]);
            return out + (v.empty() ? "0}" : "}");
        };
        std::string body = "/* Generated by ct (DerivativesCodegen); do not edit. */\n#include \"" +
                           name + ".h\"\n";
        body += sourceFor(name, false);
        body += "\nconst int " + name + "_jacobian_rows[] = " + list(s.J.rows) + ";\n";
        body += "const int " + name + "_jacobian_cols[] = " + list(s.J.cols) + ";\n";
        body += "const int " + name + "_hessian_rows[] = " + list(s.H.rows) + ";\n";
        body += "const int " + name + "_hessian_cols[] = " + list(s.H.cols) + ";\n";
        writeFile(outDir + "/" + name + ".h", header);
        writeFile(outDir + "/" + name + ".c", body);
    }

    JacobianSparsityT jacobianSparsity() const override {
        JacobianSparsityT p =
            JacobianSparsityT::Constant(this->outputDim(), this->inputDim(), false);
        for (std::size_t e = 0; e < shared_->J.size(); ++e)
            p(shared_->J.rows[e], shared_->J.cols[e]) = true;
        return p;
    }
    HessianSparsityT hessianSparsity() const override {
        HessianSparsityT p = HessianSparsityT::Constant(this->inputDim(), this->inputDim(), false);
        for (std::size_t e = 0; e < shared_->H.size(); ++e) {
            p(shared_->H.rows[e], shared_->H.cols[e]) = true;
            p(shared_->H.cols[e], shared_->H.rows[e]) = true;
        }
        return p;
    }
    //! Nodes in the recorded graph (value, Jacobian and Hessian together).
    std::size_t graphSize() const { return shared_->graph->size(); }

protected:
    // Compiled code reads x in place and writes straight into the dense result. The value and
    // Jacobian code cannot read the weights: they were built before the nodes that use them.
    void evaluate(const InVectorT& x, OutVectorT& y) override {
        if (const Compiled* c = compiled()) {
            c->forward(x.data(), y.data(), workFor(*c));
            return;
        }
        interpret(x, nullptr, shared_->outputs, valuesOut_);
        for (Eigen::Index k = 0; k < y.size(); ++k)
            y(k) = valuesOut_[static_cast<std::size_t>(k)];
    }
    void evaluateJacobian(const InVectorT& x, JacobianT& J) override {
        if (const Compiled* c = compiled()) {
            c->jacobian(x.data(), J.data(), workFor(*c));
            return;
        }
        interpret(x, nullptr, shared_->J.nodes, jacobianOut_);
        J.setZero();
        for (std::size_t e = 0; e < shared_->J.size(); ++e)
            J(shared_->J.rows[e], shared_->J.cols[e]) = jacobianOut_[e];
    }
    void evaluateHessian(const InVectorT& x, const OutVectorT& w, HessianT& H) override {
        if (const Compiled* c = compiled()) {
            setInputs(x, &w);
            c->hessian(in_.data(), H.data(), workFor(*c));
            return;
        }
        interpret(x, &w, shared_->H.nodes, hessianOut_);
        H.setZero();
        for (std::size_t e = 0; e < shared_->H.size(); ++e) {
            H(shared_->H.rows[e], shared_->H.cols[e]) = hessianOut_[e];
            H(shared_->H.cols[e], shared_->H.rows[e]) = hessianOut_[e];
        }
    }

private:
    using Fn = void (*)(const double*, double*, double*);
    static constexpr std::size_t kChunkSize = 500;  // emitFunction's default
    struct Compiled {
        std::shared_ptr<codegen::JitLibrary> library;
        Fn forward = nullptr, jacobian = nullptr, hessian = nullptr;
        std::size_t workSize = 1;  // doubles, the largest of the three functions' needs
    };
    // What clones share. Only compileJIT writes it after construction: it builds a complete
    // Compiled and publishes it with one release store, so an evaluating clone sees either no
    // code or all of it, never function pointers without their work size.
    struct Shared {
        Shared(std::shared_ptr<codegen::ExpressionGraph> g, std::vector<int> out,
               codegen::SparseNodes j, codegen::SparseNodes h)
            : graph(std::move(g)), outputs(std::move(out)), J(std::move(j)), H(std::move(h)) {}
        std::shared_ptr<codegen::ExpressionGraph> graph;
        std::vector<int> outputs;
        codegen::SparseNodes J, H;
        std::mutex compileMutex;  // serialises compileJIT calls from several clones
        std::vector<std::unique_ptr<const Compiled>> versions;
        std::atomic<const Compiled*> compiled{nullptr};
    };

    const Compiled* compiled() const { return shared_->compiled.load(std::memory_order_acquire); }

    // The work buffer is per object (clones run on different threads), sized here rather than
    // in compileJIT because a clone made earlier never saw that call: one allocation per object
    // after compiling, none per call after that.
    double* workFor(const Compiled& c) {
        if (work_.size() < c.workSize)
            work_.assign(c.workSize, 0.0);
        return work_.data();
    }

    static void writeFile(const std::string& path, const std::string& text) {
        std::ofstream out(path);
        out << text;
        if (!out)
            throw ct::Error("DerivativesCodegen::generateCode: cannot write '" + path + "'");
    }

    void resizeBuffers() {
        in_.assign(static_cast<std::size_t>(this->inputDim() + this->outputDim()), 0.0);
        valuesOut_.assign(shared_->outputs.size(), 0.0);
        jacobianOut_.assign(shared_->J.size() + 1, 0.0);
        hessianOut_.assign(shared_->H.size() + 1, 0.0);
    }

    // The source of the three functions; `dense` stores J and H as full column-major matrices
    // (for compileJIT), otherwise as the lists of non-zero entries (generateCode's interface).
    std::string sourceFor(const std::string& name, bool dense) const {
        const auto& s = *shared_;
        const int n = this->inputDim(), m = this->outputDim();
        std::string src =
            dense ? "#include <math.h>\n#include <string.h>\n\n" : "#include <math.h>\n\n";
        src += codegen::emitFunction(*s.graph, s.outputs, name + "_forward");
        if (!dense) {
            src += "\n" + codegen::emitFunction(*s.graph, s.J.nodes, name + "_jacobian");
            src += "\n" + codegen::emitFunction(*s.graph, s.H.nodes, name + "_hessian");
            return src;
        }
        codegen::OutputLayout jLayout;
        jLayout.size = m * n;
        for (std::size_t e = 0; e < s.J.size(); ++e)
            jLayout.index.push_back(s.J.cols[e] * m + s.J.rows[e]);
        src += "\n" +
               codegen::emitFunction(*s.graph, s.J.nodes, name + "_jacobian", kChunkSize, jLayout);
        // H is stored as its lower triangle: each off-diagonal entry goes to both places.
        std::vector<int> hNodes = s.H.nodes;
        codegen::OutputLayout hLayout;
        hLayout.size = n * n;
        for (std::size_t e = 0; e < s.H.size(); ++e)
            hLayout.index.push_back(s.H.cols[e] * n + s.H.rows[e]);
        for (std::size_t e = 0; e < s.H.size(); ++e)
            if (s.H.rows[e] != s.H.cols[e]) {
                hNodes.push_back(s.H.nodes[e]);
                hLayout.index.push_back(s.H.rows[e] * n + s.H.cols[e]);
            }
        src +=
            "\n" + codegen::emitFunction(*s.graph, hNodes, name + "_hessian", kChunkSize, hLayout);
        return src;
    }

    void setInputs(const InVectorT& x, const OutVectorT* w) {
        for (Eigen::Index i = 0; i < x.size(); ++i)
            in_[static_cast<std::size_t>(i)] = x(i);
        for (int k = 0; k < this->outputDim(); ++k)
            in_[static_cast<std::size_t>(this->inputDim() + k)] = w ? (*w)(k) : 0.0;
    }

    // The graph interpreter, until compileJIT.
    void interpret(const InVectorT& x, const OutVectorT* w, const std::vector<int>& nodes,
                   std::vector<double>& out) {
        setInputs(x, w);
        shared_->graph->evaluate(in_.data(), interpreted_);
        for (std::size_t e = 0; e < nodes.size(); ++e)
            out[e] = interpreted_[static_cast<std::size_t>(nodes[e])];
    }

    std::shared_ptr<Shared> shared_;  // graph and compiled code, shared by clones
    std::vector<double> in_, valuesOut_, jacobianOut_, hessianOut_, work_, interpreted_;
};

}  // namespace core
}  // namespace ct
