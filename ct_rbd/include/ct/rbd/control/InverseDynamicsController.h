#pragma once

#include <ct/core/control/Controller.h>

#include "../algorithm/Rnea.h"

namespace ct {
namespace rbd {

/**
 * @brief Computed-torque control of a fixed-base robot: inverse dynamics with PD feedback.
 *
 * u = RNEA(q, v, a_des + K_p (q_des - q) + K_d (v_des - v)), so that the joint error obeys
 * e'' + K_d e' + K_p e = 0 on the model. The state is (q, v) as in FixBaseFDSystem.
 * Usage: `InverseDynamicsController<> id(model, Kp, Kd); id.setReference(q_des);`
 */
template <int STATE_DIM = Eigen::Dynamic, int CONTROL_DIM = Eigen::Dynamic>
class InverseDynamicsController : public core::Controller<STATE_DIM, CONTROL_DIM, double> {
public:
    using Base = core::Controller<STATE_DIM, CONTROL_DIM, double>;
    using typename Base::ControlVectorT;
    using typename Base::StateVectorT;

    //! Diagonal gains K_p = diag(kp), K_d = diag(kd); both must be positive.
    InverseDynamicsController(const RigidBodyModel<double>& model, const Eigen::VectorXd& kp,
                              const Eigen::VectorXd& kd);
    InverseDynamicsController(const InverseDynamicsController& other)
        : Base(other),
          model_(other.model_),
          data_(model_),
          kp_(other.kp_),
          kd_(other.kd_),
          qDes_(other.qDes_),
          vDes_(other.vDes_),
          aDes_(other.aDes_),
          q_(other.q_),
          v_(other.v_),
          a_(other.a_) {}
    InverseDynamicsController* clone() const override {
        return new InverseDynamicsController(*this);
    }

    //! A constant or instantaneous reference (velocity and acceleration default to zero).
    void setReference(const Eigen::VectorXd& qDes, const Eigen::VectorXd& vDes = Eigen::VectorXd(),
                      const Eigen::VectorXd& aDes = Eigen::VectorXd());
    void computeControl(const StateVectorT& x, const double& t, ControlVectorT& u) override;

private:
    RigidBodyModel<double> model_;
    RigidBodyData<double> data_;
    Eigen::VectorXd kp_, kd_, qDes_, vDes_, aDes_, q_, v_, a_;
};

}  // namespace rbd
}  // namespace ct

#include "InverseDynamicsController-impl.h"
