#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "term/ConstraintBase.h"

namespace ct {
namespace optcon {

/**
 * @brief A stack of constraint terms, intermediate (on every stage, g(x, u, t)) and terminal (on
 * the last state, g(x, t)): lb <= [g_1; g_2; ...] <= ub with the rows of the terms concatenated
 * in insertion order (not summed).
 *
 * This is the interface the solvers use. Set the point with setCurrentStateAndControl, then read
 * the values, the dense Jacobians, or the values of their structural non-zeros (in the order of
 * the sparsity patterns). Results are computed once per point into preallocated members: after
 * initialize() (done on first use) none of the evaluate or Jacobian getters allocates. Terminal
 * terms are evaluated at u = 0 and their input Jacobian is a count x m zero matrix. Adding a term
 * re-initialises on the next use. clone() deep-copies the terms and the buffers, so each solver
 * thread works on its own clone. ConstraintContainerAnalytical stacks the terms' own Jacobians,
 * ConstraintContainerAD takes them from the codegen engine.
 * Usage: `c.setCurrentStateAndControl(x, u, t); const Eigen::VectorXd& g =
 * c.evaluateIntermediate();`
 */
template <int STATE_DIM, int CONTROL_DIM>
class ConstraintContainerBase {
public:
    using TermT = ConstraintBase<STATE_DIM, CONTROL_DIM, double>;
    using TermPtr = std::shared_ptr<TermT>;
    using StateVectorT = Eigen::Matrix<double, STATE_DIM, 1>;
    using ControlVectorT = Eigen::Matrix<double, CONTROL_DIM, 1>;
    using VectorXs = Eigen::VectorXd;
    using MatrixXs = Eigen::MatrixXd;

    explicit ConstraintContainerBase(int stateDim = STATE_DIM, int controlDim = CONTROL_DIM);
    ConstraintContainerBase(const ConstraintContainerBase& other);
    ConstraintContainerBase& operator=(const ConstraintContainerBase&) = delete;
    virtual ~ConstraintContainerBase() = default;

    virtual ConstraintContainerBase* clone() const = 0;

    //! Appends the rows of a term to the intermediate constraints (prints them if verbose).
    void addIntermediateConstraint(TermPtr constraint, bool verbose = false);
    //! Appends the rows of a term of x alone to the terminal constraints.
    void addTerminalConstraint(TermPtr constraint, bool verbose = false);
    //! Sizes every buffer and builds the sparsity patterns (and the derivative code for AD).
    void initialize();
    bool isInitialized() const { return initialized_; }

    //! The point (x, u, t) at which everything is evaluated; x and u must be finite.
    void setCurrentStateAndControl(const StateVectorT& x, const ControlVectorT& u, double t = 0.0);
    const StateVectorT& getState() const { return x_; }
    const ControlVectorT& getControl() const { return u_; }
    double getTime() const { return t_; }

    //! The stacked intermediate values g(x, u, t).
    const VectorXs& evaluateIntermediate() { return values(false, "evaluateIntermediate"); }
    //! The stacked terminal values g(x, t).
    const VectorXs& evaluateTerminal() { return values(true, "evaluateTerminal"); }

    const MatrixXs& jacobianStateIntermediate() {
        return jacobians(false, "jacobianStateIntermediate").Jx;
    }
    const MatrixXs& jacobianStateTerminal() { return jacobians(true, "jacobianStateTerminal").Jx; }
    const MatrixXs& jacobianInputIntermediate() {
        return jacobians(false, "jacobianInputIntermediate").Ju;
    }
    //! count x m zeros (terminal constraints do not depend on u).
    const MatrixXs& jacobianInputTerminal() { return jacobians(true, "jacobianInputTerminal").Ju; }

    //! The values of the structural non-zeros of dg/dx, in the order of the sparsity pattern.
    const VectorXs& jacobianStateSparseIntermediate() {
        return jacobians(false, "jacobianStateSparseIntermediate").sx;
    }
    const VectorXs& jacobianStateSparseTerminal() {
        return jacobians(true, "jacobianStateSparseTerminal").sx;
    }
    const VectorXs& jacobianInputSparseIntermediate() {
        return jacobians(false, "jacobianInputSparseIntermediate").su;
    }
    //! Empty (terminal constraints do not depend on u).
    const VectorXs& jacobianInputSparseTerminal() {
        return jacobians(true, "jacobianInputSparseTerminal").su;
    }

    //! Row and column of each structural non-zero of the stacked dg/dx.
    void sparsityPatternStateIntermediate(Eigen::VectorXi& rows, Eigen::VectorXi& cols) {
        pattern(false, true, rows, cols);
    }
    void sparsityPatternStateTerminal(Eigen::VectorXi& rows, Eigen::VectorXi& cols) {
        pattern(true, true, rows, cols);
    }
    //! Row and column of each structural non-zero of the stacked dg/du (none for terminal).
    void sparsityPatternInputIntermediate(Eigen::VectorXi& rows, Eigen::VectorXi& cols) {
        pattern(false, false, rows, cols);
    }
    void sparsityPatternInputTerminal(Eigen::VectorXi& rows, Eigen::VectorXi& cols) {
        pattern(true, false, rows, cols);
    }
    size_t getJacobianStateNonZeroCountIntermediate() { return nonZeros(false, true); }
    size_t getJacobianStateNonZeroCountTerminal() { return nonZeros(true, true); }
    size_t getJacobianInputNonZeroCountIntermediate() { return nonZeros(false, false); }
    size_t getJacobianInputNonZeroCountTerminal() { return nonZeros(true, false); }

