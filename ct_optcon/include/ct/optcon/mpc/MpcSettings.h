#pragma once

#include <string>

#include <ct/core/integration/IntegrationType.h>

namespace ct {
namespace optcon {

//! How the MPC's time horizon evolves (T0 = the problem's horizon, t0 = the first cycle's time).
enum MPC_MODE {
    //! The final time t0 + T0 stays fixed: T = T0 - (t - t0), until it is used up.
    FIXED_FINAL_TIME,
    //! T = T0 always: the horizon recedes.
    CONSTANT_RECEDING_HORIZON,
    //! The final time stays fixed until the horizon has shrunk to minimumTimeHorizonMpc_, then
    //! the horizon recedes: T = max(T0 - (t - t0), minimumTimeHorizonMpc_).
    FIXED_FINAL_TIME_WITH_MIN_TIME_HORIZON,
    //! The horizon recedes (T = T0) for minimumTimeHorizonMpc_ seconds, then its final time is
    //! frozen and the horizon shrinks until it is used up.
    RECEDING_HORIZON_WITH_FIXED_FINAL_TIME
};

std::string toString(MPC_MODE mode);

/**
 * @brief Settings of ct::optcon::MPC, with the original toolbox's member names; load() reads an
 * INFO or JSON block.
 *
 * Delay compensation: with stateForwardIntegration_ the measured state is integrated forward
 * over the delay (the last solve time when measureDelay_, else fixedDelayUs_, plus
 * additionalDelayUs_) under the running policy, and the new policy starts at t + delay. With
 * postTruncation_ instead, the new policy's first part (the time the solve took) is cut off.
 * Usage: `mpc_settings s; s.load("mpc.info", "mpc"); MPC<Solver> mpc(problem, settings, s);`
 */
struct mpc_settings {
    MPC_MODE mpc_mode = CONSTANT_RECEDING_HORIZON;
    bool stateForwardIntegration_ = false;
    core::IntegrationType stateForwardIntegratorType_ = core::RK4;
    double stateForwardIntegration_dt_ = 0.001;  //!< s
    bool measureDelay_ = false;
    double delayMeasurementMultiplier_ = 1.0;  //!< scales the measured delay
    int fixedDelayUs_ = 0;
    int additionalDelayUs_ = 0;
    bool postTruncation_ = false;
    bool coldStart_ = false;
    //! Time comes only from the t arguments (simulations faster than real time): delays are
    //! fixedDelayUs_ + additionalDelayUs_, never measured.
    bool useExternalTiming_ = false;
    double minimumTimeHorizonMpc_ = 1.0;  //!< s, see MPC_MODE
    int maxIterationsPerCycle_ = 1;       //!< 1: real-time iteration
    double deadlineUs_ = 0.0;  //!< a cycle slower than this is a missed deadline; 0: none

    //! Throws ct::Error naming the first bad value.
    void validate() const;
    //! Reads the keys of block `ns` (unknown keys and bad values throw, naming file and key).
    void load(const std::string& filename, const std::string& ns = "mpc");
};

}  // namespace optcon
}  // namespace ct
