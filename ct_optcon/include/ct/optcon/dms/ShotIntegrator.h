#pragma once

#include <memory>

#include <Eigen/Core>

#include "../problem/ContinuousOptConProblem.h"
#include "DmsSettings.h"

namespace ct {
namespace optcon {

/**
 * @brief One thread's integrator of DMS shots: x' = f(x, u(t), t) over [t_s, t_s + h] from x_s
 * with u(t) = u_s (ZERO_ORDER_HOLD) or u_s + (t - t_s) / h (u_{s+1} - u_s) (PIECEWISE_LINEAR),
 * together with the sensitivities S = d x(t) / d(x_s, u_s[, u_{s+1}]) from the variational
 * equations S' = A S + B du/d(x_s, u_s, u_{s+1}), and (FULL cost) the cost integral
 * J = int L(x, u, t) dt with its gradient int (L_x' S + L_u' du/d(...)) dt. Everything is one
 * augmented ODE stepped by the same explicit Runge-Kutta scheme (Euler, RK4, or Dormand-Prince
 * 5(4) with steps controlled on x and J), so S is the exact derivative of the discrete map for
 * the steps taken. A and B come from the problem's linear system (analytic, AD or generated).
 * Buffers are sized in the constructor: a shot allocates nothing.
 * Usage: `ShotIntegrator<2, 1> shot(problem, settings); shot.integrate(x, u, u, 0, 0.1, true,
 * false, 0.0); shot.xEnd();`
 */
template <int STATE_DIM, int CONTROL_DIM>
class ShotIntegrator {
public:
    using ProblemT = ContinuousOptConProblem<STATE_DIM, CONTROL_DIM>;
    using StateVectorT = Eigen::Matrix<double, STATE_DIM, 1>;
    using ControlVectorT = Eigen::Matrix<double, CONTROL_DIM, 1>;
    using StateMatrixT = Eigen::Matrix<double, STATE_DIM, STATE_DIM>;
    using StateControlMatrixT = Eigen::Matrix<double, STATE_DIM, CONTROL_DIM>;
    using SensitivityT = Eigen::Matrix<double, STATE_DIM, Eigen::Dynamic>;

    ShotIntegrator(const ProblemT& problem, const DmsSettings& settings);
    ShotIntegrator(const ShotIntegrator&) = delete;
    ShotIntegrator& operator=(const ShotIntegrator&) = delete;

    /**
     * Integrates one shot of length h from x at time t (dynamics) / t + costTimeOffset (cost).
     * u1 is used only for PIECEWISE_LINEAR. Throws a ct::Error when the state turns non-finite
     * or RK5's step falls below 1e-12 h (or exceeds maxStepsPerShot_ steps).
     */
    void integrate(const Eigen::Ref<const Eigen::VectorXd>& x,
                   const Eigen::Ref<const Eigen::VectorXd>& u0,
                   const Eigen::Ref<const Eigen::VectorXd>& u1, double t, double h,
                   bool sensitivities, bool cost, double costTimeOffset);

    const StateVectorT& xEnd() const { return z_.x; }
    //! n x p: columns d/dx_s (n), d/du_s (m), and for PIECEWISE_LINEAR d/du_{s+1} (m).
    const SensitivityT& sensitivities() const { return z_.S; }
    double costIntegral() const { return z_.J; }
    //! p entries, in the columns' order.
    const Eigen::VectorXd& costGradient() const { return z_.g; }
    int lastSteps() const { return steps_; }
    int parameterCount() const { return p_; }

    void setCostFunction(const typename ProblemT::CostPtr& cost);
    void setNonlinearSystem(const typename ProblemT::SystemPtr& system);
    void setLinearSystem(const typename ProblemT::LinearPtr& linear);

private:
    //! The augmented state (x, S, J, g) and its derivative.
    struct Augmented {
        StateVectorT x;
        SensitivityT S;
        double J = 0.0;
        Eigen::VectorXd g;
        void resize(int n, int p);
    };
    //! out = z + h sum_j a_j k_j over the first `count` stages.
    void combine(const Augmented& z, double h, const double* a, int count, Augmented& out) const;
    //! k = F(y, t): x' = f, S' = A S + B du/dp, J' = L, g' = S' L_x + (du/dp)' L_u.
    void derivative(const Augmented& y, double t, Augmented& k);
    void rungeKuttaStep(double t, double h, bool adaptive, double* errorNorm);

    std::unique_ptr<core::ControlledSystem<STATE_DIM, CONTROL_DIM>> system_;
    std::unique_ptr<core::LinearSystem<STATE_DIM, CONTROL_DIM>> linear_;
    std::unique_ptr<CostFunctionQuadratic<STATE_DIM, CONTROL_DIM>> cost_;
    DmsSettings settings_;
    int n_, m_, p_;
    bool linearSpline_;

    // The current shot.
    ControlVectorT u0_, u1_, u_;
    double tStart_ = 0.0, h_ = 0.0, costOffset_ = 0.0;
    bool withSensitivities_ = false, withCost_ = false, nonFiniteStage_ = false;
    int steps_ = 0;

    Augmented z_, y_, zNew_;
    Augmented k_[7];
    StateMatrixT A_;
    StateControlMatrixT B_;
    StateVectorT f_;
};

}  // namespace optcon
}  // namespace ct

#include "ShotIntegrator-impl.h"
