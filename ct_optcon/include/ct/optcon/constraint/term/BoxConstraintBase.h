#pragma once

#include "AnalyticConstraintBase.h"

namespace ct {
namespace optcon {

/**
 * @brief A box constraint lb <= v_S <= ub on the selected entries S of the state (v = x) or of
 * the input (v = u): row k is g_k = v_{S_k}, whose Jacobian is one 1 at column S_k.
 *
 * The selection is a 0/1 sparsity vector over v (as in the original toolbox); lb and ub have one
 * entry per selected index. Solvers treat such rows natively (ControlInputConstraint,
 * StateConstraint, TerminalConstraint derive from it).
 * Usage: derive and call `BoxConstraintBase(lb, ub, sparsity, n, m, onInputs, "MyBox")`.
 */
template <int STATE_DIM, int CONTROL_DIM, typename SCALAR = double>
class BoxConstraintBase
    : public AnalyticConstraintBase<BoxConstraintBase<STATE_DIM, CONTROL_DIM, SCALAR>, STATE_DIM,
                                    CONTROL_DIM, SCALAR, true> {
public:
    using Base = AnalyticConstraintBase<BoxConstraintBase, STATE_DIM, CONTROL_DIM, SCALAR, true>;
    using typename Base::VectorXs;

    size_t getNumNonZerosJacobianState() const override {
        return onInputs_ ? 0 : static_cast<size_t>(indices_.size());
    }
    size_t getNumNonZerosJacobianInput() const override {
        return onInputs_ ? static_cast<size_t>(indices_.size()) : 0;
    }
    void sparsityPatternState(Eigen::VectorXi& rows, Eigen::VectorXi& cols) override {
        pattern(!onInputs_, rows, cols);
    }
    void sparsityPatternInput(Eigen::VectorXi& rows, Eigen::VectorXi& cols) override {
        pattern(onInputs_, rows, cols);
    }

    //! The 0/1 selection vector over the states or the inputs.
    const Eigen::VectorXi& getSparsityVector() const { return sparsity_; }
    //! The state or input index that each row bounds.
    const Eigen::VectorXi& getBoxIndices() const { return indices_; }
    //! True if the rows bound inputs, false if they bound states.
    bool boundsInputs() const { return onInputs_; }

protected:
    /**
     * @brief Checks the selection (size n or m, entries 0 or 1) and that lb and ub have one entry
     * per selected index; errors name `className`.
     */
    BoxConstraintBase(const VectorXs& lb, const VectorXs& ub, const Eigen::VectorXi& sparsity,
                      int stateDim, int controlDim, bool onInputs, const char* className)
        : Base(stateDim, controlDim, className), sparsity_(sparsity), onInputs_(onInputs) {
        const int dim = onInputs ? controlDim : stateDim;
        const char* what = onInputs ? "inputs" : "states";
        if (sparsity.size() != dim) {
            std::ostringstream os;
            os << className << ": the sparsity vector has size " << sparsity.size() << ", expected "
               << dim << " (the number of " << what << ")";
            throw ct::Error(os.str());
        }
        int selected = 0;
        for (int i = 0; i < dim; ++i) {
            if (sparsity(i) != 0 && sparsity(i) != 1) {
                std::ostringstream os;
                os << className << ": sparsity entry " << i << " is " << sparsity(i)
                   << ", expected 0 or 1";
                throw ct::Error(os.str());
            }
            selected += sparsity(i);
        }
        for (const auto* b : {&lb, &ub})
            if (b->size() != selected) {
                std::ostringstream os;
                os << className << ": " << (b == &lb ? "the lower bound" : "the upper bound")
                   << " has size " << b->size() << ", expected " << selected << " (the number of "
                   << what << " selected by the sparsity vector)";
                throw ct::Error(os.str());
            }
        indices_.resize(selected);
        for (int i = 0, k = 0; i < dim; ++i)
            if (sparsity(i) == 1)
                indices_(k++) = i;
        this->setBounds(lb, ub);
    }
    //! The size of the bounded vector for a selection of this size: the template size if fixed.
    static int selectedDim(Eigen::Index sparsitySize, int compileTimeDim) {
        return compileTimeDim == Eigen::Dynamic ? static_cast<int>(sparsitySize) : compileTimeDim;
    }

private:
    friend Base;
    // The traced value takes no coefficient, so it is traceable for every scalar.
    template <typename T, typename X, typename U, typename Out>
    void value(const X& x, const U& u, Out&& g) const {
        for (Eigen::Index k = 0; k < indices_.size(); ++k)
            g(k) = onInputs_ ? u(indices_(k)) : x(indices_(k));
    }
    template <typename X, typename U, typename J>
    void stateJacobian(const X&, const U&, J& jacobian) const {
        selection(!onInputs_, jacobian);
    }
    template <typename X, typename U, typename J>
    void inputJacobian(const X&, const U&, J& jacobian) const {
        selection(onInputs_, jacobian);
    }
    template <typename J>
    void selection(bool active, J& jacobian) const {
        jacobian.setZero();
        if (active)
            for (Eigen::Index k = 0; k < indices_.size(); ++k)
                jacobian(k, indices_(k)) = SCALAR(1);
    }
    void pattern(bool active, Eigen::VectorXi& rows, Eigen::VectorXi& cols) const {
        if (!active) {
            rows.resize(0);
            cols.resize(0);
            return;
        }
        rows.resize(indices_.size());
        for (Eigen::Index k = 0; k < indices_.size(); ++k)
            rows(k) = static_cast<int>(k);
        cols = indices_;
    }

    Eigen::VectorXi sparsity_, indices_;
    bool onInputs_;
};

}  // namespace optcon
}  // namespace ct
