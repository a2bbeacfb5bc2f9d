#pragma once

#include <ct/core/systems/ControlledSystem.h>
#include <memory>

#include "../algorithm/Aba.h"
#include "../contact/EEContactModel.h"
#include "FDSystemOptions.h"

namespace ct {
namespace rbd {

/**
 * @brief The forward dynamics of a floating-base robot as a ControlledSystem, optionally with
 * soft ground contacts, actuator dynamics and end-effector forces as inputs.
 *
 * x = (euler XYZ, p, q, w_B, v_B, v): base orientation, base position (world), joints, base
 * angular and linear velocity in base coordinates, joint velocities; 12 + 2n states (36 for a
 * 12-joint quadruped). u = (tau, end-effector forces). x' = (T^-1 w_B, R v_B, v, ABA(...)).
 * Subclasses can map u differently (mapControl), e.g. to a wrench on the base.
 * Usage: `FloatingBaseFDSystem<36, 12> hyq(model, EEContactModel<>(feet));`
 */
template <int STATE_DIM = Eigen::Dynamic, int CONTROL_DIM = Eigen::Dynamic,
          typename SCALAR = double>
class FloatingBaseFDSystem : public core::ControlledSystem<STATE_DIM, CONTROL_DIM, SCALAR> {
public:
    using Base = core::ControlledSystem<STATE_DIM, CONTROL_DIM, SCALAR>;
    using typename Base::ControlVectorT;
    using typename Base::StateVectorT;
    using typename Base::time_t;

    //! Without contacts.
    explicit FloatingBaseFDSystem(const RigidBodyModel<SCALAR>& model,
                                  const FDSystemOptions& options = FDSystemOptions());
    //! With soft contacts at the contact model's frames.
    FloatingBaseFDSystem(const RigidBodyModel<SCALAR>& model, const EEContactModel<SCALAR>& contact,
                         const FDSystemOptions& options = FDSystemOptions());
    //! With the control dimension set by a subclass's own mapControl().
    FloatingBaseFDSystem(const RigidBodyModel<SCALAR>& model,
                         std::shared_ptr<const EEContactModel<SCALAR>> contact,
                         const FDSystemOptions& options, int controlDim);
    FloatingBaseFDSystem* clone() const override { return new FloatingBaseFDSystem(*this); }

    void computeControlledDynamics(const StateVectorT& x, const time_t& t, const ControlVectorT& u,
                                   StateVectorT& dx) override;

    static int stateDimFor(const RigidBodyModel<SCALAR>& model, const FDSystemOptions& options);
    static int controlDimFor(const RigidBodyModel<SCALAR>& model, const FDSystemOptions& options);

    //! The parts of a state.
    Isometry3<SCALAR> basePose(const StateVectorT& x) const;
    MotionVector<SCALAR> baseTwist(const StateVectorT& x) const;
    //! A state from its parts (zero actuator states).
    StateVectorT makeState(const Vector3<SCALAR>& eulerXYZ, const Vector3<SCALAR>& position,
                           const VectorX<SCALAR>& q,
                           const MotionVector<SCALAR>& twist = MotionVector<SCALAR>::Zero(),
                           const VectorX<SCALAR>& v = VectorX<SCALAR>()) const;

    const RigidBodyModel<SCALAR>& model() const { return model_; }
    RigidBodyData<SCALAR>& data() { return data_; }
    const FDSystemOptions& options() const { return options_; }
    int nJoints() const { return model_.nJoints(); }
    bool hasContacts() const { return bool(contact_); }
    const EEContactModel<SCALAR>& contactModel() const;
    //! The contact forces (world coordinates) of the last evaluation, one per contact frame.
    const std::vector<Vector3<SCALAR>>& contactForces() const { return contactForces_; }

protected:
    /**
     * Sets the joint torques tau_ (n) and the applied base wrench baseWrench_ (base coordinates)
     * from u, and may add forces to data_.fext (kinematics with velocities are up to date).
     * The default: tau = u.head(n) (or the actuator outputs), end-effector forces from the rest.
     */
    virtual void mapControl(const StateVectorT& x, const ControlVectorT& u);

    RigidBodyModel<SCALAR> model_;
    RigidBodyData<SCALAR> data_;
    VectorX<SCALAR> tau_;
    ForceVector<SCALAR> baseWrench_;

private:
    std::shared_ptr<const EEContactModel<SCALAR>> contact_;
    FDSystemOptions options_;
    std::vector<int> eeFrames_;
    std::vector<Vector3<SCALAR>> contactForces_;
    VectorX<SCALAR> q_, v_;
};

}  // namespace rbd
}  // namespace ct

#include "FloatingBaseFDSystem-impl.h"
