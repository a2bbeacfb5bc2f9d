#pragma once

#include <string>

#include <ct/core/integration/IntegrationType.h>

#include <ct/core/sensitivity/SensitivityApproximation.h>
#include "../lq/RiccatiIPMSettings.h"

namespace ct {
namespace optcon {

/**
 * @brief Line search on the merit function J + rho * sum_k ||d_k||_1 (d_k the shot defects, rho
 * chosen by the solver, see NLOptConSettings::meritFunctionRho):
 * try alpha_0, alpha_0 n_alpha, alpha_0 n_alpha^2, ... at most maxIterations times.
 *
 * NONE takes the full step; SIMPLE accepts any decrease; ARMIJO accepts
 * merit(alpha) <= merit(0) + armijo_parameter * alpha * dmerit, with dmerit the directional
 * derivative of the merit along the Gauss-Newton step; GOLDSTEIN additionally requires
 * merit(alpha) >= merit(0) + (1 - armijo_parameter) alpha dmerit unless alpha = alpha_0.
 * Usage: `settings.lineSearchSettings.type = LineSearchSettings::TYPE::ARMIJO;`
 */
struct LineSearchSettings {
    enum class TYPE { NONE = 0, SIMPLE, ARMIJO, GOLDSTEIN };
    TYPE type = TYPE::SIMPLE;
    double alpha_0 = 1.0;
    double n_alpha = 0.5;
    int maxIterations = 10;
    double armijo_parameter = 1e-4;
    bool debugPrint = false;

    //! Throws a ct::Error naming the first bad value.
    void validate() const;
};

/**
 * @brief Settings of the constrained LQ solver inside the shooting solvers (the original's
 * LQOCSolverSettings): the interior-point iteration limit num_lqoc_iterations and its debug print,
 * and the remaining RiccatiIPMSettings (tolerances). The interior point warm-starts its
 * multipliers and slacks from the previous iteration's LQ problem.
 * Usage: `settings.lqoc_solver_settings.num_lqoc_iterations = 30;`
 */
struct LQOCSolverSettings {
    int num_lqoc_iterations = 50;
    bool lqoc_debug_print = false;
    RiccatiIPMSettings ipm;  //!< tolerances etc.; maxIterations and verbose come from the above

    //! The interior point's settings, with maxIterations and verbose from the members above.
    RiccatiIPMSettings ipmSettings() const {
        RiccatiIPMSettings s = ipm;
        s.maxIterations = num_lqoc_iterations;
        s.verbose = lqoc_debug_print;
        return s;
    }
};

/**
 * @brief Settings of the Gauss-Newton shooting solvers (NLOptConSolver), with the original
 * toolbox's names and defaults; load() reads them from an INFO or .json file.
 *
 * nlocp_algorithm GNMS with K_shot = 1 is multiple shooting, K_shot > 1 is GNMS(M), and ILQR is
 * single shooting (one shot over the whole horizon, feedback in the forward pass).
 * Usage: `NLOptConSettings s; s.load("solver.info", false, "ilqr");`
 */
struct NLOptConSettings {
    enum NLOCP_ALGORITHM { GNMS = 0, ILQR, NUM_TYPES };
    //! Resource bounds that validate() enforces: a value past them would exhaust memory or run
    //! for hours, so it is an error naming the key instead.
    static constexpr int kMaxThreads = 256, kMaxIterations = 100000, kMaxSubsteps = 10000;
    //! Stages (time horizon / dt) a solver accepts, and the bytes its per-stage workspaces may
    //! take (about 12 (n + m)^2 doubles per stage).
    static constexpr int kMaxStages = 1000000;
    static constexpr double kMaxWorkspaceBytes = 16e9;
    /**
     * The LQ solver: GNRICCATI_SOLVER (unconstrained; a constrained problem takes the interior
     * point instead), or the interior point RiccatiIPMSolver under the original's name
     * HPIPM_SOLVER or its own IPM_SOLVER.
     */
    enum LQOCP_SOLVER { GNRICCATI_SOLVER = 0, HPIPM_SOLVER = 1, IPM_SOLVER = 2 };
    using APPROXIMATION = core::SensitivityApproximationSettings::APPROXIMATION;

    NLOCP_ALGORITHM nlocp_algorithm = GNMS;
    core::IntegrationType integrator = core::RK4;
    APPROXIMATION discretization = APPROXIMATION::FORWARD_EULER;
    bool useSensitivityIntegrator = false;  //!< exact A_k, B_k of the integrator map
    double dt = 0.001;                      //!< stage length
    //! The number of stages of a time horizon T: round(T / dt) (the original's computeK).
    int computeK(double T) const;
    int K_sim = 1;                        //!< integration substeps per stage
    int K_shot = 1;                       //!< stages per shot (GNMS(M))
    double epsilon = 1e-5;                //!< Hessian regularisation of the LQ subproblem
    bool fixedHessianCorrection = false;  //!< epsilon as a fixed shift, else an eigenvalue floor
    //! Record the smallest eigenvalue of every stage's control Hessian (one decomposition a stage;
    //! the LQ solver's getSmallestEigenvalue), as in the original.
    bool recordSmallestEigenvalue = false;
    int max_iterations = 100;
    double min_cost_improvement = 1e-4;  //!< converged when the merit changes by less
    double maxDefectSum = 1e-5;          //!< ... and the defects sum to less
    //! The floor of the merit weight rho on the defects: the solver raises rho at each iteration
    //! to the exact-penalty bound of its LQ step (MeritFunction), never below this value.
    double meritFunctionRho = 0.0;
    //! Converged only with the constraint violation sum_k ||max(0, g - ub, lb - g)||_1 below this.
    double maxConstraintViolation = 1e-6;
    LQOCP_SOLVER lqocp_solver = GNRICCATI_SOLVER;
    LQOCSolverSettings lqoc_solver_settings;
    int nThreads = 1;
    //! The original's thread count for Eigen's OpenMP products. ct is built without OpenMP and
    //! parallelises over stages instead (nThreads), so this is checked (1 to kMaxThreads) and has
    //! no effect; kept so that the original's code and settings files keep working.
    int nThreadsEigen = 1;
    //! With nThreads > 1: the Riccati backward pass runs behind the parallel linearisation
    //! (stage by stage as they are ready) instead of after it. Same result, less time.
    bool pipelineBackwardPass = true;
    LineSearchSettings lineSearchSettings;
    bool printSummary = true;
    bool debugPrint = false;

    //! Reads the keys under `ns` from an INFO (or .json) file; unknown keys and bad values throw
    //! a ct::Error naming the file and the key. Keys not in the file keep their values.
    void load(const std::string& filename, bool verbose = false, const std::string& ns = "alg");
    //! Throws a ct::Error naming the first bad value.
    void validate() const;
    //! One line per setting.
    std::string toString() const;
    //! Stages per shot for the algorithm: K for ILQR (given K), K_shot for GNMS.
    int shotLength(int K) const { return nlocp_algorithm == ILQR ? K : K_shot; }
};

//! The text names of the enums, as in INFO files ("GNMS", "Forward_euler", "ARMIJO").
std::string toString(NLOptConSettings::NLOCP_ALGORITHM algorithm);
std::string toString(NLOptConSettings::APPROXIMATION approximation);
std::string toString(LineSearchSettings::TYPE type);
std::string toString(NLOptConSettings::LQOCP_SOLVER solver);

}  // namespace optcon
}  // namespace ct
