#pragma once

#include <memory>

#include <ct/optcon/constraint/ConstraintContainerAnalytical.h>
#include <ct/optcon/costfunction/CostFunctionAnalytical.h>
#include <ct/optcon/mpc/MPC.h>
#include <ct/optcon/nloc/NLOptConSolver.h>

namespace ct {
namespace models {

//! Horizon, step and weights of HyQ's whole-body NMPC (diagonal weights, per unit of error).
struct HyQNmpcSettings {
    double horizon = 0.5;  //!< s
    double dt = 0.005;     //!< s, one stage and one MPC cycle
    int nThreads = 1;
    double wOrientation = 2000.0;     //!< roll, pitch, yaw (rad)
    double wPosition = 2000.0;        //!< x, y, z (m)
    double wJoints = 20.0;            //!< joint angles (rad)
    double wAngularVelocity = 10.0;   //!< base, body frame (rad/s)
    double wLinearVelocity = 50.0;    //!< base, body frame (m/s)
    double wJointVelocities = 0.5;    //!< rad/s
    double wTorques = 2e-3;           //!< Nm, about the torques that hold the stance
    double finalWeightFactor = 10.0;  //!< the final cost is this times the stage weights
    /**
     * The MPC's model of a stage: explicit Euler, for which the forward-Euler A_k = I + dt A_c,
     * B_k = dt B_c below are the exact Jacobians (one evaluation of f per stage), or RK4 (four,
     * more accurate; the sensitivities stay forward-Euler unless useSensitivityIntegrator). Euler
     * is stable here: the stiffest contact mode (15 kN/m, 100 N s/m on a foot) has |1 + dt lambda|
     * of about 0.96 at 5 ms. The closed loop's plant is RK4 on a 10x finer step either way.
     */
    core::IntegrationType integrator = core::EULER;
    //! How A_k, B_k of a stage come from the continuous Jacobians (see NLOptConSettings).
    optcon::NLOptConSettings::APPROXIMATION discretization =
        optcon::NLOptConSettings::APPROXIMATION::FORWARD_EULER;
    bool useSensitivityIntegrator = false;  //!< exact Jacobians of the RK4 step (4x the work)
    //! With nThreads > 1, run the backward pass behind the linearisation (NLOptConSettings).
    bool pipelineBackwardPass = true;
    //! Backtrack the real-time iteration's step on the merit function (one more rollout per try).
    bool lineSearch = false;
    //! The Riccati pass's stage products (GNRiccatiSolver::setMatrixProducts); Auto takes the
    //! AVX-512 small-matrix kernels where the CPU has them.
    optcon::RiccatiProducts riccatiProducts = optcon::RiccatiProducts::Auto;

    // Constraints, all off by default. Any of them makes each cycle's LQ subproblem a QP, solved
    // by the interior point (RiccatiIPMSolver) warm-started from the last cycle's multipliers.
    bool torqueLimits = false;  //!< |tau_j| <= the joint's limit (a box on the inputs)
    double torqueLimit = 0.0;   //!< Nm for every joint; 0 takes each joint's URDF effort limit
    bool jointLimits = false;   //!< the URDF's joint position limits (a box on the states)
    //! |f_x|, |f_y| <= mu f_z at every foot (HyQFrictionCone), soft: a violation of v newtons at
    //! a stage costs frictionConeLinearPenalty v + frictionConeQuadraticPenalty v^2 / 2.
    bool frictionCone = false;
    double frictionCoefficient = 0.7;
    double frictionConeLinearPenalty = 1e-2;
    double frictionConeQuadraticPenalty = 1e-3;
    //! Interior-point iterations per cycle (NLOptConSettings' num_lqoc_iterations).
    int ipmIterations = 1;
    //! The feedback phase's new x_0: re-solve the QP (true) or take the IPM's affine policy.
    bool ipmResolveForNewInitialState = false;

