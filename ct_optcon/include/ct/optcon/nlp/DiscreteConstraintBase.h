#pragma once

#include <Eigen/Core>
#include <string>

#include <ct/core/common/Error.h>

namespace ct {
namespace optcon {

/**
 * @brief One block of constraints of a nonlinear program, lb <= g(w) <= ub, over the variables w
 * that the term reads from its own OptVector: the values, the values of the Jacobian's structural
 * non-zeros (in the order of genSparsityPattern, rows local to the term, columns indices into w)
 * and, optionally, the Hessian of lambda' g.
 * Usage: derive, implement eval / evalSparseJacobian / genSparsityPattern / the bounds / sizes,
 * and add the term to a DiscreteConstraintContainerBase.
 */
class DiscreteConstraintBase {
public:
    using VectorXs = Eigen::VectorXd;

    virtual ~DiscreteConstraintBase() = default;

    //! g(w), getConstraintSize() entries.
    virtual VectorXs eval() = 0;
    //! The Jacobian's non-zeros, getNumNonZerosJacobian() entries.
    virtual VectorXs evalSparseJacobian() = 0;
    virtual size_t getNumNonZerosJacobian() = 0;
    //! Row (local) and column (in w) of each non-zero.
    virtual void genSparsityPattern(Eigen::VectorXi& iRow_vec, Eigen::VectorXi& jCol_vec) = 0;
    virtual VectorXs getLowerBound() = 0;
    virtual VectorXs getUpperBound() = 0;
    virtual size_t getConstraintSize() = 0;

    //! True when the term provides the Hessian of lambda' g (the two functions below).
    virtual bool hasHessian() const { return false; }
    //! The lower-triangle non-zeros (row >= col, indices in w) of sum_i lambda_i d2g_i/dw2.
    virtual void genSparsityPatternHessian(Eigen::VectorXi& iRow, Eigen::VectorXi& jCol) {
        (void)iRow;
        (void)jCol;
        throw ct::Error("DiscreteConstraintBase: this constraint has no Hessian");
    }
    //! The values at those entries for w = optVec and the term's multipliers lambda.
    virtual void sparseHessianValues(const Eigen::VectorXd& optVec, const Eigen::VectorXd& lambda,
                                     Eigen::VectorXd& sparseHes) {
        (void)optVec;
        (void)lambda;
        (void)sparseHes;
        throw ct::Error("DiscreteConstraintBase: this constraint has no Hessian");
    }

protected:
    /**
     * Writes the pattern of a diagonal block: num_elements entries (row r, col col_start + r)
     * from position indexNumber on; returns the number written.
     */
    static size_t genDiagonalIndices(size_t col_start, size_t num_elements,
                                     Eigen::VectorXi& iRow_vec, Eigen::VectorXi& jCol_vec,
                                     size_t indexNumber) {
        for (size_t i = 0; i < num_elements; ++i) {
            iRow_vec(static_cast<Eigen::Index>(indexNumber + i)) = static_cast<int>(i);
            jCol_vec(static_cast<Eigen::Index>(indexNumber + i)) = static_cast<int>(col_start + i);
        }
        return num_elements;
    }
    //! The pattern of a dense num_rows x num_cols block at column col_start, row-major.
    static size_t genBlockIndices(size_t col_start, size_t num_rows, size_t num_cols,
                                  Eigen::VectorXi& iRow_vec, Eigen::VectorXi& jCol_vec,
                                  size_t indexNumber) {
        size_t count = 0;
        for (size_t r = 0; r < num_rows; ++r)
            for (size_t c = 0; c < num_cols; ++c, ++count) {
                iRow_vec(static_cast<Eigen::Index>(indexNumber + count)) = static_cast<int>(r);
                jCol_vec(static_cast<Eigen::Index>(indexNumber + count)) =
                    static_cast<int>(col_start + c);
            }
        return count;
    }
};

}  // namespace optcon
}  // namespace ct
