#pragma once

#include "../common/Checks.h"
#include "../types/StateVector.h"
#include "SystemType.h"

namespace ct {
namespace core {

/**
 * @brief An autonomous or time-varying continuous-time system x' = f(x, t).
 *
 * Derive and implement computeDynamics() and clone(). With STATE_DIM = Eigen::Dynamic the state
 * dimension is given to the constructor, and ct's integrators check every state they receive.
 * Usage: `struct Decay : System<1> { void computeDynamics(x, t, dx) override { dx = -x; } ... };`
 */
template <int STATE_DIM, typename SCALAR = double>
class System {
public:
    using StateVectorT = StateVector<STATE_DIM, SCALAR>;
    using time_t = SCALAR;
    using Scalar = SCALAR;
    static constexpr int STATE_DIM_ = STATE_DIM;

    //! Fixed-size systems only.
    explicit System(SYSTEM_TYPE type = GENERAL) : type_(type), stateDim_(STATE_DIM) {
        static_assert(STATE_DIM != Eigen::Dynamic,
                      "a dynamic-size System needs its state dimension: System(stateDim, type)");
    }
    //! Any size; for fixed sizes stateDim must equal STATE_DIM.
    System(int stateDim, SYSTEM_TYPE type) : type_(type), stateDim_(stateDim) {
        checkDimensionArgument(STATE_DIM, stateDim, "System", "state dimension");
    }
    System(const System&) = default;
    System& operator=(const System&) = default;
    virtual ~System() = default;

    //! A deep copy; the caller owns it. Multi-threaded solvers give each thread its own clone.
    virtual System* clone() const = 0;

    //! Writes dx = f(x, t).
    virtual void computeDynamics(const StateVectorT& state, const time_t& t,
                                 StateVectorT& derivative) = 0;

    SYSTEM_TYPE getType() const { return type_; }
    bool isSymplectic() const { return type_ == SYMPLECTIC; }
    //! The state dimension n (STATE_DIM for fixed sizes).
    int stateDim() const { return stateDim_; }

protected:
    SYSTEM_TYPE type_;
    int stateDim_;
};

}  // namespace core
}  // namespace ct
