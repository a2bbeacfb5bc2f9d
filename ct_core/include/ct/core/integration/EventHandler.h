#pragma once

#include "../types/StateVector.h"

namespace ct {
namespace core {

/**
 * @brief Watches an integration after every accepted step and can stop it.
 *
 * When checkEvent() returns true, the integrator calls handleEvent() and stops; the state and
 * the recorded trajectory end at that step. Usage:
 * `struct HitGround : EventHandler<2> { bool checkEvent(x, t) override { return x(0) < 0; } ... };`
 */
template <int STATE_DIM, typename SCALAR = double>
class EventHandler {
public:
    using StateVectorT = StateVector<STATE_DIM, SCALAR>;

    virtual ~EventHandler() = default;
    //! True if the integration should stop after the step that reached (x, t).
    virtual bool checkEvent(const StateVectorT& state, const SCALAR& t) = 0;
    //! Called once when checkEvent() fired, before the integrator returns.
    virtual void handleEvent(const StateVectorT& state, const SCALAR& t) = 0;
    //! Called at the start of every integration.
    virtual void reset() {}
};

}  // namespace core
}  // namespace ct
