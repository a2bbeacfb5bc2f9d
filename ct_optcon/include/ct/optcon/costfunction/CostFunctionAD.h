#pragma once

#include <memory>
#include <string>
#include <vector>

#include <ct/core/derivatives/codegen/CodeEmitter.h>
#include <ct/core/derivatives/codegen/GraphDerivatives.h>
#include <ct/core/derivatives/codegen/JitCompiler.h>

#include "CostFunctionQuadratic.h"

namespace ct {
namespace optcon {

/**
 * @brief A cost function whose derivatives come from the codegen engine: the sum of all terms is
 * traced once on ct::core::ADCGScalar, its gradient and Hessian are built on the graph, and one
 * function per sum (intermediate, final) computes value, gradient and Hessian together.
 *
 * The traced inputs are z = [x, u, p, a]: the terms' time-varying parameters p(t) (references)
 * and activations a(t) are inputs, so changing them needs no recompilation; a changed weight
 * matrix or a new term re-traces on the next use. Until compileJIT() the graph is interpreted
 * (same numbers, slower). Clones share the compiled code; compile before making clones for
 * other threads (compiling while clones evaluate is not supported).
 * Usage: `CostFunctionAD<12, 4> cost; cost.addIntermediateTerm(term);
 * cost.compileJIT("quad_cost");`
 */
template <int STATE_DIM, int CONTROL_DIM>
class CostFunctionAD : public CostFunctionQuadratic<STATE_DIM, CONTROL_DIM> {
public:
    using Base = CostFunctionQuadratic<STATE_DIM, CONTROL_DIM>;
    using typename Base::ApproximationT;
    using typename Base::TermPtr;

    explicit CostFunctionAD(int stateDim = STATE_DIM, int controlDim = CONTROL_DIM)
        : Base(stateDim, controlDim) {}
    CostFunctionAD(const CostFunctionAD& other) = default;
    CostFunctionAD* clone() const override { return new CostFunctionAD(*this); }

    //! Traces the terms and builds the derivative graphs (done on first use otherwise).
    void initialize() {
        intermediateSum_ = std::make_shared<Traced>(trace(this->intermediateTerms_));
        finalSum_ = std::make_shared<Traced>(trace(this->finalTerms_));
    }
    //! Compiles both sums (or loads them from the disk cache); clones made later share the code.
    void compileJIT(const std::string& name = "ct_cost",
                    const core::codegen::JitSettings& settings = core::codegen::JitSettings()) {
        core::codegen::checkIdentifier(name, "CostFunctionAD::compileJIT");
        if (!intermediateSum_ || !finalSum_)
            initialize();
        compile(*intermediateSum_, name + "_intermediate", settings);
        compile(*finalSum_, name + "_final", settings);
    }
    bool isCompiled() const {
        return intermediateSum_ && intermediateSum_->fn && finalSum_ && finalSum_->fn;
    }
    //! The C source of the intermediate (terminal = false) or final sum.
    std::string source(const std::string& name, bool terminal = false) {
        if (!intermediateSum_ || !finalSum_)
            initialize();
        const Traced& s = terminal ? *finalSum_ : *intermediateSum_;
        return "#include <math.h>\n\n" + core::codegen::emitFunction(*s.graph, s.nodes, name);
    }

protected:
    void termsChanged() override {
        intermediateSum_.reset();
        finalSum_.reset();
    }

