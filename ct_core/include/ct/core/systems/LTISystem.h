#pragma once

#include "../common/Checks.h"
#include "LinearSystem.h"

namespace ct {
namespace core {

/**
 * @brief A linear time-invariant system x' = A x + B u.
 *
 * Dynamic sizes take their dimensions from A (n x n) and B (n x m); A and B must be finite.
 * Usage: `auto lti = std::make_shared<LTISystem<2, 1>>(A, B);`
 */
template <int STATE_DIM, int CONTROL_DIM, typename SCALAR = double>
class LTISystem : public LinearSystem<STATE_DIM, CONTROL_DIM, SCALAR> {
public:
    using Base = LinearSystem<STATE_DIM, CONTROL_DIM, SCALAR>;
    using typename Base::ControlVectorT;
    using typename Base::StateControlMatrixT;
    using typename Base::StateMatrixT;
    using typename Base::StateVectorT;
    using typename Base::time_t;

    LTISystem(const StateMatrixT& A, const StateControlMatrixT& B)
        : Base(static_cast<int>(A.rows()), static_cast<int>(B.cols()), GENERAL) {
        setAandB(A, B);
    }
    LTISystem(const LTISystem&) = default;
    LTISystem* clone() const override { return new LTISystem(*this); }

    const StateMatrixT& getDerivativeState(const StateVectorT&, const ControlVectorT&,
                                           const time_t = time_t(0)) override {
        return A_;
    }
    const StateControlMatrixT& getDerivativeControl(const StateVectorT&, const ControlVectorT&,
                                                    const time_t = time_t(0)) override {
        return B_;
    }

    void computeControlledDynamics(const StateVectorT& x, const time_t& /*t*/,
                                   const ControlVectorT& u, StateVectorT& dx) override {
        dx.noalias() = A_ * x;
        dx.noalias() += B_ * u;
    }

    const StateMatrixT& A() const { return A_; }
    const StateControlMatrixT& B() const { return B_; }
    //! Replaces A and B; the dimensions must stay those of the system.
    void setAandB(const StateMatrixT& A, const StateControlMatrixT& B) {
        checkLinearModel(A, B, this->stateDim(), this->controlDim(), "LTISystem");
        A_ = A;
        B_ = B;
    }

private:
    StateMatrixT A_;
    StateControlMatrixT B_;
};

}  // namespace core
}  // namespace ct
