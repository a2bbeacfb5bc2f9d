#pragma once

#include <array>
#include <string>
#include <vector>

#include "HyQNmpc.h"

namespace ct {
namespace models {

//! What the closed loop asks of the NMPC: stand, take a push, squat, jump out of the squat.
struct HyQScenario {
    double duration = 3.0;   //!< s
    int plantSubsteps = 10;  //!< RK4 steps of the plant per MPC cycle (dt / substeps each)
    double pushTime = 0.5;   //!< s; a negative time means no push
    //! The push, as a jump of the trunk's velocity in the world frame (m/s).
    Eigen::Vector3d pushVelocity = Eigen::Vector3d(0.0, 0.3, 0.0);
    double squatStart = 1.5, squatEnd = 2.3;  //!< s; squatEnd <= squatStart means no squat
    double squatDepth = 0.08;                 //!< m below the standing height
    /**
     * The squat jump, from the squat (which must be on at jumpTime): the reference trunk pushes
     * off with a constant acceleration to the standing height, flies a ballistic arc with its
     * apex jumpHeight above it (legs in the stance), lands with the push-off mirrored back into
     * the squat, then stands up. A negative time means no jump.
     */
    double jumpTime = -1.0;    //!< s
    double jumpHeight = 0.08;  //!< m, the apex of the reference arc above the standing height

    //! Throws a ct::Error naming the first bad value.
    void validate() const;
};

/**
 * @brief HyQ's whole-body NMPC closed against a simulation of the same robot: the templated
 * rigid-body model with soft contacts (HyQ::system()) integrated by RK4 on a step `plantSubsteps`
 * times finer than the MPC's, under the MPC's time-varying feedback policy.
 *
 * The MPC runs on external time: each cycle it is handed the state at t, and the plant then moves
 * one cycle; the solve time is measured and compared with the cycle (a missed deadline when it is
 * longer). Every cycle is logged (state, torques, contact forces, reference height, solve time).
 * Usage: `HyQNmpc nmpc; HyQClosedLoop loop(nmpc, HyQScenario()); loop.run(); loop.writeCsv(f);`
 */
class HyQClosedLoop {
public:
    struct Sample {
        double t, solveSeconds, referenceHeight;
        //! The solver iteration's phases (s): rollout, linearisation, LQ solve, line search.
        double rollout, linearization, lqSolve, lineSearch;
        Eigen::Matrix<double, 36, 1> x;
        Eigen::Matrix<double, 12, 1> u;
        std::array<Eigen::Vector3d, 4> contactForces;  //!< world frame, LF LH RF RH
    };
    struct Result {
        double rateHzMedian = 0.0, rateHzP99 = 0.0;
        double maxBaseError = 0.0;    //!< m, the trunk's position against its reference
        double finalBaseError = 0.0;  //!< m, at the end
        double maxTiltRad = 0.0;      //!< the largest |roll| or |pitch|
        double longestFlight = 0.0;   //!< s, the longest time with no foot loaded (all < 1 N)
        double apexHeight = 0.0;      //!< m, the trunk's highest point above the standing height
        double maxTorque = 0.0;       //!< Nm, the largest |tau| commanded (every plant step)
        //! Nm, the largest amount by which a commanded |tau_j| exceeded the joint's limit (the
        //! NMPC's limit when torqueLimits is on, else the URDF's effort limit); the plant's
        //! actuators saturate at the limit.
        double maxTorqueViolation = 0.0;
        int missedDeadlines = 0, failures = 0, cycles = 0;
        //! Medians over the cycles (s) of the iteration's phases.
        double rolloutMedian = 0.0, linearizationMedian = 0.0, lqSolveMedian = 0.0,
               lineSearchMedian = 0.0;
        //! "nmpc: rate_hz_median=... rate_hz_p99=... max_base_error_m=... missed_deadlines=...
        //! max_torque_violation_nm=..."
        std::string summaryLine() const;
    };

    //! The NMPC is copied; it tracks the scenario's reference (referenceAt) on the MPC's clock.
    HyQClosedLoop(const HyQNmpc& nmpc, const HyQScenario& scenario);

    //! Runs the scenario from the standing equilibrium; throws a ct::Error if the plant's state
    //! stops being finite.
    Result run();
    const std::vector<Sample>& log() const { return log_; }
    //! Throws a ct::Error before run().
    const HyQNmpc::Mpc& mpc() const;
    //! The reference state and torques at time t (stance, squat, the jump's arc).
    HyQNmpc::Equilibrium referenceAt(double t) const;
    //! One row per cycle: t, base pose, reference height, joints, torques, contact forces, solve
    //! time. Throws a ct::Error if the file cannot be written.
    void writeCsv(const std::string& filename) const;

private:
    double median(double Sample::*field) const;
    //! The trunk lowered by `depth` below the stance, joints interpolated towards the squat.
    void crouch(double depth, double verticalVelocity, double torqueScale,
                HyQNmpc::Equilibrium& out) const;

    HyQNmpc nmpc_;
    HyQScenario scenario_;
    HyQNmpc::Equilibrium squat_;
    double takeoffSpeed_ = 0.0, pushoffTime_ = 0.0, pushoffAcceleration_ = 0.0, flightTime_ = 0.0;
    std::unique_ptr<HyQNmpc::Mpc> mpc_;
    std::vector<Sample> log_;
};

}  // namespace models
}  // namespace ct
