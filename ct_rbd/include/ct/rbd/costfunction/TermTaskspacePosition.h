#pragma once

#include <ct/optcon/costfunction/TermBase.h>

#include "TaskspaceKinematics.h"

namespace ct {
namespace rbd {

/**
 * @brief A task-space cost on a frame's world position: l = (p(x) - p_ref)' Q (p(x) - p_ref).
 *
 * p(x) comes from the robot's forward kinematics (fixed- or floating-base state layout). It is
 * traceable (CostFunctionAD, with p_ref as a parameter, so a new target needs no recompilation)
 * and has analytic derivatives with the Gauss-Newton Hessian 2 J' Q J (CostFunctionAnalytical).
 * Usage: `cost.addIntermediateTerm(std::make_shared<TermTaskspacePosition<12, 6>>(model, "ee", Q,
 * target));`
 */
template <int STATE_DIM, int CONTROL_DIM>
class TermTaskspacePosition : public optcon::TermBase<STATE_DIM, CONTROL_DIM> {
public:
    using Base = optcon::TermBase<STATE_DIM, CONTROL_DIM>;
    using typename Base::ApproximationT;
    using typename Base::ControlVectorT;
    using typename Base::StateVectorT;
    using typename Base::TracedControl;
    using typename Base::TracedState;
    using typename Base::TracedVector;

    TermTaskspacePosition(const RigidBodyModel<double>& model, const std::string& frame,
                          const Eigen::Matrix3d& Q, const Eigen::Vector3d& reference, int stateDim,
                          int controlDim, const std::string& name = "taskspace-position");
    //! Sizes from the template arguments.
    TermTaskspacePosition(const RigidBodyModel<double>& model, const std::string& frame,
                          const Eigen::Matrix3d& Q, const Eigen::Vector3d& reference)
        : TermTaskspacePosition(model, frame, Q, reference, STATE_DIM, CONTROL_DIM) {}
    TermTaskspacePosition* clone() const override { return new TermTaskspacePosition(*this); }

    void setReference(const Eigen::Vector3d& reference);
    const Eigen::Vector3d& reference() const { return reference_; }

    double evaluateLocal(const StateVectorT& x, const ControlVectorT& u, double t) override;
    void addQuadraticApproximation(const StateVectorT& x, const ControlVectorT& u, double t,
                                   double weight, ApproximationT& approx) override;
    bool hasAnalyticDerivatives() const override { return true; }

    int parameterDim() const override { return 3; }
    void parameters(double t, double* p) const override;
    core::ADCGScalar evaluateTraced(const TracedState& x, const TracedControl& u,
                                    const TracedVector& p) const override;
    bool isTraceable() const override { return true; }

private:
    TaskspaceKinematics kinematics_;
    Eigen::Matrix3d Q_;
    Eigen::Vector3d reference_;
};

}  // namespace rbd
}  // namespace ct

#include "TermTaskspacePosition-impl.h"
