#pragma once

#include "BoxConstraintBase.h"

namespace ct {
namespace optcon {

/**
 * @brief Box constraints on inputs: u_lb <= u_S <= u_ub on the inputs S selected by a 0/1
 * sparsity vector (all inputs by default).
 *
 * A problem takes a container of these as its input box constraints, which solvers treat
 * natively. For a dynamic state size give the number of states.
 * Usage: `auto c = std::make_shared<ControlInputConstraint<4, 2>>(Eigen::Vector2d(-1, -2),
 * Eigen::Vector2d(1, 2));`
 */
template <int STATE_DIM, int CONTROL_DIM, typename SCALAR = double>
class ControlInputConstraint : public BoxConstraintBase<STATE_DIM, CONTROL_DIM, SCALAR> {
public:
    using Base = BoxConstraintBase<STATE_DIM, CONTROL_DIM, SCALAR>;
    using typename Base::ControlVectorT;
    using typename Base::VectorXs;

    //! Bounds lb, ub (one entry per selected input) on the inputs where sparsity is 1.
    ControlInputConstraint(const VectorXs& u_lb, const VectorXs& u_ub,
                           const Eigen::VectorXi& sparsity, int stateDim = STATE_DIM)
        : Base(u_lb, u_ub, sparsity, stateDim, Base::selectedDim(sparsity.size(), CONTROL_DIM),
               true, "ControlInputConstraint") {}
    //! Bounds on all inputs.
    ControlInputConstraint(const ControlVectorT& u_lb, const ControlVectorT& u_ub,
                           int stateDim = STATE_DIM)
        : ControlInputConstraint(u_lb, u_ub, Eigen::VectorXi::Ones(u_lb.size()), stateDim) {}

    ControlInputConstraint* clone() const override { return new ControlInputConstraint(*this); }
};

}  // namespace optcon
}  // namespace ct
