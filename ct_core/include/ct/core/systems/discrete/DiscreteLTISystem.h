#pragma once

#include "../../common/Checks.h"
#include "DiscreteLinearSystem.h"

namespace ct {
namespace core {

/**
 * @brief A discrete-time linear time-invariant system x_{n+1} = A x_n + B u_n.
 *
 * Usage: `auto sys = std::make_shared<DiscreteLTISystem<2, 1>>(A, B);`
 */
template <int STATE_DIM, int CONTROL_DIM, typename SCALAR = double>
class DiscreteLTISystem : public DiscreteLinearSystem<STATE_DIM, CONTROL_DIM, SCALAR> {
public:
    using Base = DiscreteLinearSystem<STATE_DIM, CONTROL_DIM, SCALAR>;
    using typename Base::ControlVectorT;
    using typename Base::StateControlMatrixT;
    using typename Base::StateMatrixT;
    using typename Base::StateVectorT;

    DiscreteLTISystem(const StateMatrixT& A, const StateControlMatrixT& B)
        : Base(static_cast<int>(A.rows()), static_cast<int>(B.cols()), GENERAL) {
        setAandB(A, B);
    }
    DiscreteLTISystem(const DiscreteLTISystem&) = default;
    DiscreteLTISystem* clone() const override { return new DiscreteLTISystem(*this); }

    void getAandB(const StateVectorT&, const ControlVectorT&, const int, StateMatrixT& A,
                  StateControlMatrixT& B) override {
        A = A_;
        B = B_;
    }
    void propagateControlledDynamics(const StateVectorT& x, const int /*n*/,
                                     const ControlVectorT& u, StateVectorT& xNext) override {
        xNext.noalias() = A_ * x;
        xNext.noalias() += B_ * u;
    }

    const StateMatrixT& A() const { return A_; }
    const StateControlMatrixT& B() const { return B_; }
    void setAandB(const StateMatrixT& A, const StateControlMatrixT& B) {
        checkLinearModel(A, B, this->stateDim(), this->controlDim(), "DiscreteLTISystem");
        A_ = A;
        B_ = B;
    }

private:
    StateMatrixT A_;
    StateControlMatrixT B_;
};

}  // namespace core
}  // namespace ct
