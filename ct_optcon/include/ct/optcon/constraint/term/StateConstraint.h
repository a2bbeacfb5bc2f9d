#pragma once

#include "BoxConstraintBase.h"

namespace ct {
namespace optcon {

/**
 * @brief Box constraints on states: x_lb <= x_S <= x_ub on the states S selected by a 0/1
 * sparsity vector (all states by default).
 *
 * A problem takes a container of these as its state box constraints, which solvers treat
 * natively. For a dynamic input size give the number of inputs.
 * Usage: `auto c = std::make_shared<StateConstraint<4, 2>>(lb, ub, Eigen::Vector4i(1, 0, 1, 0));`
 */
template <int STATE_DIM, int CONTROL_DIM, typename SCALAR = double>
class StateConstraint : public BoxConstraintBase<STATE_DIM, CONTROL_DIM, SCALAR> {
public:
    using Base = BoxConstraintBase<STATE_DIM, CONTROL_DIM, SCALAR>;
    using typename Base::StateVectorT;
    using typename Base::VectorXs;

    //! Bounds lb, ub (one entry per selected state) on the states where sparsity is 1.
    StateConstraint(const VectorXs& x_lb, const VectorXs& x_ub, const Eigen::VectorXi& sparsity,
                    int controlDim = CONTROL_DIM)
        : Base(x_lb, x_ub, sparsity, Base::selectedDim(sparsity.size(), STATE_DIM), controlDim,
               false, "StateConstraint") {}
    //! Bounds on all states.
    StateConstraint(const StateVectorT& x_lb, const StateVectorT& x_ub,
                    int controlDim = CONTROL_DIM)
        : StateConstraint(x_lb, x_ub, Eigen::VectorXi::Ones(x_lb.size()), controlDim) {}

    StateConstraint* clone() const override { return new StateConstraint(*this); }
};

}  // namespace optcon
}  // namespace ct