    void computeApproximation(bool terminal, ApproximationT& out) override {
        if (!intermediateSum_ || !finalSum_)
            initialize();
        Traced& s = terminal ? *finalSum_ : *intermediateSum_;
        const auto& terms = terminal ? this->finalTerms_ : this->intermediateTerms_;
        const int n = this->stateDim_, m = this->controlDim_;
        in_.resize(static_cast<std::size_t>(s.graph->numInputs()));
        for (int i = 0; i < n; ++i)
            in_[static_cast<std::size_t>(i)] = this->x_(i);
        for (int i = 0; i < m; ++i)
            in_[static_cast<std::size_t>(n + i)] = this->u_(i);
        std::size_t offset = static_cast<std::size_t>(n + m);
        for (const auto& term : terms) {
            term->parameters(this->t_, in_.data() + offset);
            offset += static_cast<std::size_t>(term->parameterDim());
        }
        for (const auto& term : terms)
            in_[offset++] = term->activation(this->t_);

        out_.resize(s.nodes.size());
        if (s.fn) {
            work_.resize(s.workSize);
            s.fn(in_.data(), out_.data(), work_.data());
        } else {
            s.graph->evaluate(in_.data(), interpreted_);
            for (std::size_t e = 0; e < s.nodes.size(); ++e)
                out_[e] = interpreted_[static_cast<std::size_t>(s.nodes[e])];
        }

        out.setZero(n, m);
        out.value = out_[0];
        for (std::size_t e = 0; e < s.gradient.size(); ++e) {
            const int c = s.gradient.cols[e];
            const double v = out_[1 + e];
            if (c < n)
                out.lx(c) = v;
            else
                out.lu(c - n) = v;
        }
        const std::size_t h0 = 1 + s.gradient.size();
        for (std::size_t e = 0; e < s.hessian.size(); ++e) {
            const int r = s.hessian.rows[e], c = s.hessian.cols[e];  // r >= c
            const double v = out_[h0 + e];
            if (r < n) {
                out.lxx(r, c) = v;
                out.lxx(c, r) = v;
            } else if (c >= n) {
                out.luu(r - n, c - n) = v;
                out.luu(c - n, r - n) = v;
            } else {
                out.lux(r - n, c) = v;
            }
        }
    }

private:
    using Fn = void (*)(const double*, double*, double*);
    struct Traced {
        std::shared_ptr<core::codegen::ExpressionGraph> graph;
        core::codegen::SparseNodes gradient, hessian;
        std::vector<int> nodes;  // [value, gradient entries, Hessian entries]
        std::shared_ptr<core::codegen::JitLibrary> library;
        Fn fn = nullptr;
        std::size_t workSize = 1;
    };

    Traced trace(const std::vector<TermPtr>& terms) const {
        using core::ADCGScalar;
        const int n = this->stateDim_, m = this->controlDim_;
        int numParameters = 0;
        for (const auto& term : terms) {
            if (!term->isTraceable())
                throw ct::Error("CostFunctionAD: term '" + term->name() +
                                "' cannot be traced for code generation");
            numParameters += term->parameterDim();
        }
        const int numInputs = n + m + numParameters + static_cast<int>(terms.size());
        Traced s;
        s.graph = std::make_shared<core::codegen::ExpressionGraph>(numInputs);
        auto& g = *s.graph;
        typename Base::TermT::TracedState x(n);
        typename Base::TermT::TracedControl u(m);
        for (int i = 0; i < n; ++i)
            x(i) = ADCGScalar(&g, g.input(i));
        for (int i = 0; i < m; ++i)
            u(i) = ADCGScalar(&g, g.input(n + i));
        int offset = n + m;
        std::vector<typename Base::TermT::TracedVector> parameters;
        for (const auto& term : terms) {
            typename Base::TermT::TracedVector p(term->parameterDim());
            for (int i = 0; i < p.size(); ++i)
                p(i) = ADCGScalar(&g, g.input(offset + i));
            offset += term->parameterDim();
            parameters.push_back(p);
        }
        ADCGScalar sum(0.0);
        for (std::size_t k = 0; k < terms.size(); ++k) {
            const ADCGScalar activation(&g, g.input(offset + static_cast<int>(k)));
            sum += activation * terms[k]->evaluateTraced(x, u, parameters[k]);
        }
        const int value = sum.nodeIn(g);
        s.gradient = core::codegen::buildJacobian(g, {value}, n + m,
                                                  core::codegen::DifferentiationMode::Reverse);
        s.hessian = core::codegen::buildHessian(g, {value}, {g.constant(1.0)}, n + m);
        s.nodes.push_back(value);
        s.nodes.insert(s.nodes.end(), s.gradient.nodes.begin(), s.gradient.nodes.end());
        s.nodes.insert(s.nodes.end(), s.hessian.nodes.begin(), s.hessian.nodes.end());
        return s;
    }

    static void compile(Traced& s, const std::string& name,
                        const core::codegen::JitSettings& settings) {
        const std::string src =
            "#include <math.h>\n\n" + core::codegen::emitFunction(*s.graph, s.nodes, name);
        auto library = core::codegen::JitCompiler::compile(name, src, settings);
        const Fn fn = reinterpret_cast<Fn>(library->symbol(name));
        using SizeFn = int (*)();
        const int work = reinterpret_cast<SizeFn>(library->symbol(name + "_work_size"))();
        // The function pointer is published last, with everything it needs already in place.
        s.workSize = static_cast<std::size_t>(std::max(work, 1));
        s.library = library;
        s.fn = fn;
    }

    std::shared_ptr<Traced> intermediateSum_, finalSum_;
    std::vector<double> in_, out_, work_, interpreted_;
};

}  // namespace optcon
}  // namespace ct
