#pragma once

#include "../types/ArrayTypes.h"
#include "../types/ControlTrajectory.h"
#include "../types/FeedbackTrajectory.h"
#include "../types/StateTrajectory.h"
#include "Controller.h"
#include "DiscreteController.h"

namespace ct {
namespace core {

/**
 * @brief The time-varying affine policy u(x, t) = u_ff(t) + K(t) (x - x_ref(t)).
 *
 * Built from x_ref (K+1 samples), u_ff (K) and K (K) on the grid t_k = t0 + k dt, and evaluated
 * with zero-order hold or linear interpolation; past the last sample the last values are held, as
 * an MPC policy needs. In discrete time, u_n = u_ff[n] + K[n] (x_n - x_ref[n]). Evaluation writes
 * into preallocated members: one instance per thread. Usage:
 * `StateFeedbackController<2, 1> pi(xRef, uff, K, 0.01); pi.computeControl(x, 0.123, u);`
 */
template <int STATE_DIM, int CONTROL_DIM, typename SCALAR = double>
class StateFeedbackController : public Controller<STATE_DIM, CONTROL_DIM, SCALAR>,
                                public DiscreteController<STATE_DIM, CONTROL_DIM, SCALAR> {
public:
    using StateVectorT = StateVector<STATE_DIM, SCALAR>;
    using ControlVectorT = ControlVector<CONTROL_DIM, SCALAR>;
    using FeedbackMatrixT = FeedbackMatrix<STATE_DIM, CONTROL_DIM, SCALAR>;
    using StateArrayT = StateVectorArray<STATE_DIM, SCALAR>;
    using ControlArrayT = ControlVectorArray<CONTROL_DIM, SCALAR>;
    using FeedbackArrayT = FeedbackArray<STATE_DIM, CONTROL_DIM, SCALAR>;

    //! An empty policy; computeControl throws until update() gives it data.
    StateFeedbackController();
    StateFeedbackController(const StateArrayT& x_ref, const ControlArrayT& uff,
                            const FeedbackArrayT& K, const SCALAR& dt, const SCALAR& t0 = SCALAR(0),
                            InterpolationType interpolation = ZOH);

    StateFeedbackController* clone() const override { return new StateFeedbackController(*this); }

    //! Replaces the policy (same checks as the constructor).
    void update(const StateArrayT& x_ref, const ControlArrayT& uff, const FeedbackArrayT& K,
                const SCALAR& dt, const SCALAR& t0 = SCALAR(0));

    void computeControl(const StateVectorT& x, const SCALAR& t, ControlVectorT& u) override;
    void computeControl(const StateVectorT& x, const int n, ControlVectorT& u) override;

    void setInterpolationType(InterpolationType type);
    InterpolationType getInterpolationType() const { return xRef_.getInterpolationType(); }

    const StateArrayT& x_ref() const { return xRef_.getDataArray(); }
    const ControlArrayT& uff() const { return uff_.getDataArray(); }
    const FeedbackArrayT& K() const { return K_.getDataArray(); }
    const StateTrajectory<STATE_DIM, SCALAR>& getReferenceStateTrajectory() const { return xRef_; }
    const ControlTrajectory<CONTROL_DIM, SCALAR>& getFeedforwardTrajectory() const { return uff_; }
    const FeedbackTrajectory<STATE_DIM, CONTROL_DIM, SCALAR>& getFeedbackTrajectory() const {
        return K_;
    }
    //! The sample times of x_ref (K+1 entries).
    const tpl::TimeArray<SCALAR>& time() const { return xRef_.getTimeArray(); }
    bool empty() const { return uff_.empty(); }
    int stateDim() const { return stateDim_; }
    int controlDim() const { return controlDim_; }

private:
    void requireData(const char* where) const;

    StateTrajectory<STATE_DIM, SCALAR> xRef_;
    ControlTrajectory<CONTROL_DIM, SCALAR> uff_;
    FeedbackTrajectory<STATE_DIM, CONTROL_DIM, SCALAR> K_;
    int stateDim_ = STATE_DIM == Eigen::Dynamic ? 0 : STATE_DIM;
    int controlDim_ = CONTROL_DIM == Eigen::Dynamic ? 0 : CONTROL_DIM;

    // Workspaces: evaluation allocates nothing once these are sized.
    StateVectorT xRefTmp_, dxTmp_;
    FeedbackMatrixT KTmp_;
};

}  // namespace core
}  // namespace ct

#include "StateFeedbackController-impl.h"

// Compiled once in libct_core (src/Instantiations.cpp).
namespace ct {
namespace core {
extern template class StateFeedbackController<Eigen::Dynamic, Eigen::Dynamic, double>;
}
}  // namespace ct
