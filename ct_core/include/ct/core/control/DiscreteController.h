#pragma once

#include "../types/ControlVector.h"
#include "../types/StateVector.h"

namespace ct {
namespace core {

/**
 * @brief A discrete-time control law u_n = pi(x_n, n).
 *
 * DiscreteControlledSystem asks it for u_n before each propagation step.
 * Usage: `controller.computeControl(x, n, u);`
 */
template <int STATE_DIM, int CONTROL_DIM, typename SCALAR = double>
class DiscreteController {
public:
    using StateVectorT = StateVector<STATE_DIM, SCALAR>;
    using ControlVectorT = ControlVector<CONTROL_DIM, SCALAR>;

    virtual ~DiscreteController() = default;

    //! A deep copy; the caller owns it.
    virtual DiscreteController* clone() const = 0;

    //! Writes u_n = pi(x_n, n).
    virtual void computeControl(const StateVectorT& state, const int n,
                                ControlVectorT& controlAction) = 0;
};

}  // namespace core
}  // namespace ct
