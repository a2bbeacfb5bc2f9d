#pragma once

#include "../../common/Checks.h"
#include "../../types/StateVector.h"
#include "../SystemType.h"

namespace ct {
namespace core {

/**
 * @brief A discrete-time system x_{n+1} = f(x_n, n).
 *
 * Usage: `sys.propagateDynamics(x, n, xNext);`
 */
template <int STATE_DIM, typename SCALAR = double>
class DiscreteSystem {
public:
    using StateVectorT = StateVector<STATE_DIM, SCALAR>;
    using Scalar = SCALAR;

    //! Fixed sizes only.
    explicit DiscreteSystem(SYSTEM_TYPE type = GENERAL) : type_(type), stateDim_(STATE_DIM) {
        static_assert(STATE_DIM != Eigen::Dynamic,
                      "a dynamic-size DiscreteSystem needs (stateDim, type)");
    }
    DiscreteSystem(int stateDim, SYSTEM_TYPE type) : type_(type), stateDim_(stateDim) {
        checkDimensionArgument(STATE_DIM, stateDim, "DiscreteSystem", "state dimension");
    }
    DiscreteSystem(const DiscreteSystem&) = default;
    virtual ~DiscreteSystem() = default;

    virtual DiscreteSystem* clone() const = 0;

    //! Writes x_{n+1} = f(x_n, n).
    virtual void propagateDynamics(const StateVectorT& state, const int n,
                                   StateVectorT& stateNext) = 0;

    SYSTEM_TYPE getType() const { return type_; }
    int stateDim() const { return stateDim_; }

protected:
    SYSTEM_TYPE type_;
    int stateDim_;
};

}  // namespace core
}  // namespace ct
