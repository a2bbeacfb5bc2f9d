#pragma once

#include <memory>
#include <sstream>
#include <string>

#include "ConstraintContainerBase.h"

namespace ct {
namespace optcon {

/**
 * @brief Throws unless a constraint container has n states and m controls; the message names
 * `where` and `which` container. Usage: `checkConstraintDims(*c, n, m, "MyProblem", "the general
 * constraints");`
 */
template <int N, int M>
void checkConstraintDims(const ConstraintContainerBase<N, M>& c, int n, int m,
                         const std::string& where, const char* which) {
    if (c.stateDim() != n || c.controlDim() != m) {
        std::ostringstream os;
        os << where << ": " << which << " have " << c.stateDim() << " states and " << c.controlDim()
           << " controls, the system " << n << " and " << m;
        throw ct::Error(os.str());
    }
}

/**
 * @brief Throws unless every row of a container is a box row on one input (onInputs) or one
 * state: g_r = v_i with exactly one structural non-zero, of value 1, in the Jacobian w.r.t. v,
 * none w.r.t. the other variable, and g_r = 0 at x = 0, u = 0 (checked on a clone at zero).
 * Input box containers have no terminal rows. Usage: `checkBoxConstraints(*c, true,
 * "DiscreteOptConProblem::setInputBoxConstraints");`
 */
template <int N, int M>
void checkBoxConstraints(const ConstraintContainerBase<N, M>& c, bool onInputs,
                         const std::string& where) {
    using Container = ConstraintContainerBase<N, M>;
    const char* what = onInputs ? "input" : "state";
    if (onInputs && c.getTerminalConstraintsCount() > 0) {
        std::ostringstream os;
        os << where << ": the container has " << c.getTerminalConstraintsCount()
           << " terminal rows; input box constraints act on the inputs of the stages only";
        throw ct::Error(os.str());
    }
    std::unique_ptr<Container> probe(c.clone());
    probe->setCurrentStateAndControl(Container::StateVectorT::Zero(c.stateDim()),
                                     Container::ControlVectorT::Zero(c.controlDim()), 0.0);
    for (const bool terminal : {false, true}) {
        Eigen::VectorXi rowsX, colsX, rowsU, colsU;
        if (terminal) {
            if (probe->getTerminalConstraintsCount() == 0)
                continue;
            probe->sparsityPatternStateTerminal(rowsX, colsX);
            probe->sparsityPatternInputTerminal(rowsU, colsU);
        } else {
            if (probe->getIntermediateConstraintsCount() == 0)
                continue;
            probe->sparsityPatternStateIntermediate(rowsX, colsX);
            probe->sparsityPatternInputIntermediate(rowsU, colsU);
        }
        const Eigen::VectorXd g =
            terminal ? probe->evaluateTerminal() : probe->evaluateIntermediate();
        const Eigen::MatrixXd Jx =
            terminal ? probe->jacobianStateTerminal() : probe->jacobianStateIntermediate();
        const Eigen::MatrixXd Ju =
            terminal ? probe->jacobianInputTerminal() : probe->jacobianInputIntermediate();
        const Eigen::VectorXi& rowsSel = onInputs ? rowsU : rowsX;
        const Eigen::VectorXi& colsSel = onInputs ? colsU : colsX;
        const Eigen::VectorXi& rowsOther = onInputs ? rowsX : rowsU;
        const Eigen::MatrixXd& Jsel = onInputs ? Ju : Jx;
        const Eigen::MatrixXd& Jother = onInputs ? Jx : Ju;
        for (Eigen::Index r = 0; r < g.size(); ++r) {
            int count = 0, col = -1, other = 0;
            for (Eigen::Index e = 0; e < rowsSel.size(); ++e)
                if (rowsSel(e) == r) {
                    ++count;
                    col = colsSel(e);
                }
            for (Eigen::Index e = 0; e < rowsOther.size(); ++e)
                other += rowsOther(e) == r ? 1 : 0;
            std::ostringstream detail;
            if (count != 1)
                detail << count << " structural non-zeros in its " << what
                       << " Jacobian, expected 1";
            else if (other != 0 || (Jother.row(r).array() != 0.0).any())
                detail << "it depends on the " << (onInputs ? "state" : "input");
            else if (Jsel(r, col) != 1.0)
                detail << "its coefficient of " << what << " " << col << " is " << Jsel(r, col)
                       << ", expected 1";
            else if ((Jsel.row(r).array() != 0.0).count() != 1)
                detail << "its Jacobian has values outside its sparsity pattern";
            else if (g(r) != 0.0)
                detail << "its value at x = 0, u = 0 is " << g(r) << ", expected 0";
            if (!detail.str().empty()) {
                std::ostringstream os;
                os << where << ": " << (terminal ? "terminal row " : "row ") << r
                   << " of the container is not a box constraint on one " << what << " ("
                   << detail.str() << ")";
                throw ct::Error(os.str());
            }
        }
    }
}

}  // namespace optcon
}  // namespace ct
