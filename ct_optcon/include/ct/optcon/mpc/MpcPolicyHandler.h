#pragma once

#include <algorithm>
#include <cmath>
#include <typeinfo>

#include <ct/core/common/Error.h>
#include <ct/core/control/StateFeedbackController.h>

namespace ct {
namespace optcon {

/**
 * @brief Builds the MPC's warm start from its last solution: the default shifts it in time.
 *
 * The new guess at stage k (time k dt) is the last policy at time k dt + shift: states
 * interpolated linearly between its stages, feedforward and gains held from the stage before;
 * past its end the last values are held. A shift of whole stages reproduces the old solution on
 * the overlap exactly. Derive and override to warm start differently.
 * Usage: `auto guess = handler.designWarmStartingPolicy(0.01, K, dt, lastPolicy);`
 */
template <int STATE_DIM, int CONTROL_DIM>
class MpcPolicyHandler {
public:
    using PolicyT = core::StateFeedbackController<STATE_DIM, CONTROL_DIM>;
    virtual ~MpcPolicyHandler() = default;
    virtual MpcPolicyHandler* clone() const { return new MpcPolicyHandler(*this); }

    /**
     * True if, for a shift of whole stages, designWarmStartingPolicy returns the last policy
     * moved by those stages: the MPC then shifts the solver's own iterate in place instead (no
     * rollout of the overlap). Only this class says so by default; a derived handler whose warm
     * start is that shift too may override this to return true.
     */
    virtual bool warmStartIsStageShift() const { return typeid(*this) == typeid(MpcPolicyHandler); }

    virtual PolicyT designWarmStartingPolicy(double shift, int K, double dt,
                                             const PolicyT& last) const {
        if (last.empty())
            throw ct::Error("MpcPolicyHandler: the last policy is empty");
        if (K < 1 || !(dt > 0.0) || !std::isfinite(shift))
            throw ct::Error("MpcPolicyHandler: needs K >= 1, dt > 0 and a finite shift");
        const auto& xs = last.x_ref();
        const auto& us = last.uff();
        const auto& Ls = last.K();
        const int Klast = int(us.size());
        const double dtLast = last.time().size() > 1 ? last.time()[1] - last.time()[0] : dt;
        typename PolicyT::StateArrayT x(K + 1);
        typename PolicyT::ControlArrayT u(K);
        typename PolicyT::FeedbackArrayT L(K);
        for (int k = 0; k <= K; ++k) {
            // Past the last stage the last values hold: clamp before any conversion to int, so
            // that a jump in time of any size cannot overflow the stage index.
            const double s = std::min(std::max(0.0, (k * dt + shift) / dtLast), double(Klast));
            // Round first so that whole-stage shifts hit the stored stages exactly.
            const double sr = std::round(s);
            const double pos = std::abs(s - sr) < 1e-9 ? sr : s;
            const int j = std::min(int(std::floor(pos)), Klast);
            const double w = std::min(pos - j, 1.0);
            x[k] = j >= Klast ? xs[Klast] : ((1.0 - w) * xs[j] + w * xs[j + 1]).eval();
            if (k < K) {
                const int ju = std::min(j, Klast - 1);
                u[k] = us[ju];
                L[k] = Ls[ju];
            }
        }
        return PolicyT(x, u, L, dt);
    }
};

}  // namespace optcon
}  // namespace ct
