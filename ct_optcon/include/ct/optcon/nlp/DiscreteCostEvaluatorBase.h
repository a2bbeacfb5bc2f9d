#pragma once

#include <Eigen/Core>

#include <ct/core/common/Error.h>

namespace ct {
namespace optcon {

/**
 * @brief The objective f(w) of a nonlinear program, read from the evaluator's own OptVector: the
 * value, the dense gradient and, optionally, the Hessian's lower-triangle non-zeros.
 * Usage: derive, implement eval and evalGradient; the Nlp holds it as costEvaluator_.
 */
class DiscreteCostEvaluatorBase {
public:
    using MapVecXs = Eigen::Map<Eigen::VectorXd>;

    virtual ~DiscreteCostEvaluatorBase() = default;

    virtual double eval() = 0;
    //! df/dw, grad_length entries.
    virtual void evalGradient(size_t grad_length, MapVecXs& grad) = 0;

    //! True when getSparsityPatternHessian and sparseHessianValues are provided.
    virtual bool hasHessian() const { return false; }
    //! Row >= col entries of d2f/dw2.
    virtual void getSparsityPatternHessian(Eigen::VectorXi& iRow, Eigen::VectorXi& jCol) {
        (void)iRow;
        (void)jCol;
        throw ct::Error("DiscreteCostEvaluatorBase: this objective has no Hessian");
    }
    //! The values at those entries for w = optVec (lambda: the constraints' multipliers).
    virtual void sparseHessianValues(const Eigen::VectorXd& optVec, const Eigen::VectorXd& lambda,
                                     Eigen::VectorXd& sparseHes) {
        (void)optVec;
        (void)lambda;
        (void)sparseHes;
        throw ct::Error("DiscreteCostEvaluatorBase: this objective has no Hessian");
    }
};

}  // namespace optcon
}  // namespace ct
