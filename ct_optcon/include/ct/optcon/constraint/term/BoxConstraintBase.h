#pragma once

#include "ConstraintBase.h"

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
class BoxConstraintBase : public ConstraintBase<STATE_DIM, CONTROL_DIM, SCALAR> {
public:
    using Base = ConstraintBase<STATE_DIM, CONTROL_DIM, SCALAR>;
    using typename Base::ControlVectorT;
    using typename Base::MatrixXs;
    using typename Base::StateVectorT;
    using typename Base::TracedControl;
    using typename Base::TracedState;
    using typename Base::TracedVector;
    using typename Base::VectorXs;

    typename Base::VectorXs evaluate(const StateVectorT& x, const ControlVectorT& u,
                                     SCALAR) override {
        VectorXs g(indices_.size());
        compute(x, u, g);
        return g;
    }
    void evaluateInto(const StateVectorT& x, const ControlVectorT& u, SCALAR,
                      Eigen::Ref<VectorXs> g) override {
        compute(x, u, g);
    }
    MatrixXs jacobianState(const StateVectorT& x, const ControlVectorT& u, SCALAR t) override {
        MatrixXs J(indices_.size(), this->stateDim_);
        jacobianStateInto(x, u, t, J);
        return J;
    }
    MatrixXs jacobianInput(const StateVectorT& x, const ControlVectorT& u, SCALAR t) override {
        MatrixXs J(indices_.size(), this->controlDim_);
        jacobianInputInto(x, u, t, J);
        return J;
    }
    void jacobianStateInto(const StateVectorT&, const ControlVectorT&, SCALAR,
                           Eigen::Ref<MatrixXs> J) override {
        selection(!onInputs_, J);
    }
    void jacobianInputInto(const StateVectorT&, const ControlVectorT&, SCALAR,
                           Eigen::Ref<MatrixXs> J) override {
        selection(onInputs_, J);
    }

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

    TracedVector evaluateTraced(const TracedState& x, const TracedControl& u,
                                core::ADCGScalar) const override {
        TracedVector g(indices_.size());
        compute(x, u, g);
        return g;
    }
    bool isTraceable() const override { return true; }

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
    template <typename X, typename U, typename Out>
    void compute(const X& x, const U& u, Out&& g) const {
        for (Eigen::Index k = 0; k < indices_.size(); ++k)
            g(k) = onInputs_ ? u(indices_(k)) : x(indices_(k));
    }
    void selection(bool active, Eigen::Ref<MatrixXs> J) const {
        J.setZero();
        if (active)
            for (Eigen::Index k = 0; k < indices_.size(); ++k)
                J(k, indices_(k)) = SCALAR(1);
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
