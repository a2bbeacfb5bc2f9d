#pragma once

#include "../types/StateControlMatrix.h"
#include "../types/StateMatrix.h"
#include "ControlledSystem.h"

namespace ct {
namespace core {

/**
 * @brief A system given by its Jacobians: x' = A(x, u, t) x + B(x, u, t) u.
 *
 * LTISystem and the linearizers implement it; solvers query A = df/dx and B = df/du.
 * Usage: `const auto& A = lin.getDerivativeState(x, u, t);`
 */
template <int STATE_DIM, int CONTROL_DIM, typename SCALAR = double>
class LinearSystem : public ControlledSystem<STATE_DIM, CONTROL_DIM, SCALAR> {
public:
    using Base = ControlledSystem<STATE_DIM, CONTROL_DIM, SCALAR>;
    using typename Base::ControllerT;
    using typename Base::ControlVectorT;
    using typename Base::StateVectorT;
    using typename Base::time_t;
    using StateMatrixT = StateMatrix<STATE_DIM, SCALAR>;
    using StateControlMatrixT = StateControlMatrix<STATE_DIM, CONTROL_DIM, SCALAR>;

    explicit LinearSystem(SYSTEM_TYPE type = GENERAL) : Base(type) {}
    LinearSystem(int stateDim, int controlDim, SYSTEM_TYPE type = GENERAL)
        : Base(stateDim, controlDim, type) {}
    LinearSystem(const LinearSystem&) = default;
    ~LinearSystem() override = default;

    LinearSystem* clone() const override = 0;

    //! A = df/dx at (x, u, t).
    virtual const StateMatrixT& getDerivativeState(const StateVectorT& x, const ControlVectorT& u,
                                                   const time_t t = time_t(0)) = 0;
    //! B = df/du at (x, u, t).
    virtual const StateControlMatrixT& getDerivativeControl(const StateVectorT& x,
                                                            const ControlVectorT& u,
                                                            const time_t t = time_t(0)) = 0;

    //! Both Jacobians; linearizers override this when computing them together is cheaper.
    virtual void getDerivatives(StateMatrixT& A, StateControlMatrixT& B, const StateVectorT& x,
                                const ControlVectorT& u, const time_t t = time_t(0)) {
        A = getDerivativeState(x, u, t);
        B = getDerivativeControl(x, u, t);
    }

    //! dx = A x + B u.
    void computeControlledDynamics(const StateVectorT& x, const time_t& t, const ControlVectorT& u,
                                   StateVectorT& dx) override {
        dx.noalias() = getDerivativeState(x, u, t) * x;
        dx.noalias() += getDerivativeControl(x, u, t) * u;
    }
};

}  // namespace core
}  // namespace ct
