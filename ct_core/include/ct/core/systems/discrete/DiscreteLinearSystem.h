#pragma once

#include "../../types/StateControlMatrix.h"
#include "../../types/StateMatrix.h"
#include "DiscreteControlledSystem.h"

namespace ct {
namespace core {

/**
 * @brief A discrete-time system given by its Jacobians: x_{n+1} = A_n x_n + B_n u_n.
 *
 * Usage: `sys.getAandB(x, u, n, A, B);`
 */
template <int STATE_DIM, int CONTROL_DIM, typename SCALAR = double>
class DiscreteLinearSystem : public DiscreteControlledSystem<STATE_DIM, CONTROL_DIM, SCALAR> {
public:
    using Base = DiscreteControlledSystem<STATE_DIM, CONTROL_DIM, SCALAR>;
    using typename Base::ControlVectorT;
    using typename Base::StateVectorT;
    using StateMatrixT = StateMatrix<STATE_DIM, SCALAR>;
    using StateControlMatrixT = StateControlMatrix<STATE_DIM, CONTROL_DIM, SCALAR>;

    explicit DiscreteLinearSystem(SYSTEM_TYPE type = GENERAL) : Base(type) {}
    DiscreteLinearSystem(int stateDim, int controlDim, SYSTEM_TYPE type = GENERAL)
        : Base(stateDim, controlDim, type) {}
    DiscreteLinearSystem(const DiscreteLinearSystem&) = default;

    DiscreteLinearSystem* clone() const override = 0;

    //! A_n = df/dx and B_n = df/du at (x_n, u_n, n).
    virtual void getAandB(const StateVectorT& x, const ControlVectorT& u, const int n,
                          StateMatrixT& A, StateControlMatrixT& B) = 0;

    //! x_{n+1} = A_n x_n + B_n u_n.
    void propagateControlledDynamics(const StateVectorT& x, const int n, const ControlVectorT& u,
                                     StateVectorT& xNext) override {
        getAandB(x, u, n, A_, B_);
        xNext.noalias() = A_ * x;
        xNext.noalias() += B_ * u;
    }

private:
    StateMatrixT A_;
    StateControlMatrixT B_;
};

}  // namespace core
}  // namespace ct
