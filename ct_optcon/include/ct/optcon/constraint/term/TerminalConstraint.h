#pragma once

#include "BoxConstraintBase.h"

namespace ct {
namespace optcon {

/**
 * @brief A constraint that brings the state to a target: g = x with lb = ub = x_target, or with
 * x_target + lb_offset <= x <= x_target + ub_offset (offsets may be infinite).
 *
 * Usually added with addTerminalConstraint; it is box-shaped, one state per row.
 * Usage: `constraints.addTerminalConstraint(std::make_shared<TerminalConstraint<4, 2>>(x_f),
 * false);`
 */
template <int STATE_DIM, int CONTROL_DIM, typename SCALAR = double>
class TerminalConstraint : public BoxConstraintBase<STATE_DIM, CONTROL_DIM, SCALAR> {
public:
    using Base = BoxConstraintBase<STATE_DIM, CONTROL_DIM, SCALAR>;
    using typename Base::StateVectorT;
    using typename Base::VectorXs;

    //! x = x_target.
    explicit TerminalConstraint(const StateVectorT& x_target, int controlDim = CONTROL_DIM)
        : Base(checkedTarget(x_target), x_target, Eigen::VectorXi::Ones(x_target.size()),
               static_cast<int>(x_target.size()), controlDim, false, "TerminalConstraint") {}
    //! x_target + lb_offset <= x <= x_target + ub_offset.
    TerminalConstraint(const StateVectorT& x_target, const StateVectorT& lb_offset,
                       const StateVectorT& ub_offset, int controlDim = CONTROL_DIM)
        : Base(offsetBound(x_target, lb_offset, "lb_offset"),
               offsetBound(x_target, ub_offset, "ub_offset"),
               Eigen::VectorXi::Ones(x_target.size()), static_cast<int>(x_target.size()),
               controlDim, false, "TerminalConstraint") {}

    TerminalConstraint* clone() const override { return new TerminalConstraint(*this); }

private:
    static const StateVectorT& checkedTarget(const StateVectorT& x_target) {
        core::checkFinite(x_target, "TerminalConstraint", "x_target");
        return x_target;
    }
    static VectorXs offsetBound(const StateVectorT& x_target, const StateVectorT& offset,
                                const char* what) {
        checkedTarget(x_target);
        core::checkSize(offset, x_target.size(), "TerminalConstraint", what);
        return x_target + offset;
    }
};

}  // namespace optcon
}  // namespace ct
