#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "DiscreteConstraintContainerBase.h"
#include "DiscreteCostEvaluatorBase.h"
#include "OptVector.h"

namespace ct {
namespace optcon {

/**
 * @brief A nonlinear program min f(w) s.t. w_lb <= w <= w_ub, g_lb <= g(w) <= g_ub, as NLP solvers
 * (IpoptSolver, NloptSolver) see it: variables (optVariables_), objective (costEvaluator_) and
 * constraints (constraints_, may be null) with a sparse Jacobian of fixed structure, and
 * optionally the sparse Hessian of the Lagrangian sigma f + lambda' g.
 *
 * Derive, set the three members in the constructor and implement updateProblem(), which runs each
 * time the solver moves to a new point (after extractOptimizationVars has stored it). A program
 * with its own fast evaluation (DMS) overrides the evaluate functions instead. Every result is
 * checked for its size and for non-finite entries, which give a ct::Error naming the function.
 * Usage: `auto nlp = std::make_shared<MyNlp>(); IpoptSolver solver(nlp, settings); solver.solve();
 * nlp->getOptimizationVars();`
 */
class Nlp {
public:
    using VectorXs = Eigen::VectorXd;
    using MapVecXs = Eigen::Map<VectorXs>;
    using MapConstVecXs = Eigen::Map<const VectorXs>;
    using MapVecXi = Eigen::Map<Eigen::VectorXi>;

    Nlp() = default;
    virtual ~Nlp() = default;

    //! Called with each new point, before anything is evaluated there.
    virtual void updateProblem() = 0;

    //! f(w) at the current point.
    virtual double evaluateCostFun();
    //! df/dw, n entries.
    virtual void evaluateCostGradient(const size_t n, MapVecXs& grad);
    //! g(w), getConstraintsCount() entries.
    virtual void evaluateConstraints(MapVecXs& values);
    //! The non-zeros of dg/dw in the order of getSparsityPatternJacobian.
    virtual void evaluateConstraintJacobian(const int nele_jac, MapVecXs& jac);
    virtual void getSparsityPatternJacobian(const int nele_jac, MapVecXi& iRow, MapVecXi& jCol);
    virtual size_t getConstraintsCount() const;
    virtual size_t getNonZeroJacobianCount() const;
    virtual void getConstraintBounds(MapVecXs& lowerBound, MapVecXs& upperBound, const size_t m);

    //! True when the exact Hessian of the Lagrangian is available (the three functions below).
    virtual bool hasHessian() const;
    virtual size_t getNonZeroHessianCount();
    //! Lower-triangle entries (row >= col), duplicates merged.
    virtual void getSparsityPatternHessian(const int nele_hes, MapVecXi& iRow, MapVecXi& jCol);
    //! obj_fac d2f/dw2 + sum_i lambda_i d2g_i/dw2 at the current point.
    virtual void evaluateHessian(const int nele_hes, MapVecXs& hes, const double obj_fac,
                                 MapConstVecXs& lambda);

    size_t getVarCount() const;
    void getVariableBounds(MapVecXs& lowerBound, MapVecXs& upperBound, const size_t n) const;
    //! Stores the solver's point; with isNew, calls updateProblem().
    void extractOptimizationVars(const MapConstVecXs& x, bool isNew);
    void getInitialGuess(const size_t n, MapVecXs& x) const;
    //! Stores the solver's final point and multipliers in optVariables_.
    void extractIpoptSolution(const MapConstVecXs& x, const MapConstVecXs& zL,
                              const MapConstVecXs& zU, const MapConstVecXs& lambda);
    const VectorXs& getOptimizationVars() const;
    const std::shared_ptr<OptVector>& getOptVector() const { return optVariables_; }

protected:
    //! Throws unless optVariables_ (and, for the default evaluations, costEvaluator_) are set.
    void requireVariables(const char* where) const;

    std::shared_ptr<DiscreteCostEvaluatorBase> costEvaluator_;
    std::shared_ptr<OptVector> optVariables_;
    std::shared_ptr<DiscreteConstraintContainerBase> constraints_;

private:
    // The merged Hessian structure: raw entries (cost's, then the constraints') map to slots.
    void buildHessianStructure();
    bool hessianBuilt_ = false;
    Eigen::VectorXi hesRows_, hesCols_;  // merged, lower triangle
    std::vector<int> costSlot_, constraintSlot_;
    VectorXs costHes_, constraintHes_, lambdaBuf_;
};

}  // namespace optcon
}  // namespace ct
