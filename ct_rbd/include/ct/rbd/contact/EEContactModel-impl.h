#pragma once

#include <cmath>
#include <sstream>

namespace ct {
namespace rbd {

template <typename S>
EEContactModel<S>::EEContactModel(std::vector<int> frames, const Parameters& parameters)
    : frames_(std::move(frames)), parameters_(parameters) {
    const auto positive = [](double value, const char* name) {
        if (!std::isfinite(value) || !(value > 0.0)) {
            std::ostringstream os;
            os << "EEContactModel: " << name << " must be positive and finite, got " << value;
            throw ct::Error(os.str());
        }
    };
    positive(parameters_.stiffness, "stiffness");
    positive(parameters_.alpha, "alpha");
    positive(parameters_.forceScale, "forceScale");
    positive(parameters_.velocityScale, "velocityScale");
    if (!std::isfinite(parameters_.damping) || parameters_.damping < 0.0 ||
        !std::isfinite(parameters_.tangentialDamping) || parameters_.tangentialDamping < 0.0)
        throw ct::Error("EEContactModel: damping and tangentialDamping must be >= 0 and finite");
    if (!std::isfinite(parameters_.groundHeight))
        throw ct::Error("EEContactModel: groundHeight must be finite");
}

template <typename S>
S EEContactModel<S>::softplus(const S& x) {
    using std::abs;
    using std::exp;
    using std::log;
    using std::max;
    // log(1 + e^x) without overflow: max(x, 0) + log(1 + e^-|x|).
    return max(x, S(0)) + log(S(1) + exp(-abs(x)));
}

template <typename S>
S EEContactModel<S>::sigmoid(const S& x) {
    using std::exp;
    return S(1) / (S(1) + exp(-x));
}

template <typename S>
S EEContactModel<S>::smoothVelocity(const S& v) const {
    using std::sqrt;
    using std::tanh;
    const S v0(parameters_.velocityScale);
    switch (parameters_.smoothing) {
        case VelocitySmoothing::Tanh:
            return v0 * tanh(v / v0);
        case VelocitySmoothing::Sigmoid:
            return v / sqrt(S(1) + (v / v0) * (v / v0));
        default:
            return v;
    }
}

template <typename S>
Vector3<S> EEContactModel<S>::force(const Vector3<Nd<S>>& p, const Vector3<Nd<S>>& v) const {
    const Parameters& c = parameters_;
    const S alpha(c.alpha), F0(c.forceScale);
    const S depth = S(c.groundHeight) - p(2);
    const S gate = sigmoid(alpha * depth);
    const S spring = S(c.stiffness) * softplus(alpha * depth) / alpha;
    // The soft clamp keeps the damper from pulling; the gate removes its log(2) F0 offset away
    // from the ground.
    const S normal = gate * F0 * softplus((spring - S(c.damping) * gate * v(2)) / F0);
    Vector3<S> f;
    f(0) = -S(c.tangentialDamping) * gate * smoothVelocity(v(0));
    f(1) = -S(c.tangentialDamping) * gate * smoothVelocity(v(1));
    f(2) = normal;
    return f;
}

template <typename S>
void EEContactModel<S>::apply(const RigidBodyModel<S>& model, RigidBodyData<S>& data,
                              std::vector<Vector3<S>>* forces) const {
    if (forces && forces->size() != frames_.size())
        forces->resize(frames_.size());
    for (std::size_t i = 0; i < frames_.size(); ++i) {
        const Isometry3<S> T = framePose(model, data, frames_[i]);
        const MotionVector<S> vel = frameVelocity(model, data, frames_[i]);
        const Vector3<S> f = force(Vector3<S>(T.translation()), Vector3<S>(vel.template tail<3>()));
        addExternalForce(model, data, frames_[i], f);
        if (forces)
            (*forces)[i] = f;
    }
}

}  // namespace rbd
}  // namespace ct
