#pragma once

#include <cstddef>
#include <iostream>
#include <string>

#include "../nlp/NlpSolverSettings.h"

namespace ct {
namespace optcon {

/**
 * @brief The settings of direct multiple shooting (DmsSolver), with the original toolbox's
 * members: N_ shots over T_ seconds, the control spline on each shot, how the cost is
 * evaluated, the shot integrator (Euler and RK4 with steps of dt_sim_, or Dormand-Prince 5(4)
 * with adaptive steps to absErrTol_ / relErrTol_), threads over the shots, and the NLP solver's
 * settings. OPTIMIZE_GRID (shot lengths as variables, at least h_min_) is not built: validate()
 * says so. Loadable from INFO/JSON with strict keys:
 * `dms { N 25  T 5  splineType ZERO_ORDER_HOLD  integrationType RK4  dt_sim 0.01 ... nlp { ... }
 * }`. Usage: `DmsSettings s; s.N_ = 25; s.T_ = 5.0; s.validate();`
 */
struct DmsSettings {
    typedef enum SplineType { ZERO_ORDER_HOLD = 0, PIECEWISE_LINEAR = 1 } SplineType_t;
    typedef enum ObjectiveType { KEEP_TIME_AND_GRID = 0, OPTIMIZE_GRID = 1 } ObjectiveType_t;
    typedef enum IntegrationType { EULER = 0, RK4 = 1, RK5 = 2 } IntegrationType_t;
    //! SIMPLE: the stage cost at the nodes times the shot length (trapezoidal for
    //! PIECEWISE_LINEAR); FULL: the stage cost integrated along each shot with its dynamics.
    typedef enum CostEvaluationType { SIMPLE = 0, FULL = 1 } CostEvaluationType_t;

    size_t N_ = 30;        //!< number of shots
    double T_ = 5.0;       //!< time horizon (s); the solver takes the problem's
    size_t nThreads_ = 1;  //!< threads integrating the shots
    SplineType_t splineType_ = ZERO_ORDER_HOLD;
    CostEvaluationType_t costEvaluationType_ = SIMPLE;
    ObjectiveType_t objectiveType_ = KEEP_TIME_AND_GRID;
    double h_min_ = 0.1;  //!< minimum shot length for OPTIMIZE_GRID
    IntegrationType_t integrationType_ = RK4;
    double dt_sim_ = 0.01;          //!< integration step (fixed schemes) or first step (RK5)
    double absErrTol_ = 1e-10;      //!< RK5 absolute error per step
    double relErrTol_ = 1e-10;      //!< RK5 relative error per step
    int maxStepsPerShot_ = 100000;  //!< RK5: more steps than this in one shot is an error
    NlpSolverSettings solverSettings_;
    bool printSolution_ = false;

    //! Ipopt with the Hessian of the Lagrangian that DmsNlp provides (limited-memory
    //! quasi-Newton stalls or diverges on nonlinear swing-ups; set it back if wanted).
    DmsSettings() { solverSettings_.ipoptSettings_.hessian_approximation_ = "exact"; }

    //! Throws a ct::Error naming the first invalid member.
    void validate() const;
    //! The original's name: validate() as a bool.
    bool parametersOk() const;
    void load(const std::string& filename, bool verbose = false, const std::string& ns = "dms");
    void print(std::ostream& os = std::cout) const;
};

std::string toString(DmsSettings::SplineType_t type);
std::string toString(DmsSettings::IntegrationType_t type);
std::string toString(DmsSettings::CostEvaluationType_t type);

}  // namespace optcon
}  // namespace ct
