#pragma once

#include <memory>

#include <ct/core/types/ArrayTypes.h>

#include "../costfunction/CostFunctionQuadratic.h"
#include "../lq/GNRiccatiSolver.h"

namespace ct {
namespace optcon {

/**
 * @brief Finite-horizon discrete-time time-varying LQR along a trajectory: the gains K_k of
 * min sum_k dt L2(dx_k, du_k) + Phi2(dx_K) s.t. dx_{k+1} = A_k dx_k + B_k du_k, where L2, Phi2
 * are the second-order expansions of the cost function at (x_k, u_k), so that du_k = K_k dx_k.
 * Usage: `FHDTLQR<2, 1> lqr(cost); lqr.designController(x, u, A, B, dt, K);`
 */
template <int STATE_DIM, int CONTROL_DIM>
class FHDTLQR {
public:
    using CostPtr = std::shared_ptr<CostFunctionQuadratic<STATE_DIM, CONTROL_DIM>>;
    using StateArrayT = core::StateVectorArray<STATE_DIM>;
    using ControlArrayT = core::ControlVectorArray<CONTROL_DIM>;
    using StateMatrixArrayT = core::StateMatrixArray<STATE_DIM>;
    using StateControlMatrixArrayT = core::StateControlMatrixArray<STATE_DIM, CONTROL_DIM>;
    using FeedbackArrayT = core::FeedbackArray<STATE_DIM, CONTROL_DIM>;

    explicit FHDTLQR(const CostPtr& costFunction)
        : cost_(costFunction ? costFunction->clone() : nullptr) {
        if (!cost_)
            throw ct::Error("FHDTLQR: the cost function is null");
    }

    //! x has K+1 entries; u, A, B have K. Writes K gains (du = K dx).
    void designController(const StateArrayT& x, const ControlArrayT& u, const StateMatrixArrayT& A,
                          const StateControlMatrixArrayT& B, double dt, FeedbackArrayT& K) {
        const std::size_t numStages = u.size();
        if (x.size() != numStages + 1 || A.size() != numStages || B.size() != numStages ||
            numStages == 0) {
            std::ostringstream os;
            os << "FHDTLQR::designController: expected x with K+1 and u, A, B with K >= 1 entries; "
                  "got x "
               << x.size() << ", u " << u.size() << ", A " << A.size() << ", B " << B.size();
            throw ct::Error(os.str());
        }
        core::checkPositiveFinite(dt, "FHDTLQR::designController", "dt");
        const int n = cost_->stateDim(), m = cost_->controlDim();
        auto lq = std::make_shared<LQOCProblem<STATE_DIM, CONTROL_DIM>>(static_cast<int>(numStages),
                                                                        n, m);
        for (std::size_t k = 0; k < numStages; ++k) {
            lq->A_[k] = A[k];
            lq->B_[k] = B[k];
            cost_->setCurrentStateAndControl(x[k], u[k], static_cast<double>(k) * dt);
            const auto& a = cost_->intermediate();
            lq->Q_[k] = dt * a.lxx;
            lq->P_[k] = dt * a.lux;
            lq->R_[k] = dt * a.luu;
        }
        cost_->setCurrentStateAndControl(x.back(), u.back(), static_cast<double>(numStages) * dt);
        lq->Q_.back() = cost_->terminal().lxx;
        lq->verify();
        GNRiccatiSolver<STATE_DIM, CONTROL_DIM> riccati;
        riccati.setProblem(lq);
        riccati.solve();
        K.assign(riccati.getFeedback().begin(), riccati.getFeedback().end());
    }

private:
    std::unique_ptr<CostFunctionQuadratic<STATE_DIM, CONTROL_DIM>> cost_;
};

}  // namespace optcon
}  // namespace ct
