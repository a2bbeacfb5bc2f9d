#pragma once

#include <Eigen/Core>

#include "../common/Checks.h"

namespace ct {
namespace core {

/**
 * @brief Derivatives of a vector function y = f(x), R^n -> R^m: value, Jacobian J = df/dx,
 * Hessian of w^T f, and their sparsity patterns.
 *
 * One interface for the three engines (DerivativesNumDiff, DerivativesAD, and the code-generating
 * engine), so that choosing an engine is a constructor, not a rewrite. Results are written into
 * preallocated members and returned by reference. Every call checks the size and finiteness of x.
 * Usage: `const auto& J = derivatives.jacobian(x);`
 */
template <int IN_DIM, int OUT_DIM, typename SCALAR = double>
class Derivatives {
public:
    using InVectorT = Eigen::Matrix<SCALAR, IN_DIM, 1>;
    using OutVectorT = Eigen::Matrix<SCALAR, OUT_DIM, 1>;
    using JacobianT = Eigen::Matrix<SCALAR, OUT_DIM, IN_DIM>;
    using HessianT = Eigen::Matrix<SCALAR, IN_DIM, IN_DIM>;
    using JacobianSparsityT = Eigen::Matrix<bool, OUT_DIM, IN_DIM>;
    using HessianSparsityT = Eigen::Matrix<bool, IN_DIM, IN_DIM>;

    Derivatives(int inputDim, int outputDim) : inputDim_(inputDim), outputDim_(outputDim) {
        checkDimensionArgument(IN_DIM, inputDim, "Derivatives", "input dimension");
        checkDimensionArgument(OUT_DIM, outputDim, "Derivatives", "output dimension");
        y_.setZero(outputDim);
        J_.setZero(outputDim, inputDim);
        H_.setZero(inputDim, inputDim);
    }
    Derivatives(const Derivatives&) = default;
    virtual ~Derivatives() = default;

    //! A deep copy for another thread; the caller owns it.
    virtual Derivatives* clone() const = 0;

    //! y = f(x).
    const OutVectorT& forwardZero(const InVectorT& x) {
        checkInput(x, "Derivatives::forwardZero");
        evaluate(x, y_);
        return y_;
    }
    //! J = df/dx, m x n.
    const JacobianT& jacobian(const InVectorT& x) {
        checkInput(x, "Derivatives::jacobian");
        evaluateJacobian(x, J_);
        return J_;
    }
    //! H = d^2 (w^T f) / dx^2, n x n and symmetric.
    const HessianT& hessian(const InVectorT& x, const OutVectorT& w) {
        checkInput(x, "Derivatives::hessian");
        checkSize(w, outputDim_, "Derivatives::hessian", "weights w");
        checkFinite(w, "Derivatives::hessian", "weights w");
        evaluateHessian(x, w, H_);
        return H_;
    }

    //! Entries of J that can be non-zero. Engines without an expression graph cannot know the
    //! structure and report every entry (a safe over-approximation).
    virtual JacobianSparsityT jacobianSparsity() const {
        return JacobianSparsityT::Constant(outputDim_, inputDim_, true);
    }
    //! Entries of H that can be non-zero (dense for engines without an expression graph).
    virtual HessianSparsityT hessianSparsity() const {
        return HessianSparsityT::Constant(inputDim_, inputDim_, true);
    }

    int inputDim() const { return inputDim_; }
    int outputDim() const { return outputDim_; }

protected:
    virtual void evaluate(const InVectorT& x, OutVectorT& y) = 0;
    virtual void evaluateJacobian(const InVectorT& x, JacobianT& J) = 0;
    virtual void evaluateHessian(const InVectorT& x, const OutVectorT& w, HessianT& H) = 0;

private:
    void checkInput(const InVectorT& x, const char* where) const {
        checkSize(x, inputDim_, where, "input x");
        checkFinite(x, where, "input x");
    }

    int inputDim_, outputDim_;
    OutVectorT y_;
    JacobianT J_;
    HessianT H_;
};

}  // namespace core
}  // namespace ct
