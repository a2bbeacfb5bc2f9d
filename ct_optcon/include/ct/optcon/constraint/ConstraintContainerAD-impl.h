#pragma once

#include <algorithm>
#include <array>
#include <tuple>

namespace ct {
namespace optcon {

template <int N, int M>
void ConstraintContainerAD<N, M>::initializeStack(bool terminal, Stack& s) {
    auto& tr = traced_[terminal ? 1 : 0];
    if (!tr)
        tr = std::make_shared<Traced>(trace(terminal, s));
    s.rowsX = tr->rowsX;
    s.colsX = tr->colsX;
    s.rowsU = tr->rowsU;
    s.colsU = tr->colsU;
    // Every buffer an evaluation touches, at its final size (the terminal stack comes last).
    in_.resize(static_cast<std::size_t>(this->stateDim_ + this->controlDim_ + 1));
    out_.resize(std::max(out_.size(), tr->allNodes.size()));
    interpreted_.reserve(std::max(interpreted_.capacity(), tr->graph->size()));
    if (work_.size() < tr->workSize)
        work_.resize(tr->workSize);
}

template <int N, int M>
typename ConstraintContainerAD<N, M>::Traced ConstraintContainerAD<N, M>::trace(
    bool terminal, const Stack& s) const {
    using core::ADCGScalar;
    const int n = this->stateDim_, m = terminal ? 0 : this->controlDim_;
    Traced tr;
    tr.graph = std::make_shared<core::codegen::ExpressionGraph>(n + m + 1);
    auto& g = *tr.graph;
    typename TermT::TracedState x(n);
    typename TermT::TracedControl u(this->controlDim_);
    for (int i = 0; i < n; ++i)
        x(i) = ADCGScalar(&g, g.input(i));
    for (int i = 0; i < this->controlDim_; ++i)
        u(i) = terminal ? ADCGScalar(0.0) : ADCGScalar(&g, g.input(n + i));
    const ADCGScalar t(&g, g.input(n + m));
    for (const auto& term : s.terms) {
        if (!term->isTraceable())
            throw ct::Error("ConstraintContainerAD: constraint '" + term->getName() +
                            "' cannot be traced for code generation; use a "
                            "ConstraintContainerAnalytical");
        typename TermT::TracedVector v;
        try {
            v = term->evaluateTraced(x, u, t);
        } catch (const ct::Error& e) {
            throw ct::Error("ConstraintContainerAD: tracing constraint '" + term->getName() +
                            "' failed: " + e.what());
        }
        if (static_cast<std::size_t>(v.size()) != term->getConstraintSize()) {
            std::ostringstream os;
            os << "ConstraintContainerAD: constraint '" << term->getName()
               << "': evaluateTraced() returned " << v.size() << " values, getConstraintSize() is "
               << term->getConstraintSize();
            throw ct::Error(os.str());
        }
        for (Eigen::Index i = 0; i < v.size(); ++i)
            tr.valueNodes.push_back(v(i).nodeIn(g));
    }
    // The Jacobian's structural non-zeros, state entries then input entries, each row by row.
    std::vector<std::array<int, 3>> entries;  // (row, column, node)
    if (!tr.valueNodes.empty()) {
        const auto J = core::codegen::buildJacobian(g, tr.valueNodes, n + m);
        for (std::size_t e = 0; e < J.size(); ++e)
            entries.push_back({J.rows[e], J.cols[e], J.nodes[e]});
    }
    std::sort(entries.begin(), entries.end(), [n](const auto& a, const auto& b) {
        return std::make_tuple(a[1] >= n, a[0], a[1]) < std::make_tuple(b[1] >= n, b[0], b[1]);
    });
    const auto numX =
        std::count_if(entries.begin(), entries.end(), [n](const auto& e) { return e[1] < n; });
    tr.rowsX.resize(numX);
    tr.colsX.resize(numX);
    tr.rowsU.resize(static_cast<Eigen::Index>(entries.size()) - numX);
    tr.colsU.resize(tr.rowsU.size());
    tr.allNodes = tr.valueNodes;
    for (std::size_t e = 0; e < entries.size(); ++e) {
        const auto k = static_cast<Eigen::Index>(e);
        if (k < numX) {
            tr.rowsX(k) = entries[e][0];
            tr.colsX(k) = entries[e][1];
        } else {
            tr.rowsU(k - numX) = entries[e][0];
            tr.colsU(k - numX) = entries[e][1] - n;
        }
        tr.allNodes.push_back(entries[e][2]);
    }
    return tr;
}

template <int N, int M>
std::string ConstraintContainerAD<N, M>::emit(const Traced& tr, const std::string& name) const {
    return "#include <math.h>\n\n" +
           core::codegen::emitFunction(*tr.graph, tr.valueNodes, name + "_values") + "\n" +
           core::codegen::emitFunction(*tr.graph, tr.allNodes, name + "_all");
}

template <int N, int M>
void ConstraintContainerAD<N, M>::compile(Traced& tr, const std::string& name,
                                          const core::codegen::JitSettings& settings) const {
    auto library = core::codegen::JitCompiler::compile(name, emit(tr, name), settings);
    const Fn values = reinterpret_cast<Fn>(library->symbol(name + "_values"));
    const Fn all = reinterpret_cast<Fn>(library->symbol(name + "_all"));
    using SizeFn = int (*)();
    const int work =
        std::max(reinterpret_cast<SizeFn>(library->symbol(name + "_values_work_size"))(),
                 reinterpret_cast<SizeFn>(library->symbol(name + "_all_work_size"))());
    // The function pointers are published last, with everything they need already in place.
    tr.workSize = static_cast<std::size_t>(std::max(work, 1));
    tr.library = library;
    tr.values = values;
    tr.all = all;
}

template <int N, int M>
void ConstraintContainerAD<N, M>::compileJIT(const std::string& name,
                                             const core::codegen::JitSettings& settings) {
    core::codegen::checkIdentifier(name, "ConstraintContainerAD::compileJIT");
    if (!this->initialized_)
        this->initialize();
    for (const bool terminal : {false, true}) {
        const Stack& s = terminal ? this->terminal_ : this->intermediate_;
        Traced& tr = *traced_[terminal ? 1 : 0];
        if (s.count() > 0 && !tr.all)
            compile(tr, name + (terminal ? "_terminal" : "_intermediate"), settings);
        if (work_.size() < tr.workSize)
            work_.resize(tr.workSize);
    }
}

template <int N, int M>
bool ConstraintContainerAD<N, M>::isCompiled() const {
    if (!this->initialized_)
        return false;
    for (const bool terminal : {false, true}) {
        const Stack& s = terminal ? this->terminal_ : this->intermediate_;
        const auto& tr = traced_[terminal ? 1 : 0];
        if (s.count() > 0 && !(tr && tr->all))
            return false;
    }
    return true;
}

template <int N, int M>
std::string ConstraintContainerAD<N, M>::source(const std::string& name, bool terminal) {
    core::codegen::checkIdentifier(name, "ConstraintContainerAD::source");
    if (!this->initialized_)
        this->initialize();
    return emit(*traced_[terminal ? 1 : 0], name);
}

template <int N, int M>
const typename ConstraintContainerAD<N, M>::Traced& ConstraintContainerAD<N, M>::fillInputs(
    bool terminal) {
    const int n = this->stateDim_, m = terminal ? 0 : this->controlDim_;
    for (int i = 0; i < n; ++i)
        in_[static_cast<std::size_t>(i)] = this->x_(i);
    for (int i = 0; i < m; ++i)
        in_[static_cast<std::size_t>(n + i)] = this->u_(i);
    in_[static_cast<std::size_t>(n + m)] = this->t_;
    return *traced_[terminal ? 1 : 0];
}

template <int N, int M>
bool ConstraintContainerAD<N, M>::runCompiled(Fn fn, const Traced& tr, double* out) {
    if (!fn)
        return false;
    if (work_.size() < tr.workSize)  // a clone made before compileJIT
        work_.resize(tr.workSize);
    fn(in_.data(), out, work_.data());
    return true;
}

template <int N, int M>
void ConstraintContainerAD<N, M>::computeValues(bool terminal, Stack& s) {
    if (s.count() == 0)
        return;
    const Traced& tr = fillInputs(terminal);
    if (runCompiled(tr.values, tr, s.g.data()))
        return;
    tr.graph->evaluate(in_.data(), interpreted_);
    for (Eigen::Index k = 0; k < s.count(); ++k)
        s.g(k) = interpreted_[static_cast<std::size_t>(tr.valueNodes[static_cast<std::size_t>(k)])];
}

template <int N, int M>
void ConstraintContainerAD<N, M>::computeJacobians(bool terminal, Stack& s) {
    if (s.count() == 0)
        return;
    const Traced& tr = fillInputs(terminal);
    if (!runCompiled(tr.all, tr, out_.data())) {
        tr.graph->evaluate(in_.data(), interpreted_);
        for (std::size_t e = 0; e < tr.allNodes.size(); ++e)
            out_[e] = interpreted_[static_cast<std::size_t>(tr.allNodes[e])];
    }
    const Eigen::Index k = s.count(), nx = s.rowsX.size(), nu = s.rowsU.size();
    s.g = Eigen::Map<const Eigen::VectorXd>(out_.data(), k);
    s.sx = Eigen::Map<const Eigen::VectorXd>(out_.data() + k, nx);
    s.su = Eigen::Map<const Eigen::VectorXd>(out_.data() + k + nx, nu);
    for (Eigen::Index e = 0; e < nx; ++e)
        s.Jx(s.rowsX(e), s.colsX(e)) = s.sx(e);
    for (Eigen::Index e = 0; e < nu; ++e)
        s.Ju(s.rowsU(e), s.colsU(e)) = s.su(e);
    s.valuesValid = true;
}

}  // namespace optcon
}  // namespace ct
