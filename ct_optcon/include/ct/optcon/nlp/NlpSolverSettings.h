#pragma once

#include <iostream>
#include <string>

namespace ct {
namespace optcon {

//! The NLP solvers ct can use. SNOPT is commercial and not packaged: selecting it is an error.
enum class NlpSolverType { IPOPT, SNOPT, NLOPT };
std::string toString(NlpSolverType type);

/**
 * @brief Ipopt's options as the original toolbox names them (each maps to the Ipopt option of the
 * same meaning). hessian_approximation_: "exact" (needs the program's Hessian) or
 * "limited-memory"; derivativeTest_: "none", "first-order", "second-order",
 * "only-second-order". Usage: `s.ipoptSettings_.max_iter_ = 100;`
 */
struct IpoptSettings {
    double tol_ = 1e-8;                 //!< tol: overall convergence tolerance
    double constr_viol_tol_ = 1e-4;     //!< constr_viol_tol: absolute constraint violation
    int max_iter_ = 200;                //!< max_iter
    double restoTol_ = 1e-7;            //!< resto.tol
    double acceptableTol_ = 1e-6;       //!< acceptable_tol
    double restoAcceptableTol_ = 1e-7;  //!< resto.acceptable_tol
    std::string linear_scaling_on_demand_ = "yes";
    std::string hessian_approximation_ = "limited-memory";
    std::string nlp_scaling_method_ = "gradient-based";
    int printLevel_ = 0;  //!< print_level, 0 (silent) .. 12
    std::string print_user_options_ = "no";
    int print_frequency_iter_ = 1;
    std::string derivativeTest_ = "none";
    double derivativeTestTol_ = 1e-4;
    double derivativeTestPerturbation_ = 1e-8;
    double point_perturbation_radius_ = 10;     //!< 0: check at the start point itself
    std::string linearSystemScaling_ = "none";  //!< linear_system_scaling
    std::string linear_solver_ = "mumps";       //!< Debian's Ipopt has MUMPS
    double maxCpuTime_ = 1e6;                   //!< max_cpu_time (s)

    void validate() const;
};

//! The NLopt algorithm: SLSQP, MMA (inequality constraints only), or an augmented Lagrangian
//! (AUGLAG) around L-BFGS. All gradient-based.
enum class NloptAlgorithm { SLSQP, MMA, AUGLAG };
std::string toString(NloptAlgorithm algorithm);

/**
 * @brief NLopt's options: the algorithm, relative tolerances on f and w, the feasibility
 * tolerance of each constraint row, and limits on evaluations and time.
 * printLevel_ > 0 prints a summary table of the evaluations after the solve.
 * Usage: `s.nloptSettings_.algorithm_ = NloptAlgorithm::SLSQP;`
 */
struct NloptSettings {
    NloptAlgorithm algorithm_ = NloptAlgorithm::SLSQP;
    double ftol_rel_ = 1e-12;
    double xtol_rel_ = 1e-10;
    double constraintTol_ = 1e-8;
    int maxEvaluations_ = 2000;
    double maxTimeSeconds_ = 0.0;  //!< 0: no limit
    int printLevel_ = 0;

    void validate() const;
};

//! SNOPT's options, kept so that settings written for the original compile; SNOPT itself is not
//! available (commercial, not packaged for Debian).
struct SnoptSettings {
    int scale_option_param_ = 0;
    int derivative_option_param_ = 1;
    int verify_level_param_ = -1;
    int major_iteration_limit_param_ = 500;
    int minor_iteration_limit_param_ = 500;
    int iteration_limit_param_ = 5000;
    double major_optimality_tolerance_param_ = 1e-6;
    double major_feasibility_tolerance_param_ = 1e-6;
    double minor_feasibility_tolerance_param_ = 1e-6;
    int print_file_param_ = 0;
    int minor_print_level_param_ = 0;
    int major_print_level_param_ = 0;
    int new_basis_file_param_ = 0;
    int old_basis_file_param_ = 0;
    int backup_basis_file_param_ = 0;
    double line_search_tolerance_param_ = 0.9;
    int crash_option_ = 3;
    int hessian_updates_ = 5;
};

/**
 * @brief Which NLP solver runs and with which options, as in the original toolbox, plus
 * nloptSettings_. Loadable from INFO or JSON with strict keys:
 * `nlp { solverType IPOPT  ipopt { tol 1e-8  max_iter 100 }  nlopt { algorithm SLSQP } }`.
 * Usage: `NlpSolverSettings s; s.load("dms.info", false, "nlp");`
 */
struct NlpSolverSettings {
    NlpSolverType solverType_ = NlpSolverType::IPOPT;
    bool useGeneratedCostGradient_ = false;
    bool useGeneratedConstraintJacobian_ = false;
    IpoptSettings ipoptSettings_;
    NloptSettings nloptSettings_;
    SnoptSettings snoptSettings_;

    //! Throws a ct::Error naming the first invalid member (SNOPT: not available).
    void validate() const;
    void load(const std::string& filename, bool verbose = false, const std::string& ns = "nlp");
    void print(std::ostream& os = std::cout) const;
};

}  // namespace optcon
}  // namespace ct
