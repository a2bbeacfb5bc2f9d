#pragma once

#include <vector>

#include "../algorithm/Kinematics.h"

namespace ct {
namespace rbd {

//! How EEContactModel smooths the tangential velocity.
enum class ContactVelocitySmoothing { None, Tanh, Sigmoid };

//! The parameters of EEContactModel (the same for every scalar).
struct EEContactParameters {
    double stiffness = 5000.0;         //!< k, N/m
    double damping = 300.0;            //!< c, N s/m, normal
    double alpha = 300.0;              //!< 1/m: sharpness of penetration smoothing and gate
    double forceScale = 5.0;           //!< F0, N: how softly f_z is kept >= 0
    double groundHeight = 0.0;         //!< h_ground, m
    double tangentialDamping = 300.0;  //!< c_t, N s/m
    ContactVelocitySmoothing smoothing = ContactVelocitySmoothing::Tanh;
    double velocityScale = 0.05;  //!< v0, m/s
};

/**
 * @brief A smooth soft ground contact at end-effector frames, differentiable everywhere, so that
 * AD, codegen and NMPC go through contacts.
 *
 * With penetration d = h_ground - z and gate g = sigmoid(alpha d):
 * f_z = g F0 sp((k sp_a(d) - c g zdot) / F0) (a spring-damper that cannot pull), f_xy =
 * -c_t g s(v_xy) (tangential damping on a smoothed velocity s = v0 tanh(v / v0), or the algebraic
 * sigmoid v / sqrt(1 + (v / v0)^2)), where sp(x) = log(1 + e^x) and sp_a(d) = sp(alpha d) / alpha.
 * Usage: `EEContactModel<double> contact({footA, footB}); contact.apply(model, data);`
 */
template <typename S = double>
class EEContactModel {
public:
    using VelocitySmoothing = ContactVelocitySmoothing;
    using Parameters = EEContactParameters;

    //! Contacts at the given frame ids; throws ct::Error for non-positive or non-finite
    //! parameters.
    explicit EEContactModel(std::vector<int> frames, const Parameters& parameters = Parameters());

    const std::vector<int>& frames() const { return frames_; }
    const Parameters& parameters() const { return parameters_; }

    //! The ground's force on a point at world position p moving with world velocity v.
    Vector3<S> force(const Vector3<Nd<S>>& p, const Vector3<Nd<S>>& v) const;

    /**
     * After forwardKinematics() with velocities: adds each frame's contact force to data.fext and,
     * when `forces` is given (one entry per frame), writes the forces (world coordinates) there.
     */
    void apply(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
               std::vector<Vector3<S>>* forces = nullptr) const;

    template <typename T>
    EEContactModel<T> cast() const {
        return EEContactModel<T>(frames_, parameters_);
    }

private:
    static S softplus(const S& x);
    static S sigmoid(const S& x);
    S smoothVelocity(const S& v) const;

    std::vector<int> frames_;
    Parameters parameters_;
};

}  // namespace rbd
}  // namespace ct

#include "EEContactModel-impl.h"
