#pragma once

#include <Eigen/Core>
#include <memory>
#include <sstream>
#include <string>

#include <ct/core/common/Checks.h>
#include <ct/core/derivatives/codegen/ADCGScalar.h>

#include "QuadraticApproximation.h"
#include "activation/ActivationBase.h"

namespace ct {
namespace optcon {

/**
 * @brief One term of a cost function: L(x, u, t) = a(t) l(x, u, t), with a time activation a(t).
 *
 * A term gives its value in double and, for the code-generating CostFunctionAD, a traced value
 * l(x, u, p) on ct::core::ADCGScalar, where p = parameters(t) holds its time-varying data (for
 * example references), so that changing a reference needs no recompilation. The built-in terms
 * write l once, as a template on the scalar, and also add their analytic derivatives (used by
 * CostFunctionAnalytical). One term type serves both containers: unlike the original toolbox
 * there is no second scalar template parameter.
 * Usage: `cost.addIntermediateTerm(std::make_shared<TermQuadratic<2, 1>>(Q, R));`
 */
template <int STATE_DIM, int CONTROL_DIM>
class TermBase {
public:
    using StateVectorT = Eigen::Matrix<double, STATE_DIM, 1>;
    using ControlVectorT = Eigen::Matrix<double, CONTROL_DIM, 1>;
    using TracedState = Eigen::Matrix<core::ADCGScalar, STATE_DIM, 1>;
    using TracedControl = Eigen::Matrix<core::ADCGScalar, CONTROL_DIM, 1>;
    using TracedVector = Eigen::Matrix<core::ADCGScalar, Eigen::Dynamic, 1>;
    using ApproximationT = QuadraticApproximation<STATE_DIM, CONTROL_DIM>;

    TermBase(int stateDim, int controlDim, std::string name)
        : stateDim_(stateDim), controlDim_(controlDim), name_(std::move(name)) {
        core::checkDimensionArgument(STATE_DIM, stateDim, "TermBase", "state dimension");
        core::checkDimensionArgument(CONTROL_DIM, controlDim, "TermBase", "control dimension");
    }
    TermBase(const TermBase& other)
        : stateDim_(other.stateDim_),
          controlDim_(other.controlDim_),
          name_(other.name_),
          activation_(other.activation_
                          ? std::shared_ptr<ActivationBase>(other.activation_->clone())
                          : nullptr) {}
    TermBase& operator=(const TermBase&) = delete;
    virtual ~TermBase() = default;

    virtual TermBase* clone() const = 0;

    //! l(x, u, t), without the activation.
    virtual double evaluateLocal(const StateVectorT& x, const ControlVectorT& u, double t) = 0;
    //! a(t) l(x, u, t).
    double evaluate(const StateVectorT& x, const ControlVectorT& u, double t) {
        const double a = activation(t);
        return a == 0.0 ? 0.0 : a * evaluateLocal(x, u, t);
    }

    //! Adds weight * (value, gradient and Hessian of l) at (x, u, t) to `approx`.
    virtual void addQuadraticApproximation(const StateVectorT& /*x*/, const ControlVectorT& /*u*/,
                                           double /*t*/, double /*weight*/,
                                           ApproximationT& /*approx*/) {
        throw ct::Error("cost term '" + name_ +
                        "' has no analytic derivatives; use it in a CostFunctionAD");
    }
    virtual bool hasAnalyticDerivatives() const { return false; }

    //! Number of time-varying parameters p(t) of the traced value.
    virtual int parameterDim() const { return 0; }
    //! Writes p(t) into p[0 .. parameterDim()).
    virtual void parameters(double /*t*/, double* /*p*/) const {}
    //! l(x, u, p) recorded on the tracing scalar.
    virtual core::ADCGScalar evaluateTraced(const TracedState& /*x*/, const TracedControl& /*u*/,
                                            const TracedVector& /*p*/) const {
        throw ct::Error("cost term '" + name_ +
                        "' cannot be traced for code generation; use it in a "
                        "CostFunctionAnalytical");
    }
    virtual bool isTraceable() const { return false; }

    void setTimeActivation(std::shared_ptr<ActivationBase> activation) {
        activation_ = std::move(activation);
    }
    double activation(double t) const {
        return activation_ ? activation_->computeActivation(t) : 1.0;
    }
    bool isActiveAt(double t) const { return activation_ ? activation_->isActive(t) : true; }

    const std::string& name() const { return name_; }
    void setName(const std::string& name) { name_ = name; }
    int stateDim() const { return stateDim_; }
    int controlDim() const { return controlDim_; }

protected:
    int stateDim_, controlDim_;
    std::string name_;
    std::shared_ptr<ActivationBase> activation_;
};

}  // namespace optcon
}  // namespace ct