    const VectorXs& getLowerBoundsIntermediate() const { return intermediate_.lb; }
    const VectorXs& getUpperBoundsIntermediate() const { return intermediate_.ub; }
    const VectorXs& getLowerBoundsTerminal() const { return terminal_.lb; }
    const VectorXs& getUpperBoundsTerminal() const { return terminal_.ub; }

    //! max(g - ub, 0), row by row (zero where satisfied or unbounded).
    const VectorXs& getUpperBoundsViolationIntermediate() { return violations(false).upper; }
    const VectorXs& getUpperBoundsViolationTerminal() { return violations(true).upper; }
    //! min(g - lb, 0), row by row.
    const VectorXs& getLowerBoundsViolationIntermediate() { return violations(false).lower; }
    const VectorXs& getLowerBoundsViolationTerminal() { return violations(true).lower; }
    //! g - ub where g > ub, g - lb where g < lb, else 0.
    const VectorXs& getTotalBoundsViolationIntermediate() { return violations(false).total; }
    const VectorXs& getTotalBoundsViolationTerminal() { return violations(true).total; }

    size_t getIntermediateConstraintsCount() const {
        return static_cast<size_t>(intermediate_.lb.size());
    }
    size_t getTerminalConstraintsCount() const { return static_cast<size_t>(terminal_.lb.size()); }
    size_t getConstraintsCount() const {
        return getIntermediateConstraintsCount() + getTerminalConstraintsCount();
    }
    const std::vector<TermPtr>& getIntermediateConstraints() const { return intermediate_.terms; }
    const std::vector<TermPtr>& getTerminalConstraints() const { return terminal_.terms; }

    int stateDim() const { return stateDim_; }
    int controlDim() const { return controlDim_; }

protected:
    //! One stack of terms (intermediate or terminal) with everything an evaluation writes.
    struct Stack {
        std::vector<TermPtr> terms;
        std::vector<Eigen::Index> offsets;  // first row of each term
        VectorXs lb, ub;
        VectorXs g, sx, su, upper, lower, total;
        MatrixXs Jx, Ju;
        Eigen::VectorXi rowsX, colsX, rowsU, colsU;
        bool valuesValid = false, jacobiansValid = false, violationsValid = false;
        Eigen::Index count() const { return lb.size(); }
    };

    //! Fills the sparsity patterns of s (and prepares the engine); buffers are already sized.
    virtual void initializeStack(bool terminal, Stack& s) = 0;
    //! Writes s.g at the current point.
    virtual void computeValues(bool terminal, Stack& s) = 0;
    //! Writes s.Jx, s.Ju (intermediate only), s.sx and s.su at the current point; may also write
    //! s.g and set s.valuesValid.
    virtual void computeJacobians(bool terminal, Stack& s) = 0;
    //! Called when a term is added.
    virtual void termsChanged() {}

    //! The terms' own sparsity patterns, stacked (checked against their sizes).
    void stackTermPatterns(bool terminal, Stack& s);
    //! s.sx and s.su from the dense Jacobians, at the patterns' entries.
    static void gatherSparse(Stack& s);
    //! The input at which terms are evaluated: u, or zero for terminal terms.
    const ControlVectorT& controlOf(bool terminal) const { return terminal ? uZero_ : u_; }

    int stateDim_, controlDim_;
    StateVectorT x_;
    ControlVectorT u_, uZero_;
    double t_ = 0.0;
    bool pointSet_ = false, initialized_ = false;
    Stack intermediate_, terminal_;

private:
    void addConstraint(bool terminal, TermPtr constraint, bool verbose, const char* where);
    //! The stack, after initialize() if that is due.
    Stack& initializedStack(bool terminal);
    Stack& prepare(bool terminal, const char* where);
    void pattern(bool terminal, bool state, Eigen::VectorXi& rows, Eigen::VectorXi& cols);
    size_t nonZeros(bool terminal, bool state);
    const VectorXs& values(bool terminal, const char* where);
    const Stack& jacobians(bool terminal, const char* where);
    const Stack& violations(bool terminal);
    void checkFiniteResult(const Stack& s, bool jacobians, bool terminal) const;
};

}  // namespace optcon
}  // namespace ct

#include "ConstraintContainerBase-impl.h"

namespace ct {
namespace optcon {
// Compiled once in libct_optcon (src/constraint/Instantiations.cpp).
extern template class ConstraintContainerBase<Eigen::Dynamic, Eigen::Dynamic>;
}  // namespace optcon
}  // namespace ct
