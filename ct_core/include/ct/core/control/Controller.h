#pragma once

#include "../types/ControlVector.h"
#include "../types/StateVector.h"

namespace ct {
namespace core {

/**
 * @brief A continuous-time control law u = pi(x, t).
 *
 * ControlledSystem asks its controller for u before every evaluation of its dynamics.
 * Usage: `class MyLaw : public Controller<2, 1> { void computeControl(x, t, u) override {...} };`
 */
template <int STATE_DIM, int CONTROL_DIM, typename SCALAR = double>
class Controller {
public:
    using StateVectorT = StateVector<STATE_DIM, SCALAR>;
    using ControlVectorT = ControlVector<CONTROL_DIM, SCALAR>;

    virtual ~Controller() = default;

    //! A deep copy; the caller owns it. Covariant, so derived classes return their own type.
    virtual Controller* clone() const = 0;

    //! Writes u = pi(x, t).
    virtual void computeControl(const StateVectorT& state, const SCALAR& t,
                                ControlVectorT& controlAction) = 0;
};

}  // namespace core
}  // namespace ct
