#pragma once

#include "../systems/LinearSystem.h"

namespace ct {
namespace core {

/**
 * @brief The common frame of the continuous linearizers: checks (x, u), asks the engine to fill
 * A = df/dx and B = df/du, and serves them through the LinearSystem interface.
 *
 * Usage: `class MyLinearizer : public LinearizerBase<N, M> { void linearize(x, u, t) override; };`
 */
template <int STATE_DIM, int CONTROL_DIM, typename SCALAR = double>
class LinearizerBase : public LinearSystem<STATE_DIM, CONTROL_DIM, SCALAR> {
public:
    using Base = LinearSystem<STATE_DIM, CONTROL_DIM, SCALAR>;
    using typename Base::ControlVectorT;
    using typename Base::StateControlMatrixT;
    using typename Base::StateMatrixT;
    using typename Base::StateVectorT;
    using typename Base::time_t;

    LinearizerBase(int stateDim, int controlDim, const char* name)
        : Base(stateDim, controlDim), name_(name) {
        A_.setZero(stateDim, stateDim);
        B_.setZero(stateDim, controlDim);
    }
    LinearizerBase(const LinearizerBase&) = default;

    const StateMatrixT& getDerivativeState(const StateVectorT& x, const ControlVectorT& u,
                                           const time_t t = time_t(0)) final {
        checkedLinearize(x, u, t);
        return A_;
    }
    const StateControlMatrixT& getDerivativeControl(const StateVectorT& x, const ControlVectorT& u,
                                                    const time_t t = time_t(0)) final {
        checkedLinearize(x, u, t);
        return B_;
    }
    void getDerivatives(StateMatrixT& A, StateControlMatrixT& B, const StateVectorT& x,
                        const ControlVectorT& u, const time_t t = time_t(0)) final {
        checkedLinearize(x, u, t);
        A = A_;
        B = B_;
    }

protected:
    //! Writes A_ and B_ at (x, u, t); x and u are checked already.
    virtual void linearize(const StateVectorT& x, const ControlVectorT& u, const time_t& t) = 0;

    StateMatrixT A_;
    StateControlMatrixT B_;

private:
    void checkedLinearize(const StateVectorT& x, const ControlVectorT& u, const time_t& t) {
        checkSize(x, this->stateDim(), name_, "state x");
        checkSize(u, this->controlDim(), name_, "control u");
        checkFinite(x, name_, "state x");
        checkFinite(u, name_, "control u");
        linearize(x, u, t);
    }

    const char* name_;
};

}  // namespace core
}  // namespace ct
