#pragma once

#include <memory>
#include <sstream>

#include <ct/core/linearization/SystemLinearizer.h>
#include <ct/core/systems/ControlledSystem.h>
#include <ct/core/systems/LinearSystem.h>

#include "../costfunction/CostFunctionQuadratic.h"
#include "ProblemConstraints.h"

namespace ct {
namespace optcon {

/**
 * @brief A continuous-time optimal control problem: min_u  integral_0^tf L(x, u, t) dt + Phi(x(tf))
 * subject to x' = f(x, u, t), x(0) = x0, and optionally to box constraints on inputs and states
 * and general constraints lb <= g(x, u, t) <= ub.
 *
 * It holds the nonlinear system, its linearisation (a numerical-difference SystemLinearizer when
 * none is given), the cost function and the constraint containers (null when none), and
 * validates them with verify(). The box containers must consist of box rows (one input or state
 * each, coefficient 1: ControlInputConstraint, StateConstraint), which solvers treat natively;
 * the constraint setters and getters are those of ProblemConstraints.
 * Usage: `ContinuousOptConProblem<2, 1> problem(3.0, x0, system, cost, linearizer);
 * problem.setInputBoxConstraints(inputBoxes);`
 */
template <int STATE_DIM, int CONTROL_DIM>
class ContinuousOptConProblem
    : public ProblemConstraints<ContinuousOptConProblem<STATE_DIM, CONTROL_DIM>, STATE_DIM,
                                CONTROL_DIM> {
public:
    using StateVectorT = Eigen::Matrix<double, STATE_DIM, 1>;
    using SystemPtr = std::shared_ptr<core::ControlledSystem<STATE_DIM, CONTROL_DIM>>;
    using LinearPtr = std::shared_ptr<core::LinearSystem<STATE_DIM, CONTROL_DIM>>;
    using CostPtr = std::shared_ptr<CostFunctionQuadratic<STATE_DIM, CONTROL_DIM>>;
    using ConstraintPtr = std::shared_ptr<ConstraintContainerBase<STATE_DIM, CONTROL_DIM>>;

    ContinuousOptConProblem(double tf, const StateVectorT& x0, SystemPtr nonlinearSystem,
                            CostPtr costFunction, LinearPtr linearSystem = nullptr)
        : ProblemConstraints<ContinuousOptConProblem, STATE_DIM, CONTROL_DIM>(
              "ContinuousOptConProblem"),
          tf_(tf),
          x0_(x0),
          system_(std::move(nonlinearSystem)),
          linearSystem_(std::move(linearSystem)),
          cost_(std::move(costFunction)) {
        if (system_ && !linearSystem_) {
            linearSystem_ =
                std::make_shared<core::SystemLinearizer<STATE_DIM, CONTROL_DIM>>(system_);
            ownLinearizer_ = true;
        }
        verify();
    }
    /**
     * The original's constructor without the time horizon and the initial state: x0 starts at
     * zero, and a solver refuses the problem until setTimeHorizon has been called.
     */
    ContinuousOptConProblem(SystemPtr nonlinearSystem, CostPtr costFunction,
                            LinearPtr linearSystem = nullptr)
        : ProblemConstraints<ContinuousOptConProblem, STATE_DIM, CONTROL_DIM>(
              "ContinuousOptConProblem"),
          tf_(0.0),
          system_(std::move(nonlinearSystem)),
          linearSystem_(std::move(linearSystem)),
          cost_(std::move(costFunction)),
          horizonSet_(false) {
        if (system_ && !linearSystem_) {
            linearSystem_ =
                std::make_shared<core::SystemLinearizer<STATE_DIM, CONTROL_DIM>>(system_);
            ownLinearizer_ = true;
        }
        if (system_)
            x0_ = StateVectorT::Zero(system_->stateDim());
        check(false);
    }
    //! As above, with constraint containers (each may be null).
    ContinuousOptConProblem(double tf, const StateVectorT& x0, SystemPtr nonlinearSystem,
                            CostPtr costFunction, LinearPtr linearSystem,
                            ConstraintPtr inputBoxConstraints,
                            ConstraintPtr stateBoxConstraints = nullptr,
                            ConstraintPtr generalConstraints = nullptr)
        : ContinuousOptConProblem(tf, x0, std::move(nonlinearSystem), std::move(costFunction),
                                  std::move(linearSystem)) {
        this->setConstraints(inputBoxConstraints, stateBoxConstraints, generalConstraints);
    }

    //! Throws a ct::Error naming what is missing or inconsistent.
    void verify() const { check(true); }

    double getTimeHorizon() const { return tf_; }
    void setTimeHorizon(double tf) {
        tf_ = tf;
        horizonSet_ = true;
        check(true);
    }
    const StateVectorT& getInitialState() const { return x0_; }
    void setInitialState(const StateVectorT& x0) {
        x0_ = x0;
        check(horizonSet_);
    }
    const SystemPtr& getNonlinearSystem() const { return system_; }
    /**
     * A new system; when the problem made its own numerical linearizer (none was given), that
     * linearizer now differentiates the new system. A linear system set by the user stays.
     */
    void setNonlinearSystem(const SystemPtr& s) {
        const SystemPtr oldSystem = system_;
        const LinearPtr oldLinear = linearSystem_;
        system_ = s;
        try {
            if (ownLinearizer_ && s)
                linearSystem_ = std::make_shared<core::SystemLinearizer<STATE_DIM, CONTROL_DIM>>(s);
            check(horizonSet_);
        } catch (...) {
            // Nothing changes when the new system does not fit.
            system_ = oldSystem;
            linearSystem_ = oldLinear;
            throw;
        }
    }
    const LinearPtr& getLinearSystem() const { return linearSystem_; }
    //! The linear system (Jacobians) from now on; the problem no longer makes its own.
    void setLinearSystem(const LinearPtr& s) {
        linearSystem_ = s;
        ownLinearizer_ = false;
        check(horizonSet_);
    }
    const CostPtr& getCostFunction() const { return cost_; }
    void setCostFunction(const CostPtr& c) {
        cost_ = c;
        check(horizonSet_);
    }

    int stateDim() const { return system_->stateDim(); }
    int controlDim() const { return system_->controlDim(); }

private:
    //! verify() with or without the time horizon (not yet set by the original's constructor).
    void check(bool requireHorizon) const {
        const char* where = "ContinuousOptConProblem";
        if (!system_)
            throw ct::Error(std::string(where) + ": the nonlinear system is null");
        if (!linearSystem_)
            throw ct::Error(std::string(where) + ": the linear system is null");
        if (!cost_)
            throw ct::Error(std::string(where) + ": the cost function is null");
        if (requireHorizon && !horizonSet_)
            throw ct::Error(std::string(where) +
                            ": the time horizon is not set (call setTimeHorizon)");
        if (horizonSet_ && (!(tf_ > 0.0) || !std::isfinite(tf_))) {
            std::ostringstream os;
            os << where << ": the time horizon tf must be finite and > 0, got " << tf_;
            throw ct::Error(os.str());
        }
        const int n = system_->stateDim(), m = system_->controlDim();
        core::checkSize(x0_, n, where, "initial state x0");
        core::checkFinite(x0_, where, "initial state x0");
        std::ostringstream os;
        if (linearSystem_->stateDim() != n || linearSystem_->controlDim() != m)
            os << "the linear system has " << linearSystem_->stateDim() << " states and "
               << linearSystem_->controlDim() << " controls";
        else if (cost_->stateDim() != n || cost_->controlDim() != m)
            os << "the cost function has " << cost_->stateDim() << " states and "
               << cost_->controlDim() << " controls";
        if (!os.str().empty())
            throw ct::Error(std::string(where) + ": " + os.str() + ", the system " +
                            std::to_string(n) + " and " + std::to_string(m));
        this->verifyConstraints(n, m);
    }

    double tf_;
    StateVectorT x0_;
    SystemPtr system_;
    LinearPtr linearSystem_;
    CostPtr cost_;
    bool ownLinearizer_ = false;  // linearSystem_ is the SystemLinearizer made for system_
    bool horizonSet_ = true;      // false from the constructor without tf until setTimeHorizon
};

//! The original toolbox's name for the continuous-time problem.
template <int STATE_DIM, int CONTROL_DIM>
using OptConProblem = ContinuousOptConProblem<STATE_DIM, CONTROL_DIM>;

}  // namespace optcon
}  // namespace ct
