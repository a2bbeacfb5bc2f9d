#pragma once

#include "ConstraintContainerBase.h"

namespace ct {
namespace optcon {

/**
 * @brief A constraint container whose Jacobians are its terms' own (analytic for the built-in
 * terms), stacked: J = [dg_1/dx; dg_2/dx; ...], with the terms' sparsity patterns shifted by
 * their row offsets.
 *
 * Each term writes straight into its rows of the preallocated buffers. Any term works here, also
 * one that cannot be traced. Usage: `ConstraintContainerAnalytical<4, 2> c;
 * c.addIntermediateConstraint(term, false); c.initialize();`
 */
template <int STATE_DIM, int CONTROL_DIM>
class ConstraintContainerAnalytical : public ConstraintContainerBase<STATE_DIM, CONTROL_DIM> {
public:
    using Base = ConstraintContainerBase<STATE_DIM, CONTROL_DIM>;
    using typename Base::Stack;

    explicit ConstraintContainerAnalytical(int stateDim = STATE_DIM, int controlDim = CONTROL_DIM)
        : Base(stateDim, controlDim) {}
    ConstraintContainerAnalytical(const ConstraintContainerAnalytical& other) = default;
    ConstraintContainerAnalytical* clone() const override {
        return new ConstraintContainerAnalytical(*this);
    }

protected:
    void initializeStack(bool terminal, Stack& s) override { this->stackTermPatterns(terminal, s); }
    void computeValues(bool terminal, Stack& s) override {
        const auto& u = this->controlOf(terminal);
        for (std::size_t i = 0; i < s.terms.size(); ++i) {
            auto& term = *s.terms[i];
            const Eigen::Index k = static_cast<Eigen::Index>(term.getConstraintSize());
            term.evaluateInto(this->x_, u, this->t_, s.g.segment(s.offsets[i], k));
        }
    }
    void computeJacobians(bool terminal, Stack& s) override {
        const auto& u = this->controlOf(terminal);
        for (std::size_t i = 0; i < s.terms.size(); ++i) {
            auto& term = *s.terms[i];
            const Eigen::Index k = static_cast<Eigen::Index>(term.getConstraintSize());
            term.jacobianStateInto(this->x_, u, this->t_, s.Jx.middleRows(s.offsets[i], k));
            if (!terminal)
                term.jacobianInputInto(this->x_, u, this->t_, s.Ju.middleRows(s.offsets[i], k));
        }
        Base::gatherSparse(s);
    }
};

}  // namespace optcon
}  // namespace ct

namespace ct {
namespace optcon {
// Compiled once in libct_optcon (src/constraint/Instantiations.cpp).
extern template class ConstraintContainerAnalytical<Eigen::Dynamic, Eigen::Dynamic>;
}  // namespace optcon
}  // namespace ct