    //! Throws a ct::Error naming the first bad value.
    void validate() const;
};

/**
 * @brief Whole-body NMPC of the HyQ quadruped through its soft contacts: the optimal control
 * problem min dt sum_k |x_k - x_ref|_Q^2 + |u_k - u_eq|_R^2 + |x_K - x_ref|_Qf^2 on the 36-state
 * model with code-generated (ahead-of-time) dynamics and Jacobians, solved by GNMS with one
 * iteration per cycle (real-time iteration) in the dynamic-size solver of libct_optcon.
 *
 * The reference is an equilibrium: standing (x_eq, u_eq), or a squat (squatEquilibrium()).
 * Torque limits, joint limits and the feet's friction cones can be switched on in the settings;
 * then each cycle solves a QP by a warm-started interior point.
 * Usage: `HyQNmpc nmpc; auto mpc = nmpc.makeMpc(x0); mpc->setInitialGuess(nmpc.standingGuess());`
 */
class HyQNmpc {
public:
    static constexpr int Dyn = Eigen::Dynamic;
    using Problem = optcon::ContinuousOptConProblem<Dyn, Dyn>;
    using Solver = optcon::NLOptConSolver<Dyn, Dyn>;
    using Mpc = optcon::MPC<Solver>;
    using Policy = core::StateFeedbackController<Dyn, Dyn>;
    using Cost = optcon::CostFunctionAnalytical<Dyn, Dyn>;
    using Constraints = optcon::ConstraintContainerAnalytical<Dyn, Dyn>;

    //! A state and input at which HyQ rests on its four feet: f(x_eq, u_eq) = 0.
    struct Equilibrium {
        Eigen::VectorXd x, u;
    };
    /**
     * Standing still in the nominal stance: solves f(x, u) = 0 for the trunk's roll, pitch and
     * height and the 12 torques (Gauss-Newton on the generated Jacobians). Throws a ct::Error if
     * no equilibrium is found within 1e-9 (m/s^2 and rad/s^2).
     */
    static Equilibrium standingEquilibrium(double heightGuess = 0.55);
    //! The equilibrium with the joints at `joints` (roll, pitch, height and torques solved for).
    static Equilibrium equilibrium(const Eigen::VectorXd& joints, double heightGuess);
    /**
     * Squatting `depth` metres below the stance with the feet where they stand: the joints from
     * inverse kinematics of the four feet (Newton on the foot Jacobians), then the equilibrium.
     */
    static Equilibrium squatEquilibrium(const Equilibrium& stance, double depth);

    explicit HyQNmpc(const HyQNmpcSettings& settings = HyQNmpcSettings());

    const HyQNmpcSettings& settings() const { return settings_; }
    const Equilibrium& equilibrium() const { return equilibrium_; }
    int numStages() const { return K_; }

    //! The stage and final tracking cost around the reference (x_ref, u_ref).
    std::shared_ptr<Cost> cost(const Equilibrium& reference) const;
    //! The same weights on time-varying references (TermQuadTracking, linear interpolation).
    std::shared_ptr<Cost> trackingCost(const core::StateTrajectory<Dyn>& xRef,
                                       const core::ControlTrajectory<Dyn>& uRef) const;
    //! The problem from x0 with the standing cost, or with `cost`.
    Problem problem(const Eigen::VectorXd& x0) const;
    Problem problem(const Eigen::VectorXd& x0, const std::shared_ptr<Cost>& cost) const;
    //! GNMS, one iteration per cycle, stages of dt (settings().integrator), forward-Euler
    //! sensitivities, no line search (the real-time iteration takes the full step).
    optcon::NLOptConSettings solverSettings() const;
    optcon::mpc_settings mpcSettings() const;
    std::unique_ptr<Mpc> makeMpc(const Eigen::VectorXd& x0) const;
    std::unique_ptr<Mpc> makeMpc(const Eigen::VectorXd& x0,
                                 const std::shared_ptr<Cost>& cost) const;
    //! K stages of (x_eq, u_eq) with zero gains.
    Policy standingGuess() const;

    //! Whether any constraint of the settings is on.
    bool constrained() const;
    //! Each joint's torque limit (Nm): settings().torqueLimit, or the URDF's effort limits.
    Eigen::VectorXd jointTorqueLimits() const;
    //! The URDF's joint position limits (rad), lower and upper.
    static void jointPositionLimits(Eigen::VectorXd& lower, Eigen::VectorXd& upper);
    //! The constraint containers of the settings (null where that kind is off).
    std::shared_ptr<Constraints> inputBoxConstraints() const;
    std::shared_ptr<Constraints> stateBoxConstraints() const;
    std::shared_ptr<Constraints> generalConstraints() const;

private:
    //! The diagonal stage weights Q (36 x 36) and R (12 x 12).
    void weights(Eigen::MatrixXd& Q, Eigen::MatrixXd& R) const;

    HyQNmpcSettings settings_;
    Equilibrium equilibrium_;
    int K_;
};

}  // namespace models
}  // namespace ct
