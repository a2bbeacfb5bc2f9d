#pragma once

#include <iostream>

#include <memory>
#include <vector>

#include "TermBase.h"

namespace ct {
namespace optcon {

/**
 * @brief A cost function with a second-order expansion: intermediate L(x, u, t) = sum_i L_i and
 * final Phi(x, t) = sum_j Phi_j, each a sum of TermBase terms.
 *
 * Set the point with setCurrentStateAndControl, then read values and derivatives; the expansion
 * is computed once per point (value, gradients and Hessians together) into preallocated members.
 * CostFunctionAnalytical sums the terms' analytic derivatives; CostFunctionAD compiles one
 * function for the whole sum. Clones deep-copy the terms.
 * Usage: `cost.setCurrentStateAndControl(x, u, t); const auto& q =
 * cost.stateDerivativeIntermediate();`
 */
template <int STATE_DIM, int CONTROL_DIM>
class CostFunctionQuadratic {
public:
    using TermT = TermBase<STATE_DIM, CONTROL_DIM>;
    using TermPtr = std::shared_ptr<TermT>;
    using StateVectorT = Eigen::Matrix<double, STATE_DIM, 1>;
    using ControlVectorT = Eigen::Matrix<double, CONTROL_DIM, 1>;
    using StateMatrixT = Eigen::Matrix<double, STATE_DIM, STATE_DIM>;
    using ControlMatrixT = Eigen::Matrix<double, CONTROL_DIM, CONTROL_DIM>;
    using FeedbackMatrixT = Eigen::Matrix<double, CONTROL_DIM, STATE_DIM>;
    using ApproximationT = QuadraticApproximation<STATE_DIM, CONTROL_DIM>;

    explicit CostFunctionQuadratic(int stateDim = STATE_DIM, int controlDim = CONTROL_DIM)
        : stateDim_(stateDim), controlDim_(controlDim) {
        core::checkDimensionArgument(STATE_DIM, stateDim, "CostFunctionQuadratic",
                                     "state dimension");
        core::checkDimensionArgument(CONTROL_DIM, controlDim, "CostFunctionQuadratic",
                                     "control dimension");
        x_.setZero(stateDim);
        u_.setZero(controlDim);
        intermediate_.setZero(stateDim, controlDim);
        terminal_.setZero(stateDim, controlDim);
    }
    CostFunctionQuadratic(const CostFunctionQuadratic& other)
        : stateDim_(other.stateDim_),
          controlDim_(other.controlDim_),
          x_(other.x_),
          u_(other.u_),
          t_(other.t_),
          intermediate_(other.intermediate_),
          terminal_(other.terminal_) {
        for (const auto& term : other.intermediateTerms_)
            intermediateTerms_.emplace_back(term->clone());
        for (const auto& term : other.finalTerms_)
            finalTerms_.emplace_back(term->clone());
    }
    CostFunctionQuadratic& operator=(const CostFunctionQuadratic&) = delete;
    virtual ~CostFunctionQuadratic() = default;

    virtual CostFunctionQuadratic* clone() const = 0;

    //! Adds a term of L; returns its index. verbose prints the term's name (as the original).
    std::size_t addIntermediateTerm(const TermPtr& term, bool verbose = false) {
        checkTerm(term, "addIntermediateTerm");
        intermediateTerms_.push_back(term);
        termsChanged();
        if (verbose)
            std::cout << "added intermediate cost term '" << term->name() << "'" << std::endl;
        return intermediateTerms_.size() - 1;
    }
    //! Adds a term of Phi; returns its index. verbose prints the term's name.
    std::size_t addFinalTerm(const TermPtr& term, bool verbose = false) {
        checkTerm(term, "addFinalTerm");
        finalTerms_.push_back(term);
        termsChanged();
        if (verbose)
            std::cout << "added final cost term '" << term->name() << "'" << std::endl;
        return finalTerms_.size() - 1;
    }
    const std::vector<TermPtr>& intermediateTerms() const { return intermediateTerms_; }
    const std::vector<TermPtr>& finalTerms() const { return finalTerms_; }
    //! The first term with this name, or nullptr.
    TermPtr findTerm(const std::string& name) const {
        for (const auto* list : {&intermediateTerms_, &finalTerms_})
            for (const auto& term : *list)
                if (term->name() == name)
                    return term;
        return nullptr;
    }

