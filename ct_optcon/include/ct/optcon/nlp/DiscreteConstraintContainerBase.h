#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "DiscreteConstraintBase.h"

namespace ct {
namespace optcon {

/**
 * @brief The constraints lb <= g(w) <= ub of a nonlinear program: the rows of its terms stacked
 * in insertion order, their Jacobian non-zeros concatenated (rows shifted by each term's first
 * row). prepareEvaluation / prepareJacobianEvaluation run before the terms are evaluated (e.g. to
 * integrate the shots once for all continuity terms). A term whose sizes disagree with what it
 * declared gives a ct::Error naming the term's position.
 * Usage: `class MyConstraints : public DiscreteConstraintContainerBase { ...
 * constraints_.push_back( term); ... };`
 */
class DiscreteConstraintContainerBase {
public:
    using VectorXs = Eigen::VectorXd;
    using MapVecXs = Eigen::Map<VectorXs>;
    using MapVecXi = Eigen::Map<Eigen::VectorXi>;

    virtual ~DiscreteConstraintContainerBase() = default;

    //! Called before the values are evaluated at a new point.
    virtual void prepareEvaluation() {}
    //! Called before the Jacobian is evaluated at a new point.
    virtual void prepareJacobianEvaluation() {}

    void evalConstraints(MapVecXs& c_nlp);
    void evalSparseJacobian(MapVecXs& jac_nlp, const int nzz);
    void getSparsityPattern(MapVecXi& iRow_nlp, MapVecXi& jCol_nlp, const int nnz_jac_g);
    size_t getConstraintsCount() const;
    size_t getNonZerosJacobianCount() const;
    void getBounds(MapVecXs& lowerBound, MapVecXs& upperBound);

    //! True when every term provides its Hessian.
    bool hasHessian() const;
    //! The terms' Hessian patterns, concatenated.
    void getSparsityPatternHessian(Eigen::VectorXi& iRow, Eigen::VectorXi& jCol);
    //! The values at those entries, lambda holding one multiplier per constraint row.
    void sparseHessianValues(const VectorXs& optVec, const VectorXs& lambda, VectorXs& sparseHes);

    const std::vector<std::shared_ptr<DiscreteConstraintBase>>& getConstraints() const {
        return constraints_;
    }

protected:
    std::vector<std::shared_ptr<DiscreteConstraintBase>> constraints_;
};

}  // namespace optcon
}  // namespace ct
