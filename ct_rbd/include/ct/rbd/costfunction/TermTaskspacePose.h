#pragma once

#include <ct/optcon/costfunction/TermBase.h>

#include "TaskspaceKinematics.h"

namespace ct {
namespace rbd {

/**
 * @brief A task-space cost on a frame's world pose: position and orientation error.
 *
 * l = e_p' Q_p e_p + e_R' Q_R e_R with e_p = p(x) - p_ref and the smooth orientation error
 * e_R = vee(R_ref' R(x) - R(x)' R_ref) / 2 (sin of the error angle times its axis; no branches, so
 * it traces). Traceable, with the reference pose as 12 parameters; derivatives come from the
 * codegen engine (CostFunctionAD). Usage: `TermTaskspacePose<12, 6> t(model, "ee", Qp, QR,
 * target);`
 */
template <int STATE_DIM, int CONTROL_DIM>
class TermTaskspacePose : public optcon::TermBase<STATE_DIM, CONTROL_DIM> {
public:
    using Base = optcon::TermBase<STATE_DIM, CONTROL_DIM>;
    using typename Base::ControlVectorT;
    using typename Base::StateVectorT;
    using typename Base::TracedControl;
    using typename Base::TracedState;
    using typename Base::TracedVector;

    TermTaskspacePose(const RigidBodyModel<double>& model, const std::string& frame,
                      const Eigen::Matrix3d& Qposition, const Eigen::Matrix3d& Qrotation,
                      const Isometry3<double>& reference, int stateDim = STATE_DIM,
                      int controlDim = CONTROL_DIM, const std::string& name = "taskspace-pose");
    TermTaskspacePose* clone() const override { return new TermTaskspacePose(*this); }

    void setReference(const Isometry3<double>& reference);
    const Isometry3<double>& reference() const { return reference_; }

    double evaluateLocal(const StateVectorT& x, const ControlVectorT& u, double t) override;

    int parameterDim() const override { return 12; }
    void parameters(double t, double* p) const override;
    core::ADCGScalar evaluateTraced(const TracedState& x, const TracedControl& u,
                                    const TracedVector& p) const override;
    bool isTraceable() const override { return true; }

private:
    //! The cost of pose T against (p_ref, R_ref) on any scalar.
    template <typename S>
    S value(const Isometry3<S>& T, const Vector3<S>& pRef, const Matrix3<S>& RRef) const;

    TaskspaceKinematics kinematics_;
    Eigen::Matrix3d Qp_, QR_;
    Isometry3<double> reference_;
};

}  // namespace rbd
}  // namespace ct

#include "TermTaskspacePose-impl.h"