    void setCurrentStateAndControl(const StateVectorT& x, const ControlVectorT& u, double t = 0.0) {
        core::checkSize(x, stateDim_, "CostFunctionQuadratic::setCurrentStateAndControl", "x");
        core::checkSize(u, controlDim_, "CostFunctionQuadratic::setCurrentStateAndControl", "u");
        core::checkFinite(x, "CostFunctionQuadratic::setCurrentStateAndControl", "x");
        core::checkFinite(u, "CostFunctionQuadratic::setCurrentStateAndControl", "u");
        if (!std::isfinite(t))
            throw ct::Error("CostFunctionQuadratic::setCurrentStateAndControl: t is not finite");
        x_ = x;
        u_ = u;
        t_ = t;
        intermediateValid_ = terminalValid_ = false;
    }
    const StateVectorT& getState() const { return x_; }
    const ControlVectorT& getControl() const { return u_; }
    double getTime() const { return t_; }

    //! L(x, u, t).
    double evaluateIntermediate() { return sumValues(intermediateTerms_); }
    //! Phi(x, t).
    double evaluateTerminal() { return sumValues(finalTerms_); }

    const StateVectorT& stateDerivativeIntermediate() { return intermediate().lx; }
    const StateVectorT& stateDerivativeTerminal() { return terminal().lx; }
    const StateMatrixT& stateSecondDerivativeIntermediate() { return intermediate().lxx; }
    const StateMatrixT& stateSecondDerivativeTerminal() { return terminal().lxx; }
    const ControlVectorT& controlDerivativeIntermediate() { return intermediate().lu; }
    const ControlVectorT& controlDerivativeTerminal() { return terminal().lu; }
    const ControlMatrixT& controlSecondDerivativeIntermediate() { return intermediate().luu; }
    const ControlMatrixT& controlSecondDerivativeTerminal() { return terminal().luu; }
    //! d^2 L / du dx, m x n.
    const FeedbackMatrixT& stateControlDerivativeIntermediate() { return intermediate().lux; }
    const FeedbackMatrixT& stateControlDerivativeTerminal() { return terminal().lux; }

    //! The whole expansion of L at the current point (value included).
    const ApproximationT& intermediate() {
        if (!intermediateValid_) {
            computeApproximation(false, intermediate_);
            checkApproximation(intermediate_, "intermediate");
            intermediateValid_ = true;
        }
        return intermediate_;
    }
    //! The whole expansion of Phi at the current point.
    const ApproximationT& terminal() {
        if (!terminalValid_) {
            computeApproximation(true, terminal_);
            checkApproximation(terminal_, "final");
            terminalValid_ = true;
        }
        return terminal_;
    }

    int stateDim() const { return stateDim_; }
    int controlDim() const { return controlDim_; }

protected:
    //! Writes value, gradients and Hessians of L (terminal = false) or Phi at (x_, u_, t_).
    virtual void computeApproximation(bool terminal, ApproximationT& out) = 0;
    //! Called when a term is added.
    virtual void termsChanged() {}

    int stateDim_, controlDim_;
    StateVectorT x_;
    ControlVectorT u_;
    double t_ = 0.0;
    std::vector<TermPtr> intermediateTerms_, finalTerms_;

private:
    double sumValues(const std::vector<TermPtr>& terms) {
        double sum = 0.0;
        for (const auto& term : terms)
            sum += term->evaluate(x_, u_, t_);
        if (!std::isfinite(sum))
            throw ct::Error("CostFunctionQuadratic: the cost is not finite at t = " +
                            std::to_string(t_));
        return sum;
    }
    void checkTerm(const TermPtr& term, const char* where) const {
        if (!term)
            throw ct::Error(std::string("CostFunctionQuadratic::") + where + ": the term is null");
        if (term->stateDim() != stateDim_ || term->controlDim() != controlDim_) {
            std::ostringstream os;
            os << "CostFunctionQuadratic::" << where << ": term '" << term->name() << "' has "
               << term->stateDim() << " states and " << term->controlDim()
               << " controls, the cost function " << stateDim_ << " and " << controlDim_;
            throw ct::Error(os.str());
        }
    }
    void checkApproximation(const ApproximationT& a, const char* which) const {
        if (!std::isfinite(a.value) || !a.lx.allFinite() || !a.lu.allFinite() ||
            !a.lxx.allFinite() || !a.luu.allFinite() || !a.lux.allFinite())
            throw ct::Error(std::string("CostFunctionQuadratic: the ") + which +
                            " cost or its derivatives are not finite at t = " + std::to_string(t_));
    }

    ApproximationT intermediate_, terminal_;
    bool intermediateValid_ = false, terminalValid_ = false;
};

}  // namespace optcon
}  // namespace ct
