#pragma once

#include <type_traits>

#include "ConstraintBase.h"

namespace ct {
namespace optcon {

/**
 * @brief The base of the built-in terms: g is written once as a template on the scalar and gives
 * the plain and the traced value, and the analytic Jacobians are written straight into the
 * caller's buffer (so the `...Into` evaluations allocate nothing).
 *
 * Derived (CRTP; make this base its friend) gives three const member templates on the argument
 * types, which this class calls from every evaluation it overrides:
 * - `value<T>(x, u, g)` writes the k values into g, with T = SCALAR or core::ADCGScalar (take a
 *   coefficient as T with `Base::template lift<T>(c)`);
 * - `stateJacobian(x, u, J)` and `inputJacobian(x, u, J)` write every entry of dg/dx (k x n) and
 *   dg/du (k x m);
 * and overrides the sparsity patterns and their non-zero counts. k is the number of bounds given
 * to setBounds. TRACEABLE false (the default for a scalar that is not a floating-point type, whose
 * coefficients cannot be taken as doubles) makes evaluateTraced throw.
 * Usage: `class MyTerm : public AnalyticConstraintBase<MyTerm<N, M>, N, M>`.
 */
template <typename Derived, int STATE_DIM, int CONTROL_DIM, typename SCALAR = double,
          bool TRACEABLE = std::is_floating_point<SCALAR>::value>
class AnalyticConstraintBase : public ConstraintBase<STATE_DIM, CONTROL_DIM, SCALAR> {
public:
    using Base = ConstraintBase<STATE_DIM, CONTROL_DIM, SCALAR>;
    using typename Base::ControlVectorT;
    using typename Base::MatrixXs;
    using typename Base::StateVectorT;
    using typename Base::TracedControl;
    using typename Base::TracedState;
    using typename Base::TracedVector;
    using typename Base::VectorXs;

    VectorXs evaluate(const StateVectorT& x, const ControlVectorT& u, SCALAR) override {
        VectorXs g(rows());
        derived().template value<SCALAR>(x, u, g);
        return g;
    }
    void evaluateInto(const StateVectorT& x, const ControlVectorT& u, SCALAR,
                      Eigen::Ref<VectorXs> g) override {
        derived().template value<SCALAR>(x, u, g);
    }
    MatrixXs jacobianState(const StateVectorT& x, const ControlVectorT& u, SCALAR t) override {
        MatrixXs J(rows(), this->stateDim_);
        this->jacobianStateInto(x, u, t, J);
        return J;
    }
    MatrixXs jacobianInput(const StateVectorT& x, const ControlVectorT& u, SCALAR t) override {
        MatrixXs J(rows(), this->controlDim_);
        this->jacobianInputInto(x, u, t, J);
        return J;
    }
    void jacobianStateInto(const StateVectorT& x, const ControlVectorT& u, SCALAR,
                           Eigen::Ref<MatrixXs> J) override {
        derived().stateJacobian(x, u, J);
    }
    void jacobianInputInto(const StateVectorT& x, const ControlVectorT& u, SCALAR,
                           Eigen::Ref<MatrixXs> J) override {
        derived().inputJacobian(x, u, J);
    }

    TracedVector evaluateTraced(const TracedState& x, const TracedControl& u,
                                core::ADCGScalar t) const override {
        if constexpr (!TRACEABLE) {
            return Base::evaluateTraced(x, u, t);
        } else {
            TracedVector g(rows());
            derived().template value<core::ADCGScalar>(x, u, g);
            return g;
        }
    }
    bool isTraceable() const override { return TRACEABLE; }

protected:
    AnalyticConstraintBase(int stateDim, int controlDim, std::string name)
        : Base(stateDim, controlDim, std::move(name)) {}

private:
    const Derived& derived() const { return static_cast<const Derived&>(*this); }
    Eigen::Index rows() const { return this->lb_.size(); }
};

}  // namespace optcon
}  // namespace ct
