#pragma once

#include <algorithm>
#include <fstream>
#include <functional>
#include <memory>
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
        shared_ = std::make_shared<Shared>(Shared{graph, outputs, J, H, nullptr, {}, {}, {}});
        resizeBuffers();
    }

    DerivativesCodegen* clone() const override { return new DerivativesCodegen(*this); }

    //! Compiles the value, Jacobian and Hessian functions (or loads them from the cache).
    //! Clones share the compiled code.
    void compileJIT(const std::string& name = "ct_derivatives",
                    const codegen::JitSettings& settings = codegen::JitSettings()) {
        auto& s = *shared_;
        s.library = codegen::JitCompiler::compile(name, source(name), settings);
        s.forward = reinterpret_cast<Fn>(s.library->symbol(name + "_forward"));
        s.jacobian = reinterpret_cast<Fn>(s.library->symbol(name + "_jacobian"));
        s.hessian = reinterpret_cast<Fn>(s.library->symbol(name + "_hessian"));
        using SizeFn = int (*)();
        const int work =
            std::max({reinterpret_cast<SizeFn>(s.library->symbol(name + "_forward_work_size"))(),
                      reinterpret_cast<SizeFn>(s.library->symbol(name + "_jacobian_work_size"))(),
                      reinterpret_cast<SizeFn>(s.library->symbol(name + "_hessian_work_size"))()});
        work_.assign(static_cast<std::size_t>(std::max(work, 1)), 0.0);
    }
    bool isCompiled() const { return shared_->library != nullptr; }

    //! The C source of the three functions (what compileJIT compiles).
    std::string source(const std::string& name) const {
        const auto& s = *shared_;
        std::string src = "#include <math.h>\n\n";
        src += codegen::emitFunction(*s.graph, s.outputs, name + "_forward");
        src += "\n" + codegen::emitFunction(*s.graph, s.J.nodes, name + "_jacobian");
        src += "\n" + codegen::emitFunction(*s.graph, s.H.nodes, name + "_hessian");
        return src;
    }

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
        body += source(name);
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
    void evaluate(const InVectorT& x, OutVectorT& y) override {
        run(shared_->forward, x, nullptr, shared_->outputs, valuesOut_);
        for (Eigen::Index k = 0; k < y.size(); ++k)
            y(k) = valuesOut_[static_cast<std::size_t>(k)];
    }
    void evaluateJacobian(const InVectorT& x, JacobianT& J) override {
        run(shared_->jacobian, x, nullptr, shared_->J.nodes, jacobianOut_);
        J.setZero();
        for (std::size_t e = 0; e < shared_->J.size(); ++e)
            J(shared_->J.rows[e], shared_->J.cols[e]) = jacobianOut_[e];
    }
    void evaluateHessian(const InVectorT& x, const OutVectorT& w, HessianT& H) override {
        run(shared_->hessian, x, &w, shared_->H.nodes, hessianOut_);
        H.setZero();
        for (std::size_t e = 0; e < shared_->H.size(); ++e) {
            H(shared_->H.rows[e], shared_->H.cols[e]) = hessianOut_[e];
            H(shared_->H.cols[e], shared_->H.rows[e]) = hessianOut_[e];
        }
    }

private:
    using Fn = void (*)(const double*, double*, double*);
    struct Shared {
        std::shared_ptr<codegen::ExpressionGraph> graph;
        std::vector<int> outputs;
        codegen::SparseNodes J, H;
        std::shared_ptr<codegen::JitLibrary> library;
        Fn forward = nullptr, jacobian = nullptr, hessian = nullptr;
    };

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

    // Compiled code when available, else the graph interpreter.
    void run(Fn fn, const InVectorT& x, const OutVectorT* w, const std::vector<int>& nodes,
             std::vector<double>& out) {
        for (Eigen::Index i = 0; i < x.size(); ++i)
            in_[static_cast<std::size_t>(i)] = x(i);
        for (int k = 0; k < this->outputDim(); ++k)
            in_[static_cast<std::size_t>(this->inputDim() + k)] = w ? (*w)(k) : 0.0;
        if (fn) {
            fn(in_.data(), out.data(), work_.data());
            return;
        }
        shared_->graph->evaluate(in_.data(), interpreted_);
        for (std::size_t e = 0; e < nodes.size(); ++e)
            out[e] = interpreted_[static_cast<std::size_t>(nodes[e])];
    }

    std::shared_ptr<Shared> shared_;  // graph and compiled code, shared by clones
    std::vector<double> in_, valuesOut_, jacobianOut_, hessianOut_, work_, interpreted_;
};

}  // namespace core
}  // namespace ct
