#pragma once

#include <memory>
#include <sstream>

#include <ct/core/systems/discrete/DiscreteControlledSystem.h>
#include <ct/core/systems/discrete/DiscreteLinearSystem.h>

#include "../costfunction/CostFunctionQuadratic.h"
#include "ProblemConstraints.h"

namespace ct {
namespace optcon {

/**
 * @brief A discrete-time optimal control problem: min_u sum_{k<K} L(x_k, u_k, k) + Phi(x_K)
 * subject to x_{k+1} = f(x_k, u_k, k), x_0 = x0, and optionally to box constraints on inputs
 * and states and general constraints lb <= g(x_k, u_k, k) <= ub (containers, null when none).
 * Stage k is passed to the cost and the constraints as time k. The box containers must consist
 * of box rows (ControlInputConstraint, StateConstraint), which solvers treat natively; the
 * constraint setters and getters are those of ProblemConstraints.
 * Usage: `DiscreteOptConProblem<2, 1> problem(50, x0, discreteSystem, cost, discreteLinear);`
 */
template <int STATE_DIM, int CONTROL_DIM>
class DiscreteOptConProblem
    : public ProblemConstraints<DiscreteOptConProblem<STATE_DIM, CONTROL_DIM>, STATE_DIM,
                                CONTROL_DIM> {
public:
    using StateVectorT = Eigen::Matrix<double, STATE_DIM, 1>;
    using SystemPtr = std::shared_ptr<core::DiscreteControlledSystem<STATE_DIM, CONTROL_DIM>>;
    using LinearPtr = std::shared_ptr<core::DiscreteLinearSystem<STATE_DIM, CONTROL_DIM>>;
    using CostPtr = std::shared_ptr<CostFunctionQuadratic<STATE_DIM, CONTROL_DIM>>;
    using ConstraintPtr = std::shared_ptr<ConstraintContainerBase<STATE_DIM, CONTROL_DIM>>;

    DiscreteOptConProblem(int K, const StateVectorT& x0, SystemPtr nonlinearSystem,
                          CostPtr costFunction, LinearPtr linearSystem)
        : ProblemConstraints<DiscreteOptConProblem, STATE_DIM, CONTROL_DIM>(
              "DiscreteOptConProblem"),
          K_(K),
          x0_(x0),
          system_(std::move(nonlinearSystem)),
          linearSystem_(std::move(linearSystem)),
          cost_(std::move(costFunction)) {
        verify();
    }
    //! As above, with constraint containers (each may be null).
    DiscreteOptConProblem(int K, const StateVectorT& x0, SystemPtr nonlinearSystem,
                          CostPtr costFunction, LinearPtr linearSystem,
                          ConstraintPtr inputBoxConstraints,
                          ConstraintPtr stateBoxConstraints = nullptr,
                          ConstraintPtr generalConstraints = nullptr)
        : DiscreteOptConProblem(K, x0, std::move(nonlinearSystem), std::move(costFunction),
                                std::move(linearSystem)) {
        this->setConstraints(inputBoxConstraints, stateBoxConstraints, generalConstraints);
    }

    //! Throws a ct::Error naming what is missing or inconsistent.
    void verify() const {
        const std::string where = "DiscreteOptConProblem";
        if (!system_ || !linearSystem_ || !cost_)
            throw ct::Error(where + ": the " +
                            (!system_         ? "nonlinear system"
                             : !linearSystem_ ? "linear system"
                                              : "cost function") +
                            " is null");
        if (K_ < 1)
            throw ct::Error(where + ": the number of stages K must be >= 1, got " +
                            std::to_string(K_));
        const int n = system_->stateDim(), m = system_->controlDim();
        core::checkSize(x0_, n, where.c_str(), "initial state x0");
        core::checkFinite(x0_, where.c_str(), "initial state x0");
        if (linearSystem_->stateDim() != n || linearSystem_->controlDim() != m ||
            cost_->stateDim() != n || cost_->controlDim() != m) {
            std::ostringstream os;
            os << where << ": dimensions disagree: system " << n << "/" << m << ", linear system "
               << linearSystem_->stateDim() << "/" << linearSystem_->controlDim()
               << ", cost function " << cost_->stateDim() << "/" << cost_->controlDim();
            throw ct::Error(os.str());
        }
        this->verifyConstraints(n, m);
    }

    int getTimeHorizon() const { return K_; }
    void setTimeHorizon(int K) {
        K_ = K;
        verify();
    }
    const StateVectorT& getInitialState() const { return x0_; }
    void setInitialState(const StateVectorT& x0) {
        x0_ = x0;
        verify();
    }
    const SystemPtr& getNonlinearSystem() const { return system_; }
    const LinearPtr& getLinearSystem() const { return linearSystem_; }
    const CostPtr& getCostFunction() const { return cost_; }

private:
    int K_;
    StateVectorT x0_;
    SystemPtr system_;
    LinearPtr linearSystem_;
    CostPtr cost_;
};

}  // namespace optcon
}  // namespace ct
