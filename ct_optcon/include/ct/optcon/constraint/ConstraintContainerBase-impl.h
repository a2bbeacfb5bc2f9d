#pragma once

#include <iostream>
#include <sstream>

namespace ct {
namespace optcon {

template <int N, int M>
ConstraintContainerBase<N, M>::ConstraintContainerBase(int stateDim, int controlDim)
    : stateDim_(stateDim), controlDim_(controlDim) {
    core::checkDimensionArgument(N, stateDim, "ConstraintContainer", "state dimension");
    core::checkDimensionArgument(M, controlDim, "ConstraintContainer", "control dimension");
    x_.setZero(stateDim);
    u_.setZero(controlDim);
    uZero_.setZero(controlDim);
    for (Stack* s : {&intermediate_, &terminal_}) {
        s->lb.resize(0);
        s->ub.resize(0);
    }
}

template <int N, int M>
ConstraintContainerBase<N, M>::ConstraintContainerBase(const ConstraintContainerBase& other)
    : stateDim_(other.stateDim_),
      controlDim_(other.controlDim_),
      x_(other.x_),
      u_(other.u_),
      uZero_(other.uZero_),
      t_(other.t_),
      pointSet_(other.pointSet_),
      initialized_(other.initialized_),
      intermediate_(other.intermediate_),
      terminal_(other.terminal_) {
    for (Stack* s : {&intermediate_, &terminal_})
        for (auto& term : s->terms)
            term.reset(term->clone());
}

template <int N, int M>
void ConstraintContainerBase<N, M>::addIntermediateConstraint(TermPtr constraint, bool verbose) {
    addConstraint(false, std::move(constraint), verbose, "addIntermediateConstraint");
}

template <int N, int M>
void ConstraintContainerBase<N, M>::addTerminalConstraint(TermPtr constraint, bool verbose) {
    addConstraint(true, std::move(constraint), verbose, "addTerminalConstraint");
}

template <int N, int M>
void ConstraintContainerBase<N, M>::addConstraint(bool terminal, TermPtr term, bool verbose,
                                                  const char* where) {
    if (!term)
        throw ct::Error(std::string("ConstraintContainer::") + where + ": the constraint is null");
    const std::string name = term->getName();
    if (term->stateDim() != stateDim_ || term->controlDim() != controlDim_) {
        std::ostringstream os;
        os << "ConstraintContainer::" << where << ": constraint '" << name << "' has "
           << term->stateDim() << " states and " << term->controlDim()
           << " controls, the container " << stateDim_ << " and " << controlDim_;
        throw ct::Error(os.str());
    }
    const Eigen::Index k = static_cast<Eigen::Index>(term->getConstraintSize());
    const VectorXs& lb = term->getLowerBound();
    const VectorXs& ub = term->getUpperBound();
    if (lb.size() != k || ub.size() != k) {
        std::ostringstream os;
        os << "ConstraintContainer::" << where << ": constraint '" << name << "' has " << k
           << " rows but bounds of sizes " << lb.size() << " and " << ub.size();
        throw ct::Error(os.str());
    }
    Stack& s = terminal ? terminal_ : intermediate_;
    const Eigen::Index offset = s.lb.size();
    VectorXs newLb(offset + k), newUb(offset + k);
    newLb << s.lb, lb;
    newUb << s.ub, ub;
    s.terms.push_back(std::move(term));
    s.offsets.push_back(offset);
    s.lb.swap(newLb);
    s.ub.swap(newUb);
    initialized_ = false;
    termsChanged();
    if (verbose)
        std::cout << "ConstraintContainer: added " << (terminal ? "terminal" : "intermediate")
                  << " constraint '" << name << "' with " << k << " rows (rows " << offset << " to "
                  << offset + k - 1 << ")" << std::endl;
}

template <int N, int M>
void ConstraintContainerBase<N, M>::initialize() {
    for (const bool terminal : {false, true}) {
        Stack& s = terminal ? terminal_ : intermediate_;
        const Eigen::Index k = s.count();
        s.g.setZero(k);
        s.upper.setZero(k);
        s.lower.setZero(k);
        s.total.setZero(k);
        s.Jx.setZero(k, stateDim_);
        s.Ju.setZero(k, controlDim_);
        s.valuesValid = s.jacobiansValid = s.violationsValid = false;
        initializeStack(terminal, s);
        if (terminal) {
            s.rowsU.resize(0);
            s.colsU.resize(0);
        }
        for (const bool state : {true, false}) {
            const Eigen::VectorXi& rows = state ? s.rowsX : s.rowsU;
            const Eigen::VectorXi& cols = state ? s.colsX : s.colsU;
            const int dim = state ? stateDim_ : controlDim_;
            bool ok = rows.size() == cols.size();
            for (Eigen::Index e = 0; ok && e < rows.size(); ++e)
                ok = rows(e) >= 0 && rows(e) < k && cols(e) >= 0 && cols(e) < dim;
            if (!ok)
                throw ct::Error(std::string("ConstraintContainer::initialize: the ") +
                                (terminal ? "terminal " : "intermediate ") +
                                (state ? "state" : "input") +
                                " sparsity pattern has an entry outside the Jacobian");
        }
        s.sx.setZero(s.rowsX.size());
        s.su.setZero(s.rowsU.size());
    }
    initialized_ = true;
}

template <int N, int M>
void ConstraintContainerBase<N, M>::stackTermPatterns(bool terminal, Stack& s) {
    std::vector<int> rowsX, colsX, rowsU, colsU;
    Eigen::VectorXi r, c;
    for (std::size_t i = 0; i < s.terms.size(); ++i) {
        TermT& term = *s.terms[i];
        const int offset = static_cast<int>(s.offsets[i]);
        const int k = static_cast<int>(term.getConstraintSize());
        for (const bool state : {true, false}) {
            if (!state && terminal)
                continue;
            std::size_t nnz;
            if (state) {
                term.sparsityPatternState(r, c);
                nnz = term.getNumNonZerosJacobianState();
            } else {
                term.sparsityPatternInput(r, c);
                nnz = term.getNumNonZerosJacobianInput();
            }
            const int dim = state ? stateDim_ : controlDim_;
            std::ostringstream os;
            if (r.size() != c.size() || static_cast<std::size_t>(r.size()) != nnz)
                os << "its " << (state ? "state" : "input") << " sparsity pattern has " << r.size()
                   << " rows and " << c.size() << " columns, expected " << nnz
                   << " (getNumNonZeros)";
            for (Eigen::Index e = 0; os.str().empty() && e < r.size(); ++e)
                if (r(e) < 0 || r(e) >= k || c(e) < 0 || c(e) >= dim)
                    os << "its " << (state ? "state" : "input") << " sparsity pattern entry " << e
                       << " (" << r(e) << ", " << c(e) << ") is outside the " << k << "x" << dim
                       << " Jacobian";
            if (!os.str().empty())
                throw ct::Error("ConstraintContainer: constraint '" + term.getName() +
                                "': " + os.str());
            auto& rows = state ? rowsX : rowsU;
            auto& cols = state ? colsX : colsU;
            for (Eigen::Index e = 0; e < r.size(); ++e) {
                rows.push_back(offset + r(e));
                cols.push_back(c(e));
            }
        }
    }
    auto toEigen = [](const std::vector<int>& v, Eigen::VectorXi& out) {
        out = Eigen::Map<const Eigen::VectorXi>(v.data(), static_cast<Eigen::Index>(v.size()));
    };
    toEigen(rowsX, s.rowsX);
    toEigen(colsX, s.colsX);
    toEigen(rowsU, s.rowsU);
    toEigen(colsU, s.colsU);
}

template <int N, int M>
void ConstraintContainerBase<N, M>::gatherSparse(Stack& s) {
    for (Eigen::Index e = 0; e < s.rowsX.size(); ++e)
        s.sx(e) = s.Jx(s.rowsX(e), s.colsX(e));
    for (Eigen::Index e = 0; e < s.rowsU.size(); ++e)
        s.su(e) = s.Ju(s.rowsU(e), s.colsU(e));
}

template <int N, int M>
void ConstraintContainerBase<N, M>::setCurrentStateAndControl(const StateVectorT& x,
                                                              const ControlVectorT& u, double t) {
    const char* where = "ConstraintContainer::setCurrentStateAndControl";
    core::checkSize(x, stateDim_, where, "x");
    core::checkSize(u, controlDim_, where, "u");
    core::checkFinite(x, where, "x");
    core::checkFinite(u, where, "u");
    if (!std::isfinite(t))
        throw ct::Error(std::string(where) + ": t is not finite");
    // The same point again (a rollout's cost and its violation at one stage): the values and
    // Jacobians computed for it stay valid.
    if (pointSet_ && t == t_ && x == x_ && u == u_)
        return;
    x_ = x;
    u_ = u;
    t_ = t;
    pointSet_ = true;
    for (Stack* s : {&intermediate_, &terminal_})
        s->valuesValid = s->jacobiansValid = s->violationsValid = false;
}

template <int N, int M>
typename ConstraintContainerBase<N, M>::Stack& ConstraintContainerBase<N, M>::prepare(
    bool terminal, const char* where) {
    if (!pointSet_)
        throw ct::Error(std::string("ConstraintContainer::") + where +
                        ": no point set; call setCurrentStateAndControl first");
    return initializedStack(terminal);
}

template <int N, int M>
typename ConstraintContainerBase<N, M>::Stack& ConstraintContainerBase<N, M>::initializedStack(
    bool terminal) {
    if (!initialized_)
        initialize();
    return terminal ? terminal_ : intermediate_;
}

template <int N, int M>
const Eigen::VectorXd& ConstraintContainerBase<N, M>::values(bool terminal, const char* where) {
    Stack& s = prepare(terminal, where);
    if (!s.valuesValid) {
        computeValues(terminal, s);
        checkFiniteResult(s, false, terminal);
        s.valuesValid = true;
    }
    return s.g;
}

template <int N, int M>
const typename ConstraintContainerBase<N, M>::Stack& ConstraintContainerBase<N, M>::jacobians(
    bool terminal, const char* where) {
    Stack& s = prepare(terminal, where);
    if (!s.jacobiansValid) {
        computeJacobians(terminal, s);
        checkFiniteResult(s, true, terminal);
        if (s.valuesValid)  // the engine computed the values as well
            checkFiniteResult(s, false, terminal);
        s.jacobiansValid = true;
    }
    return s;
}

template <int N, int M>
const typename ConstraintContainerBase<N, M>::Stack& ConstraintContainerBase<N, M>::violations(
    bool terminal) {
    values(terminal,
           terminal ? "getTotalBoundsViolationTerminal" : "getTotalBoundsViolationIntermediate");
    Stack& s = terminal ? terminal_ : intermediate_;
    if (!s.violationsValid) {
        for (Eigen::Index i = 0; i < s.count(); ++i) {
            const double above = s.g(i) - s.ub(i), below = s.g(i) - s.lb(i);
            s.upper(i) = above > 0.0 ? above : 0.0;
            s.lower(i) = below < 0.0 ? below : 0.0;
            s.total(i) = above > 0.0 ? above : below < 0.0 ? below : 0.0;
        }
        s.violationsValid = true;
    }
    return s;
}

template <int N, int M>
void ConstraintContainerBase<N, M>::checkFiniteResult(const Stack& s, bool jacobians,
                                                      bool terminal) const {
    const bool finite =
        jacobians ? (core::allFinite(s.Jx) && core::allFinite(s.Ju)) : core::allFinite(s.g);
    if (finite)
        return;
    for (std::size_t i = 0; i < s.terms.size(); ++i) {
        const Eigen::Index k = static_cast<Eigen::Index>(s.terms[i]->getConstraintSize());
        const bool bad = jacobians ? !(core::allFinite(s.Jx.middleRows(s.offsets[i], k)) &&
                                       core::allFinite(s.Ju.middleRows(s.offsets[i], k)))
                                   : !core::allFinite(s.g.segment(s.offsets[i], k));
        if (bad) {
            std::ostringstream os;
            os << "ConstraintContainer: the " << (jacobians ? "Jacobian" : "value") << " of "
               << (terminal ? "terminal" : "intermediate") << " constraint '"
               << s.terms[i]->getName() << "' (rows " << s.offsets[i] << " to "
               << s.offsets[i] + k - 1 << ") is not finite at t = " << t_;
            throw ct::Error(os.str());
        }
    }
}

template <int N, int M>
void ConstraintContainerBase<N, M>::pattern(bool terminal, bool state, Eigen::VectorXi& rows,
                                            Eigen::VectorXi& cols) {
    const Stack& s = initializedStack(terminal);
    rows = state ? s.rowsX : s.rowsU;
    cols = state ? s.colsX : s.colsU;
}

template <int N, int M>
size_t ConstraintContainerBase<N, M>::nonZeros(bool terminal, bool state) {
    const Stack& s = initializedStack(terminal);
    return static_cast<size_t>((state ? s.rowsX : s.rowsU).size());
}

}  // namespace optcon
}  // namespace ct
