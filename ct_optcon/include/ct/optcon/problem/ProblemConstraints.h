#pragma once

#include <cmath>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "../constraint/ConstraintChecks.h"
#include "../constraint/ConstraintContainerBase.h"

namespace ct {
namespace optcon {

/**
 * @brief The constraint containers of an optimal control problem, each null when there is none:
 * box constraints on the inputs, box constraints on the states, and general constraints
 * lb <= g(x, u, t) <= ub (a discrete-time problem passes stage k as t).
 *
 * The setters check a container before taking it (nothing changes if a check fails): it must have
 * the problem's dimensions, and the box containers must consist of box rows (one input or state
 * each, coefficient 1: ControlInputConstraint, StateConstraint), which solvers treat natively.
 * ContinuousOptConProblem and DiscreteOptConProblem derive from it: Problem is the deriving class
 * (its getNonlinearSystem() gives the dimensions) and `owner` its name, which errors start with.
 * Usage: `class MyProblem : public ProblemConstraints<MyProblem, N, M>` constructed with
 * `ProblemConstraints<MyProblem, N, M>("MyProblem")`, whose verify() calls verifyConstraints(n, m).
 */
//! Linear (z) and quadratic (Z) penalties on the violation of each general-constraint row, for
//! the intermediate stages and (Z_f, z_f) the terminal one; empty: all rows hard.
struct SoftConstraintWeights {
    Eigen::VectorXd Z, z, Z_f, z_f;
};

template <typename Problem, int STATE_DIM, int CONTROL_DIM>
class ProblemConstraints {
public:
    using ConstraintPtr = std::shared_ptr<ConstraintContainerBase<STATE_DIM, CONTROL_DIM>>;

    /**
     * @brief Box constraints on inputs (null: none). Every row must bound one input with
     * coefficient 1 and the container must have the system's dimensions; nothing changes if not.
     */
    void setInputBoxConstraints(const ConstraintPtr& constraints) {
        setBox(inputBox_, constraints, true, "setInputBoxConstraints", "the input box constraints");
    }
    //! Box constraints on states (null: none); every row must bound one state with coefficient 1.
    void setStateBoxConstraints(const ConstraintPtr& constraints) {
        setBox(stateBox_, constraints, false, "setStateBoxConstraints",
               "the state box constraints");
    }
    //! General constraints lb <= g(x, u, t) <= ub (null: none). Clears their soft weights.
    void setGeneralConstraints(const ConstraintPtr& constraints) {
        checkDims(constraints, "setGeneralConstraints", "the general constraints");
        general_ = constraints;
        soft_ = SoftConstraintWeights();
    }
    /**
     * @brief Makes rows of the general constraints soft: a violation v >= 0 of row i at a stage
     * costs z_i v + Z_i v^2 / 2 there (added to the stage's cost, not scaled by dt) instead of
     * being forbidden; rows with Z_i = z_i = 0 stay hard. Z, z have one entry per intermediate
     * row, Z_f, z_f one per terminal row. Requires the general constraints; the weights must be
     * finite and >= 0 (a ct::Error names the first bad one; the weights do not change then).
     */
    void setSoftGeneralConstraints(const Eigen::VectorXd& Z, const Eigen::VectorXd& z,
                                   const Eigen::VectorXd& Z_f, const Eigen::VectorXd& z_f) {
        const std::string where = std::string(owner_) + "::setSoftGeneralConstraints";
        if (!general_)
            throw ct::Error(where + ": set the general constraints first");
        general_->initialize();
        const Eigen::Index ni =
            static_cast<Eigen::Index>(general_->getIntermediateConstraintsCount());
        const Eigen::Index nt = static_cast<Eigen::Index>(general_->getTerminalConstraintsCount());
        checkSoftWeights(Z, ni, where, "Z");
        checkSoftWeights(z, ni, where, "z");
        checkSoftWeights(Z_f, nt, where, "Z_f");
        checkSoftWeights(z_f, nt, where, "z_f");
        soft_ = SoftConstraintWeights{Z, z, Z_f, z_f};
    }
    bool hasSoftGeneralConstraints() const { return soft_.Z.size() + soft_.Z_f.size() > 0; }
    //! The weights of setSoftGeneralConstraints (all empty: every row hard).
    const SoftConstraintWeights& getSoftGeneralConstraints() const { return soft_; }
    const ConstraintPtr& getInputBoxConstraints() const { return inputBox_; }
    const ConstraintPtr& getStateBoxConstraints() const { return stateBox_; }
    const ConstraintPtr& getGeneralConstraints() const { return general_; }
    bool hasInputBoxConstraints() const { return inputBox_ != nullptr; }
    bool hasStateBoxConstraints() const { return stateBox_ != nullptr; }
    bool hasGeneralConstraints() const { return general_ != nullptr; }

protected:
    explicit ProblemConstraints(const char* owner) : owner_(owner) {}
    ProblemConstraints(const ProblemConstraints&) = default;
    ProblemConstraints& operator=(const ProblemConstraints&) = default;
    ~ProblemConstraints() = default;

    //! Sets the three containers through the setters (for the constructors that take them).
    void setConstraints(const ConstraintPtr& inputBox, const ConstraintPtr& stateBox,
                        const ConstraintPtr& general) {
        setInputBoxConstraints(inputBox);
        setStateBoxConstraints(stateBox);
        setGeneralConstraints(general);
    }
    //! Throws unless every container present has n states and m controls (for verify()).
    void verifyConstraints(int n, int m) const {
        if (inputBox_)
            checkConstraintDims(*inputBox_, n, m, owner_, "the input box constraints");
        if (stateBox_)
            checkConstraintDims(*stateBox_, n, m, owner_, "the state box constraints");
        if (general_)
            checkConstraintDims(*general_, n, m, owner_, "the general constraints");
    }

private:
    static void checkSoftWeights(const Eigen::VectorXd& w, Eigen::Index rows,
                                 const std::string& where, const char* name) {
        if (w.size() != rows)
            throw ct::Error(where + ": " + name + " has " + std::to_string(w.size()) +
                            " entries, the general constraints have " + std::to_string(rows) +
                            " rows");
        for (Eigen::Index i = 0; i < w.size(); ++i)
            if (!std::isfinite(w(i)) || w(i) < 0.0)
                throw ct::Error(where + ": " + name + "(" + std::to_string(i) +
                                ") must be finite and >= 0, got " + std::to_string(w(i)));
    }
    void checkDims(const ConstraintPtr& c, const char* setter, const char* which) const {
        if (!c)
            return;
        const auto& system = static_cast<const Problem&>(*this).getNonlinearSystem();
        checkConstraintDims(*c, system->stateDim(), system->controlDim(),
                            std::string(owner_) + "::" + setter, which);
    }
    void setBox(ConstraintPtr& target, const ConstraintPtr& constraints, bool onInputs,
                const char* setter, const char* which) {
        checkDims(constraints, setter, which);
        if (constraints)
            checkBoxConstraints(*constraints, onInputs, std::string(owner_) + "::" + setter);
        target = constraints;
    }

    const char* owner_;
    ConstraintPtr inputBox_, stateBox_, general_;
    SoftConstraintWeights soft_;
};

}  // namespace optcon
}  // namespace ct
