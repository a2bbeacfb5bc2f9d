#pragma once

#include <memory>
#include <vector>

#include "../constraint/ConstraintContainerBase.h"
#include "../problem/ContinuousOptConProblem.h"
#include "../problem/LQOCProblem.h"

namespace ct {
namespace optcon {

/**
 * @brief One thread's copy of a problem's constraints for the shooting solvers: the input box,
 * state box and general constraint containers, their l1 violation at a stage, and their
 * linearisation into the bounds of stage k of the LQ subproblem, in the deviations dx, du:
 * box rows lb - x_j <= dx_j <= ub - x_j, general rows lb - g <= (dg/dx) dx + (dg/du) du <= ub - g.
 * Soft general rows (the problem's setSoftGeneralConstraints) pass their weights to the LQ
 * problem, leave the violation and add their penalty (softPenalty) to the stage cost instead.
 *
 * Box containers hold rows that each select one entry (checked by the problem's setters); rows
 * on the same entry combine to the tightest bounds. State bounds at stage 0 are left to the
 * violation's stage-0 exception: x_0 is given, so they neither count nor constrain.
 * Usage: `StageConstraints<2, 1> c(problem); c.enable(lq); c.linearize(k, t, x, u, lq);
 * double v = c.violation(k, t, x, u);`
 */
template <int STATE_DIM, int CONTROL_DIM>
class StageConstraints {
public:
    using ProblemT = ContinuousOptConProblem<STATE_DIM, CONTROL_DIM>;
    using ContainerT = ConstraintContainerBase<STATE_DIM, CONTROL_DIM>;
    using StateVectorT = Eigen::Matrix<double, STATE_DIM, 1>;
    using ControlVectorT = Eigen::Matrix<double, CONTROL_DIM, 1>;

    //! Clones the problem's containers (none: no constraints).
    StageConstraints(const ProblemT& problem, int K);
    StageConstraints(const StageConstraints& other);

    bool any() const { return inputBox_ || stateBox_ || general_; }
    bool hasBox() const { return inputBox_ || stateBox_; }
    int generalIntermediate() const { return ngIntermediate_; }
    int generalTerminal() const { return ngTerminal_; }

    //! Gives the LQ problem the constraint structure (box arrays, general rows per stage).
    void enable(LQOCProblem<STATE_DIM, CONTROL_DIM>& lq) const;
    //! The bounds of stage k (k = K: terminal) around (x, u) at time t.
    void linearize(int k, double t, const StateVectorT& x, const ControlVectorT& u,
                   LQOCProblem<STATE_DIM, CONTROL_DIM>& lq);
    //! sum over the stage's hard rows of max(0, g - ub, lb - g); k = K uses the terminal rows.
    double violation(int k, double t, const StateVectorT& x, const ControlVectorT& u);
    bool hasSoft() const { return soft_.Z.size() + soft_.Z_f.size() > 0; }
    //! sum over the stage's soft general rows of z v + Z v^2 / 2, v = max(0, g - ub, lb - g).
    double softPenalty(int k, double t, const StateVectorT& x, const ControlVectorT& u);

private:
    static std::unique_ptr<ContainerT> cloneOf(const std::shared_ptr<ContainerT>& c);
    //! Row r's violation counts if counted(r) (all rows when counted is empty).
    static double rowsViolation(const Eigen::VectorXd& g, const Eigen::VectorXd& lb,
                                const Eigen::VectorXd& ub, const Eigen::VectorXd& soft = {},
                                const Eigen::VectorXd& softLinear = {});
    //! The stage's soft weights (Z, z), empty when none.
    const Eigen::VectorXd& softQuadratic(bool terminal) const {
        return terminal ? soft_.Z_f : soft_.Z;
    }
    const Eigen::VectorXd& softLinear(bool terminal) const {
        return terminal ? soft_.z_f : soft_.z;
    }
    //! Column of each row of a box container (from its sparsity pattern).
    void indexRows();

    int K_;
    std::unique_ptr<ContainerT> inputBox_, stateBox_, general_;
    std::vector<int> inputColumn_, stateColumn_, stateColumnTerminal_;
    int ngIntermediate_ = 0, ngTerminal_ = 0;
    SoftConstraintWeights soft_;
    ControlVectorT zeroControl_;
};

}  // namespace optcon
}  // namespace ct

#include "StageConstraints-impl.h"
